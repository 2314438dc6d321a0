// JSON output of `rmdf construct` and `rmdf sample`, over any scalar.
#pragma once

#include <nlohmann/json.hpp>

#include "rmdf/segment.hpp"

namespace rmdf::cli {

using json = nlohmann::json;

/// How a scalar is written: doubles as JSON numbers (shortest text that reads
/// back exactly), MPFR values as decimal strings with `digits` significant digits.
template <class T>
struct Writer;

template <>
struct Writer<double> {
    int digits = 17;
    json operator()(double x) const { return x; }
};

template <>
struct Writer<Mpfr> {
    int digits = 50;
    json operator()(const Mpfr& x) const { return x.str(digits - 1, std::ios_base::scientific); }  // d.ddd: digits significant
};

template <class T, class W>
json vec(const Vec3<T>& v, const W& w) { return json::array({w(v.x), w(v.y), w(v.z)}); }
template <class T, class W>
json quat(const Quat<T>& q, const W& w) { return json::array({w(q.w), w(q.x), w(q.y), w(q.z)}); }

/// The angle of (c, s) in [0, 2 pi).
template <class T>
T angle(const T& c, const T& s) {
    using Tr = Scalar_traits<T>;
    T a = Tr::atan2(s, c);
    if (Tr::sign(a).certainly_negative()) a += T(2) * Tr::pi();
    return a;
}

template <class T, class W>
json frame_defect_json(const Frame_defect<T>& d, const W& w) {
    return {{"unit_u", w(d.unit_u)},         {"unit_v", w(d.unit_v)},           {"u_dot_v", w(d.u_dot_v)},
            {"u_dot_o", w(d.u_dot_o)},       {"v_dot_o", w(d.v_dot_o)},         {"handedness", w(d.handedness)},
            {"completion_u", w(d.completion_u)}, {"completion_v", w(d.completion_v)}};
}

template <class T, class W>
json construct_json(const Prepared<T>& p, const Construction<T>& c, const W& w) {
    json sols = json::array();
    for (int n = 0; n < c.count; ++n) {
        const Solution<T>& s = c.solution[n];
        json rho = json::array();
        for (int j = 0; j <= s.rho.k; ++j) rho.push_back(w(s.rho.coefficient(j)));
        const T beta = angle(s.cos_beta, s.sin_beta);
        json A = json::array(), Wq = json::array(), P = json::array();
        for (int j = 0; j < 3; ++j) A.push_back(quat(s.A[j], w));
        for (int j = 0; j < 3; ++j) Wq.push_back(quat(s.W[j], w));
        for (int j = 0; j < 5; ++j) P.push_back(vec(s.P[j], w));
        json R = json::array();
        for (int r = 0; r < 3; ++r) R.push_back(vec(p.R.row[r], w));
        const Frame_jet<T> end = evaluate(s, T(1));
        const Vec3<T> tf = p.R * end.velocity;
        sols.push_back({{"branch", std::string(1, s.label)},
                        {"beta", w(beta)},
                        {"phi", json::array({w(T(0)), w(angle(s.cos_phi1, s.sin_phi1)), w(beta)})},
                        {"lambda", w(s.lambda)},
                        {"mu", w(s.mu)},
                        {"k", s.rho.k},
                        {"rho", rho},
                        {"A", A},
                        {"W", Wq},
                        {"control_points", P},
                        {"rotation", R},
                        {"final_tangent", vec(Vec3<T>(tf / norm(tf)), w)}});
    }
    json branches = json::array();
    for (const Beta_branch<T>& b : c.branch)
        branches.push_back({{"branch", std::string(1, b.label)},
                            {"eta", w(angle(b.cos_eta, b.sin_eta))},
                            {"beta", w(angle(b.cos_beta, b.sin_beta))},
                            {"w_dot_f", w(b.w_dot_f)},
                            {"admissible", b.admissible}});
    return {{"arith", Scalar_traits<T>::name()},
            {"solutions", sols},
            {"branches", branches},
            {"standard_frame",
             {{"o_f", vec(p.data.o_f, w)}, {"u_f", vec(p.data.u_f, w)}, {"v_f", vec(p.data.v_f, w)},
              {"f_i", vec(c.f_i, w)}, {"g_i", vec(c.g_i, w)}, {"s_i", w(c.s_i)}, {"c_i", w(c.c_i)},
              {"n2", vec(c.n2, w)}, {"delta", w(c.delta)}, {"j2_dot_v_f", w(T(-c.S))}, {"k2_dot_v_f", w(c.C)},
              {"o_f_dot_f_i", w(dot(p.data.o_f, c.f_i))}, {"o_f_dot_g_i", w(dot(p.data.o_f, c.g_i))}}},
            {"frame_defect", {{"initial", frame_defect_json(p.initial.defect, w)}, {"final", frame_defect_json(p.final_.defect, w)}}}};
}

template <class T, class W>
json sample_json(const Prepared<T>& p, const Construction<T>& c, int n, const W& w) {
    json sols = json::array();
    for (int s = 0; s < c.count; ++s) {
        json samples = json::array();
        for (int j = 0; j < n; ++j) {
            const T t = n == 1 ? T(0) : T(j) / T(n - 1);
            const Frame_jet<T> f = evaluate(c.solution[s], t);
            samples.push_back({{"t", w(t)},
                               {"position", vec(p.R * f.position, w)},
                               {"o", vec(p.R * f.o, w)},
                               {"u", vec(p.R * f.u, w)},
                               {"v", vec(p.R * f.v, w)}});
        }
        sols.push_back({{"branch", std::string(1, c.solution[s].label)}, {"samples", samples}});
    }
    return {{"arith", Scalar_traits<T>::name()}, {"solutions", sols}};
}

}  // namespace rmdf::cli
