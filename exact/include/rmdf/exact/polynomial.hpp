// Polynomials over Q (monomial basis), quaternion polynomials over Q, and exact
// positivity on [0, 1] (Bernstein filter, then Sturm sequence).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rmdf/numeric/interval.hpp"
#include "rmdf/numeric/quaternion.hpp"

namespace rmdf {

/// p(t) = sum c[j] t^j over Q.  The zero polynomial has no coefficients.
class Poly {
public:
    Poly() = default;
    Poly(int c) : Poly(Rational(c)) {}  // NOLINT: constants convert (Quat<Poly> needs T(0))
    Poly(const Rational& c) {           // NOLINT
        if (c != 0) c_.push_back(c);
    }
    explicit Poly(std::vector<Rational> c) : c_(std::move(c)) { trim(); }
    /// The polynomial t.
    static Poly t() { return Poly(std::vector<Rational>{0, 1}); }

    int degree() const { return static_cast<int>(c_.size()) - 1; }  ///< -1 for the zero polynomial
    bool is_zero() const { return c_.empty(); }
    const std::vector<Rational>& coefficients() const { return c_; }
    Rational coefficient(int j) const { return j < static_cast<int>(c_.size()) ? c_[static_cast<std::size_t>(j)] : Rational(0); }

    Poly operator-() const {
        Poly r = *this;
        for (auto& x : r.c_) x = -x;
        return r;
    }
    Poly& operator+=(const Poly& b);
    Poly& operator-=(const Poly& b) { return *this += -b; }
    friend Poly operator+(Poly a, const Poly& b) { return a += b; }
    friend Poly operator-(Poly a, const Poly& b) { return a -= b; }
    friend Poly operator*(const Poly& a, const Poly& b);
    friend Poly operator/(const Poly& a, const Poly& b);  ///< \pre b is a nonzero constant

    Poly derivative() const;
    Rational operator()(const Rational& t) const;
    Interval operator()(const Interval& t) const;
    /// Coefficients in the Bernstein basis of degree max(deg, n) on [0, 1].
    std::vector<Rational> bernstein(int n = -1) const;
    /// Largest bit size of a numerator or denominator.
    std::size_t max_bits() const;

private:
    void trim() {
        while (!c_.empty() && c_.back() == 0) c_.pop_back();
    }
    std::vector<Rational> c_;
};

/// Outcome of a positivity test on [0, 1].
struct Positivity {
    bool positive = false;
    bool decided = true;   ///< false: the exact computation hit max_exact_bits (then positive is false)
    std::string method;    ///< "bernstein" (all Bernstein coefficients > 0), "sturm" or "bernstein-subdivision"
    std::string evidence;  ///< a sentence: what was found
};

/// Bit size of a coefficient above which an exact computation on polynomials (the Sturm
/// sequence) stops with Exact_limit: a memory and time guard against coefficient growth.
constexpr std::size_t max_exact_bits = std::size_t(1) << 14;

struct Exact_limit : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// p(t) > 0 on [0, 1] from the Bernstein coefficients b of p, by exact subdivision at midpoints (de
/// Casteljau over Z): positive when every piece has all coefficients positive, not_positive when a
/// piece's end value (a value of p) is <= 0, undecided past the bounds below (a zero of even
/// multiplicity off the dyadic points is never decided).
struct Subdivision {
    enum Outcome { positive, not_positive, undecided } outcome = undecided;
    std::string evidence;
};
constexpr unsigned long max_subdivision_depth = 4096;
constexpr std::size_t max_subdivision_bits = std::size_t(1) << 17;
constexpr double max_subdivision_work = 1 << 26;  ///< word operations (about 0.1 s)
Subdivision subdivide_bernstein(const std::vector<Rational>& b);

/// Decides exactly whether p(t) > 0 for every t in [0, 1]: the Bernstein coefficients, else a Sturm
/// sequence, else (the sequence's coefficients past max_exact_bits) subdivide_bernstein; undecided
/// (decided = false) only past the bounds of both.
Positivity positive_on_unit_interval(const Poly& p);

/// Number of distinct real roots of p in the open interval (0, 1) (Sturm's theorem); \pre p(0), p(1) != 0.
/// \throws Exact_limit when a coefficient of the sequence exceeds max_exact_bits.
int sturm_roots_in_open_unit_interval(const Poly& p);

using QPoly = Quat<Poly>;

/// A(t) = A0 (1-t)^2 + 2 A1 (1-t) t + A2 t^2 as a quaternion polynomial.
QPoly bernstein_quadratic(const Quat<Rational> (&A)[3]);

/// Rational numbers as "p/q" strings (and back).
std::string to_string(const Rational& q);

}  // namespace rmdf
