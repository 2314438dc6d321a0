// Claim `interpolants`: whether the data admit an interpolant at all (made when the certified
// construction emits none): refuted when (35) fails for both beta, undecided when an admissible
// beta exists but rho would need a degree above the limit.
#include "rmdf/claims.hpp"

namespace rmdf {

Claim prove_interpolants(const Certified_construction& cc, const Certify_options& opt) {
    Claim c;
    c.id = "interpolants";
    c.statement = "the data admit an interpolant";
    c.method = "interval";
    if (cc.c.branch[0].degree_limited || cc.c.branch[1].degree_limited) {
        // an interpolant exists; only its rho needs a degree above the limit
        c.verdict = Verdict::undecided;
        c.evidence = {{"reason", "an admissible beta exists but rho needs a degree k above --max-degree " + std::to_string(opt.max_degree)}};
    } else {
        c.verdict = Verdict::refuted;
        c.evidence = {{"reason", "(35) fails for both beta_A and beta_B (decided)"}};
    }
    return c;
}

}  // namespace rmdf
