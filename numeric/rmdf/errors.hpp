// Errors a user can cause, each with the exit code the command line gives it.
#pragma once

#include <stdexcept>
#include <string>

namespace rmdf {

/// Documented exit codes of the `rmdf` command (README, "Exit codes").
enum Exit_code : int {
    exit_ok = 0,
    exit_internal = 1,       // a bug: please report
    exit_usage = 2,          // bad command line
    exit_bad_input = 3,      // the input file or a value in it is invalid
    exit_no_interpolant = 4, // valid data that admit no interpolant (the message says why)
    exit_refuted = 5,        // certify: some claim was refuted
    exit_undecided = 6,      // certify: no claim refuted, some undecided
    exit_rejected = 7,       // verify: the certificate does not check
    exit_interrupted = 8,    // fuzz: stopped by SIGINT/SIGTERM (every complete line kept; --resume continues)
    exit_incomplete = 9,     // fuzz-merge, fuzz-report: cases missing, or lines of another campaign
};

/// Bad input: names the field ("p_f[2]", "u_i", "t_i", ...).
struct Input_error : std::runtime_error {
    Input_error(std::string field_, const std::string& msg)
        : std::runtime_error(field_ + ": " + msg), field(std::move(field_)) {}
    std::string field;
};

/// A value of the input beyond the range of double: bad input for the double run only (the
/// exact, interval and MPFR paths read it exactly from its text).
struct Double_range_error : Input_error {
    explicit Double_range_error(const std::string& field_)
        : Input_error(field_, "beyond the range of double: the double run cannot represent it (--arith mpfr, interval and exact read it exactly)") {}
};

/// Valid data for which the scheme has no interpolant; `condition` names the failed one.
struct No_interpolant : std::runtime_error {
    explicit No_interpolant(const std::string& condition) : std::runtime_error("no interpolant: " + condition) {}
};

}  // namespace rmdf
