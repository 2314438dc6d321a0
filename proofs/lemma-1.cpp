// Claim `lemma-1`: for each admissible beta, the vectors of Lemma 1 -- w (22), w x i, w1,
// w2 (26) and g_i x (w1 x w2) -- are nonzero, so that n1 (24) and A1 (23) are defined and
// the system (30) has a solution.  Decided on the certified enclosures.
#include "rmdf/proofs/claims.hpp"

namespace rmdf {

Claim prove_lemma_1(const Certified_construction& cc) {
    using TrI = Scalar_traits<Interval>;
    Claim c;
    c.id = "lemma-1";
    c.statement = "for each admissible beta, w, w x i, w1, w2 and g_i x (w1 x w2) are nonzero (Lemma 1)";
    c.method = "interval";
    bool all = true, refuted = false;
    nlohmann::json ev = nlohmann::json::array();
    const Vec3<Interval> i = Vec3<Interval>::i();
    for (int n = 0; n < cc.c.count; ++n) {
        const Solution<Interval>& s = cc.c.solution[n];
        const Beta_branch<Interval>& B = cc.c.branch[s.label == 'A' ? 0 : 1];
        const Interval q[5] = {norm2(B.w), norm2(cross(B.w, i)), norm2(s.w1), norm2(s.w2),
                               norm2(cross(cc.c.g_i, cross(s.w1, s.w2)))};
        const char* names[5] = {"|w|^2", "|w x i|^2", "|w1|^2", "|w2|^2", "|g_i x (w1 x w2)|^2"};
        nlohmann::json e = nlohmann::json::object();
        for (int k = 0; k < 5; ++k) {
            e[names[k]] = enclosure_text(q[k]);
            all = all && TrI::sign(q[k]).certainly_positive();
            refuted = refuted || TrI::sign(q[k]).certainly_zero();
        }
        ev.push_back({{"branch", std::string(1, s.label)}, {"enclosures", e}});
    }
    c.verdict = refuted ? Verdict::refuted : (all ? Verdict::proved : Verdict::undecided);
    c.evidence = {{"branches", ev}};
    return c;
}

}  // namespace rmdf
