// Exact real algebraic numbers of a tower of quadratic extensions
//     K_0 = Q,  K_j = K_{j-1}(r_j),  r_j = sqrt(g_j) > 0,  g_j > 0 in K_{j-1},
// enough for the data-level predicates of Propositions 1, 3, 4: the input expressions
// (rationals, + - * / and sqrt) and the shallow predicates of rmdf/numeric/predicates.hpp.
// A number is a sparse sum of rational multiples of the basis elements prod r_j^(e_j),
// e_j in {0, 1}, one term per mask e with a nonzero coefficient: generators a number does not
// use cost it nothing, so unrelated square roots (the data's norms, the checker's misses) live
// in one tower side by side.
//
// Signs are exact: with r = r_L the highest generator a number uses, it is a + b r with a, b
// free of r, and sign(a + b r) is sign(a) when a and b agree in sign (or b = 0), and otherwise
// sign(a) sign(a^2 - b^2 g_L) -- comparisons in the fields below.  No root is approximated, so a
// zero is decided as such (docs/derivations.md, 8: Example 2's j2 . v_f = 0, Example 3's o_f . g_i = 0).
// The representation need not be unique (a radicand may be a square in the field below); every
// operation is correct anyway.  The tower is bounded (max_generators square roots, max_terms
// terms per number): beyond it, Tower_limit is thrown and the caller escalates or says
// "cannot decide".
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rmdf/input/exact_input.hpp"

namespace rmdf {

class Tower;

/// An element of the current tower (Tower::Scope).
class Tnum {
public:
    using Mask = unsigned long long;  ///< bit j: the basis element has the factor r_j
    Tnum() = default;
    Tnum(int v);              // NOLINT: integer constants convert (T(2) in generic code)
    Tnum(const Rational& q);  // NOLINT
    /// 1 + the highest generator used (0: rational).
    int level() const;
    bool is_rational() const;
    /// \pre is_rational().
    Rational rational_value() const;
    /// The number of terms (basis elements with a nonzero coefficient).
    std::size_t terms() const { return terms_.size(); }
    /// The terms (mask, coefficient), sorted by mask.
    const std::vector<std::pair<Mask, Rational>>& term_list() const { return terms_; }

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
    /// rational square, a rational square times a generator's rational radicand, or a
    /// generator's radicand).  \pre *this >= 0.  \throws Tower_limit when the tower is full.
    Tnum sqrt() const;
    /// An approximation (for choosing between equal formulas only).
    double to_double() const;
    /// A rigorous enclosure at the current interval precision (each generator enclosed as the
    /// square root of its radicand's enclosure).
    Interval enclosure() const;

private:
    friend class Tower;
    Tnum(std::vector<std::pair<Mask, Rational>> t, int) : terms_(std::move(t)) {}
    std::vector<std::pair<Mask, Rational>> terms_;  ///< sorted by mask, no zero coefficient
};

struct Tower_limit : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The tower work of one run (a segment's certification, a certificate's check): every tower built
/// while a Scope of it is in force spends from it as well as from its own max_work, so that a
/// hostile input cannot buy a fresh budget with each tower a run builds (the certifier's data stage,
/// its Lazy arenas; the checker's derivation) and the whole run stays within about a second of tower
/// work (docs/trusted-base.md).  The innermost Scope is in force.
class Tower_budget {
public:
    explicit Tower_budget(unsigned long long max_work);
    struct Scope {
        explicit Scope(Tower_budget& b);
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;
        Tower_budget* saved;
    };
    unsigned long long spent() const { return spent_; }
    unsigned long long max_work() const { return max_; }
    /// The budget in force, or null.
    static Tower_budget* current();

private:
    friend class Tower;
    unsigned long long max_, spent_ = 0;
};

/// The generators r_j = sqrt(g_j).  Arithmetic on Tnum uses the tower of the innermost Scope.
class Tower {
public:
    static constexpr int max_generators = 64;          ///< (the bits of Tnum::Mask)
    static constexpr std::size_t max_terms = 1 << 14;  ///< per number
    /// The work of a tower, in limb products (each rational product costs the product of its
    /// operands' sizes in 64-bit limbs, or n log^2 n for large ones, plus 16; a sum over one
    /// denominator the sum of the sizes, over two what a product costs; a copy a quarter of the
    /// size, a split of a term 8): 0.3-0.7 s measured (Example 2 scaled by sums of 5 to 16 roots).  A hostile input meets this limit, not a hang (docs/trusted-base.md).
    static constexpr unsigned long long max_work = 1ull << 26;
    /// The tower work of one run over all its towers (Tower_budget): the same.
    static constexpr unsigned long long max_run_work = 1ull << 26;
    /// The certifier's: half as much again, its first try at the data in one tower of the whole
    /// expressions (exact_core/exact_data.cpp) capped at that half, so that its stages over Lazy numbers
    /// have at least what the checker has for the same decisions.
    static constexpr unsigned long long max_certifier_run_work = 3ull << 25;
    /// The largest coefficient, in limbs (2^21 bits): memory stays bounded with max_terms.
    static constexpr std::size_t max_coefficient_limbs = std::size_t(1) << 15;
    /// The largest number, in limbs over all its coefficients (32 MiB).
    static constexpr std::size_t max_number_limbs = std::size_t(1) << 22;
    /// Makes `tower` the current one for the lifetime of the scope.
    struct Scope {
        explicit Scope(Tower& t);
        ~Scope();
        Tower* saved;
    };
    /// Caps the tower's work for the lifetime of the scope at `slice` more than it has spent (a
    /// first attempt at a sign that more digits may settle instead: it must not spend what later
    /// exact zeros need).
    struct Cap {
        Cap(const Tower& t, unsigned long long slice);
        ~Cap();
        Cap(const Cap&) = delete;
        Cap& operator=(const Cap&) = delete;
        const Tower& tower;
        unsigned long long saved;
    };
    int size() const { return static_cast<int>(radicands_.size()); }
    const Tnum& radicand(int j) const { return radicands_[static_cast<std::size_t>(j)]; }
    static Tower& current();
    /// The work spent so far (limb products).
    unsigned long long work() const { return work_; }
    /// Counts n limb products, here and in the Tower_budget in force.  \throws Tower_limit beyond
    /// max_work or beyond that budget.
    void spend(std::size_t n) const;

private:
    friend class Tnum;
    std::vector<Tnum> radicands_;
    std::vector<double> approx_;  ///< r_j as a double
    mutable unsigned long long work_ = 0;
    mutable unsigned long long cap_ = ~0ull;  ///< (Cap)
};

/// The data of a segment in the tower of its square roots.  \throws Input_error as the other
/// evaluators (negative radicand, division by zero), Tower_limit beyond max_generators.
Segment<Tnum> evaluate_tower(const Segment_input& s);

template <> struct Scalar_traits<Tnum> {
    static constexpr bool is_exact = true;
    static constexpr bool is_enclosure = false;
    static Uncertain_sign sign(const Tnum& x) { return x.sign(); }
    static Tnum sqrt(const Tnum& x) { return x.sqrt(); }
    static Tnum sqrt_nonneg(const Tnum& x) { return x.sqrt(); }
    static Tnum abs(const Tnum& x) { return x.sign() < 0 ? -x : x; }
    static double to_double(const Tnum& x) { return x.to_double(); }
    static bool is_finite(const Tnum&) { return true; }
    static const char* name() { return "tower"; }
    static Tnum from_rational(const Rational& q) { return Tnum(q); }
};

}  // namespace rmdf
