// What a scalar type can do, stated once (cf. CGAL's Algebraic_structure_traits).
//
// The construction in construction.hpp is written over any T for which
// Scalar_traits<T> is specialised.  It never tests is_floating_point and
// contains no double literal or epsilon: every constant is built as T(n) / T(m)
// and every branch goes through `sign()`, which is exact for double and MPFR
// (a floating-point number has a definite sign), three-valued for enclosures,
// and exact for exact number types.
//
// Members of a specialisation:
//   is_exact            arithmetic is exact (no rounding)
//   is_enclosure        a value is a set that contains the true value
//   sign(x)             Uncertain_sign of x
//   sqrt(x)             square root; \pre x >= 0
//   sqrt_nonneg(x)      square root of a quantity that is >= 0 in exact
//                       arithmetic but may have been rounded below 0
//   abs(x), to_double(x) (nearest or midpoint; for output and for choosing
//                       between equally valid formulas only), is_finite(x)
//   pi(), atan2(y, x)   for printing angles only; never used by the construction
//   name()              for messages
//   Integer             the type of the degree k of rho (46): an integer of any size where
//                       T is exact or an enclosure (GMP), the floating type itself otherwise
//   floor_bounds(x, lo, hi)  floors of the lower and upper ends of x (lo == hi for a point)
//   successor(n)        the least Integer above n (a float beyond 2^p: the next float)
//   from_integer(n), integer_text(n), integer_from_text(s)
//   log2_estimate(x)    log2 |x| approximately, over the whole exponent range (a choice, not a branch)
//   from_rational(q)    (exact types) the exact value of a rational
//   power_one_minus(t, n)  (1 - t)^n for t in [0, 1], accurate for tiny t and huge n
//                       (exp(n log1p(-t))); used to evaluate rho (44), never by the construction
#pragma once

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <gmpxx.h>

#include <boost/multiprecision/mpfr.hpp>

#include "rmdf/numeric/uncertain.hpp"

namespace rmdf {

template <class T> struct Scalar_traits;  // specialised per scalar type

template <> struct Scalar_traits<double> {
    static constexpr bool is_exact = false;
    static constexpr bool is_enclosure = false;
    static Uncertain_sign sign(double x) { return (x > 0) - (x < 0); }
    static double sqrt(double x) { return std::sqrt(x); }
    static double sqrt_nonneg(double x) { return x > 0 ? std::sqrt(x) : 0.0; }
    static double abs(double x) { return std::fabs(x); }
    static double to_double(double x) { return x; }
    static bool is_finite(double x) { return std::isfinite(x); }
    static double pi() { return 3.14159265358979323846; }
    static double atan2(double y, double x) { return std::atan2(y, x); }
    static const char* name() { return "double"; }
    /// Below this magnitude a value of order 1 computed through the construction may have its sign
    /// from rounding (about 2^12 units in the last place: the construction's error is tens of them).
    static double rounding_margin() { return 0x1p-40; }

    using Integer = double;
    static void floor_bounds(double x, double& lo, double& hi) { lo = hi = std::floor(x); }
    static double successor(double n) { return n + 1 > n ? n + 1 : std::nextafter(n, HUGE_VAL); }
    static double from_integer(double n) { return n; }
    static std::string integer_text(double n) {
        char buf[400];
        std::snprintf(buf, sizeof buf, "%.0f", n);
        return buf;
    }
    static double integer_from_text(const std::string& s) { return std::stod(s); }
    static double log2_estimate(double x) { return std::log2(std::fabs(x)); }
    static double power_one_minus(double t, double n) {
        if (n == 0) return 1;
        return t < 0.25 ? std::exp(n * std::log1p(-t)) : std::pow(1 - t, n);
    }
};

/// MPFR with precision chosen at run time (Mpfr::default_precision()).  Expression
/// templates are off so that generic code can mix T with Vec3<T> and Quat<T>.
using Mpfr = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<0>, boost::multiprecision::et_off>;

template <> struct Scalar_traits<Mpfr> {
    static constexpr bool is_exact = false;
    static constexpr bool is_enclosure = false;
    static Uncertain_sign sign(const Mpfr& x) { return x.sign() > 0 ? 1 : (x.sign() < 0 ? -1 : 0); }
    static Mpfr sqrt(const Mpfr& x) { return boost::multiprecision::sqrt(x); }
    static Mpfr sqrt_nonneg(const Mpfr& x) { return x.sign() > 0 ? Mpfr(boost::multiprecision::sqrt(x)) : Mpfr(0); }
    static Mpfr abs(const Mpfr& x) { return boost::multiprecision::abs(x); }
    static double to_double(const Mpfr& x) { return x.convert_to<double>(); }
    static bool is_finite(const Mpfr& x) { return boost::multiprecision::isfinite(x); }
    static Mpfr pi() { return boost::math::constants::pi<Mpfr>(); }
    static Mpfr atan2(const Mpfr& y, const Mpfr& x) { return boost::multiprecision::atan2(y, x); }
    static const char* name() { return "mpfr"; }
    /// As for double: about 2^12 units in the last place of the working precision.
    static double rounding_margin() { return std::ldexp(1.0, 12 - static_cast<int>(3.33 * Mpfr::default_precision())); }

    using Integer = Mpfr;
    static void floor_bounds(const Mpfr& x, Mpfr& lo, Mpfr& hi) { lo = hi = Mpfr(boost::multiprecision::floor(x)); }
    static Mpfr successor(const Mpfr& n) {
        Mpfr m = n + 1;
        if (m > n) return m;
        mpfr_nextabove(m.backend().data());
        return m;
    }
    static Mpfr from_integer(const Mpfr& n) { return n; }
    static std::string integer_text(const Mpfr& n) {
        mpz_class z;
        mpfr_get_z(z.get_mpz_t(), n.backend().data(), MPFR_RNDN);
        return z.get_str();
    }
    static Mpfr integer_from_text(const std::string& s) { return Mpfr(s); }
    static double log2_estimate(const Mpfr& x) {
        long e = 0;
        const double m = mpfr_get_d_2exp(&e, x.backend().data(), MPFR_RNDN);
        return std::log2(std::fabs(m)) + static_cast<double>(e);
    }
    static Mpfr power_one_minus(const Mpfr& t, const Mpfr& n) {
        if (n == 0) return Mpfr(1);
        return Mpfr(boost::multiprecision::exp(n * boost::multiprecision::log1p(-t)));
    }
};

}  // namespace rmdf
