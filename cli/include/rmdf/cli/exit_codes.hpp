// The documented exit codes of the `rmdf` command (README, "Exit codes").
#pragma once

namespace rmdf {

/// Documented exit codes of the `rmdf` command (README, "Exit codes").
enum Exit_code : int {
    exit_ok = 0,
    exit_internal = 1,        // a bug: please report
    exit_usage = 2,           // bad command line
    exit_bad_input = 3,       // the input file or a value in it is invalid
    exit_no_interpolant = 4,  // valid data that admit no interpolant (the message says why)
    exit_refuted = 5,         // certify: some claim was refuted
    exit_undecided = 6,       // certify: no claim refuted, some undecided (a spline: no certificate, a segment after a choice stays unproved)
    exit_rejected = 7,        // verify: the certificate does not check
    exit_interrupted = 8,     // fuzz: stopped by SIGINT/SIGTERM (every complete line kept; --resume continues)
    exit_incomplete = 9,      // fuzz-merge, fuzz-report: cases missing, or lines of another campaign
    exit_cannot_verify = 10,  // verify: a fact is beyond the checker's exact stage (never "valid"); certify, audit: so no certificate
    exit_write_failed = 11,   // an output could not be written (the file and the cause named; nothing half-written is left)
    exit_double_limit = 12,   // valid data beyond what the double run can compute (overflow, a sign within rounding): use --arith mpfr or certify
};

}  // namespace rmdf
