// Claim `lemma-1`: for each admissible beta, the vectors of Lemma 1 -- w (22), w x i, w1,
// w2 (26) and g_i x (w1 x w2) -- are nonzero, so that n1 (24) and A1 (23) are defined and
// the system (30) has a solution.  Decided on the certified enclosures of w and g_i.
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

Claim prove_lemma_1(const Certified_construction& cc) {
    using TrI = Scalar_traits<Interval>;
    Claim c;
    c.id = "lemma-1";
    c.statement = format::lemma_1_statement();
    c.method = format::interval;
    bool all = true, refuted = false;
    nlohmann::json ev = nlohmann::json::array();
    const Vec3<Interval> i = Vec3<Interval>::i();
    for (int b = 0; b < 2; ++b) {
        const Beta_branch<Interval>& B = cc.c.branch[b];
        if (!B.admissible) continue;
        // (24), (26) from the branch's w (a refused branch has no solution of its own)
        const Interval wn = norm(B.w);
        const Vec3<Interval> n1 = (B.w + wn * i) / norm(B.w + wn * i);
        const Interval sw = TrI::sqrt_nonneg(wn);
        const Vec3<Interval> w1 = sw * n1, w2 = sw * cross(n1, i);
        const Interval q[5] = {norm2(B.w), norm2(cross(B.w, i)), norm2(w1), norm2(w2), norm2(cross(cc.c.g_i, cross(w1, w2)))};
        const char* names[5] = {"|w|^2 > 0", "|w x i|^2 > 0", "|w1|^2 > 0", "|w2|^2 > 0", "|g_i x (w1 x w2)|^2 > 0"};
        nlohmann::json e = {{"branch", std::string(1, B.label)}};
        for (int k = 0; k < 5; ++k) {
            const bool pos = TrI::sign(q[k]).certainly_positive();
            e[names[k]] = pos;
            all = all && pos;
            refuted = refuted || TrI::sign(q[k]).certainly_zero();
        }
        ev.push_back(e);
    }
    c.verdict = refuted ? Verdict::refuted : (all ? Verdict::proved : Verdict::undecided);
    c.evidence = {{"branches", ev}};
    return c;
}

}  // namespace rmdf
