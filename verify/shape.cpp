// The shape measures of a spline's witness (rmdf/verify/shape.hpp).  Part of the checker's trusted
// base: it measures again what the certificate records, on the curves it has verified.
#include "rmdf/verify/shape.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "rmdf/numeric/great_circle.hpp"
#include "rmdf/numeric/quadrature.hpp"
#include "segment.hpp"

namespace rmdf {

using namespace verify_detail;

namespace {

using D3 = std::array<double, 3>;
using DQ = std::array<double, 4>;

DQ dq(const QR& q) { return {q.w.get_d(), q.x.get_d(), q.y.get_d(), q.z.get_d()}; }
DQ mul(const DQ& a, const DQ& b) {
    return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
DQ conj(const DQ& a) { return {a[0], -a[1], -a[2], -a[3]}; }
DQ operator+(const DQ& a, const DQ& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]}; }
double n2(const DQ& a) { return a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]; }
D3 vect(const DQ& a) { return {a[1], a[2], a[3]}; }
using great_circle::cross;
using great_circle::dot;
using great_circle::len;
using great_circle::unit;
/// The angle between a and b as atan2(|a x b|, a . b), of their unit vectors: within an ulp or two of the
/// angle between these doubles at any angle (acos of the cosine lost 1e-16 / angle: keys 1e-8 rad apart
/// read 0, the fourteenth red team's A1).
double angle_between(const D3& a, const D3& b) {
    const D3 ua = unit(a), ub = unit(b);
    return std::atan2(len(cross(ua, ub)), dot(ua, ub));
}

constexpr double least_great_circle = great_circle::least_angle;

/// A witness curve in double: its coefficients, the rotation R(q) as a matrix, rho's compact form.
struct Dcurve {
    DQ A[3], W[3];
    double R[3][3];
    double k, rho0, rho1, rhof;

    explicit Dcurve(const Curve& c) {
        for (int j = 0; j < 3; ++j) A[j] = dq(c.A[j]), W[j] = dq(c.W[j]);
        // R(q) formed exactly, then rounded (a spline's pinned q has components far beyond double range)
        const Rational s = norm2(c.q);
        const VR e[3] = {VR(1, 0, 0), VR(0, 1, 0), VR(0, 0, 1)};
        for (int col = 0; col < 3; ++col) {
            const VR v = sandwich(c.q, e[col]);
            R[0][col] = Rational(v.x / s).get_d(), R[1][col] = Rational(v.y / s).get_d(), R[2][col] = Rational(v.z / s).get_d();
        }
        k = c.k.get_d();
        rho0 = c.rho0.get_d(), rho1 = c.rho1.get_d(), rhof = c.rhof.get_d();
    }
    D3 rot(const D3& x) const {
        D3 y{};
        for (int r = 0; r < 3; ++r) y[static_cast<std::size_t>(r)] = R[r][0] * x[0] + R[r][1] * x[1] + R[r][2] * x[2];
        return y;
    }
    static DQ at(const DQ (&C)[3], double t) {
        const double u = 1 - t;
        DQ x{};
        for (int i = 0; i < 4; ++i) x[static_cast<std::size_t>(i)] = u * u * C[0][i] + 2 * u * t * C[1][i] + t * t * C[2][i];
        return x;
    }
    static DQ d_at(const DQ (&C)[3], double t) {
        DQ x{};
        for (int i = 0; i < 4; ++i) x[static_cast<std::size_t>(i)] = 2 * (1 - t) * (C[1][i] - C[0][i]) + 2 * t * (C[2][i] - C[1][i]);
        return x;
    }
    /// rho (44)-(47) and rho' at t: rho_f + (rho_0 - rho_f)(1-t)^k + k (rho_1 - rho_f) t (1-t)^(k-1)
    void rho(double t, double& r, double& dr) const {
        const double u = 1 - t, pk1 = std::pow(u, k - 1), pk2 = std::pow(u, k - 2);
        r = rhof + (rho0 - rhof) * pk1 * u + k * (rho1 - rhof) * t * pk1;
        dr = -k * (rho0 - rhof) * pk1 + k * (rho1 - rhof) * (pk1 - (k - 1) * t * pk2);
    }
    /// position, velocity, o', u at t (user coordinates; o' in the curve's own frame: its norm is all
    /// that is measured)
    void eval(double t, D3& pos, D3& vel, D3& d_o, D3& u) const {
        const DQ a = at(A, t), da = d_at(A, t), i{0, 1, 0, 0};
        const D3 r = vect(mul(mul(a, i), conj(a))), dr = vect(mul(mul(da, i), conj(a)) + mul(mul(a, i), conj(da)));
        const double n = n2(a), dn = 2 * (a[0] * da[0] + a[1] * da[1] + a[2] * da[2] + a[3] * da[3]);
        D3 o{}, od{};
        for (int c = 0; c < 3; ++c) {
            o[static_cast<std::size_t>(c)] = r[static_cast<std::size_t>(c)] / n;
            od[static_cast<std::size_t>(c)] = dr[static_cast<std::size_t>(c)] / n - r[static_cast<std::size_t>(c)] * dn / (n * n);
        }
        double p = 0, dp = 0;
        rho(t, p, dp);
        D3 ps{}, vs{};
        for (int c = 0; c < 3; ++c) {
            ps[static_cast<std::size_t>(c)] = p * o[static_cast<std::size_t>(c)];
            vs[static_cast<std::size_t>(c)] = dp * o[static_cast<std::size_t>(c)] + p * od[static_cast<std::size_t>(c)];
        }
        pos = rot(ps), vel = rot(vs), d_o = od;
        const DQ b = mul(a, conj(at(W, t)));
        u = rot(vect(mul(mul(b, DQ{0, 0, 1, 0}), conj(b))));
    }
    D3 o_at(double t) const {
        const DQ a = at(A, t);
        const D3 r = vect(mul(mul(a, DQ{0, 1, 0, 0}), conj(a)));
        const double n = n2(a);
        return rot({r[0] / n, r[1] / n, r[2] / n});
    }
};

Curve curve_at(const Jv& v, const std::string& p) {
    std::vector<std::string> failures;
    Reader rd(failures);
    try {
        return read_curve(rd, v, p);
    } catch (const Rejected&) {
        throw std::invalid_argument(failures.empty() ? p : failures.front());
    }
}

}  // namespace

Jv measure_number(double x) { return Jv::number(nlohmann::json(x).dump()); }

Jv shape_measures(const Jv& wsegs, const std::vector<D3>& keys) {
    double length = 0, chord = 0, sweep = 0, great = 0, tilt = 0, mean = 0, lowest_key = keys.empty() ? 0 : keys[0][2];
    // (a key whose distance is not a normal double -- 2e-400 rounds to 0 -- has no direction in double: its
    // great-circle angle would read 0 for keys 90 degrees apart; no measures then, the thirteenth red team's L2)
    for (const D3& key : keys)
        if (!(len(key) >= std::numeric_limits<double>::min())) return Jv();
    for (std::size_t k = 0; k < keys.size(); ++k) {
        mean += len(keys[k]) / static_cast<double>(keys.size());
        lowest_key = std::min(lowest_key, keys[k][2]);
        if (k + 1 < keys.size()) {
            const D3 d{keys[k + 1][0] - keys[k][0], keys[k + 1][1] - keys[k][1], keys[k + 1][2] - keys[k][2]};
            chord += len(d);
            great += angle_between(keys[k], keys[k + 1]);
        }
    }
    double lowest = lowest_key;
    for (std::size_t j = 0; j < wsegs.items.size(); ++j) {
        const Jv& w = wsegs.items[j];
        const Jv* chosen = w.find("chosen");
        const Jv* curves = w.find("curves");
        if (!chosen || !curves || !curves->is(Jv::Kind::array)) throw std::invalid_argument("witness.segments[" + std::to_string(j) + "]");
        const std::size_t n = static_cast<std::size_t>(std::strtoul(chosen->text.c_str(), nullptr, 10));
        // (a segment without interpolant: there is no motion to measure, the fifteenth red team's S5 -- a refuted
        // spline's checked shape said length 0, "never below the lowest key")
        if (n >= curves->items.size()) return Jv();
        const Curve c = curve_at(curves->items[n], "witness.segments[" + std::to_string(j) + "].curves[" + std::to_string(n) + "]");
        if (c.k > (mpz_class(1) << 40)) return Jv();
        const Dcurve d(c);
        D3 pos, vel, d_o, u;
        const quadrature::Values<2> m = quadrature::integrate<2>(
            [&](double t) {
                d.eval(t, pos, vel, d_o, u);
                return quadrature::Values<2>{len(vel), len(d_o)};
            },
            d.k);
        length += m[0];
        sweep += m[1];
        const std::vector<double> ts = quadrature::samples(d.k);
        lowest = std::min(lowest, -quadrature::refined_max([&](double t) { return d.eval(t, pos, vel, d_o, u), -pos[2]; }, ts));
        tilt = std::max(tilt, quadrature::refined_max(
                                  [&](double t) {
                                      d.eval(t, pos, vel, d_o, u);
                                      return std::asin(std::min(1.0, std::abs(u[2]) / len(u)));
                                  },
                                  ts));
    }
    // (a key's own height, evaluated again, may come out an ulp below it, and the double motion and the certified
    // curves differ by rounding: no dip within the shape tolerance of the keys' size -- the eleventh run-through's
    // certify said 1.63e-12 below and warned, rmdf spline 0)
    const double below = great_circle::dip_below(lowest_key, lowest, mean);
    // (the ratio to a great circle of less than 1e-6 rad, which the keys' rounding decides, is none: null)
    const double values[11] = {
        length, chord, chord > 0 ? length / chord : 0, sweep, great, great >= least_great_circle ? sweep / great : 0, tilt, lowest_key,
        lowest, below, mean > 0 ? below / mean : 0};
    static const char* const names[11] = {
        "length",       "chord",    "length_over_chord", "sweep",         "great_circle", "sweep_over_great_circle", "horizon_tilt",
        "lowest_key_z", "lowest_z", "below_lowest_key",  "below_relative"};
    Jv out = Jv::object();
    for (int k = 0; k < 11; ++k) {
        if (!std::isfinite(values[k])) return Jv();
        out.set(names[k], k == 5 && !(great >= least_great_circle) ? Jv() : measure_number(values[k]));
    }
    return out;
}

Jv deviations(const Jv& w, const D3& pi, const D3& pf) {
    Jv out = Jv::array();
    // (keys whose directions are within 1e-6 rad of the same or the opposite fix no plane: none, as for
    // parallel keys)
    if (!great_circle::fixed_by(pi, pf)) return out;
    D3 n = cross(pi, pf);
    double nn = len(n);
    if (!(nn > 0x1p-900) && len(pi) > 0 && len(pf) > 0) {  // (tiny or huge keys: the normal of their unit vectors)
        n = cross(unit(pi), unit(pf));
        nn = len(n);
    }
    const Jv* curves = w.find("curves");
    if (!(nn > 0) || !curves) return out;
    for (double& x : n) x /= nn;
    for (std::size_t m = 0; m < curves->items.size(); ++m) {
        const Dcurve d(curve_at(curves->items[m], "curves[" + std::to_string(m) + "]"));
        const std::vector<double> ts = quadrature::samples(0);
        out.push(measure_number(quadrature::refined_max([&](double t) { return std::abs(dot(d.o_at(t), n)); }, ts)));
    }
    return out;
}

namespace {
/// The measures of annotations.shape that are lengths (compared relative to the scene, the keys' chord).
bool is_length(const std::string& name) {
    return name == "length" || name == "chord" || name == "lowest_key_z" || name == "lowest_z" || name == "below_lowest_key";
}
}  // namespace

bool same_measures(const Jv& rec, const Jv& der, std::string& why, double scale) {
    if (rec.kind != der.kind) {
        why = "is " + brief(rec) + ", the checker measures " + brief(der);
        return false;
    }
    if (der.is(Jv::Kind::number)) {
        const double a = std::strtod(rec.text.c_str(), nullptr), b = std::strtod(der.text.c_str(), nullptr);
        if (std::abs(a - b) <= shape_tolerance * std::max(scale, std::abs(b))) return true;
        why = "is " + rec.text + ", the checker measures " + der.text + " on the witness";
        return false;
    }
    if (der.is(Jv::Kind::object)) {
        if (rec.members.size() != der.members.size()) {
            why = "holds other measures than " + brief(der, 120);
            return false;
        }
        // a length relative to the scene (the chord of the keys, as measured here), whatever its units
        const Jv* chord = der.find("chord");
        const double scene = chord && chord->is(Jv::Kind::number) ? std::strtod(chord->text.c_str(), nullptr) : 0;
        for (const auto& m : der.members) {
            const Jv* r = rec.find(m.first);
            if (!r || !same_measures(*r, m.second, why, is_length(m.first) && scene > 0 ? scene : scale)) {
                why = m.first + ": " + (r ? why : "missing");
                return false;
            }
        }
        return true;
    }
    if (der.is(Jv::Kind::array)) {
        if (rec.items.size() != der.items.size()) {
            why = "holds " + std::to_string(rec.items.size()) + " measures, the checker measures " + std::to_string(der.items.size());
            return false;
        }
        for (std::size_t k = 0; k < der.items.size(); ++k)
            if (!same_measures(rec.items[k], der.items[k], why, scale)) {
                why = "[" + std::to_string(k) + "] " + why;
                return false;
            }
        return true;
    }
    return rec == der;
}

}  // namespace rmdf
