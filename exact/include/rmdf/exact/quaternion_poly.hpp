// Exact algebra of quaternion polynomials of the scheme over Q: the rotation R(q) of a rational
// quaternion, Shepperd's table, W from A (14), the residual of (12), the RM identity (B* B')_i
// (docs/derivations.md, 6), |A|^2 and |B|^2, rho in Bernstein form, and sup |P| / N by Bernstein subdivision.
#pragma once

#include <initializer_list>

#include <vector>

#include "rmdf/exact/polynomial.hpp"

namespace rmdf {

using QR = Quat<Rational>;
using VR = Vec3<Rational>;

/// The exact rational value of a double.
Rational exact(double x);

/// A rational quaternion q with R(q) close to the rotation matrix M (rows), by
/// Shepperd's method on doubles.
QR rotation_quaternion(const double (&M)[3][3]);
/// The same table on an exact matrix: R(q) = M exactly when M is a rotation (each row of the
/// table is proportional to q); zero only when M is not.
QR rotation_quaternion(const Rational (&M)[3][3]);
/// R(q) x = q x q* / |q|^2.
VR rotate(const QR& q, const VR& x);
/// The columns R(q) i, R(q) j, R(q) k, exactly, formed in integers (q scaled by its common
/// denominator, one normalisation per entry): the frame (13) of B is the columns of R(B).
/// \pre q != 0.
void rotation_columns(const QR& q, VR (&col)[3]);
/// The same of the product of the factors (R(q B) = R(q) R(B)), the product formed over Z from each
/// factor scaled to integers (a multiple of the product: the same rotation, no rational operation).
void rotation_columns(std::initializer_list<QR> factors, VR (&col)[3]);
/// The polar vector o = E i E* / |E|^2 of a quaternion value E = A(t) and its derivative
/// o' = r' / |E|^2 - r (|E|^2)' / |E|^4 for E' = A'(t) (r = E i E*), exactly: E and E' scaled by one
/// common denominator (which changes neither) and formed in integers.  \pre E != 0.
void polar_and_derivative(const QR& E, const QR& dE, VR& o, VR& d_o);
/// The position R(q) (rho o) and the velocity R(q) (rho' o + rho o') of a curve at a point, o and o' as in
/// polar_and_derivative (E = A(t), E' = A'(t)), rho and rho' its distance and derivative there: formed over Z
/// with one normalisation an entry (6 gcds, where polar_and_derivative, the rational products and
/// Integer_rotation took 12 and the products' own).  Exactly rotate(q, rho o) and rotate(q, rho' o + rho o').
/// \pre q != 0, E != 0.
void position_and_velocity(const QR& q, const QR& E, const QR& dE, const Rational& rho, const Rational& drho, VR& position, VR& velocity);
/// R x from the columns of R.
inline VR apply(const VR (&col)[3], const VR& x) { return x.x * col[0] + x.y * col[1] + x.z * col[2]; }
/// R(q) as an integer matrix M over one denominator n (q scaled to integers): R(q) x = M X / (n L)
/// for X = L x over the common denominator L of x -- nine integer products and three
/// normalisations, where applying the rational columns costs 15 rational operations, each with its
/// gcd.  Exactly rotate(q, x).  \pre q != 0.
struct Integer_rotation {
    mpz_class m[3][3], n;
    explicit Integer_rotation(const QR& q);
    /// R of the product of the factors, formed over Z (as rotation_columns of factors).
    explicit Integer_rotation(std::initializer_list<QR> factors);
    VR operator()(const VR& x) const;
};

/// W from A by the formulas after (14), W0 = 1 (formed over Z, exactly the rational formulas).
void rmdf_W(const QR (&A)[3], QR (&W)[3]);
/// a i a* exactly (sandwich(a, i)), formed over Z with one normalisation an entry.
VR sandwich_i(const QR& a);

/// A1 i A1* - vect(A2 i A0*): the residual of (12) (zero vector iff (12) holds).
VR constraint12_residual(const QR (&A)[3]);

/// (B* B')_i with B = A W*: U' . V = 2 |B|^2 (B* B')_i (docs/derivations.md, 6), so the
/// frame (13) is rotation-minimizing iff this polynomial is zero.
Poly rm_polynomial(const QR (&A)[3], const QR (&W)[3]);
/// Whether rm_polynomial(A, W) is the zero polynomial, decided in Z[t]: A and W are scaled by a
/// common denominator each (a positive factor; (B* B')_i is homogeneous of degree 2 in B), B = A W*
/// formed in the monomial basis with integer coefficients, and the 8 coefficients of (B* B')_i
/// compared with 0 -- no rational arithmetic, no gcd (the prototype's "reduced identity over mpz").
bool rm_identity_holds(const QR (&A)[3], const QR (&W)[3]);
/// |B(t)|^2 = |A(t)|^2 |W(t)|^2.
Poly B_norm2(const QR (&A)[3], const QR (&W)[3]);
/// |A(t)|^2 = |r(t)| (Proposition 2).
Poly A_norm2(const QR (&A)[3]);
/// rho(t) > 0 on [0, 1] from its Bernstein coefficients: at once when they are all
/// positive (the Bernstein basis is a nonnegative partition of unity), else exactly in
/// the monomial basis (Sturm).
Positivity positive_bernstein(const std::vector<Rational>& bernstein);
/// rho(t) > 0 on [0, 1] for rho in the compact form of (45)-(47) -- degree k >= 2, Bernstein
/// coefficients rho_0, rho_1, then rho_f -- for any k: at once when the three are positive;
/// refuted when rho_0 or rho_f is not; else (rho_1 <= 0) by the minimum of the convex
/// g(u) = rho(t) / (1 - t)^k = rho_0 + k rho_1 u + rho_f ((1 + u)^k - 1 - k u), u = t / (1 - t),
/// at (1 + u)^(k-1) = 1 - rho_1 / rho_f, enclosed at rising precision (undecided when it stays 0).
Positivity compact_rho_positive(const mpz_class& k, const Rational& rho0, const Rational& rho1, const Rational& rhof);
/// rho and rho' at t by de Casteljau, O(k^2) (no change of basis).
void rho_at(const std::vector<Rational>& bernstein, const Rational& t, Rational& value, Rational& derivative);
/// rho(t) in the monomial basis.
Poly rho_polynomial(const std::vector<Rational>& bernstein);

/// Upper bound of sup_{[0,1]} |P| / min_{[0,1]} N from Bernstein coefficients
/// (rigorous: |P| <= max |b(P)|, N >= min b(N)); negative when min b(N) <= 0.
Rational bernstein_ratio_bound(const Poly& P, const Poly& N);

/// sup_{[0,1]} |P| / N refined by Bernstein subdivision (de Casteljau on the coefficients, exactly)
/// until the certified upper bound is within `ratio` (2) of a lower bound attained at a sample
/// point, or `max_pieces` pieces are used.  \pre N > 0 on [0, 1] (else `unbounded` is set).
struct Sup_bound {
    Rational upper, lower;   ///< upper >= sup |P|/N >= lower
    bool unbounded = false;  ///< N has a nonpositive value on [0, 1] (no finite bound exists, or N was not proved positive)
    int pieces = 0;
};
Sup_bound sup_ratio(const Poly& P, const Poly& N, const Rational& ratio = 2, int max_pieces = 4096);

/// sup_{[0,1]} |u' . v| / 2 = sup |(B* B')_i| / |B|^2 as sup_ratio(P, N) with P, N formed in Z[t] from
/// A and W scaled by their common denominators (the ratio does not change: both are of degree 2
/// in B), so that the subdivision works on integers: the same bound as sup_ratio(rm_polynomial(A, W),
/// B_norm2(A, W)), far cheaper for coefficients with long denominators (a double run's curve).
Sup_bound sup_rm_ratio(const QR (&A)[3], const QR (&W)[3]);

}  // namespace rmdf
