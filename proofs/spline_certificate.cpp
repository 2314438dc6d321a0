// Certification of G1 splines: segments chained exactly, joints certified.
#include <cmath>

#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/certify.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

/// The shape measure on an exact curve, evaluated in double: max |o(t) . n| over 65 samples.
double deviation(const Rational_curve& c, const Vec3<double>& n) {
    double worst = 0;
    for (int j = 0; j <= 64; ++j) {
        const Rational_jet f = evaluate(c, Rational(j, 64));
        worst = std::max(worst, std::abs(f.o.x.get_d() * n.x + f.o.y.get_d() * n.y + f.o.z.get_d() * n.z));
    }
    return worst;
}

json texts(const Expr3& v) { return json::array({v[0].text(), v[1].text(), v[2].text()}); }

}  // namespace

json certify_spline(const Spline_input& in, const Certify_options& opt0) {
    json segments = json::array(), chosen = json::array(), joints = json::array();
    Rational_curve prev;
    bool have_prev = false, refuted = false, undecided = false;
    json t_i = texts(in.t_i);
    for (std::size_t j = 0; j + 1 < in.nodes.size(); ++j) {
        const json seg = {{"p_i", texts(in.nodes[j][0])},     {"u_i", texts(in.nodes[j][1])},     {"v_i", texts(in.nodes[j][2])},
                          {"p_f", texts(in.nodes[j + 1][0])}, {"u_f", texts(in.nodes[j + 1][1])}, {"v_f", texts(in.nodes[j + 1][2])},
                          {"t_i", t_i}};
        const std::string text = seg.dump() + "\n";
        const Segment_input si = read_segment(parse_json_keeping_numbers(text));
        Certify_options opt = opt0;
        opt.pin_start = have_prev ? &prev : nullptr;
        const Certificate c = certify(si, opt);
        const json cj = certificate_file(c, text, si, opt);
        segments.push_back(cj);
        refuted = refuted || cj["verdict"] == "refuted";
        undecided = undecided || cj["verdict"] == "undecided";
        if (c.curves.empty()) {
            joints.push_back({{"id", "segment-" + std::to_string(j)}, {"statement", "segment " + std::to_string(j) + " has an interpolant"},
                              {"verdict", "refuted"}, {"method", "interval"}, {"evidence", {{"reason", "no admissible interpolant"}}}});
            refuted = true;
            break;
        }
        // choose by the least great-circle deviation (section 5)
        const Vec3<double> pi = evaluate_vector_double(in.nodes[j][0], "p"), pf = evaluate_vector_double(in.nodes[j + 1][0], "p");
        Vec3<double> n = cross(pi, pf);
        const double nn = norm(n);
        int pick = 0;
        if (c.curves.size() == 2 && nn > 0) {
            n = n / nn;
            pick = deviation(c.curves[1], n) < deviation(c.curves[0], n) ? 1 : 0;
        }
        chosen.push_back(pick);
        const Rational_curve& cur = c.curves[static_cast<std::size_t>(pick)];
        if (have_prev) {
            const Rational_jet e = evaluate(prev, Rational(1)), s = evaluate(cur, Rational(0));
            auto eq = [](const VR& a, const VR& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
            const bool cont = eq(e.position, s.position) && eq(e.o, s.o) && eq(e.u, s.u) && eq(e.v, s.v);
            const Interval_precision prec(40);
            const Vec3<Interval> a(enclose(e.velocity.x), enclose(e.velocity.y), enclose(e.velocity.z));
            const Vec3<Interval> b(enclose(s.velocity.x), enclose(s.velocity.y), enclose(s.velocity.z));
            const Interval gap = Scalar_traits<Interval>::sqrt_nonneg(norm2(a / norm(a) - b / norm(b)));
            const std::string bound = upper_decimal(gap);
            const double hi = upper(gap).convert_to<double>();
            const bool g1 = hi <= opt0.interpolation_threshold;
            joints.push_back({{"id", "joint-" + std::to_string(j)},
                              {"statement", "segments " + std::to_string(j - 1) + " and " + std::to_string(j) +
                                                " meet with equal position and frame (exactly, in Q) and unit tangents within " +
                                                short_decimal(opt0.interpolation_threshold)},
                              {"verdict", cont && g1 ? "proved" : "refuted"},
                              {"method", "exact-rational"},
                              {"evidence", {{"position_and_frame_equal", cont}, {"tangent_gap_bound", bound}}}});
            refuted = refuted || !(cont && g1);
        }
        // the next segment starts with this curve's final direction, rounded to 64 bits a component (the
        // exact one has numbers that grow from segment to segment; the joint's tangent gap bounds the rounding)
        const Rational_jet end = evaluate(cur, Rational(1));
        auto round64 = [](const Rational& x) {
            mpfr_t m;
            mpfr_init2(m, 64);
            mpfr_set_q(m, x.get_mpq_t(), MPFR_RNDN);
            Rational q;
            mpfr_get_q(q.get_mpq_t(), m);
            mpfr_clear(m);
            return to_string(q);
        };
        t_i = json::array({round64(end.velocity.x), round64(end.velocity.y), round64(end.velocity.z)});
        prev = cur;
        have_prev = true;
    }
    return {{"format", "rmdf-spline-certificate"},
            {"version", 1},
            {"segments", segments},
            {"chosen", chosen},
            {"joints", joints},
            {"verdict", refuted ? "refuted" : (undecided ? "undecided" : "proved")}};
}

}  // namespace rmdf
