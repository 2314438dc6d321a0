// The circular helix r(th) = (R cos th, R sin th, K th) and its rotation-minimizing
// directed frame (the paper's Example 4, after Example 2 of its reference [7]),
// computed two independent ways.
#pragma once

#include <cmath>

#include "rmdf/numeric/vec3.hpp"

namespace rmdf {

struct Helix {
    double R = 2, K = 1;

    Vec3<double> r(double th) const { return {R * std::cos(th), R * std::sin(th), K * th}; }
    Vec3<double> dr(double th) const { return {-R * std::sin(th), R * std::cos(th), K}; }
    Vec3<double> ddr(double th) const { return {-R * std::cos(th), -R * std::sin(th), 0.0}; }

    /// o, o', o'' with r = n o (n = |r|): o' = (r' - n' o)/n, o'' = (r'' - n'' o - 2 n' o')/n.
    void polar(double th, Vec3<double>& o, Vec3<double>& o1, Vec3<double>& o2) const {
        const Vec3<double> p = r(th), p1 = dr(th), p2 = ddr(th);
        const double n = norm(p);
        o = p / n;
        const double n1 = dot(p, p1) / n;
        const double n2 = (dot(p1, p1) + dot(p, p2) - n1 * n1) / n;
        o1 = (p1 - n1 * o) / n;
        o2 = (p2 - n2 * o - 2.0 * n1 * o1) / n;
    }

    /// The initial image-plane axis: the direction of motion projected orthogonally to o.
    Vec3<double> u0() const {
        Vec3<double> o, o1, o2;
        polar(0, o, o1, o2);
        const Vec3<double> t = dr(0);
        const Vec3<double> up = t - dot(t, o) * o;
        return up / norm(up);
    }
};

/// Method 1 (quadrature): with e1 = o'/|o'| and e2 = o x e1, the RMDF is
/// u = cos psi e1 + sin psi e2 with psi' = -e1' . e2 = -o'' . (o x o') / |o'|^2
/// (u' . v = 0 gives exactly this).  psi is integrated by composite 8-point
/// Gauss-Legendre quadrature, `panels` panels per unit of th.
inline void helix_rmdf_quadrature(const Helix& h, double th, Vec3<double>& u, Vec3<double>& v, int panels = 64) {
    static const double x8[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                 0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
    static const double w8[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                 0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
    auto rate = [&](double s) {
        Vec3<double> o, o1, o2;
        h.polar(s, o, o1, o2);
        return -dot(o2, cross(o, o1)) / norm2(o1);
    };
    auto frame = [&](double s, Vec3<double>& e1, Vec3<double>& e2, Vec3<double>& o) {
        Vec3<double> o1, o2;
        h.polar(s, o, o1, o2);
        e1 = o1 / norm(o1);
        e2 = cross(o, e1);
    };
    Vec3<double> e1, e2, o;
    frame(0, e1, e2, o);
    const Vec3<double> u0 = h.u0();
    double psi = std::atan2(dot(u0, e2), dot(u0, e1));
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(th) * panels)));
    const double step = th / n;
    for (int k = 0; k < n; ++k) {
        const double a = k * step, m = a + step / 2;
        for (int q = 0; q < 8; ++q) psi += step / 2 * w8[q] * rate(m + step / 2 * x8[q]);
    }
    frame(th, e1, e2, o);
    u = std::cos(psi) * e1 + std::sin(psi) * e2;
    v = cross(o, u);
}

/// Method 2 (ODE): u' = -(u . o') o from u(0) = u0, classical Runge-Kutta of order 4
/// with `steps` steps per unit of th; v = o x u.
inline void helix_rmdf_ode(const Helix& h, double th, Vec3<double>& u, Vec3<double>& v, int steps = 4000) {
    auto f = [&](double s, const Vec3<double>& x) {
        Vec3<double> o, o1, o2;
        h.polar(s, o, o1, o2);
        return -dot(x, o1) * o;
    };
    u = h.u0();
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(th) * steps)));
    const double dt = th / n;
    for (int k = 0; k < n; ++k) {
        const double s = k * dt;
        const Vec3<double> k1 = f(s, u), k2 = f(s + dt / 2, u + (dt / 2) * k1), k3 = f(s + dt / 2, u + (dt / 2) * k2), k4 = f(s + dt, u + dt * k3);
        u = u + (dt / 6) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    Vec3<double> o, o1, o2;
    h.polar(th, o, o1, o2);
    v = cross(o, u);
}

}  // namespace rmdf
