// `rmdf spline`, `rmdf helix`, `rmdf helix-study`, `rmdf export`.
#pragma once

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "rmdf/io/export.hpp"
#include "rmdf/numeric/helix.hpp"
#include "rmdf/input/input.hpp"
#include "rmdf/proofs/rational_curve.hpp"

namespace rmdf::api {

using json = nlohmann::json;

inline json vec_json(const Vec3<double>& v) { return json::array({v.x, v.y, v.z}); }

/// `rmdf spline FILE`: every segment, the interpolant chosen and why.
inline json spline_json(const std::vector<Spline_segment<double>>& sp) {
    json segs = json::array();
    for (std::size_t j = 0; j < sp.size(); ++j) {
        const Spline_segment<double>& g = sp[j];
        const Solution<double>& s = g.c.solution[g.chosen];
        json dev = json::array();
        for (int n = 0; n < g.c.count; ++n)
            dev.push_back({{"branch", std::string(1, g.c.solution[n].label)}, {"deviation", g.measured ? json(g.deviation[n]) : json()}});
        segs.push_back({{"segment", j},
                        {"admissible", g.c.count},
                        {"chosen", std::string(1, s.label)},
                        {"why", g.c.count != 2 ? "the only admissible interpolant"
                                : g.measured   ? "least great-circle deviation max |o(t) . n| of the two"
                                               : "the first of the two: its keys' directions lie within 1e-6 rad of the same or the opposite, "
                                                 "where no great circle is fixed and no deviation measured"},
                        {"great_circle_deviation", dev},
                        {"k", integer_json(s.rho.k)},
                        {"parametrization", to_string(s.parametrization)},
                        {"a", s.a},
                        {"mu", s.mu},
                        {"t_i", vec_json(g.t_i)},
                        {"final_tangent", vec_json(g.t_f)}});
    }
    return {{"segments", segs},
            {"shape_measure",
             "each segment's deviation: the largest |o(t) . n| (65 samples t = q/64, then a golden-section search about each local maximum), n the "
             "unit normal of the plane of its keys p_i, p_f (the great circle through o_i and o_f)"}};
}

/// The steepest helix `rmdf helix` samples: |K| / R at most this.
inline constexpr double max_helix_pitch_ratio = 1e6;

/// `rmdf helix`: spline input sampled from the helix, frames from its RMDF (quadrature).
inline json helix_input(const Helix& h, double theta_max, int samples) {
    // (the frames are computed in double from o' = (r' - |r|' o) / |r|, which cancels to a part of relative size
    // R / |K| far along the helix: their error u . o grows as 1e-16 |K| / R -- 1e-4 at R = 1e-6, K = 1e6, the
    // eighth red team, whose nodes the reader refused)
    if (std::abs(h.K) > max_helix_pitch_ratio * h.R) {
        char b[200];
        std::snprintf(b, sizeof b,
                      "|K| / R = %.3g: at most %.0e (a helix so steep is nearly its axis, and its frames in double are not "
                      "orthogonal to o within 1e-10)",
                      std::abs(h.K) / h.R, max_helix_pitch_ratio);
        throw Input_error("--k", b);
    }
    json nodes = json::array();
    const Helix_rmdf_table rmdf(h, 0, theta_max);
    for (int j = 0; j < samples; ++j) {
        const double th = theta_max * j / (samples - 1);
        Vec3<double> u, v;
        rmdf.frame(th, u, v);
        nodes.push_back({{"p", vec_json(h.r(th))}, {"u", vec_json(u)}, {"v", vec_json(v)}});
    }
    const Vec3<double> t = h.dr(0);
    return {{"nodes", nodes}, {"t_i", vec_json(t / norm(t))}};
}

struct Deviation {
    double position = 0, frame = 0;
};

/// Largest distance of the spline's points from the helix and of its frames from the
/// helix's RMDF at the nearest helix point, over 32 samples per segment.
inline Deviation spline_deviation(const Helix& h, const std::vector<Spline_segment<double>>& sp, double theta_max) {
    Deviation d;
    const double dth = theta_max / static_cast<double>(sp.size());
    const Helix_rmdf_table rmdf(h, -0.5 * dth, (static_cast<double>(sp.size()) + 0.5) * dth);
    for (std::size_t j = 0; j < sp.size(); ++j)
        for (int m = 0; m <= 32; ++m) {
            const Frame_jet<double> f = evaluate_spline(sp, static_cast<double>(j) + m / 32.0);
            // nearest helix point: golden-section search on |r(th) - P|^2 around the segment
            double a = (static_cast<double>(j) - 0.5) * dth, b = (static_cast<double>(j) + 1.5) * dth;
            const double g = (std::sqrt(5.0) - 1) / 2;
            auto dist2 = [&](double th) { return norm2(h.r(th) - f.position); };
            double c = b - g * (b - a), e = a + g * (b - a);
            for (int it = 0; it < 200; ++it) {
                if (dist2(c) < dist2(e)) b = e;
                else a = c;
                c = b - g * (b - a);
                e = a + g * (b - a);
            }
            const double th = (a + b) / 2;
            Vec3<double> u, v;
            rmdf.frame(th, u, v);
            d.position = std::max(d.position, std::sqrt(dist2(th)));
            d.frame = std::max({d.frame, norm(f.u - u), norm(f.v - v)});
        }
    return d;
}

/// `rmdf helix-study`: the convergence table on [0, theta_max], at 5 node counts doubling from n0 nodes: 4, or as
/// many as keep the nodes at most 2 rad apart round the axis (sampled more coarsely the helix's keys are no
/// spline: from theta-max 50 the 4 nodes of the first row were 16 rad apart and the study stopped, exit 4, naming
/// nodes the user never gave -- the eleventh run-through's F3).  A row whose spline has no interpolant says so.
inline std::string helix_study(const Helix& h, double theta_max, double tolerance) {
    std::string out;
    char line[320];
    std::snprintf(line, sizeof line, "helix R = %g, K = %g on [0, %.6g]: deviation of the G1 rational RMDF spline\n", h.R, h.K, theta_max);
    out += line;
    std::snprintf(line, sizeof line, "%6s %14s %8s %14s %8s\n", "N", "position", "order", "frame", "order");
    out += line;
    double prev_p = 0, prev_f = 0, prev_h = 0;
    const int n0 = std::max(4, static_cast<int>(std::ceil(theta_max / 2)) + 1);
    int rows = 0;
    std::string first_failure;
    for (int r = 0; r < 5; ++r) {
        const int n = n0 << r;
        const json in = helix_input(h, theta_max, n);
        std::vector<Spline_segment<double>> sp;
        try {
            const Spline_input si = read_spline(parse_json_keeping_numbers(in.dump()));
            sp = construct_spline(evaluate_nodes_double(si), evaluate_vector_double(si.t_i, "t_i"), tolerance);
        } catch (const Input_error& e) {  // (the nodes are the study's own: what the user chose is the helix)
            char b[200];
            std::snprintf(b, sizeof b, "the helix R = %g, K = %g on [0, %g] sampled at %d nodes is no spline input rmdf can use: ", h.R, h.K,
                          theta_max, n);
            throw Input_error("--r, --k, --theta-max", b + std::string(e.what()));
        } catch (const Spline_error& e) {
            std::snprintf(line, sizeof line, "%6d  %s\n", n, e.what());
            out += line;
            if (first_failure.empty()) first_failure = std::to_string(n) + " nodes: " + e.what();
            prev_h = 0;
            continue;
        }
        const Deviation d = spline_deviation(h, sp, theta_max);
        const double step = theta_max / (n - 1);
        char op[16] = "", of[16] = "";
        if (prev_h > 0) {
            std::snprintf(op, sizeof op, "%.2f", std::log(prev_p / d.position) / std::log(prev_h / step));
            std::snprintf(of, sizeof of, "%.2f", std::log(prev_f / d.frame) / std::log(prev_h / step));
        }
        std::snprintf(line, sizeof line, "%6d %14.6e %8s %14.6e %8s\n", n, d.position, op, d.frame, of);
        out += line;
        ++rows;
        prev_p = d.position;
        prev_f = d.frame;
        prev_h = step;
    }
    if (rows == 0)
        throw No_interpolant("the helix R = " + short_decimal(h.R) + ", K = " + short_decimal(h.K) + " on [0, " + short_decimal(theta_max) +
                             "] has no spline at any node count of the study (" + first_failure + ")");
    return out;
}

}  // namespace rmdf::api
