// Claim `interpolation`: the emitted curve meets the data (1)-(2) -- the end points, the end
// frames and the initial direction of motion -- to within the format's threshold: each miss, from
// exact values of the curve at t = 0, 1 against the exact data (Lazy numbers), rounded up.
#include "rmdf/exact/decimal.hpp"
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

namespace {
Vec3<Lazy> lazy(const VR& v) { return {Lazy(v.x), Lazy(v.y), Lazy(v.z)}; }
Vec3<Interval> enclosed(const VR& a) { return {enclose(a.x), enclose(a.y), enclose(a.z)}; }
Interval distance(const VR& a, const Vec3<Interval>& b) { return Scalar_traits<Interval>::sqrt_nonneg(norm2(enclosed(a) - b)); }
}  // namespace

Lazy_data lazy_data(const Segment_input& in, double tolerance) {
    const Segment<Lazy> s = evaluate_lazy(in);
    Lazy_data d;
    d.initial = complete_frame(s.p_i, s.u_i, s.v_i, "i", tolerance);
    d.final_ = complete_frame(s.p_f, s.u_f, s.v_f, "f", tolerance);
    d.p_i = s.p_i;
    d.p_f = s.p_f;
    d.t_unit = s.t_i / norm(s.t_i);
    return d;
}

Frame_turn turn_to_data(const Rational_curve& rc, const Lazy_data& d) {
    const Rational_jet j0 = evaluate(rc, Rational(0));
    return turn_toward(d.initial.u, lazy(j0.u), lazy(j0.v));
}

std::array<Lazy, 8> interpolation_misses(const End_jets& ends, const Lazy_data& d, const Frame_turn& turn) {
    const Rational_jet &j0 = ends.at0, &j1 = ends.at1;
    const Lazy scale = (d.initial.d - d.final_.d).sign() >= 0 ? d.initial.d : d.final_.d;
    const Vec3<Lazy> v = lazy(j0.velocity);
    Vec3<Lazy> u0 = lazy(j0.u), v0 = lazy(j0.v), u1 = lazy(j1.u), v1 = lazy(j1.v);
    if (turn.on) {
        const Vec3<Lazy> a0 = turn.c * u0 + turn.s * v0, b0 = turn.c * v0 - turn.s * u0;
        const Vec3<Lazy> a1 = turn.c * u1 + turn.s * v1, b1 = turn.c * v1 - turn.s * u1;
        u0 = a0, v0 = b0, u1 = a1, v1 = b1;
    }
    return {norm(lazy(j0.position) - d.p_i) / scale,
            norm(lazy(j1.position) - d.p_f) / scale,
            norm(u0 - d.initial.u),
            norm(v0 - d.initial.v),
            norm(lazy(j1.o) - d.final_.o),
            norm(u1 - d.final_.u),
            norm(v1 - d.final_.v),
            norm(v / norm(v) - d.t_unit)};
}

std::array<Interval, 8> interpolation_misses(const End_jets& ends, const Prepared<Interval>& p) {
    using TrI = Scalar_traits<Interval>;
    const Interval dscale = TrI::to_double(p.initial.d) > TrI::to_double(p.final_.d) ? p.initial.d : p.final_.d;
    const Vec3<Interval> pi = p.initial.d * p.initial.o, pf = p.final_.d * p.final_.o;
    const Vec3<Interval> ti = p.R * p.data.t_i;  // the user's t_i (exactly rotated back)
    const Rational_jet &j0 = ends.at0, &j1 = ends.at1;
    const Vec3<Interval> ve = enclosed(j0.velocity);
    return {distance(j0.position, pi) / dscale, distance(j1.position, pf) / dscale,
            distance(j0.u, p.initial.u),        distance(j0.v, p.initial.v),
            distance(j1.o, p.final_.o),         distance(j1.u, p.final_.u),
            distance(j1.v, p.final_.v),         TrI::sqrt_nonneg(norm2(ve / norm(ve) - ti / norm(ti)))};
}

Claim prove_interpolation(const std::vector<Rational_curve>& curves, const Lazy_data& data, const std::string& statement, const Frame_turn& turn,
                          const std::vector<End_jets>* ends) {
    Claim ip{"interpolation", statement.empty() ? format::interpolation_statement() : statement, Verdict::proved, format::interval,
             nlohmann::json::object()};
    nlohmann::json eip = nlohmann::json::array();
    const Lazy threshold(format::interpolation_threshold());
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const Rational_curve& rc = curves[n];
        const bool given = ends && ends->size() == curves.size();
        const End_jets own = given ? End_jets{} : end_jets(rc);
        const std::array<Lazy, 8> miss = interpolation_misses(given ? (*ends)[n] : own, data, turn);
        nlohmann::json e = nlohmann::json::object();
        const End_jets* enc = given && (*ends)[n].enclosed ? &(*ends)[n] : nullptr;
        for (int k = 0; k < 8; ++k) {
            const std::size_t kk = static_cast<std::size_t>(k);
            // filter, then escalate: the emission's enclosure of the same miss (the interval construction's data, a
            // rigorous enclosure of the exact data) gives the decimal when both of its ends round to it, and the verdict
            // when it lies below the threshold; else the exact data (Lazy), whose enclosures the miss of 1e-12 among
            // numbers of size 1 sends to 40 digits.  (The points' misses only where the larger distance is certain
            // there: the scale is the same one.)
            std::string text;
            bool below = false;
            if (enc && (k >= 2 || enc->scale_decided)) {
                const Interval& m = enc->misses[kk];
                if (Scalar_traits<Interval>::is_finite(m) && Scalar_traits<Interval>::sign(m).is_certain() && lower(m) > 0) {
                    const std::string lo = decimal_text(to_rational(lower(m)), format::digits, Rounding::up);
                    if (lo == decimal_text(to_rational(upper(m)), format::digits, Rounding::up)) text = lo;
                    below = to_rational(upper(m)) <= format::interpolation_threshold();
                }
            }
            e[format::miss_names[k]] = text.empty() ? decimal_text(miss[kk], format::digits, Rounding::up) : text;
            if (!below && (miss[kk] - threshold).sign() > 0) ip.verdict = Verdict::refuted;
        }
        // (the points' misses are recorded over the larger distance; each must also be within the threshold of
        // its own point's distance: over the larger alone a curve could end 50% off the nearer key)
        const Lazy larger = (data.initial.d - data.final_.d).sign() >= 0 ? data.initial.d : data.final_.d;
        if ((miss[0] * larger - threshold * data.initial.d).sign() > 0 || (miss[1] * larger - threshold * data.final_.d).sign() > 0)
            ip.verdict = Verdict::refuted;
        eip.push_back({{"branch", std::string(1, rc.label)}, {"upper_bounds", e}});
    }
    ip.evidence = {{"branches", eip}};
    return ip;
}

}  // namespace rmdf
