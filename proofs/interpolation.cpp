// Claim `interpolation`: the emitted curve meets the data (1)-(2) -- the end points, the end
// frames and the initial direction of motion -- to within the threshold: certified upper
// bounds of each miss, from exact values of the curve at t = 0, 1 against enclosures of the
// exact data.
#include "rmdf/proofs/claims.hpp"

namespace rmdf {

namespace {
/// An upper bound of |a - b| for a rational vector a and an enclosed b.
Interval distance(const VR& a, const Vec3<Interval>& b) {
    const Vec3<Interval> d(enclose(a.x) - b.x, enclose(a.y) - b.y, enclose(a.z) - b.z);
    return Scalar_traits<Interval>::sqrt_nonneg(norm2(d));
}
}  // namespace

std::array<Interval, 8> interpolation_misses(const Rational_curve& rc, const Prepared<Interval>& p) {
    using TrI = Scalar_traits<Interval>;
    const Interval dscale = TrI::to_double(p.initial.d) > TrI::to_double(p.final_.d) ? p.initial.d : p.final_.d;  // any positive scale
    const Vec3<Interval> pi = p.initial.d * p.initial.o, pf = p.final_.d * p.final_.o;
    const Vec3<Interval> ti = p.R * p.data.t_i;  // the user's t_i (exactly rotated back)
    const Vec3<Interval> tu = ti / norm(ti);
    const Rational_jet j0 = evaluate(rc, Rational(0)), j1 = evaluate(rc, Rational(1));
    // the tangent direction: enclose the rational velocity, normalise in intervals
    const VR vel = j0.velocity;
    const Vec3<Interval> ve(enclose(vel.x), enclose(vel.y), enclose(vel.z));
    const Vec3<Interval> vn = ve / norm(ve);
    return {distance(j0.position, pi) / dscale, distance(j1.position, pf) / dscale,
            distance(j0.u, p.initial.u),        distance(j0.v, p.initial.v),
            distance(j1.o, p.final_.o),         distance(j1.u, p.final_.u),
            distance(j1.v, p.final_.v),         TrI::sqrt_nonneg(norm2(vn - tu))};
}

Claim prove_interpolation(const std::vector<Rational_curve>& curves, const Certified_construction& cc,
                          const Certify_options& opt) {
    Claim ip{"interpolation", "the emitted curve meets the end points, end frames and initial tangent to within " +
                                  short_decimal(opt.interpolation_threshold) + " (relative to the distances for points)",
             Verdict::proved, "interval", nlohmann::json::object()};
    nlohmann::json eip = nlohmann::json::array();
    for (const Rational_curve& rc : curves) {
        const std::array<Interval, 8> miss = interpolation_misses(rc, cc.p);
        const char* names[8] = {"position_0", "position_1", "u_0", "v_0", "o_1", "u_1", "v_1", "tangent_0"};
        nlohmann::json e = nlohmann::json::object();
        for (int k = 0; k < 8; ++k) {
            e[names[k]] = upper_decimal(miss[k]);
            const double hi = upper(miss[k]).convert_to<double>(), lo = lower(miss[k]).convert_to<double>();
            if (lo > opt.interpolation_threshold) ip.verdict = Verdict::refuted;
            else if (!(hi <= opt.interpolation_threshold) && ip.verdict == Verdict::proved) ip.verdict = Verdict::undecided;
        }
        eip.push_back({{"branch", std::string(1, rc.label)}, {"upper_bounds", e}});
    }
    ip.evidence = {{"branches", eip}};
    return ip;
}

}  // namespace rmdf
