// Bernstein forms over T: quadratic quaternion polynomials (9), (14) and the
// polar distance rho(t) of (44).
#pragma once

#include "rmdf/quaternion.hpp"

namespace rmdf {

/// A(t) = A0 (1-t)^2 + A1 2(1-t)t + A2 t^2, and its derivative.
template <class T>
Quat<T> bernstein2(const Quat<T> (&c)[3], const T& t) {
    const T s = T(1) - t;
    return (s * s) * c[0] + (T(2) * s * t) * c[1] + (t * t) * c[2];
}
template <class T>
Quat<T> bernstein2_derivative(const Quat<T> (&c)[3], const T& t) {
    const T s = T(1) - t;
    return (T(2) * s) * (c[1] - c[0]) + (T(2) * t) * (c[2] - c[1]);
}

/// rho(t) of (44) with the default coefficients (45)-(47):
/// rho_0 = d_i, rho_1 by (46), rho_2 = ... = rho_k = d_f.
/// Stored without allocation; coefficient(j) rebuilds the full list.
template <class T>
struct Rho {
    int k = 2;
    T rho0{0}, rho1{0}, rhof{0};

    const T& coefficient(int j) const { return j == 0 ? rho0 : (j == 1 ? rho1 : rhof); }

    /// de Casteljau evaluation of (44).  For the derivative we use
    /// rho'(t) = k * sum_j (rho_{j+1} - rho_j) B^{k-1}_j(t).
    T value(const T& t) const { return eval(t, false); }
    T derivative(const T& t) const { return eval(t, true); }

private:
    T eval(const T& t, bool deriv) const {
        // Coefficients are rho0, rho1, rhof, ..., rhof (k+1 of them).  Their
        // differences are rho1-rho0, rhof-rho1, 0, ..., 0.  Evaluate by the
        // closed form of a Bernstein sum with only the first terms distinct:
        //   sum_j c_j B^n_j = c_tail + sum_{j<m} (c_j - c_tail) B^n_j.
        const T s = T(1) - t;
        const int n = deriv ? k - 1 : k;
        const T c0 = deriv ? T(k) * (rho1 - rho0) : rho0;
        const T c1 = deriv ? T(k) * (rhof - rho1) : rho1;
        const T tail = deriv ? T(0) : rhof;
        // B^n_0 = s^n, B^n_1 = n s^(n-1) t
        T sp = T(1);
        for (int j = 0; j < n - 1; ++j) sp = sp * s;  // s^(n-1)
        const T b0 = sp * s;
        const T b1 = T(n) * sp * t;
        if (n == 0) return c0;
        return tail + (c0 - tail) * b0 + (c1 - tail) * b1;
    }
};

}  // namespace rmdf
