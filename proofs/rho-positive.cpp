// Claim `rho-positive` (section 6): rho(t) > 0 on [0, 1] for the emitted curve, so that the
// interpolant rho(t) o(t) (4) has the RMDF of o(t); decided exactly.  With (47) rho has three
// distinct Bernstein coefficients rho_0, rho_1, rho_f, so positivity follows from theirs for any
// degree k (docs/derivations.md).  Evidence: k (the least degree with rho_1 > 0 in (46), which
// the checker derives).
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

Claim prove_rho_positive(const std::vector<Rational_curve>& curves, const std::string& statement) {
    Claim c{"rho-positive", statement.empty() ? format::rho_positive_statement() : statement, Verdict::proved, format::exact_rational,
            nlohmann::json::object()};
    nlohmann::json ev = nlohmann::json::array();
    for (const Rational_curve& rc : curves) {
        const Positivity pr = rc.rho.positive();
        if (!pr.decided && c.verdict == Verdict::proved) c.verdict = Verdict::undecided;
        else if (pr.decided && !pr.positive) c.verdict = Verdict::refuted;
        ev.push_back({{"branch", std::string(1, rc.label)}, {"method", pr.method}, {"evidence", pr.evidence}, {"k", rc.rho.degree().get_str()}});
    }
    c.evidence = {{"branches", ev}};
    return c;
}

}  // namespace rmdf
