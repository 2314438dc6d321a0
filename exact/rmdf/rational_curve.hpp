// The emitted exact curve (MATH-NOTES 4): a rational curve whose rational RMDF is
// exactly rotation-minimizing.
//
// From an approximation of an interpolant: A0 = i, A1 rounded to rationals,
// vect(A2) := A1 i A1* and scal(A2) rounded, so that (12) holds exactly over Q;
// W1, W2 from the formulas after (14), rational; rho rounded (Bernstein form);
// the user's frame through a rational rotation R(q) x = q x q* / |q|^2.  Then
// U' . V == 0 holds exactly in Q[t]; only the interpolation of the end data is
// approximate, by bounds that intervals certify.
#pragma once

#include <vector>

#include "rmdf/polynomial.hpp"

namespace rmdf {

using QR = Quat<Rational>;
using VR = Vec3<Rational>;

struct Rational_curve {
    char label = 'A';
    QR q;                      ///< rotation: user = R(q) standard
    QR A[3], W[3];             ///< standard frame, (9) and (14)
    std::vector<Rational> rho; ///< Bernstein coefficients of rho(t), degree k = size - 1

    int k() const { return static_cast<int>(rho.size()) - 1; }
};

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

/// Builds the curve from A1, scal(A2) and rho given as doubles, enforcing (12)
/// and computing W exactly.  \pre rho0 > 0 and the rho coefficients are positive.
Rational_curve make_rational_curve(char label, const double (&A1)[4], double A2w, const std::vector<double>& rho,
                                   const QR& q);

/// W from A by the formulas after (14), W0 = 1.
void rmdf_W(const QR (&A)[3], QR (&W)[3]);

/// A1 i A1* - vect(A2 i A0*): the residual of (12) (zero vector iff (12) holds).
VR constraint12_residual(const QR (&A)[3]);

/// (B* B')_i with B = A W*: U' . V = 2 |B|^2 (B* B')_i (MATH-NOTES 6), so the
/// frame (13) is rotation-minimizing iff this polynomial is zero.
Poly rm_polynomial(const QR (&A)[3], const QR (&W)[3]);
/// |B(t)|^2 = |A(t)|^2 |W(t)|^2.
Poly B_norm2(const QR (&A)[3], const QR (&W)[3]);
/// |A(t)|^2 = |r(t)| (Proposition 2).
Poly A_norm2(const QR (&A)[3]);
/// rho(t) > 0 on [0, 1] from its Bernstein coefficients: at once when they are all
/// positive (the Bernstein basis is a nonnegative partition of unity), else exactly in
/// the monomial basis (Sturm).
Positivity positive_bernstein(const std::vector<Rational>& bernstein);
/// rho and rho' at t by de Casteljau, O(k^2) (no change of basis).
void rho_at(const std::vector<Rational>& bernstein, const Rational& t, Rational& value, Rational& derivative);
/// rho(t) in the monomial basis.
Poly rho_polynomial(const std::vector<Rational>& bernstein);

/// Exact point data of the curve at a rational t, in the user's coordinates.
struct Rational_jet {
    VR position, velocity, o, u, v;
};
Rational_jet evaluate(const Rational_curve& c, const Rational& t);

/// Upper bound of sup_{[0,1]} |P| / min_{[0,1]} N from Bernstein coefficients
/// (rigorous: |P| <= max |b(P)|, N >= min b(N)); negative when min b(N) <= 0.
Rational bernstein_ratio_bound(const Poly& P, const Poly& N);

}  // namespace rmdf
