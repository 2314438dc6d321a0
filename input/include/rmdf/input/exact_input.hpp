// Exact and enclosed evaluation of input expressions.
#pragma once

#include "rmdf/input/input.hpp"
#include "rmdf/numeric/interval.hpp"

namespace rmdf {

/// Bit size above which an exact rational input is refused (memory guard).
constexpr std::size_t max_rational_bits = 1u << 16;

/// The exact value of a number node of an expression (digits * 10^exp10).
Rational number_value(const Expr_node& n);

/// The exact value of a sqrt-free expression.  \throws Input_error (division by
/// zero, or a value larger than max_rational_bits).
Rational evaluate_rational(const Expr& e, const std::string& field);

/// True when no coordinate of the segment holds a sqrt.
bool is_rational(const Segment_input& s);

Segment<Rational> evaluate_rational(const Segment_input& s);

/// Rigorous enclosures at the current Interval::default_precision().
/// \throws Input_error when a radicand is certainly negative.
Segment<Interval> evaluate_interval(const Segment_input& s);
/// One expression's enclosure (`field` names it in an Input_error).
Interval evaluate_interval(const Expr& e, const std::string& field);

/// Sets the Interval (and MPFR) default precision, in decimal digits, for a scope.
struct Interval_precision {
    unsigned saved_i = Interval::default_precision();
    unsigned saved_f = Mpfr::default_precision();
    explicit Interval_precision(unsigned digits10) {
        Interval::default_precision(digits10);
        Mpfr::default_precision(digits10);
    }
    ~Interval_precision() {
        Interval::default_precision(saved_i);
        Mpfr::default_precision(saved_f);
    }
};

}  // namespace rmdf
