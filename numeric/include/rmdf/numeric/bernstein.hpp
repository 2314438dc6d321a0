// Bernstein forms over T: quadratic quaternion polynomials (9), (14) and the
// polar distance rho(t) of (44).
#pragma once

#include "rmdf/numeric/quaternion.hpp"

namespace rmdf {

/// A(t) = A0 (1-t)^2 + A1 2(1-t)t + A2 t^2, and its derivative.
template <class T> Quat<T> bernstein2(const Quat<T> (&c)[3], const T& t) {
    const T s = T(1) - t;
    return (s * s) * c[0] + (T(2) * s * t) * c[1] + (t * t) * c[2];
}
template <class T> Quat<T> bernstein2_derivative(const Quat<T> (&c)[3], const T& t) {
    const T s = T(1) - t;
    return (T(2) * s) * (c[1] - c[0]) + (T(2) * t) * (c[2] - c[1]);
}

/// rho(t) of (44) with the default coefficients (45)-(47): rho_0 = d_i, rho_1 by (46),
/// rho_2 = ... = rho_k = d_f.  Only three Bernstein coefficients are distinct, so rho is
/// stored as (k, rho_0, rho_1, rho_f) whatever k (an Integer of T: exact where T is exact or
/// an enclosure), and evaluated in closed form (docs/derivations.md, 4):
///   rho(t)  = rho_f + (rho_0 - rho_f)(1-t)^k + k (rho_1 - rho_f) t (1-t)^(k-1),
///   rho'(t) = k [(rho_1 - rho_0)(1-t)^(k-1) + (k-1)(rho_f - rho_1) t (1-t)^(k-2)],
/// in O(1) operations (one power).  rho > 0 on [0, 1] once rho_0, rho_1, rho_f > 0.
template <class T> struct Rho {
    using Integer = typename Scalar_traits<T>::Integer;
    Integer k{2};
    T rho0{0}, rho1{0}, rhof{0};

    /// The Bernstein coefficient rho_j (j <= k).
    const T& coefficient(int j) const { return j == 0 ? rho0 : (j == 1 ? rho1 : rhof); }

    T value(const T& t) const {
        T p0, p1, p2;
        powers(t, p0, p1, p2);
        return rhof + (rho0 - rhof) * p0 + Scalar_traits<T>::from_integer(k) * (rho1 - rhof) * t * p1;
    }
    T derivative(const T& t) const {
        T p0, p1, p2;
        powers(t, p0, p1, p2);
        const T K = Scalar_traits<T>::from_integer(k);
        return K * ((rho1 - rho0) * p1 + (K - T(1)) * (rhof - rho1) * t * p2);
    }

private:
    /// (1-t)^k, (1-t)^(k-1), (1-t)^(k-2).
    void powers(const T& t, T& p0, T& p1, T& p2) const {
        const T s = T(1) - t;
        p2 = Scalar_traits<T>::power_one_minus(t, Integer(k - 2));
        p1 = p2 * s;
        p0 = p1 * s;
    }
};

}  // namespace rmdf
