// Claim `interpolants` (the checker's side of proofs/interpolants.cpp): the admissible betas, the
// curves the certificate holds, those refused by max_degree.  Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

Jv interpolants_claim(const Seg& s) {
    Jv admissible = Jv::array(), emitted = Jv::array(), refused = Jv::array();
    int n = 0;
    for (int b = 0; b < 2; ++b) {
        if (!s.admissible[b]) continue;
        ++n;
        admissible.push(js(label(b)));
        if (s.refused[b]) refused.push(jo({{"branch", js(label(b))}, {"k", js(s.k[b].get_str())}, {"a", js(text(s.a[b]))}}));
    }
    for (int b : s.emitted) emitted.push(js(label(b)));
    Jv ev = jo({{"admissible", admissible}, {"emitted", emitted}, {"refused", refused}});
    std::string verdict = "proved";
    if (n == 0) {
        verdict = "refuted";
        ev.set("reason", js("(35) fails for both beta_A and beta_B"));
    } else if (!refused.items.empty()) {
        verdict = "undecided";
        ev.set("reason", js("an admissible interpolant is left out: its rho needs a degree k above max_degree " + std::to_string(s.st.max_degree)));
    }
    return make_claim("interpolants", interpolants_statement(n), verdict, exact_algebraic, ev);
}

}  // namespace rmdf::verify_detail
