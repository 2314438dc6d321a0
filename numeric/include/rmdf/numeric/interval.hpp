// Interval arithmetic (MPFI through Boost.Multiprecision) as a scalar of the construction.
//
// A value is a closed interval that contains the true value; every operation
// rounds outward.  sign() is three-valued: it promises a sign only when every
// point of the interval has it (as Arb's predicates do).
#pragma once

#include <stdexcept>
#include <string>

#include <gmpxx.h>

#include <boost/multiprecision/mpfi.hpp>

#include "rmdf/numeric/scalar_traits.hpp"

namespace rmdf {

using Interval = boost::multiprecision::number<boost::multiprecision::mpfi_float_backend<0>, boost::multiprecision::et_off>;
using Rational = mpq_class;

/// The tightest interval containing the rational q (at the current default precision).
inline Interval enclose(const Rational& q) {
    Interval x;
    mpfi_set_q(x.backend().data(), q.get_mpq_t());
    return x;
}

inline Mpfr lower(const Interval& x) { return Mpfr(boost::multiprecision::lower(x)); }
inline Mpfr upper(const Interval& x) { return Mpfr(boost::multiprecision::upper(x)); }

/// The exact rational value of a finite MPFR number (for outward-rounded decimal output and checks).
inline Rational to_rational(const Mpfr& x) {
    mpq_class q;
    mpfr_exp_t e;
    mpz_class m;
    e = mpfr_get_z_2exp(m.get_mpz_t(), x.backend().data());
    q = m;
    if (e > 0) mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
    else if (e < 0) mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
    return q;
}

template <> struct Scalar_traits<Interval> {
    static constexpr bool is_exact = false;
    static constexpr bool is_enclosure = true;
    static Uncertain_sign sign(const Interval& x) {
        const int lo = mpfr_sgn(&x.backend().data()->left);
        const int hi = mpfr_sgn(&x.backend().data()->right);
        if (mpfr_nan_p(&x.backend().data()->left) || mpfr_nan_p(&x.backend().data()->right)) return Uncertain_sign::indeterminate();
        return {lo > 0 ? 1 : (lo < 0 ? -1 : 0), hi > 0 ? 1 : (hi < 0 ? -1 : 0)};
    }
    static Interval sqrt(const Interval& x) { return boost::multiprecision::sqrt(x); }
    /// \pre the true value is >= 0: the interval is first cut to [0, +inf).
    static Interval sqrt_nonneg(const Interval& x) {
        if (sign(x).certainly_negative()) throw std::logic_error("sqrt_nonneg of a certainly negative interval");
        Interval y = x;
        if (mpfr_sgn(&y.backend().data()->left) < 0) mpfr_set_zero(&y.backend().data()->left, 1);
        return boost::multiprecision::sqrt(y);
    }
    static Interval abs(const Interval& x) { return boost::multiprecision::abs(x); }
    static double to_double(const Interval& x) { return boost::multiprecision::median(x).convert_to<double>(); }
    static bool is_finite(const Interval& x) { return mpfr_number_p(&x.backend().data()->left) && mpfr_number_p(&x.backend().data()->right); }
    static Interval pi() { return boost::math::constants::pi<Interval>(); }
    static Interval atan2(const Interval& y, const Interval& x) { return boost::multiprecision::atan2(y, x); }
    static Interval hull(const Interval& a, const Interval& b) { return boost::multiprecision::hull(a, b); }
    static const char* name() { return "interval"; }

    /// The degree k of rho is an exact integer: decided from the floors of both ends.
    using Integer = mpz_class;
    static void floor_bounds(const Interval& x, mpz_class& lo, mpz_class& hi) {
        mpfr_get_z(lo.get_mpz_t(), &x.backend().data()->left, MPFR_RNDD);
        mpfr_get_z(hi.get_mpz_t(), &x.backend().data()->right, MPFR_RNDD);
    }
    static mpz_class successor(const mpz_class& n) { return n + 1; }
    static Interval from_integer(const mpz_class& n) {
        Interval x;
        mpfi_set_z(x.backend().data(), n.get_mpz_t());
        return x;
    }
    static std::string integer_text(const mpz_class& n) { return n.get_str(); }
    static mpz_class integer_from_text(const std::string& s) { return mpz_class(s, 10); }
    /// width / |midpoint| (infinite when the interval holds 0 or is not finite)
    static double relative_width(const Interval& x) {
        const double m = std::fabs(to_double(x));
        return m > 0 && is_finite(x) ? boost::multiprecision::width(x).convert_to<double>() / m : HUGE_VAL;
    }
    static double log2_estimate(const Interval& x) { return Scalar_traits<Mpfr>::log2_estimate(Mpfr(boost::multiprecision::median(x))); }
    /// (1 - t)^n = exp(n log1p(-t)), outward rounded (MPFI); exactly 1 for n = 0.
    static Interval power_one_minus(const Interval& t, const mpz_class& n) {
        if (n == 0) return Interval(1);
        Interval l, r;
        mpfi_neg(l.backend().data(), t.backend().data());
        mpfi_log1p(l.backend().data(), l.backend().data());
        mpfi_mul(r.backend().data(), l.backend().data(), from_integer(n).backend().data());
        mpfi_exp(r.backend().data(), r.backend().data());
        return r;
    }
};

/// "[lo, hi]" with the ends rounded outward to `digits` significant digits.
inline std::string enclosure_text(const Interval& x, int digits = 17) {
    char lo[128], hi[128];
    mpfr_snprintf(lo, sizeof lo, "%.*RDe", digits - 1, &x.backend().data()->left);
    mpfr_snprintf(hi, sizeof hi, "%.*RUe", digits - 1, &x.backend().data()->right);
    return std::string("[") + lo + ", " + hi + "]";
}

/// Text of an upper bound: the upper end rounded up ("0" when it is exactly 0).
inline std::string upper_decimal(const Interval& x) {
    if (mpfr_zero_p(&x.backend().data()->right)) return "0";
    char buf[64];
    mpfr_snprintf(buf, sizeof buf, "%.6RUe", &x.backend().data()->right);
    return buf;
}
/// Text of an upper bound of a rational, rounded up ("0" when it is 0).
inline std::string upper_decimal(const Rational& q) {
    if (q == 0) return "0";
    Mpfr x;
    mpfr_set_q(x.backend().data(), q.get_mpq_t(), MPFR_RNDU);
    char buf[64];
    mpfr_snprintf(buf, sizeof buf, "%.6RUe", x.backend().data());
    return buf;
}

/// Width of an interval as a double (rounded up).
inline double width(const Interval& x) { return boost::multiprecision::width(x).convert_to<double>(); }
inline bool contains(const Interval& x, const Mpfr& v) { return boost::multiprecision::in(v, x); }

}  // namespace rmdf
