// Errors a user can cause (the command line gives each its exit code: cli/exit_codes.hpp).
#pragma once

#include <stdexcept>
#include <string>

namespace rmdf {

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
