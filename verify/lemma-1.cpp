// Claim `lemma-1` (the checker's side of proofs/lemma-1.cpp): for each admissible beta, w, w x i, w1,
// w2 and g_i x (w1 x w2) nonzero.  Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

Jv lemma_1_claim(const Seg& s) {
    static const char* names[5] = {"|w|^2 > 0", "|w x i|^2 > 0", "|w1|^2 > 0", "|w2|^2 > 0", "|g_i x (w1 x w2)|^2 > 0"};
    Jv branches = Jv::array();
    bool all = true;
    for (int b = 0; b < 2; ++b) {
        if (!s.admissible[b]) continue;
        Jv e = jo({{"branch", js(label(b))}});
        for (int k = 0; k < 5; ++k) {
            const bool pos = s.facts.branch[b].lemma_1[static_cast<std::size_t>(k)] > 0;
            e.set(names[k], jb(pos));
            all = all && pos;
        }
        branches.push(e);
    }
    return make_claim("lemma-1", lemma_1_statement(), all ? "proved" : "refuted", interval, jo({{"branches", branches}}));
}

}  // namespace rmdf::verify_detail
