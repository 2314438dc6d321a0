// The bound q = -mu s_i / c_i of (46) in a closed form with few square roots, over the user's
// data (no rotation, no construction): the least degree of rho is k = max(2, floor(q) + 1).
//
// Beyond the paper (checked here against the construction, tests): from (21) and (27),
// A1 i A1* = sqrt(lambda) w with vect(A1) = (mu/4) f_i + i; writing A1 = a0 + vect(A1) and
// comparing components on (i, f_i, g_i) gives
//     sqrt(lambda) w.i = a0^2 + 1 - mu^2/16,  sqrt(lambda) w.f_i = mu/2,  sqrt(lambda) w.g_i = -a0 mu/2,
// and |A1|^2 = sqrt(lambda) |w|, whence
//     mu = 4 (|w| - w . i) / (w . f_i)      and      sqrt(lambda) = 2 (|w| - w . i) / (w . f_i)^2,
// both free of the scale of w.  With w proportional to x n2 + sin(eta) (n2 x i), x = cos eta - delta
// (select_beta() in construction.hpp), every quantity is a short expression of the data: for the
// usual rational data (rational frames and distances) four square roots in all (delta, cos eta,
// |p_i x t_i| and |w|), so that an exact sign of n - q is cheap in the tower of quadratic
// extensions (rmdf/exact/quadratic_tower.hpp) where the full construction would be far too deep.
#pragma once

#include "rmdf/numeric/segment.hpp"

namespace rmdf {

/// q = -mu s_i / c_i of (46) for branch br (0: beta_A, 1: beta_B).
/// \pre o_f != +-o_i, c_i > 0 and the branch is admissible ((35): w . f_i > 0); at o_f = -o_i an exact T
/// throws std::domain_error (a division by 1 + o_i . o_f = 0).
template <class T> T degree_bound(const Segment<T>& s, int br) {
    using Tr = Scalar_traits<T>;
    using V = Vec3<T>;
    const T one(1), two(2), four(4);
    const V &P = s.p_i, &Q = s.p_f, &t = s.t_i;
    const T P2 = norm2(P), Q2 = norm2(Q);
    const T nP = Tr::sqrt(P2), nQ = Tr::sqrt(Q2);
    // the completed frames (as in complete_frame and shallow_predicates), normalised
    const V ui = P2 * s.u_i - dot(s.u_i, P) * P, uf = Q2 * s.u_f - dot(s.u_f, Q) * Q;
    const T nui = Tr::sqrt(norm2(ui)), nuf = Tr::sqrt(norm2(uf));
    const V oi = P / nP, of = Q / nQ, u_i = ui / nui, v_i = cross(P, ui) / (nP * nui), v_f = cross(Q, uf) / (nQ * nuf);
    // (39): delta^2 = (1 + o_i . o_f) / 2; (49): (sin 2eta, cos 2eta) = (-j2 . v_f, k2 . v_f), with
    // j2 . v_f = u_i . v_f - (u_i . o_f)(o_i . v_f) / (1 + o_i . o_f) and k2 likewise with v_i
    const T c = dot(oi, of);
    const T delta = Tr::sqrt((one + c) / two);
    const T S = -(dot(u_i, v_f) - dot(u_i, of) * dot(oi, v_f) / (one + c));
    const T C = dot(v_i, v_f) - dot(v_i, of) * dot(oi, v_f) / (one + c);
    const int sS = Tr::sign(S).value();
    T cos_eta = Tr::sqrt((one + C) / two);
    const T sin_eta_A = sS == 0 ? Tr::sqrt((one - C) / two) : Tr::abs(S) / (two * cos_eta);
    if (sS < 0) cos_eta = -cos_eta;
    const T sin_eta = br == 0 ? sin_eta_A : -sin_eta_A;
    if (br == 1) cos_eta = -cos_eta;
    // (22) up to a positive factor, in the basis (i, f_i, g_i) of the standard frame
    const T x = cos_eta - delta;
    const V tp = cross(P, t);
    const T ntp = Tr::sqrt(norm2(tp));
    const T of_f = (P2 * dot(Q, t) - dot(t, P) * dot(Q, P)) / (nQ * nP * ntp);  // o_f . f_i
    const T of_g = dot(Q, tp) / (nQ * ntp);                                     // o_f . g_i
    const T w_i = x * delta;
    const T w_f = (x * of_f + sin_eta * of_g) / (two * delta);
    const T w_n = Tr::sqrt(x * x + sin_eta * sin_eta * (one - delta * delta));
    const T mu = four * (w_n - w_i) / w_f;
    return -mu * dot(t, P) / ntp;  // s_i / c_i = (t . p_i) / |p_i x t|
}

}  // namespace rmdf
