// Batched evaluation of an interpolant's camera motion in double: position and the frame
// (o, u, v) of (13) at N parameters, into arrays the caller provides.  No allocation, no
// branch in the loop, so that the compiler vectorizes it.
//
// The frame (13) is the rotation of B(t) = A(t) W*(t) (a quartic quaternion polynomial):
// o = B i B* / |B|^2, u = B j B* / |B|^2, v = B k B* / |B|^2.  The rotation R from the
// standard frame to the user's is folded into B (B <- q_R B, q_R the unit quaternion of R), so
// the user's frame comes out of the same quadratic forms; B's four components are expanded
// once into power form and evaluated by Horner.  rho(t) is (44) in its closed form (bernstein.hpp).
#pragma once

#include <cmath>
#include <cstddef>

#include "rmdf/numeric/construction.hpp"

namespace rmdf {

/// The unit quaternion of the rotation with columns (c0, c1, c2) (Shepperd's method).
inline Quat<double> rotation_of_columns(const Vec3<double>& c0, const Vec3<double>& c1, const Vec3<double>& c2) {
    const double m[3][3] = {{c0.x, c1.x, c2.x}, {c0.y, c1.y, c2.y}, {c0.z, c1.z, c2.z}};
    const double tr = m[0][0] + m[1][1] + m[2][2];
    Quat<double> q;
    if (tr > 0) {
        const double s = std::sqrt(tr + 1) * 2;
        q = {s / 4, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s};
    } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
        const double s = std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]) * 2;
        q = {(m[2][1] - m[1][2]) / s, s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s};
    } else if (m[1][1] > m[2][2]) {
        const double s = std::sqrt(1 + m[1][1] - m[0][0] - m[2][2]) * 2;
        q = {(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s};
    } else {
        const double s = std::sqrt(1 + m[2][2] - m[0][0] - m[1][1]) * 2;
        q = {(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4};
    }
    return q / std::sqrt(norm2(q));
}

/// What the batched evaluation needs of one interpolant: B in power form (user's frame) and rho.
struct Frame_kernel {
    double b[4][5] = {};  ///< b[c][j]: coefficient of t^j of component c (w, x, y, z) of q_R A(t) W*(t)
    double rho0 = 0, rho1 = 0, rhof = 0, k = 2;
};

/// The kernel of solution s, R the rotation from the standard frame to the user's (Prepared::R).
inline Frame_kernel frame_kernel(const Solution<double>& s, const Mat3<double>& R) {
    using Q = Quat<double>;
    // R's columns are the images of the standard axes
    const Vec3<double> c0(R.row[0].x, R.row[1].x, R.row[2].x), c1(R.row[0].y, R.row[1].y, R.row[2].y), c2(R.row[0].z, R.row[1].z, R.row[2].z);
    const Q qR = rotation_of_columns(c0, c1, c2);
    // A, W* in power form: A(t) = A0 + 2 (A1 - A0) t + (A0 - 2 A1 + A2) t^2
    const Q a[3] = {s.A[0], 2.0 * (s.A[1] - s.A[0]), s.A[0] - 2.0 * s.A[1] + s.A[2]};
    const Q w[3] = {s.W[0].conj(), 2.0 * (s.W[1] - s.W[0]).conj(), (s.W[0] - 2.0 * s.W[1] + s.W[2]).conj()};
    Frame_kernel K;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const Q p = qR * (a[i] * w[j]);
            K.b[0][i + j] += p.w;
            K.b[1][i + j] += p.x;
            K.b[2][i + j] += p.y;
            K.b[3][i + j] += p.z;
        }
    K.rho0 = s.rho.rho0;
    K.rho1 = s.rho.rho1;
    K.rhof = s.rho.rhof;
    K.k = s.rho.k;
    return K;
}

/// Position, o, u, v (user's coordinates) at t[0..n): each output holds 3n doubles, row j =
/// (x, y, z) at t[j].  Agrees with evaluate() to rounding (tested).  Blocks of 16 parameters
/// are evaluated as arrays (vectorized; AVX2 with FMA where the machine has it, chosen at load
/// time) and then written out row by row.  Defined in numeric/frames.cpp.
void evaluate_frames(const Frame_kernel& K, const double* t, std::size_t n, double* pos, double* o, double* u, double* v);

}  // namespace rmdf
