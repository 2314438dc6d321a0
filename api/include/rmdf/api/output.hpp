// JSON output of `rmdf construct` and `rmdf sample`, over any scalar.
#pragma once

#include <nlohmann/json.hpp>

#include "rmdf/input/exact_input.hpp"
#include "rmdf/numeric/frames.hpp"
#include "rmdf/numeric/interval.hpp"
#include "rmdf/proofs/rational_curve.hpp"
#include "rmdf/numeric/segment.hpp"

namespace rmdf::api {

using json = nlohmann::json;

/// How a scalar is written: doubles as JSON numbers (shortest text that reads
/// back exactly), MPFR values as decimal strings with `digits` significant digits.
template <class T> struct Writer;

template <> struct Writer<double> {
    int digits = 17;
    json operator()(double x) const { return x; }
};

template <> struct Writer<Mpfr> {
    int digits = 50;
    json operator()(const Mpfr& x) const { return x.str(digits - 1, std::ios_base::scientific); }  // d.ddd: digits significant
};

template <> struct Writer<Interval> {
    int digits = 17;
    json operator()(const Interval& x) const { return enclosure_text(x, digits); }
};

template <class T, class W> json vec(const Vec3<T>& v, const W& w) { return json::array({w(v.x), w(v.y), w(v.z)}); }
template <class T, class W> json quat(const Quat<T>& q, const W& w) { return json::array({w(q.w), w(q.x), w(q.y), w(q.z)}); }

/// The angle of (c, s) in [0, 2 pi).
template <class T> T angle(const T& c, const T& s) {
    using Tr = Scalar_traits<T>;
    T a = Tr::atan2(s, c);
    if (Tr::sign(a).certainly_negative()) a += T(2) * Tr::pi();
    return a;
}

template <class T, class W> json frame_defect_json(const Frame_defect<T>& d, const W& w) {
    return {{"unit_u", w(d.unit_u)},   {"unit_v", w(d.unit_v)},         {"u_dot_v", w(d.u_dot_v)},           {"u_dot_o", w(d.u_dot_o)},
            {"v_dot_o", w(d.v_dot_o)}, {"handedness", w(d.handedness)}, {"completion_u", w(d.completion_u)}, {"completion_v", w(d.completion_v)}};
}

/// The degree k of rho as JSON: a number below 2^53, else its decimal text.
template <class T> json degree_json(const typename Scalar_traits<T>::Integer& k) {
    return integer_json(mpz_class(Scalar_traits<T>::integer_text(k)));
}

/// The admissible branches left out because their rho needs a degree above --max-degree.
template <class T> json refused_json(const Construction<T>& c) {
    json r = json::array();
    for (const Beta_branch<T>& b : c.branch)
        if (b.refused) r.push_back({{"branch", std::string(1, b.label)}, {"k", integer_json(mpz_class(b.refused_k))}});
    return r;
}

template <class T, class W> json construct_json(const Prepared<T>& p, const Construction<T>& c, const W& w) {
    json sols = json::array();
    for (int n = 0; n < c.count; ++n) {
        const Solution<T>& s = c.solution[n];
        const json rho = {{"k", degree_json<T>(s.rho.k)}, {"rho0", w(s.rho.rho0)}, {"rho1", w(s.rho.rho1)}, {"rhof", w(s.rho.rhof)}};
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
                        {"parametrization", to_string(s.parametrization)},
                        {"a", w(s.a)},
                        {"k", degree_json<T>(s.rho.k)},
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
            {"refused", refused_json(c)},
            {"branches", branches},
            {"standard_frame",
             {{"o_f", vec(p.data.o_f, w)},
              {"u_f", vec(p.data.u_f, w)},
              {"v_f", vec(p.data.v_f, w)},
              {"f_i", vec(c.f_i, w)},
              {"g_i", vec(c.g_i, w)},
              {"s_i", w(c.s_i)},
              {"c_i", w(c.c_i)},
              {"n2", vec(c.n2, w)},
              {"delta", w(c.delta)},
              {"j2_dot_v_f", w(T(-c.S))},
              {"k2_dot_v_f", w(c.C)},
              {"o_f_dot_f_i", w(dot(p.data.o_f, c.f_i))},
              {"o_f_dot_g_i", w(dot(p.data.o_f, c.g_i))}}},
            {"frame_defect", {{"initial", frame_defect_json(p.initial.defect, w)}, {"final", frame_defect_json(p.final_.defect, w)}}}};
}

template <class T, class W> json sample_json(const Prepared<T>& p, const Construction<T>& c, int n, const W& w) {
    json sols = json::array();
    for (int s = 0; s < c.count; ++s) {
        json samples = json::array();
        for (int j = 0; j < n; ++j) {
            const T t = n == 1 ? T(0) : T(j) / T(n - 1);
            const Frame_jet<T> f = evaluate(c.solution[s], t);
            samples.push_back(
                {{"t", w(t)}, {"position", vec(p.R * f.position, w)}, {"o", vec(p.R * f.o, w)}, {"u", vec(p.R * f.u, w)}, {"v", vec(p.R * f.v, w)}});
        }
        sols.push_back({{"branch", std::string(1, c.solution[s].label)}, {"samples", samples}});
    }
    return {{"arith", Scalar_traits<T>::name()}, {"solutions", sols}};
}

/// The same in double, through the batched frames (frames.hpp) that sample_arrays and the
/// Python module use, so that all of them print the same doubles.
inline json sample_json(const Prepared<double>& p, const Construction<double>& c, int n, const Writer<double>& w) {
    const auto m = static_cast<std::size_t>(n);
    std::vector<double> t(m), pos(3 * m), o(3 * m), u(3 * m), v(3 * m);
    for (std::size_t j = 0; j < m; ++j) t[j] = m == 1 ? 0.0 : static_cast<double>(j) / static_cast<double>(m - 1);
    json sols = json::array();
    for (int s = 0; s < c.count; ++s) {
        evaluate_frames(frame_kernel(c.solution[s], p.R), t.data(), m, pos.data(), o.data(), u.data(), v.data());
        json samples = json::array();
        auto row = [&](const std::vector<double>& a, std::size_t j) { return json::array({w(a[3 * j]), w(a[3 * j + 1]), w(a[3 * j + 2])}); };
        for (std::size_t j = 0; j < m; ++j)
            samples.push_back({{"t", w(t[j])}, {"position", row(pos, j)}, {"o", row(o, j)}, {"u", row(u, j)}, {"v", row(v, j)}});
        sols.push_back({{"branch", std::string(1, c.solution[s].label)}, {"samples", samples}});
    }
    return {{"arith", Scalar_traits<double>::name()}, {"solutions", sols}};
}

/// `construct --arith exact`: the emitted rational curves, every number a "p/q" string.
inline json exact_construct_json(const std::vector<Rational_curve>& curves) {
    auto q = [](const QR& x) { return json::array({to_string(x.w), to_string(x.x), to_string(x.y), to_string(x.z)}); };
    auto v = [](const VR& x) { return json::array({to_string(x.x), to_string(x.y), to_string(x.z)}); };
    json sols = json::array();
    for (const Rational_curve& c : curves) {
        const json rho =
            c.rho.compact()
                ? json{{"k", c.rho.k.get_str()}, {"rho0", to_string(c.rho.rho0)}, {"rho1", to_string(c.rho.rho1)}, {"rhof", to_string(c.rho.rhof)}}
                : json{{"bernstein", json::array()}};
        const VR i(1, 0, 0);
        const VR P[5] = {sandwich(c.A[0], i), sandwich2(c.A[0], i, c.A[1]) / Rational(2),
                         (sandwich2(c.A[0], i, c.A[2]) + Rational(4) * sandwich(c.A[1], i)) / Rational(6), sandwich2(c.A[1], i, c.A[2]) / Rational(2),
                         sandwich(c.A[2], i)};
        json cp = json::array();
        for (const VR& p : P) cp.push_back(v(p));
        json R = json::array();
        const VR e[3] = {VR(1, 0, 0), VR(0, 1, 0), VR(0, 0, 1)};
        const VR col[3] = {rotate(c.q, e[0]), rotate(c.q, e[1]), rotate(c.q, e[2])};
        for (int r = 0; r < 3; ++r) R.push_back(json::array({to_string(col[0][r]), to_string(col[1][r]), to_string(col[2][r])}));
        const Rational_jet end = evaluate(c, Rational(1));
        const double tx = end.velocity.x.get_d(), ty = end.velocity.y.get_d(), tz = end.velocity.z.get_d();
        const double tn = std::sqrt(tx * tx + ty * ty + tz * tz);
        sols.push_back({{"branch", std::string(1, c.label)},
                        {"parametrization", to_string(c.parametrization)},
                        {"a", to_string(c.a)},
                        {"k", integer_json(c.k())},
                        {"rho", rho},
                        {"A", {q(c.A[0]), q(c.A[1]), q(c.A[2])}},
                        {"W", {q(c.W[0]), q(c.W[1]), q(c.W[2])}},
                        {"control_points", cp},
                        {"rotation_quaternion", q(c.q)},
                        {"rotation", R},
                        {"final_tangent", json::array({tx / tn, ty / tn, tz / tn})}});
    }
    return {{"arith", "exact"},
            {"note",
             "the emitted rational curves: (12) and U'.V == 0 hold exactly; A, W, control points in the standard "
             "frame, rotation = R(q) x = q x q*/|q|^2 to the user's; final_tangent is the double nearest the exact direction"},
            {"solutions", sols}};
}

/// `sample --arith exact`: exact values at rational t, printed as the nearest doubles.
inline json exact_sample_json(const std::vector<Rational_curve>& curves, int n) {
    auto v = [](const VR& x) { return json::array({x.x.get_d(), x.y.get_d(), x.z.get_d()}); };
    json sols = json::array();
    for (const Rational_curve& c : curves) {
        json samples = json::array();
        for (int j = 0; j < n; ++j) {
            const Rational t = n == 1 ? Rational(0) : Rational(j, n - 1);
            const Rational_jet f = evaluate(c, t);
            json pos = v(f.position);
            if (!f.has_position) {  // rho of a degree too high for its exact value: the nearest doubles of an enclosure
                const Interval_precision prec(40);
                Vec3<Interval> pe, ve;
                enclose_position(c, t, pe, ve);
                const auto mid = [](const Interval& x) { return Scalar_traits<Interval>::to_double(x); };
                pos = json::array({mid(pe.x), mid(pe.y), mid(pe.z)});
            }
            samples.push_back({{"t", t.get_d()}, {"position", pos}, {"o", v(f.o)}, {"u", v(f.u)}, {"v", v(f.v)}});
        }
        sols.push_back({{"branch", std::string(1, c.label)}, {"samples", samples}});
    }
    return {{"arith", "exact"}, {"solutions", sols}};
}

}  // namespace rmdf::api
