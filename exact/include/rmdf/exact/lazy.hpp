// Lazy exact real numbers: filter, then escalate (as CGAL's Lazy_exact_nt and Filtered_predicate).
//
// A Lazy is a node of a DAG of rationals, +, -, *, / and sqrt, owned by the current Lazy_arena.
// Its sign is decided by an outward-rounded enclosure (MPFI) at the rising precisions of the
// schedule (rmdf/exact/precision.hpp), each memoized per node; only when every enclosure holds 0 is the node's exact
// value formed, in the tower of quadratic extensions of its radicands (quadratic_tower.hpp), where
// a zero is decided as such.  So a nonzero sign costs one enclosure, and a true zero costs the
// exact value of that sub-DAG alone, not of the whole computation.
//
// Promises (Arb's style): sign() is the exact sign or throws Lazy_undecidable (the tower would be
// too tall: Tower::max_generators); enclosure(d) contains the exact value; decimal rounding
// (rmdf/exact/decimal.hpp) is correct or throws.  \pre the radicand of sqrt() is >= 0 and a divisor
// is nonzero: a violation is found when the node is evaluated exactly (std::domain_error), and an
// enclosure of it is merely wide.
#pragma once

#include <memory>
#include <stdexcept>
#include <vector>

#include "rmdf/exact/quadratic_tower.hpp"
#include "rmdf/input/input.hpp"

namespace rmdf {

/// A sign or a rounding the exact stage cannot decide within its limits (the checker then says
/// "cannot verify"; it never guesses).
struct Lazy_undecidable : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class Lazy_arena;

class Lazy {
public:
    Lazy();                   ///< 0
    Lazy(int v);              // NOLINT: integer constants convert (T(2) in generic code)
    Lazy(const Rational& q);  // NOLINT

    friend Lazy operator+(const Lazy& a, const Lazy& b);
    friend Lazy operator-(const Lazy& a, const Lazy& b);
    friend Lazy operator*(const Lazy& a, const Lazy& b);
    friend Lazy operator/(const Lazy& a, const Lazy& b);
    Lazy operator-() const;
    Lazy& operator+=(const Lazy& b) { return *this = *this + b; }
    Lazy& operator-=(const Lazy& b) { return *this = *this - b; }
    /// \pre *this >= 0 (the exact stage checks it).
    Lazy sqrt() const;

    /// -1, 0, +1, exactly (memoized: a node's sign is decided once).  \throws Lazy_undecidable.
    int sign() const;

private:
    int decide_sign() const;

public:
    /// An enclosure at `digits10` decimal digits (memoized; the current Interval precision is
    /// left as it was).
    Interval enclosure(unsigned digits10) const;
    /// An enclosure in doubles (each operation rounded outward; memoized): false when it is not
    /// finite.  The filter's first, cheapest stage.
    bool double_enclosure(double& lo, double& hi) const;
    /// The exact value in the arena's tower.  \throws Lazy_undecidable, std::domain_error.
    const Tnum& exact() const;
    /// A rational leaf (no operation): the value, without the tower.
    bool is_leaf(Rational& q) const;
    /// The exact value of a number free of square roots (its operations done over Q, memoized),
    /// while its numbers stay below 2^16 bits; false otherwise.
    bool rational_value(Rational& q) const;

private:
    friend class Lazy_arena;
    explicit Lazy(int id, bool) : id_(id) {}
    int id_ = 0;
};

/// The nodes of the Lazy numbers created while it is current (Scope), and the tower of their
/// exact values.  Not thread-safe; one per derivation.
class Lazy_arena {
public:
    Lazy_arena();
    ~Lazy_arena();
    struct Scope {
        explicit Scope(Lazy_arena& a);
        ~Scope();
        Lazy_arena* saved;
    };
    static Lazy_arena& current();
    std::size_t size() const;
    /// How many signs were decided exactly (for the checker's report and the benchmarks).
    long exact_signs() const;

    struct Impl;  ///< (lazy.cpp)
    std::unique_ptr<Impl> impl_;
};

/// floor(x), exactly.  \throws Lazy_undecidable.
mpz_class lazy_floor(const Lazy& x);

/// max(2, floor(q) + 1): the least integer k >= 2 with k > q, exactly (the least degree of rho in
/// (46) for q = -mu s_i / c_i).  \throws Lazy_undecidable.
mpz_class least_degree_above(const Lazy& q);

/// The data of a segment as Lazy numbers (each expression's tree, its numbers exact).
/// \throws Input_error naming the field (a negative radicand, a division by zero).
Segment<Lazy> evaluate_lazy(const Segment_input& s);
Vec3<Lazy> evaluate_lazy(const Expr3& v, const std::string& name);

template <> struct Scalar_traits<Lazy> {
    static constexpr bool is_exact = true;
    static constexpr bool is_enclosure = false;
    static Uncertain_sign sign(const Lazy& x) { return x.sign(); }
    static Lazy sqrt(const Lazy& x) { return x.sqrt(); }
    static Lazy sqrt_nonneg(const Lazy& x) { return x.sqrt(); }
    static Lazy abs(const Lazy& x) { return x.sign() < 0 ? -x : x; }
    static double to_double(const Lazy& x);
    static bool is_finite(const Lazy&) { return true; }
    static const char* name() { return "lazy"; }
    static Lazy from_rational(const Rational& q) { return Lazy(q); }

    // (the construction's degree k of rho (46), an integer of any size)
    using Integer = mpz_class;
    static void floor_bounds(const Lazy& x, mpz_class& lo, mpz_class& hi) { lo = hi = lazy_floor(x); }
    static mpz_class successor(const mpz_class& n) { return n + 1; }
    static Lazy from_integer(const mpz_class& n) { return Lazy(Rational(n)); }
    static std::string integer_text(const mpz_class& n) { return n.get_str(); }
    static mpz_class integer_from_text(const std::string& s) { return mpz_class(s, 10); }
    static double log2_estimate(const Lazy& x);
};

}  // namespace rmdf
