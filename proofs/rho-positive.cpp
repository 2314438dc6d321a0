// Claim `rho-positive` (section 6): rho(t) > 0 on [0, 1] for the emitted curve, so that the
// interpolant rho(t) o(t) (4) has the RMDF of o(t); decided exactly.  With (47) rho has three
// distinct Bernstein coefficients rho_0, rho_1, rho_f, so positivity follows from theirs for any
// degree k (MATH-NOTES 7).  Evidence: k, and that it is the least k >= 2 with rho_1 > 0 in (46).
#include "rmdf/proofs/claims.hpp"

namespace rmdf {

Claim prove_rho_positive(const std::vector<Rational_curve>& curves, const Curve_sources& src) {
    Claim c{"rho-positive", "rho(t) > 0 on [0, 1] for the emitted curve", Verdict::proved, "exact-rational", nlohmann::json::object()};
    nlohmann::json ev = nlohmann::json::array();
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const Rational_curve& rc = curves[n];
        const Positivity pr = rc.rho.positive();
        if (!pr.decided && c.verdict == Verdict::proved) c.verdict = Verdict::undecided;
        else if (pr.decided && !pr.positive) c.verdict = Verdict::refuted;
        nlohmann::json e = {{"branch", std::string(1, rc.label)}, {"method", pr.method}, {"evidence", pr.evidence}, {"k", integer_json(rc.k())}};
        if (src.certified)
            e["k_is_least"] = src.certified->c.solution[n].k_minimal ? "proved: k = max(2, floor(-mu s_i / c_i) + 1), floor decided" : "undecided";
        ev.push_back(e);
    }
    c.evidence = {{"branches", ev}};
    return c;
}

}  // namespace rmdf
