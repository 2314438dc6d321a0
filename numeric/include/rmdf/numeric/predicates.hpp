// The data-level quantities of Propositions 1, 3 and 4 (section 4 and the Appendix),
// in the standard frame, over any scalar.  Their signs decide which proposition
// applies and whether its hypotheses hold.
#pragma once

#include "rmdf/numeric/proposition_case.hpp"
#include "rmdf/numeric/segment.hpp"

namespace rmdf {

template <class T> struct Data_predicates {
    T of_dot_f{0};        ///< o_f . f_i
    T of_dot_g{0};        ///< o_f . g_i
    T j2_dot_vf{0};       ///< j2 . v_f (38)
    T k2_dot_vf{0};       ///< k2 . v_f (38)
    T cos_2eta_hat{0};    ///< cos 2 eta^ = 2 delta^2 - 1 (40)
    T k2vf_minus_cos{0};  ///< k2 . v_f - cos 2 eta^, the second inequality of (41) and (52)
    T vf_minus_k2{0};     ///< |v_f - k2|^2: zero iff v_f = k2 (Proposition 4)
};

/// \pre c was computed by construct() on d (it supplies f_i, g_i, j2, k2, delta^2).
template <class T> Data_predicates<T> data_predicates(const Standard_data<T>& d, const Construction<T>& c) {
    Data_predicates<T> p;
    p.of_dot_f = dot(d.o_f, c.f_i);
    p.of_dot_g = dot(d.o_f, c.g_i);
    p.j2_dot_vf = -c.S;
    p.k2_dot_vf = c.C;
    p.cos_2eta_hat = T(2) * c.delta2 - T(1);
    p.k2vf_minus_cos = p.k2_dot_vf - p.cos_2eta_hat;
    p.vf_minus_k2 = norm2(d.v_f - c.k2);
    return p;
}

/// The same signs from the user's data without the rotation of step 1 and with
/// positive factors removed, so that they are shallow (for exact arithmetic: at
/// most one square root, of |p_i|^2 |p_f|^2 and of |v~_i|^2 |v~_f|^2, over the
/// data).  The frames are the completed ones of complete_frame(), scaled:
/// u~ = |p|^2 u - (u . p) p is a positive multiple of u', v~ = p x u~ of v'.
/// Each member has the sign of the member of Data_predicates of that name.
template <class T> struct Shallow_predicates {
    T of_cross_oi{0};  ///< |p_i x p_f|^2: zero iff o_f = +-o_i
    T of_dot_oi{0};    ///< p_i . p_f
    T ci{0};           ///< |t_i x p_i|^2: c_i > 0 in (3) iff positive
    T of_dot_f{0}, of_dot_g{0}, j2_dot_vf{0}, k2vf_minus_cos{0}, k2vf_minus_one{0};
};

template <class T> Shallow_predicates<T> shallow_predicates(const Segment<T>& s) {
    using Tr = Scalar_traits<T>;
    Shallow_predicates<T> r;
    const Vec3<T>&pi = s.p_i, &pf = s.p_f, &t = s.t_i;
    auto tilde_u = [](const Vec3<T>& p, const Vec3<T>& u) { return norm2(p) * u - dot(u, p) * p; };
    const Vec3<T> ui = tilde_u(pi, s.u_i), uf = tilde_u(pf, s.u_f);
    const Vec3<T> vi = cross(pi, ui), vf = cross(pf, uf);
    const T q = dot(pi, pf);
    r.of_cross_oi = norm2(cross(pi, pf));
    r.of_dot_oi = q;
    r.ci = norm2(cross(t, pi));
    r.of_dot_f = norm2(pi) * dot(pf, t) - dot(t, pi) * q;  // x |p_f| c_i |t| |p_i|^2
    r.of_dot_g = dot(pf, cross(pi, t));                    // x |p_f| |p_i| c_i |t|
    const T sq = Tr::sqrt(norm2(pi) * norm2(pf));          // |p_i||p_f|
    const T rr = Tr::sqrt(norm2(vi) * norm2(vf));          // |v~_i||v~_f|
    const bool antipodal = Tr::sign(r.of_cross_oi).certainly_zero() && Tr::sign(q).certainly_negative();
    if (antipodal) {
        // o_f = -o_i: n2 = j in the standard frame, j2 = j, k2 = -k, cos 2eta^ = -1.
        r.j2_dot_vf = -dot(ui, vf);
        r.k2vf_minus_cos = dot(vi, vf) + rr;
        r.k2vf_minus_one = dot(vi, vf) - rr;
        return r;
    }
    // j2 . v_f = u_i . v_f - (u_i . o_f)(o_i . v_f)/(1 + o_i . o_f), and likewise k2 with v_i.
    const T D = sq + q;  // |p_i||p_f| (1 + o_i . o_f) > 0
    r.j2_dot_vf = D * dot(ui, vf) - dot(ui, pf) * dot(pi, vf);
    const T Nk = D * dot(vi, vf) - dot(vi, pf) * dot(pi, vf);  // k2 . v_f = Nk / (D rr)
    r.k2vf_minus_cos = Nk * sq - q * D * rr;                   // cos 2eta^ = o_i . o_f = q / sq
    r.k2vf_minus_one = Nk - D * rr;
    return r;
}

}  // namespace rmdf
