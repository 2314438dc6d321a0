// Recovering the quadratic quaternion polynomial A(t) of (9) from the control
// points (10) of a P quartic r(t) = A(t) i A*(t) (8), exactly over Q.
//
// Write A = a + b j with complex polynomials a, b (i as the imaginary unit).
// Then (8) reads
//     r = (|a|^2 - |b|^2) i + (y + z i) j,   y + z i = -2 i a b,
// and |r| = |a|^2 + |b|^2 (Proposition 2).  So with sigma = |r(t)| (a
// polynomial for a P curve)
//     |a|^2 = (sigma + x) / 2,   |b|^2 = (sigma - x) / 2,   a b = (-z + y i) / 2,
// all three known exactly.  The roots of a are the common roots of a b and
// |a|^2 = a conj(a), so in the generic case a is, up to a constant factor,
// gcd(a b, |a|^2) -- a gcd over Q(i), hence with Gaussian rational
// coefficients.  The constant factor is |c| e^(i theta): e^(i theta) is the
// freedom A -> A e^(i theta) that leaves r unchanged (and turns the frame
// (13) about o by 2 theta), and the modulus is removed by scaling A by a
// positive rational, which leaves o = r / |r|, the frame (13) and the camera
// path rho o unchanged.  The result is verified by recomputing A i A* exactly.
#pragma once

#include <string>

#include "rmdf/exact/quaternion_poly.hpp"

namespace rmdf {

/// The monic square root of a monic polynomial p of even degree, when p is a
/// square in Q[t] (a monic real square root of a monic rational polynomial is rational).
bool monic_sqrt(const Poly& p, Poly& m);

/// The square root of a nonnegative rational when it is rational.
bool rational_sqrt(const Rational& x, Rational& s);

/// r(t) from its five Bernstein control points (10).
Vec3<Poly> quartic_from_control_points(const VR (&p)[5]);

/// The control points (11) of A i A*.
void control_points_of(const QR (&A)[3], VR (&p)[5]);

struct Preimage {
    enum class Status {
        found,        ///< A holds a rational preimage: A i A* = scale * r, with A0, A2 nonzero
        not_p_curve,  ///< |r|^2 is not the square of a polynomial: no A exists (refutation)
        undecided     ///< an A may exist, but not with rational coefficients found here (reason)
    } status = Status::undecided;
    QR A[3];             ///< Bernstein coefficients of (9), in the coordinates of r
    Rational scale;      ///< A i A* = scale * r, scale > 0
    Poly sigma;          ///< |r(t)| when it is a rational polynomial
    std::string reason;  ///< for not_p_curve and undecided: a sentence
};

/// \pre r is not the zero polynomial.
Preimage recover_preimage(const Vec3<Poly>& r);

}  // namespace rmdf
