// The circular helix r(th) = (R cos th, R sin th, K th) and its rotation-minimizing
// directed frame (the paper's Example 4, after Example 2 of its reference [7]),
// computed two independent ways.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "rmdf/numeric/quadrature.hpp"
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
namespace helix_detail {
/// The increment of psi over [a, b]: ceil(|b - a| panels) panels (at least one).
inline double psi_increment(const Helix& h, double a, double b, int panels) {
    using quadrature::gw;  // (8-point Gauss-Legendre, the nodes of rmdf/numeric/quadrature.hpp)
    using quadrature::gx;
    auto rate = [&](double s) {
        Vec3<double> o, o1, o2;
        h.polar(s, o, o1, o2);
        return -dot(o2, cross(o, o1)) / norm2(o1);
    };
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(b - a) * panels)));
    const double step = (b - a) / n;
    double d = 0;
    for (int k = 0; k < n; ++k) {
        const double m = a + k * step + step / 2;
        for (int q = 0; q < 8; ++q) d += step / 2 * gw[q] * rate(m + step / 2 * gx[q]);
    }
    return d;
}
inline void frame(const Helix& h, double s, Vec3<double>& e1, Vec3<double>& e2, Vec3<double>& o) {
    Vec3<double> o1, o2;
    h.polar(s, o, o1, o2);
    e1 = o1 / norm(o1);
    e2 = cross(o, e1);
}
/// psi at th = 0: the angle of u0 from e1.
inline double psi0(const Helix& h) {
    Vec3<double> e1, e2, o;
    frame(h, 0, e1, e2, o);
    const Vec3<double> u0 = h.u0();
    return std::atan2(dot(u0, e2), dot(u0, e1));
}
inline void frame_of_psi(const Helix& h, double th, double psi, Vec3<double>& u, Vec3<double>& v) {
    Vec3<double> e1, e2, o;
    frame(h, th, e1, e2, o);
    u = std::cos(psi) * e1 + std::sin(psi) * e2;
    v = cross(o, u);
}
}  // namespace helix_detail

inline void helix_rmdf_quadrature(const Helix& h, double th, Vec3<double>& u, Vec3<double>& v, int panels = 64) {
    helix_detail::frame_of_psi(h, th, helix_detail::psi0(h) + helix_detail::psi_increment(h, 0, th, panels), u, v);
}

/// The same quadrature for many angles in [lo, hi]: psi is tabulated once at th = k / panels (one panel
/// each), and each frame integrates from the table point below it, within one panel.  The frames of
/// helix_rmdf_quadrature, at the cost of one pass over [lo, hi] (the eighth red team: one quadrature
/// from 0 per sample cost samples x theta_max, 60 s and more for 10,000 samples to theta 1000).
class Helix_rmdf_table {
public:
    Helix_rmdf_table(const Helix& h, double lo, double hi, int panels = 64) : h_(h), panels_(panels) {
        lo = std::min(lo, 0.0);
        hi = std::max(hi, 0.0);
        k0_ = static_cast<long>(std::floor(lo * panels));
        const long k1 = static_cast<long>(std::ceil(hi * panels));
        psi_.assign(static_cast<std::size_t>(k1 - k0_ + 1), 0.0);
        psi_[static_cast<std::size_t>(-k0_)] = helix_detail::psi0(h);
        for (long k = 1; k <= k1; ++k)  // forward from 0, then backward
            psi_[static_cast<std::size_t>(k - k0_)] =
                psi_[static_cast<std::size_t>(k - 1 - k0_)] + helix_detail::psi_increment(h, at(k - 1), at(k), panels);
        for (long k = -1; k >= k0_; --k)
            psi_[static_cast<std::size_t>(k - k0_)] =
                psi_[static_cast<std::size_t>(k + 1 - k0_)] + helix_detail::psi_increment(h, at(k + 1), at(k), panels);
    }
    void frame(double th, Vec3<double>& u, Vec3<double>& v) const {
        const long last = k0_ + static_cast<long>(psi_.size()) - 1;
        const double f = std::floor(th * panels_);
        const long k = f <= static_cast<double>(k0_) ? k0_ : f >= static_cast<double>(last) ? last : static_cast<long>(f);
        const double psi = psi_[static_cast<std::size_t>(k - k0_)] + (th == at(k) ? 0.0 : helix_detail::psi_increment(h_, at(k), th, panels_));
        helix_detail::frame_of_psi(h_, th, psi, u, v);
    }

private:
    double at(long k) const { return static_cast<double>(k) / panels_; }
    Helix h_;
    int panels_;
    long k0_ = 0;
    std::vector<double> psi_;
};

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
