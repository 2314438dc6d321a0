// Exact real algebraic numbers of a tower of quadratic extensions
//     K_0 = Q,  K_j = K_{j-1}(r_j),  r_j = sqrt(g_j) > 0,  g_j > 0 in K_{j-1},
// enough for the data-level predicates of Propositions 1, 3, 4: the input expressions
// (rationals, + - * / and sqrt) and the shallow predicates of rmdf/numeric/predicates.hpp
// (at most two more square roots).  A number of K_L is a + b r_L with a, b in K_{L-1},
// stored as its 2^L rational coordinates on the basis prod r_j^(e_j), e_j in {0, 1}.
//
// Signs are exact: sign(a + b r) is sign(a) when a and b agree in sign (or b = 0), and
// otherwise sign(a) sign(a^2 - b^2 g) -- two comparisons one level down.  No root is
// approximated, so a zero is decided as such (MATH-NOTES 3: Example 2's j2 . v_f = 0,
// Example 3's o_f . g_i = 0).  The representation need not be unique (a radicand may be a
// square in the field below); every operation is correct anyway.  The tower is bounded
// (max_generators): beyond it, Tower_limit is thrown and the caller escalates (CORE).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rmdf/input/exact_input.hpp"

namespace rmdf {

class Tower;

/// An element of the current tower (Tower::Scope): 2^level rational coordinates.
class Tnum {
public:
    Tnum() : c_(1) {}
    Tnum(int v) : c_(1, Rational(v)) {}            // NOLINT: integer constants convert (T(2) in generic code)
    Tnum(const Rational& q) : c_(1, q) {}          // NOLINT
    int level() const;
    const std::vector<Rational>& coordinates() const { return c_; }
    bool is_rational() const;

    friend Tnum operator+(const Tnum& a, const Tnum& b);
    friend Tnum operator-(const Tnum& a, const Tnum& b);
    friend Tnum operator*(const Tnum& a, const Tnum& b);
    friend Tnum operator/(const Tnum& a, const Tnum& b);
    Tnum operator-() const;
    Tnum& operator+=(const Tnum& b) { return *this = *this + b; }
    Tnum& operator-=(const Tnum& b) { return *this = *this - b; }
    /// -1, 0, +1, exactly.
    int sign() const;
    /// The square root (a new generator of the current tower, unless the radicand is a
    /// rational square or a rational square times a generator's rational radicand).
    /// \pre *this >= 0.  \throws Tower_limit when the tower is full.
    Tnum sqrt() const;
    /// An approximation (for choosing between equal formulas only).
    double to_double() const;
    /// A rigorous enclosure at the current interval precision (each generator enclosed as the
    /// square root of its radicand's enclosure).
    Interval enclosure() const;

private:
    friend class Tower;
    explicit Tnum(std::vector<Rational> c) : c_(std::move(c)) {}
    std::vector<Rational> c_;
};

struct Tower_limit : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The generators r_j = sqrt(g_j).  Arithmetic on Tnum uses the tower of the innermost Scope.
class Tower {
public:
    static constexpr int max_generators = 6;
    /// Makes `tower` the current one for the lifetime of the scope.
    struct Scope {
        explicit Scope(Tower& t);
        ~Scope();
        Tower* saved;
    };
    int size() const { return static_cast<int>(radicands_.size()); }
    const Tnum& radicand(int j) const { return radicands_[static_cast<std::size_t>(j)]; }
    static Tower& current();

private:
    friend class Tnum;
    std::vector<Tnum> radicands_;
    std::vector<double> approx_;  ///< r_j as a double
};

/// The data of a segment in the tower of its square roots.  \throws Input_error as the other
/// evaluators (negative radicand, division by zero), Tower_limit beyond max_generators.
Segment<Tnum> evaluate_tower(const Segment_input& s);

template <>
struct Scalar_traits<Tnum> {
    static constexpr bool is_exact = true;
    static constexpr bool is_enclosure = false;
    static Uncertain_sign sign(const Tnum& x) { return x.sign(); }
    static Tnum sqrt(const Tnum& x) { return x.sqrt(); }
    static Tnum sqrt_nonneg(const Tnum& x) { return x.sqrt(); }
    static Tnum abs(const Tnum& x) { return x.sign() < 0 ? -x : x; }
    static double to_double(const Tnum& x) { return x.to_double(); }
    static bool is_finite(const Tnum&) { return true; }
    static const char* name() { return "tower"; }
};

}  // namespace rmdf
