// Claim `rho-positive` (section 6): rho(t) > 0 on [0, 1] for the emitted curve, so that the
// interpolant rho(t) o(t) (4) has the RMDF of o(t); decided exactly.  Evidence: the degree k
// and whether it is the least k >= 2 with rho_1 > 0 in (46).
#include "rmdf/claims.hpp"

namespace rmdf {

Claim prove_rho_positive(const std::vector<Rational_curve>& curves, const Curve_sources& src) {
    Claim c{"rho-positive", "rho(t) > 0 on [0, 1] for the emitted curve", Verdict::proved, "exact-rational", nlohmann::json::object()};
    nlohmann::json ev = nlohmann::json::array();
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const Rational_curve& rc = curves[n];
        const Positivity pr = positive_bernstein(rc.rho);
        if (!pr.decided && c.verdict == Verdict::proved) c.verdict = Verdict::undecided;
        else if (pr.decided && !pr.positive) c.verdict = Verdict::refuted;
        nlohmann::json e = {{"branch", std::string(1, rc.label)}, {"method", pr.method}, {"evidence", pr.evidence}, {"k", rc.k()}};
        if (src.certified)
            e["k_is_least"] = src.certified->c.solution[n].k_minimal ? "proved" : "undecided (rho_1 at k - 1 may be exactly 0; k is safe)";
        ev.push_back(e);
    }
    c.evidence = {{"branches", ev}};
    return c;
}

}  // namespace rmdf
