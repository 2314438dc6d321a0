// Claim `interpolants` (completeness): how many interpolants the data admit -- the values of
// beta that satisfy (35), decided on the certified construction -- and that the certificate
// holds every one of them.  An admissible branch that is not emitted (refused because its rho
// needs a degree above --max-degree) leaves the claim undecided, with the reason; none is ever
// silently absent.  With no admissible beta the claim "the data admit an interpolant" is refuted.
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

Claim prove_interpolants(const Certified_construction& cc, const std::vector<Rational_curve>& curves, const Certify_options& opt) {
    Claim c;
    c.id = "interpolants";
    c.method = format::exact_algebraic;
    if (!cc.decided) {
        c.statement = "the number of interpolants the data admit";
        c.verdict = Verdict::undecided;
        c.evidence = {{"reason", "the construction stayed undecided at " + cc.undecided_at}};
        return c;
    }
    nlohmann::json admissible = nlohmann::json::array(), emitted = nlohmann::json::array(), refused = nlohmann::json::array();
    for (int b = 0; b < 2; ++b) {
        const Beta_branch<Interval>& B = cc.c.branch[b];
        if (!B.admissible) continue;
        admissible.push_back(std::string(1, B.label));
        if (B.refused) refused.push_back({{"branch", std::string(1, B.label)}, {"k", B.refused_k}, {"a", to_string(refused_factor(cc, b))}});
    }
    for (const Rational_curve& rc : curves) emitted.push_back(std::string(1, rc.label));
    const int n = static_cast<int>(admissible.size());
    c.statement = format::interpolants_statement(n);
    c.evidence = {{"admissible", admissible}, {"emitted", emitted}, {"refused", refused}};
    if (n == 0) {
        c.verdict = Verdict::refuted;
        c.evidence["reason"] = "(35) fails for both beta_A and beta_B";
    } else if (!refused.empty()) {
        c.verdict = Verdict::undecided;
        c.evidence["reason"] = "an admissible interpolant is left out: its rho needs a degree k above max_degree " + std::to_string(opt.max_degree);
    } else {
        c.verdict = emitted.size() == admissible.size() ? Verdict::proved : Verdict::refuted;
    }
    return c;
}

Rational refused_factor(const Certified_construction& cc, int b) {
    const int e = cc.c.log.get_exponent(b) == Decision_log::no_exponent ? 0 : cc.c.log.get_exponent(b);
    return e >= 0 ? Rational(mpz_class(1) << e) : Rational(1, mpz_class(1) << -e);
}

}  // namespace rmdf
