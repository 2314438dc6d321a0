// The checker's exact evaluation of a certificate's curves (curve.hpp).  Part of the trusted base.
#include "curve.hpp"

#include "rmdf/exact/quaternion_poly.hpp"

namespace rmdf::verify_detail {

namespace {
const VR e_i(1, 0, 0), e_j(0, 1, 0), e_k(0, 0, 1);
QR part(const QR& a) { return {a.w, a.x, 0, 0}; }
QPoly quadratic(const QR (&A)[3]) { return bernstein_quadratic(A); }
}  // namespace

bool W_of_A(const QR (&A)[3], QR (&W)[3]) {
    const QR a01 = part(A[0].conj() * A[1]), a12 = part(A[1].conj() * A[2]);
    const Rational n0 = norm2(A[0]), n01 = norm2(a01);
    if (n0 == 0 || n01 == 0) return false;
    W[0] = QR(1, 0, 0, 0);
    W[1] = a01 / n0;
    W[2] = (a01 * a12) / n01;
    return true;
}

VR residual_12(const QR (&A)[3]) { return constraint12_residual(A); }  // (over Z: exact/quaternion_poly.cpp)

std::string curve_defined(const Curve& c, Ends& e) {
    if (norm2(c.q) == 0) return "the rotation quaternion is zero";
    if (norm2(c.A[0]) == 0) return "A0 is zero";
    if (norm2(c.A[2]) == 0) return "A2 is zero";
    if (norm2(c.W[0]) == 0) return "W0 is zero (the frame (13) is undefined at t = 0)";
    if (norm2(c.W[2]) == 0) return "W2 is zero (the frame (13) is undefined at t = 1)";
    if (c.compact() ? c.k < 2 : c.list.size() < 2) return "rho has degree below 1";
    e = curve_ends(c);
    if (norm2(e.t0) == 0) return "rho'(0) = 0: the curve has no direction at t = 0";
    if (norm2(e.t1) == 0) return "rho'(1) = 0: the curve has no direction at t = 1";
    return "";
}

Rational speed2(const Curve& c, int end) {
    const QR q = end == 0 ? c.A[0].conj() * c.A[1] : c.A[2].conj() * c.A[1];
    const Rational n = norm2(end == 0 ? c.A[0] : c.A[2]);
    return (q.y * q.y + q.z * q.z) / (n * n);
}

Ends curve_ends(const Curve& c) {
    // R(q) x = q x q* / |q|^2 as an integer matrix over one denominator (a spline's pinned curves carry
    // large q); the frames (13) at the ends are R(q) R(B0), R(q) R(B1): the columns of R(q B0), R(q B1)
    const Integer_rotation rot(c.q);
    VR f0[3], f1[3];
    rotation_columns({c.q, c.A[0], c.W[0].conj()}, f0);
    rotation_columns({c.q, c.A[2], c.W[2].conj()}, f1);
    Ends e;
    const Rational K(c.compact() ? c.k : mpz_class(static_cast<unsigned long>(c.list.size() - 1)));
    e.p0 = c.first() * Integer_rotation({c.q, c.A[0]})(e_i);  // (rho_0 o(0): o = R(q A0) i)
    e.p1 = c.last() * Integer_rotation({c.q, c.A[2]})(e_i);
    e.o0 = f0[0];
    e.u0 = f0[1];
    e.v0 = f0[2];
    e.o1 = f1[0];
    e.u1 = f1[1];
    e.v1 = f1[2];
    // rho'(t) = rho'(t) o(t) + rho(t) o'(t) at an end E = A(t), E' = A'(t): o = r / |E|^2, r = E i E*;
    // A'(0) = 2 (A1 - A0), A'(1) = 2 (A2 - A1); rho'(0) = k (rho_1 - rho_0), rho'(1) = k (rho_k - rho_(k-1))
    auto tangent = [&](const QR& E, const QR& dE, const Rational& rho, const Rational& drho) {
        VR o, d_o;
        polar_and_derivative(E, dE, o, d_o);
        return rot(drho * o + rho * d_o);
    };
    e.t0 = tangent(c.A[0], Rational(2) * (c.A[1] - c.A[0]), c.first(), K * (c.second() - c.first()));
    e.t1 = tangent(c.A[2], Rational(2) * (c.A[2] - c.A[1]), c.last(), K * (c.last() - c.second_to_last()));
    return e;
}

Poly A_norm2(const Curve& c) { return rmdf::A_norm2(c.A); }  // (over Z: exact/quaternion_poly.cpp)
Poly B_norm2(const Curve& c) { return norm2(quadratic(c.A) * quadratic(c.W).conj()); }

Positivity rho_positive(const Curve& c) { return c.compact() ? compact_rho_positive(c.k, c.rho0, c.rho1, c.rhof) : positive_bernstein(c.list); }

}  // namespace rmdf::verify_detail
