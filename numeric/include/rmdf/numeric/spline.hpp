// G1 spline motions (section 7 and Example 4): segments chained so that each
// starts with the final unit tangent of the one before.
#pragma once

#include <string>
#include <vector>

#include "rmdf/numeric/great_circle.hpp"
#include "rmdf/numeric/segment.hpp"

namespace rmdf {

/// The shape measure that chooses between two admissible interpolants (the paper's
/// suggestion, section 5): the largest distance of o(t) from the plane of the great
/// circle through o_i and o_f, |o(t) . n| with n = o_i x o_f / |o_i x o_f|, over 64
/// samples.  When o_f = -o_i no great circle is singled out and the measure is 0 (construct_spline measures
/// it only where the keys fix a great circle, great_circle.hpp).
template <class T> T great_circle_deviation(const Solution<T>& s, const Vec3<T>& o_f_std) {
    using Tr = Scalar_traits<T>;
    const Vec3<T> n = cross(Vec3<T>::i(), o_f_std);
    const T nn = norm2(n);
    if (!Tr::sign(nn).certainly_positive()) return T(0);
    const Vec3<T> nu = n / Tr::sqrt(nn);
    T worst(0);
    for (int j = 0; j <= 64; ++j) {
        const Frame_jet<T> f = evaluate(s, T(j) / T(64));
        const T d = Tr::abs(dot(f.o, nu));
        if (Tr::to_double(d) > Tr::to_double(worst)) worst = d;
    }
    return worst;
}

template <class T> struct Spline_segment {
    Prepared<T> p;
    Construction<T> c;
    int chosen = 0;         ///< index into c.solution of the interpolant used
    T deviation[2];         ///< the shape measure of each admissible interpolant (0 where not measured)
    bool measured = false;  ///< whether the keys fix a great circle, so that deviation[] is measured (great_circle.hpp)
    Vec3<T> t_i;            ///< the initial tangent used (user's coordinates)
    Vec3<T> t_f;            ///< its final unit tangent (user's coordinates)
    Decision_log log;       ///< the construction's decisions (which of them were within rounding of zero)
};

/// Thrown when a segment of a spline admits no interpolant; names the segment.
struct Spline_error : No_interpolant {
    Spline_error(int seg, const std::string& why)
        : No_interpolant("segment " + std::to_string(seg) + " (nodes " + std::to_string(seg) + " -> " + std::to_string(seg + 1) + "): " + why),
          segment(seg) {}
    int segment;
};

/// The construction options of a camera that is flown: the balanced parametrization
/// (construction.hpp, balance()), whose end speeds agree, and no limit on the degree of rho.
inline Construct_options flying_options() {
    Construct_options o;
    o.parametrization = Parametrization::balanced;
    return o;
}

/// Constructs the G1 spline through the nodes; t_i is the first initial tangent.  Where two
/// interpolants are admissible, segment j takes the one labelled labels[j] when given (the
/// motion's choice, motion_choice.hpp), else the one of least great-circle deviation.
/// \throws Spline_error, Input_error (field "nodes[j].u" ...).
template <class T>
std::vector<Spline_segment<T>> construct_spline(const std::vector<Node<T>>& nodes, const Vec3<T>& t_i, double tolerance,
                                                const Construct_options& opt = flying_options(), const std::vector<char>& labels = {}) {
    if (nodes.size() < 2) throw Input_error("nodes", "a spline needs at least 2 nodes");
    std::vector<Spline_segment<T>> out;
    Vec3<T> t = t_i;
    for (std::size_t j = 0; j + 1 < nodes.size(); ++j) {
        Segment<T> s{nodes[j].p, nodes[j].u, nodes[j].v, nodes[j + 1].p, nodes[j + 1].u, nodes[j + 1].v, t};
        Spline_segment<T> seg;
        try {
            seg.p = prepare(s, tolerance);
        } catch (const Input_error& e) {
            // rename p_i/p_f ... to the nodes they come from
            std::string f = e.field;
            const std::string node = "nodes[" + std::to_string(f.find("_f") != std::string::npos ? j + 1 : j) + "]";
            if (f == "t_i")
                f = j == 0 ? "t_i" : "t_i of segment " + std::to_string(j) + " (the final tangent of segment " + std::to_string(j - 1) + ")";
            else f = node + "." + f.substr(0, 1);
            throw Input_error(f, std::string(e.what()).substr(e.field.size() + 2));
        }
        Context<T> ctx;
        construct(seg.p.data, ctx, seg.c, opt);
        seg.log = ctx.log;
        if (seg.c.count == 0)
            throw Spline_error(static_cast<int>(j), seg.c.branch[0].refused || seg.c.branch[1].refused
                                                        ? "every admissible interpolant needs a degree k of rho above --max-degree"
                                                    : seg.c.branch[0].overflow || seg.c.branch[1].overflow
                                                        ? "the double run overflowed (o_f too close to o_i for double arithmetic)"
                                                        : "condition (35) fails for both beta_A and beta_B");
        // (keys within 1e-6 rad of the same or the opposite direction fix no plane: no measure, the first interpolant
        // is taken -- as the checker decides it, from the keys' doubles: the fifteenth red team's P1 flew the other)
        const auto d3 = [](const Vec3<T>& v) {
            using Tr = Scalar_traits<T>;
            return great_circle::D3{Tr::to_double(v.x), Tr::to_double(v.y), Tr::to_double(v.z)};
        };
        seg.measured = great_circle::fixed_by(d3(nodes[j].p), d3(nodes[j + 1].p));
        for (int n = 0; n < seg.c.count; ++n) seg.deviation[n] = seg.measured ? great_circle_deviation(seg.c.solution[n], seg.p.data.o_f) : T(0);
        seg.chosen = 0;
        if (j < labels.size()) {
            if (seg.c.count == 2 && seg.c.solution[1].label == labels[j]) seg.chosen = 1;
        } else if (seg.c.count == 2 && Scalar_traits<T>::to_double(seg.deviation[1]) < Scalar_traits<T>::to_double(seg.deviation[0])) {
            seg.chosen = 1;
        }
        seg.t_i = t;
        const Frame_jet<T> end = evaluate(seg.c.solution[seg.chosen], T(1));
        const Vec3<T> tf = seg.p.R * end.velocity;
        seg.t_f = tf / norm(tf);
        t = seg.t_f;
        out.push_back(seg);
    }
    return out;
}

/// Position and frame of one segment's chosen interpolant at its own t in [0, 1], in the user's
/// coordinates (t = 1 is this segment's end, not the next one's start).
template <class T> Frame_jet<T> evaluate_segment(const Spline_segment<T>& g, const T& t) {
    Frame_jet<T> f = evaluate(g.c.solution[g.chosen], t);
    const Mat3<T>& R = g.p.R;
    f.position = R * f.position;
    f.velocity = R * f.velocity;
    f.o = R * f.o;
    f.u = R * f.u;
    f.v = R * f.v;
    f.do_ = R * f.do_;
    f.du = R * f.du;
    f.dv = R * f.dv;
    return f;
}

/// Position and frame of a spline at global parameter s in [0, segments]: segment
/// floor(s), local t = s - floor(s); in the user's coordinates.
template <class T> Frame_jet<T> evaluate_spline(const std::vector<Spline_segment<T>>& sp, double s) {
    int j = static_cast<int>(s);
    if (j >= static_cast<int>(sp.size())) j = static_cast<int>(sp.size()) - 1;
    if (j < 0) j = 0;
    return evaluate_segment(sp[static_cast<std::size_t>(j)], T(s - j));
}

}  // namespace rmdf
