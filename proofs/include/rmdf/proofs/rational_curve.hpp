// The emitted exact curve (docs/derivations.md, 7): a rational curve whose rational RMDF is
// exactly rotation-minimizing.
//
// A0 = i, A1 rational, vect(A2) := A1 i A1* and scal(A2) rational, so that (12) holds
// exactly over Q; W1, W2 from the formulas after (14), rational; rho(t) exact (the compact
// form of (45)-(47): a degree k of any size and three rationals); the user's frame through
// a rational rotation R(q) x = q x q* / |q|^2.  Then U' . V == 0 holds exactly in Q[t]; only
// the interpolation of the end data is approximate, by bounds that intervals certify.
// (How a certified interpolant is rounded to such a curve: proofs/emit.cpp.)
#pragma once

#include <array>

#include <vector>

#include <nlohmann/json.hpp>

#include "rmdf/numeric/bernstein.hpp"
#include "rmdf/numeric/parametrization.hpp"
#include "rmdf/exact/quaternion_poly.hpp"

namespace rmdf {

/// rho(t) of (44), exactly: the compact form of (45)-(47) -- a degree k of any size and the
/// three distinct Bernstein coefficients rho_0, rho_1, rho_f (= rho_2 = ... = rho_k) -- or, for
/// an audited curve, any list of Bernstein coefficients.
struct Exact_rho {
    mpz_class k = 2;
    Rational rho0, rho1, rhof;      ///< the compact form (general is empty)
    std::vector<Rational> general;  ///< the general form: Bernstein coefficients, k = size - 1

    bool compact() const { return general.empty(); }
    mpz_class degree() const { return compact() ? k : mpz_class(static_cast<unsigned long>(general.size() - 1)); }
    /// rho_j for j in {0, 1, k - 1, k} (and any j of the general form).
    Rational coefficient(const mpz_class& j) const;
    /// rho(0), rho(1), rho'(0) = k (rho_1 - rho_0), rho'(1) = k (rho_k - rho_(k-1)): closed forms, any k.
    Rational value0() const { return coefficient(0); }
    Rational value1() const { return coefficient(degree()); }
    Rational derivative0() const;
    Rational derivative1() const;
    /// rho and rho' at t, exactly, when the exact value is small enough to compute (t in {0, 1},
    /// or (1 - t)^k of at most ~2^16 bits); false otherwise (use enclose_at).
    bool exact_at(const Rational& t, Rational& value, Rational& derivative) const;
    /// Enclosures of rho and rho' at t (any k: one power, O(log k)), at the current precision.
    void enclose_at(const Interval& t, Interval& value, Interval& derivative) const;
    /// rho(t) > 0 on [0, 1]: at once when every distinct Bernstein coefficient is positive (a
    /// nonnegative partition of unity); else exactly (Sturm) when the degree allows it.
    Positivity positive() const;
    /// The Bernstein coefficients as a list (\pre degree() is small: at most max_listed_degree).
    std::vector<Rational> bernstein() const;
    static constexpr unsigned long max_listed_degree = 100000;
};

struct Rational_curve {
    char label = 'A';
    QR q;           ///< rotation: user = R(q) standard
    QR A[3], W[3];  ///< standard frame, (9) and (14)
    Exact_rho rho;  ///< (44)-(47)
    Parametrization parametrization = Parametrization::paper;
    Rational a = 1;      ///< the Moebius factor (balanced: A_j, W_j are a^j times the paper's)
    bool given = false;  ///< handed in (audit), not emitted: its parametrization is its own

    const mpz_class& k() const { return rho.k; }
};

/// An integer as JSON: a number when it is below 2^53 in magnitude (read back exactly by any
/// JSON reader), else its decimal text.
nlohmann::json integer_json(const mpz_class& k);
nlohmann::json integer_json(double k);

/// Exact point data of the curve at a rational t, in the user's coordinates.  The frame is
/// always exact; the position and velocity are exact when rho is (has_position), else zero
/// (use enclose_position).
struct Rational_jet {
    VR position, velocity, o, u, v;
    bool has_position = true;
};
Rational_jet evaluate(const Rational_curve& c, const Rational& t);
/// The frame alone (o, u, v; has_position false): what comparing frames needs, without rho's
/// evaluation (de Casteljau over Z, costly for a rho of high degree and long coefficients).
Rational_jet evaluate_frame(const Rational_curve& c, const Rational& t);
/// The jets at t = 0 and t = 1 (what the interpolation claim and the emission's refinement read).
struct End_jets {
    Rational_jet at0, at1;
    /// The emission's enclosures of the eight misses of the interpolation claim (the same quantities, from the
    /// interval construction's data; its first rung), when `enclosed`; `scale_decided` when the larger of the two
    /// distances that scale the points' misses is certain there.
    std::array<Interval, 8> misses{};
    bool enclosed = false, scale_decided = false;
};
inline End_jets end_jets(const Rational_curve& c) { return {evaluate(c, Rational(0)), evaluate(c, Rational(1))}; }
/// Enclosures of the position and velocity at t (any degree of rho), at the current precision.
void enclose_position(const Rational_curve& c, const Rational& t, Vec3<Interval>& position, Vec3<Interval>& velocity);

}  // namespace rmdf
