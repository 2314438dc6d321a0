// Claim `interpolants` (completeness): how many interpolants the data admit -- the values of
// beta that satisfy (35), decided on the certified construction -- and that the certificate
// holds every one of them.  An admissible branch that is not emitted (refused because its rho
// needs a degree above --max-degree) leaves the claim undecided, with the reason; none is ever
// silently absent.  With no admissible beta the claim "the data admit an interpolant" is refuted.
#include "rmdf/proofs/claims.hpp"

namespace rmdf {

Claim prove_interpolants(const Certified_construction& cc, const std::vector<Rational_curve>& curves, const Certify_options& opt) {
    Claim c;
    c.id = "interpolants";
    c.method = "interval";
    if (!cc.decided) {
        c.statement = "the number of interpolants the data admit";
        c.verdict = Verdict::undecided;
        c.evidence = {{"reason", "the construction stayed undecided at " + cc.undecided_at}};
        return c;
    }
    nlohmann::json admissible = nlohmann::json::array(), emitted = nlohmann::json::array(), refused = nlohmann::json::array();
    nlohmann::json decided_by = nlohmann::json::object();
    for (int b = 0; b < 2; ++b) {
        const Beta_branch<Interval>& B = cc.c.branch[b];
        const Branch br = b == 0 ? Branch::admissible_A : Branch::admissible_B;
        decided_by[std::string("(35) for beta_") + B.label] = cc.c.log.from_known(br) ? "exact" : "interval";
        if (!B.admissible) continue;
        admissible.push_back(std::string(1, B.label));
        if (B.refused) {
            const int e = cc.c.log.get_exponent(b) == Decision_log::no_exponent ? 0 : cc.c.log.get_exponent(b);
            const Rational a = e >= 0 ? Rational(mpz_class(1) << e) : Rational(1, mpz_class(1) << -e);
            refused.push_back({{"branch", std::string(1, B.label)}, {"k", integer_json(mpz_class(B.refused_k))}, {"a", to_string(a)}});
        }
    }
    for (const Rational_curve& rc : curves) emitted.push_back(std::string(1, rc.label));
    const std::size_t n = admissible.size();
    c.evidence = {{"admissible", admissible}, {"emitted", emitted}, {"refused", refused}, {"decided_by", decided_by}};
    if (n == 0) {
        c.statement = "the data admit an interpolant";
        c.verdict = Verdict::refuted;
        c.evidence["reason"] = "(35) fails for both beta_A and beta_B (decided)";
        return c;
    }
    c.statement = "the data admit exactly " + std::to_string(n) + (n == 1 ? " interpolant" : " interpolants") +
                  " ((35) holds for exactly that many of beta_A, beta_B), and the certificate holds every one";
    if (!refused.empty()) {
        c.verdict = Verdict::undecided;
        c.evidence["reason"] = "an admissible interpolant is left out: its rho needs a degree k above --max-degree " +
                               std::to_string(opt.max_degree) + " (refused as asked; without --max-degree it is certified)";
    } else {
        c.verdict = emitted.size() == n ? Verdict::proved : Verdict::refuted;
    }
    return c;
}

}  // namespace rmdf
