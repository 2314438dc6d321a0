// Exact real expressions of the input: integers, decimals (exactly as written),
// + - * /, parentheses and sqrt(...).  "-0.963624" is -963624/10^6, "1e-3" is 1/1000.
//
// Parsed once into a small tree; evaluated over any scalar by evaluate<T>()
// (double, MPFR here; GMP rationals, CORE::Expr and intervals in exact/).
#pragma once

#include <string>
#include <vector>

#include "rmdf/numeric/errors.hpp"

namespace rmdf {

/// Limits that keep a hostile input from exhausting memory or the stack.
struct Expr_limits {
    static constexpr std::size_t max_length = 4096;  ///< characters of one expression
    static constexpr int max_depth = 64;             ///< nesting of parentheses, sqrt and unary signs
    static constexpr int max_digits = 1000;          ///< digits of one number
    static constexpr long max_exponent = 1000;       ///< |e| of a decimal exponent
};

struct Expr_node {
    enum Kind { number, add, sub, mul, div, neg, sqrt } kind = number;
    std::string digits;  ///< number: the decimal digits, no sign, no point (value = digits * 10^exp10)
    long exp10 = 0;
    int a = -1, b = -1;  ///< operands (indices into the node list)
};

class Expr {
public:
    /// Parses `text`; \throws Input_error naming `field` with the position of the fault.
    static Expr parse(const std::string& text, const std::string& field);

    const std::string& text() const { return text_; }
    const std::vector<Expr_node>& nodes() const { return nodes_; }
    int root() const { return root_; }
    /// True when no sqrt occurs: the value is rational.
    bool is_rational() const;

    /// Evaluates over T.  `make(node)` turns a number node into T; `sqrt(x)`,
    /// and `is_zero(x)` (to refuse a division by an exact zero) are supplied by
    /// the caller, which also decides what a negative radicand means.
    template <class T, class Make, class Sqrt, class Is_zero>
    T evaluate(Make&& make, Sqrt&& sqrt, Is_zero&& is_zero, const std::string& field) const {
        return eval<T>(root_, make, sqrt, is_zero, field);
    }

private:
    template <class T, class Make, class Sqrt, class Is_zero>
    T eval(int n, Make& make, Sqrt& sqrt, Is_zero& is_zero, const std::string& field) const {
        const Expr_node& e = nodes_[static_cast<std::size_t>(n)];
        switch (e.kind) {
            case Expr_node::number: return make(e);
            case Expr_node::neg: return -eval<T>(e.a, make, sqrt, is_zero, field);
            case Expr_node::sqrt: return sqrt(eval<T>(e.a, make, sqrt, is_zero, field));
            default: break;
        }
        T x = eval<T>(e.a, make, sqrt, is_zero, field);
        T y = eval<T>(e.b, make, sqrt, is_zero, field);
        switch (e.kind) {
            case Expr_node::add: return x + y;
            case Expr_node::sub: return x - y;
            case Expr_node::mul: return x * y;
            default:
                if (is_zero(y)) throw Input_error(field, "division by zero in \"" + text_ + "\"");
                return x / y;
        }
    }

    std::string text_;
    std::vector<Expr_node> nodes_;
    int root_ = -1;
};

}  // namespace rmdf
