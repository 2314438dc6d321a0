// The only translation unit that includes CORE.
#include "rmdf/exact_core/core_exact.hpp"

#include <cmath>

#include <gmpxx.h>

#include <CGAL/CORE/Expr.h>

#include "rmdf/input/evaluate.hpp"
#include "rmdf/input/exact_input.hpp"
#include "rmdf/numeric/construction_decisions.hpp"
#include "rmdf/numeric/segment.hpp"
#include "rmdf/numeric/degree_bound.hpp"
#include "rmdf/exact_core/shallow_signs.hpp"

namespace rmdf {

using Core = CORE::Expr;

template <> struct Scalar_traits<Core> {
    static constexpr bool is_exact = true;
    static constexpr bool is_enclosure = false;
    static Uncertain_sign sign(const Core& x) { return x.sign(); }
    static Core sqrt(const Core& x) { return CORE::sqrt(x); }
    static Core sqrt_nonneg(const Core& x) { return CORE::sqrt(x); }  // exact: x >= 0 holds
    static Core abs(const Core& x) { return CORE::abs(x); }
    static double to_double(const Core& x) { return x.doubleValue(); }
    static bool is_finite(const Core&) { return true; }
    static const char* name() { return "exact"; }
    static Core from_rational(const mpq_class& q) { return Core(CORE::BigRat(q.get_mpq_t())); }

    using Integer = mpz_class;
    static void floor_bounds(const Core& x, mpz_class& lo, mpz_class& hi) {
        const CORE::BigInt f = CORE::floor(x);
        lo = hi = mpz_class(f.get_mp());
    }
    static mpz_class successor(const mpz_class& n) { return n + 1; }
    static Core from_integer(const mpz_class& n) { return Core(CORE::BigInt(n.get_mpz_t())); }
    static std::string integer_text(const mpz_class& n) { return n.get_str(); }
    static mpz_class integer_from_text(const std::string& s) { return mpz_class(s, 10); }
    static double log2_estimate(const Core& x) { return std::log2(std::fabs(x.doubleValue())); }
};

namespace {

Core leaf(const Expr_node& n) {
    const Rational q = evaluate_rational(Expr::parse(n.digits + "e" + std::to_string(n.exp10), "number"), "number");
    return Core(CORE::BigRat(q.get_mpq_t()));
}

Segment<Core> evaluate_core(const Segment_input& s) {
    struct Ops {
        Core number(const Expr_node& n) const { return leaf(n); }
        bool negative(const Core& x) const { return x.sign() < 0; }
        Core sqrt(const Core& x) const { return CORE::sqrt(x); }
        bool zero(const Core& x) const { return x.sign() == 0; }
    };
    return evaluate_segment<Core>(s, Ops{});
}

}  // namespace

Exact_data exact_data_over_core(const Segment_input& in) {
    Exact_data r;
    detail::shallow_signs(evaluate_core(in), r);  // exact: every sign is certain
    r.method = "exact-algebraic";
    r.decided_by = "core";
    return r;
}

int degree_side_over_core(const Segment_input& in, int br, const mpz_class& n) {
    const Segment<Core> seg = evaluate_core(in);
    return (Scalar_traits<Core>::from_integer(n) - degree_bound(seg, br)).sign();
}

Decision_log exact_construction_decisions(const Segment_input& in, const Decision_log& known, double tolerance, const Construct_options& opt) {
    return construction_decisions(evaluate_core(in), known, tolerance, opt);
}

}  // namespace rmdf
