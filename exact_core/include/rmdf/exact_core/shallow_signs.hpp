// The signs of the shallow data predicates (rmdf/numeric/predicates.hpp) over any T, and the
// data-level decisions of construct() they imply.  Shared by the interval filter, the exact
// tower (quadratic_tower.hpp) and the CORE fallback.
#pragma once

#include "rmdf/exact_core/core_exact.hpp"

namespace rmdf::detail {

/// Fills r from the signs of the shallow predicates over T; false when one is undecided.
template <class T> bool shallow_signs(const Segment<T>& seg, Exact_data& r) {
    const Shallow_predicates<T> p = shallow_predicates(seg);
    const Uncertain_sign u[] = {
        Scalar_traits<T>::sign(p.of_cross_oi),    Scalar_traits<T>::sign(p.of_dot_oi),     Scalar_traits<T>::sign(p.ci),
        Scalar_traits<T>::sign(p.of_dot_f),       Scalar_traits<T>::sign(p.of_dot_g),      Scalar_traits<T>::sign(p.j2_dot_vf),
        Scalar_traits<T>::sign(p.k2vf_minus_cos), Scalar_traits<T>::sign(p.k2vf_minus_one)};
    for (const Uncertain_sign& x : u)
        if (!x.is_certain()) return false;
    const bool collinear = u[0].value() == 0;
    const int q = u[1].value();
    r.o_f_equals_o_i = collinear && q > 0;
    r.o_f_equals_minus_o_i = collinear && q < 0;
    r.c_i_sign = u[2].value();
    r.signs.of_dot_f = u[3].value();
    r.signs.of_dot_g = u[4].value();
    r.signs.j2_dot_vf = u[5].value();
    r.signs.k2vf_minus_cos = u[6].value();
    const int k2vf_minus_one = u[7].value();  // <= 0 always; 0 iff v_f = k2
    r.signs.vf_minus_k2 = k2vf_minus_one == 0 ? 0 : 1;
    // The data-level branch points of construct() (standard frame: o_f = i iff o_f = o_i).
    r.known.set(Branch::of_is_plus_i, collinear ? 0 : 1);
    if (collinear) r.known.set(Branch::of_dot_i, q);
    r.known.set(Branch::of_is_minus_i, r.o_f_equals_minus_o_i ? 0 : 1);
    r.known.set(Branch::eta_S, -r.signs.j2_dot_vf);
    if (k2vf_minus_one == 0 && !r.o_f_equals_minus_o_i) {
        // v_f = k2 (Proposition 4's exception; the squared (51) has a double root there): eta_A = 0,
        // beta_A = 0 and beta_B = -pi exactly, so w = +-n2 in (22) and (35) reads +-(o_f . f_i) / |o_f + i|:
        // both admissibility signs are data-level signs (zero for both when o_f . f_i = 0).
        r.known.set(Branch::admissible_A, r.signs.of_dot_f);
        r.known.set(Branch::admissible_B, -r.signs.of_dot_f);
    }
    return true;
}

}  // namespace rmdf::detail
