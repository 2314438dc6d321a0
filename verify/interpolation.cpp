// Claim `interpolation` (the checker's side of proofs/interpolation.cpp): each emitted curve's misses
// of the end data, as exact upper bounds, within the threshold.  Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

/// Each emitted curve's misses of the end data (docs/certificates.md): |rho(0) - p_i| and
/// |rho(1) - p_f| relative to max(d_i, d_f) (and, for the verdict, each within the threshold of its own
/// point's distance too), the frames against the completed ones, the unit tangent against t_i / |t_i|.
namespace {

std::array<Lazy, 8> misses(const Data_facts& f, const Ends& e, const Turn* turn) {
    auto L = [](const VR& v) { return LV(Lazy(v.x), Lazy(v.y), Lazy(v.z)); };
    const Lazy scale = (f.d_i - f.d_f).sign() >= 0 ? f.d_i : f.d_f;
    const LV t0 = L(e.t0);
    LV u0 = L(e.u0), v0 = L(e.v0), u1 = L(e.u1), v1 = L(e.v1);
    if (turn && turn->on) {
        const LV a0 = turn->c * u0 + turn->s * v0, b0 = turn->c * v0 - turn->s * u0;
        const LV a1 = turn->c * u1 + turn->s * v1, b1 = turn->c * v1 - turn->s * u1;
        u0 = a0, v0 = b0, u1 = a1, v1 = b1;
    }
    return {norm(L(e.p0) - f.p_i) / scale,
            norm(L(e.p1) - f.p_f) / scale,
            norm(u0 - f.u_i),
            norm(v0 - f.v_i),
            norm(L(e.o1) - f.o_f),
            norm(u1 - f.u_f),
            norm(v1 - f.v_f),
            norm(t0 / norm(t0) - f.t_unit)};
}

}  // namespace

Jv interpolation_claim(const std::vector<Curve>& curves, const std::vector<Ends>& ends, const Data_facts& facts, const Turn* turn, bool audit,
                       const Curve_notes& notes) {
    Jv ip = Jv::array();
    bool ip_ok = true;
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const std::array<Lazy, 8> miss = misses(facts, ends[n], turn);
        // (over the larger distance alone a curve could end 50% off the nearer key: each point's miss within
        // the threshold of its own distance as well)
        const Lazy larger = (facts.d_i - facts.d_f).sign() >= 0 ? facts.d_i : facts.d_f, thr(interpolation_threshold());
        for (int k = 0; k < 2; ++k)
            if ((miss[static_cast<std::size_t>(k)] * larger - thr * (k == 0 ? facts.d_i : facts.d_f)).sign() > 0) {
                ip_ok = false;
                notes.fault(n, std::string("interpolation fails: it misses ") + miss_names[k] + " by more than " + interpolation_threshold_text +
                                   " of that point's own distance");
            }
        Jv ub = Jv::object();
        for (int k = 0; k < 8; ++k) {
            ub.set(miss_names[k], js(up(miss[static_cast<std::size_t>(k)])));
            const bool within = (miss[static_cast<std::size_t>(k)] - Lazy(interpolation_threshold())).sign() <= 0;
            ip_ok = ip_ok && within;
            if (!within)
                notes.fault(n, std::string("interpolation fails: it misses ") + miss_names[k] + " by " + up(miss[static_cast<std::size_t>(k)]) +
                                   " (the threshold is " + interpolation_threshold_text + ")");
        }
        ip.push(jo({{"branch", js(std::string(1, curves[n].branch))}, {"upper_bounds", ub}}));
    }
    return make_claim("interpolation", curve_statement(audit, "interpolation", interpolation_statement()), ip_ok ? "proved" : "refuted", interval,
                      jo({{"branches", ip}}));
}

}  // namespace rmdf::verify_detail
