#include "rmdf/exact/decimal.hpp"
#include "rmdf/exact/precision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace rmdf {

namespace {

mpz_class pow10(long e) {
    mpz_class p;
    mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(e));
    return p;
}

/// floor(log10(a)) for a > 0, exactly: an estimate, then corrected by exact comparisons.
long floor_log10(const Rational& a) {
    const long bits = static_cast<long>(mpz_sizeinbase(a.get_num_mpz_t(), 2)) - static_cast<long>(mpz_sizeinbase(a.get_den_mpz_t(), 2));
    long e = static_cast<long>(static_cast<double>(bits) * 0.30102999566398120);
    auto ten_to = [](long k) { return k >= 0 ? Rational(pow10(k)) : Rational(mpz_class(1), pow10(-k)); };
    while (ten_to(e) > a) --e;
    while (ten_to(e + 1) <= a) ++e;
    return e;
}

}  // namespace

std::string decimal_text(const Rational& q, int digits, Rounding r) {
    if (q == 0) return "0";
    const bool negative = q < 0;
    const Rational a = negative ? Rational(-q) : q;
    long e = floor_log10(a);
    // m = a / 10^(e - digits + 1) lies in [10^(digits-1), 10^digits)
    const long shift = e - digits + 1;
    const Rational m = shift >= 0 ? Rational(a / Rational(pow10(shift))) : Rational(a * Rational(pow10(-shift)));
    const bool magnitude_up = r == Rounding::away || (r == Rounding::up) != negative;
    mpz_class M;
    if (magnitude_up) mpz_cdiv_q(M.get_mpz_t(), m.get_num_mpz_t(), m.get_den_mpz_t());
    else mpz_fdiv_q(M.get_mpz_t(), m.get_num_mpz_t(), m.get_den_mpz_t());
    if (M == pow10(digits)) {
        M = pow10(digits - 1);
        ++e;
    }
    const std::string s = M.get_str();
    std::string out = negative ? "-" : "";
    out += s.substr(0, 1);
    if (s.size() > 1) out += "." + s.substr(1);
    char ex[32];
    std::snprintf(ex, sizeof ex, "e%c%02ld", e < 0 ? '-' : '+', e < 0 ? -e : e);
    return out + ex;
}

std::string decimal_text(const Lazy& x, int digits, Rounding r) {
    if (x.sign() == 0) return "0";
    Rational leaf;
    if (x.is_leaf(leaf) || x.rational_value(leaf)) return decimal_text(leaf, digits, r);
    bool tried_exact = false;
    // the filter's first stage: both ends of the double enclosure rounding to the same decimal
    double dlo = 0, dhi = 0;
    unsigned first = precision::filter[0];
    if (x.double_enclosure(dlo, dhi) && (dlo > 0 || dhi < 0)) {
        const std::string lo = decimal_text(Rational(dlo), digits, r), hi = decimal_text(Rational(dhi), digits, r);
        if (lo == hi) return lo;
        // the double enclosure's relative width over double's rounding is what the operands' cancellation
        // amplifies (a miss of 1e-12 among operands of size 1: 1e4): the rungs of the schedule whose digits
        // cannot give `digits` (and 3 more, for a value near a rounding boundary) are skipped
        const double rel = (dhi - dlo) / std::min(std::fabs(dlo), std::fabs(dhi)), amplification = std::max(1.0, rel / 2.3e-16);
        const double needed = digits + 3 + std::log10(amplification);
        while (first < precision::filter_last && first < needed) first = precision::next(first);
    }
    for (unsigned d = first; d <= precision::rounding_last; d = precision::next(d)) {
        const Interval e = x.enclosure(d);
        if (Scalar_traits<Interval>::is_finite(e) && Scalar_traits<Interval>::sign(e).is_certain()) {
            const std::string lo = decimal_text(to_rational(lower(e)), digits, r), hi = decimal_text(to_rational(upper(e)), digits, r);
            if (lo == hi) return lo;
        }
        if (!tried_exact && d >= 320) {
            // both ends never round alike when x is itself such a decimal: its exact value settles it
            tried_exact = true;
            try {
                const Tnum& t = x.exact();
                if (t.is_rational()) return decimal_text(t.rational_value(), digits, r);
            } catch (const Lazy_undecidable&) {}
        }
    }
    throw Lazy_undecidable("a decimal rounding stays on a boundary at " + std::to_string(precision::rounding_last) + " digits");
}

Rational round_to_bits(const Rational& q, int bits) {
    mpfr_t m;
    mpfr_init2(m, bits);
    mpfr_set_q(m, q.get_mpq_t(), MPFR_RNDN);
    Rational r;
    mpfr_get_q(r.get_mpq_t(), m);
    mpfr_clear(m);
    return r;
}

bool decimal_value(const std::string& text, Rational& q) {
    // [-]D[.DDD][e[+-]N], at most 64 characters
    if (text.empty() || text.size() > 64) return false;
    std::size_t i = 0;
    const bool negative = text[0] == '-';
    if (negative) ++i;
    std::string digits;
    long frac = 0;
    bool point = false, any = false;
    for (; i < text.size() && text[i] != 'e'; ++i) {
        const char c = text[i];
        if (c == '.' && !point) {
            point = true;
        } else if (c >= '0' && c <= '9') {
            digits += c;
            any = true;
            if (point) ++frac;
        } else {
            return false;
        }
    }
    if (!any) return false;
    long e = 0;
    if (i < text.size()) {
        const std::string ex = text.substr(i + 1);
        if (ex.empty() || ex.size() > 6 || ex.find_first_not_of("+-0123456789") != std::string::npos) return false;
        char* end = nullptr;
        e = std::strtol(ex.c_str(), &end, 10);
        if (*end != '\0') return false;
    }
    const long p = e - frac;
    const mpz_class m(digits, 10);  // (base 10: GMP's default base 0 reads a leading 0 as octal)
    q = p >= 0 ? Rational(m * pow10(p)) : Rational(m, pow10(-p));
    q.canonicalize();
    if (negative) q = -q;
    return true;
}

}  // namespace rmdf
