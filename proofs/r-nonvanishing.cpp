// Claim `r-nonvanishing` (Proposition 2): |r(t)| = |A(t)|^2 > 0 on [0, 1] for the emitted
// curve, so that the polar indicatrix o = r/|r| is defined; decided exactly (Bernstein
// coefficients, else a Sturm sequence).
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

Claim prove_r_nonvanishing(const std::vector<Rational_curve>& curves, const std::string& statement) {
    Claim c{"r-nonvanishing", statement.empty() ? format::r_nonvanishing_statement() : statement, Verdict::proved, format::exact_rational,
            nlohmann::json::object()};
    nlohmann::json ev = nlohmann::json::array();
    for (const Rational_curve& rc : curves) {
        const Positivity pa = positive_on_unit_interval(A_norm2(rc.A));
        if (!pa.decided && c.verdict == Verdict::proved) c.verdict = Verdict::undecided;
        else if (pa.decided && !pa.positive) c.verdict = Verdict::refuted;
        ev.push_back({{"branch", std::string(1, rc.label)}, {"method", pa.method}, {"evidence", pa.evidence}});
    }
    c.evidence = {{"branches", ev}};
    return c;
}

}  // namespace rmdf
