// Claim `omega-dot-o`: the frame (13) of the emitted curve is rotation-minimizing, o . omega = 0,
// i.e. U' . V == 0 in Q[t] (docs/derivations.md, 1), decided through the equivalent identity
// (B* B')_i == 0 of degree 7 (docs/derivations.md).  When it fails: a rigorous bound of
// sup |u' . v| on [0, 1] and a value attained (Bernstein subdivision, within a factor 2).
#include "rmdf/exact/decimal.hpp"
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

nlohmann::json sup_abs_u_prime_dot_v(const QR (&A)[3], const QR (&W)[3]) {
    // sup |u' . v| = sup 2 |(B* B')_i| / |B|^2, refined by Bernstein subdivision to within 2x of a value attained
    const Sup_bound b = sup_rm_ratio(A, W);
    if (b.unbounded) return "unbounded: |B(t)|^2 is not positive on [0, 1]";
    return {{"upper_bound", decimal_text(Rational(2 * b.upper), format::digits, Rounding::up)},
            {"attained_lower_bound", decimal_text(Rational(2 * b.lower), format::digits, Rounding::down)}};
}

Claim prove_omega_dot_o(const std::vector<Rational_curve>& curves, const std::string& statement) {
    Claim c{"omega-dot-o", statement.empty() ? format::omega_dot_o_statement() : statement, Verdict::proved, format::exact_rational,
            nlohmann::json::object()};
    nlohmann::json ev = nlohmann::json::array();
    for (const Rational_curve& rc : curves) {
        const bool zero = rm_identity_holds(rc.A, rc.W);
        if (!zero) c.verdict = Verdict::refuted;
        nlohmann::json e = {{"branch", std::string(1, rc.label)}, {"identity_holds", zero}};
        if (!zero) e["sup_abs_u_prime_dot_v"] = sup_abs_u_prime_dot_v(rc.A, rc.W);
        ev.push_back(e);
    }
    c.evidence = {{"branches", ev}};
    return c;
}

}  // namespace rmdf
