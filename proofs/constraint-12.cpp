// Claim `constraint-12`: the emitted curve satisfies the rational-RMDF condition (12)
// A1 i A1* = vect(A2 i A0*) exactly over Q (it was enforced by construction, docs/derivations.md, 7,
// and is checked here); evidence: the largest component of the residual, exactly.
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

Rational max_abs(const VR& v) { return std::max({Rational(abs(v.x)), Rational(abs(v.y)), Rational(abs(v.z))}); }

Claim prove_constraint_12(const std::vector<Rational_curve>& curves, const std::string& statement) {
    Claim c{"constraint-12", statement.empty() ? format::constraint_12_statement() : statement, Verdict::proved, format::exact_rational,
            nlohmann::json::object()};
    nlohmann::json ev = nlohmann::json::array();
    for (const Rational_curve& rc : curves) {
        const Rational m = max_abs(constraint12_residual(rc.A));
        if (m != 0) c.verdict = Verdict::refuted;
        ev.push_back({{"branch", std::string(1, rc.label)}, {"residual_zero", m == 0}, {"residual_max_abs", to_string(m)}});
    }
    c.evidence = {{"branches", ev}};
    return c;
}

}  // namespace rmdf
