// A rational curve of a certificate as the checker reads and evaluates it (private to verify/):
// A, W (9), (14) in the standard frame, the rotation R(q) to the user's, rho (44) in the compact
// form of (45)-(47) or (audited curves) as a list of Bernstein coefficients.  Exact throughout.
#pragma once

#include <string>
#include <vector>

#include "reader.hpp"
#include "rmdf/exact/polynomial.hpp"

namespace rmdf::verify_detail {

struct Curve {
    char branch = 'A';
    QR A[3], W[3], q;
    mpz_class k = 2;              ///< the degree of rho
    Rational rho0, rho1, rhof;    ///< the compact form (list empty)
    std::vector<Rational> list;   ///< or the Bernstein coefficients (audited curves)
    Rational a = 1;               ///< vect(A1) . i: the Moebius factor (1 for the paper's parametrization)
    bool named_balanced = false;  ///< the witness's parametrization.name (must be the statement's)

    bool compact() const { return list.empty(); }
    Rational first() const { return compact() ? rho0 : list.front(); }
    Rational second() const { return compact() ? rho1 : list[1]; }
    Rational last() const { return compact() ? rhof : list.back(); }
    Rational second_to_last() const { return compact() ? (k == 2 ? rho1 : rhof) : list[list.size() - 2]; }
};

/// The end data of a curve, exactly, in the user's coordinates: rho(0), rho(1), the frames (13)
/// at 0 and 1, and rho'(0), rho'(1).  \pre |q|, |A0|, |A2|, |B(0)|, |B(1)| nonzero (the caller
/// checks them first: curve_defined()).
struct Ends {
    VR p0, p1, o0, u0, v0, o1, u1, v1, t0, t1;
};
Ends curve_ends(const Curve& c);

/// "" when every quantity the evaluation divides by is nonzero: |q|^2, |A0|^2, |A2|^2, |W0|^2,
/// |W2|^2 and the end tangents rho'(0), rho'(1); else what vanishes.
/// `e`: the curve's ends (computed on the way).
std::string curve_defined(const Curve& c, Ends& e);

/// W0 = 1, W1 = (A0* A1)_{1,i} / |A0|^2, W2 = (A0* A1)_{1,i} (A1* A2)_{1,i} / |(A0* A1)_{1,i}|^2
/// (the formulas after (14)); false when (A0* A1)_{1,i} = 0 (W2 undefined).
bool W_of_A(const QR (&A)[3], QR (&W)[3]);

/// The residual A1 i A1* - vect(A2 i A0*) of (12).
VR residual_12(const QR (&A)[3]);

/// |A(t)|^2 = |r(t)| (Proposition 2) and |B(t)|^2.
Poly A_norm2(const Curve& c);
Poly B_norm2(const Curve& c);

/// rho(t) > 0 on [0, 1], decided exactly for any degree: the three distinct Bernstein coefficients
/// of the compact form positive; else, with rho_0, rho_f > 0 and rho_1 <= 0, the minimum of the
/// convex g(u) = rho(t) / (1 - t)^k over u = t / (1 - t) >= 0 (enclosures); a listed rho by its
/// Bernstein coefficients, then Sturm.
Positivity rho_positive(const Curve& c);

/// |o'(0)|^2 / 16, |o'(1)|^2 / 16 of the curve's polar indicatrix (\pre |A0|, |A2| nonzero).
Rational speed2(const Curve& c, int end);

}  // namespace rmdf::verify_detail
