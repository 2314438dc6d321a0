// Errors a user can cause (the command line gives each its exit code: cli/exit_codes.hpp).
#pragma once

#include <stdexcept>
#include <string>

#include "rmdf/numeric/utf8.hpp"

namespace rmdf {

/// Bad input: names the field ("p_f[2]", "u_i", "t_i", ...).  The message may quote the input: it
/// is kept valid UTF-8 (a quotation cut inside a character is repaired), so that it can be printed
/// as JSON or handed to Python as a str.
/// A message's text: valid UTF-8, and a NUL written \u0000 (what() is a C string: the message ended at a NUL the
/// input held, the eighteenth red team's C8; \0 could be the input's own two characters, the nineteenth's C11).
inline std::string message_text(const std::string& s) {
    std::string out = utf8_clean(s);
    for (std::size_t at = out.find('\0'); at != std::string::npos; at = out.find('\0', at + 6)) out.replace(at, 1, "\\u0000");
    return out;
}

struct Input_error : std::runtime_error {
    Input_error(std::string field_, const std::string& msg) : std::runtime_error(message_text(field_ + ": " + msg)), field(message_text(field_)) {}
    std::string field;
};

/// Valid data on which the double run cannot do what was asked: a value beyond double's range, an
/// overflow in the construction, a sign it cannot tell from rounding.  Not bad input: the message
/// says what double could not do and points at the arithmetic that can (exit code 12).
struct Double_limit : std::runtime_error {
    Double_limit(std::string field_, const std::string& msg)
        : std::runtime_error(utf8_clean(field_ + ": " + msg + "; --arith mpfr, --arith interval and rmdf certify compute it")),
          field(utf8_clean(field_)) {}
    /// With its own remedy (where the other arithmetics do not apply: a choice made in double).
    Double_limit(std::string field_, const std::string& msg, const std::string& remedy)
        : std::runtime_error(utf8_clean(field_ + ": " + msg + "; " + remedy)), field(utf8_clean(field_)) {}
    std::string field;
};

/// A value of the input beyond the range of double (the exact, interval and MPFR paths read it
/// exactly from its text).
struct Double_range_error : Double_limit {
    explicit Double_range_error(const std::string& field_) : Double_limit(field_, "beyond the range of double: the double run cannot represent it") {}
};

/// Valid data for which the scheme has no interpolant; `condition` names the failed one.
struct No_interpolant : std::runtime_error {
    explicit No_interpolant(const std::string& condition) : std::runtime_error("no interpolant: " + condition) {}
};

/// Valid data on which a spline's certificate would leave a segment undecided (or refuted) that
/// the keys do not determine alone: its data rest on the choices before it (a curve's final
/// tangent, a branch, a free roll), so the verdict would not be a fact about the keys (exit code 6).
struct Undecided_by_choice : std::runtime_error {
    explicit Undecided_by_choice(const std::string& why) : std::runtime_error("no certificate: " + why) {}
};

/// A certificate the certifier made that the checker cannot verify (a fact beyond its exact stage's
/// limits, docs/trusted-base.md): it is not written (exit code 10, as `verify` would answer).
struct Cannot_certify : std::runtime_error {
    explicit Cannot_certify(const std::string& why)
        : std::runtime_error("no certificate: the checker could not verify it (" + why + "); nothing is written") {}
};

}  // namespace rmdf
