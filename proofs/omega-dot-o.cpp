// Claim `omega-dot-o`: the frame (13) of the emitted curve is rotation-minimizing, o . omega = 0,
// i.e. U' . V == 0 in Q[t] (MATH-NOTES 1), decided through the equivalent identity
// (B* B')_i == 0 of degree 7 (MATH-NOTES 6).  Evidence: a rigorous bound of sup |u' . v| on
// [0, 1] for the curve when it fails, and for the double run's coefficients.
#include "double_solution.hpp"

namespace rmdf {

namespace {
nlohmann::json sup_bound(const QR (&A)[3], const QR (&W)[3]) {
    // sup |u' . v| = sup 2 |(B* B')_i| / |B|^2, refined by Bernstein subdivision to within 2x of a value attained
    const Sup_bound b = sup_ratio(rm_polynomial(A, W), B_norm2(A, W));
    return b.unbounded ? nlohmann::json("unbounded") : nlohmann::json(upper_decimal(Rational(2 * b.upper)));
}
}  // namespace

Claim prove_omega_dot_o(const std::vector<Rational_curve>& curves, const Curve_sources& src) {
    Claim c{"omega-dot-o", "the RMDF (13) of the emitted curve is rotation-minimizing: U' . V == 0 in Q[t]", Verdict::proved,
            "exact-rational", nlohmann::json::object()};
    nlohmann::json ev = nlohmann::json::array();
    for (const Rational_curve& rc : curves) {
        const Poly P = rm_polynomial(rc.A, rc.W);
        if (!P.is_zero()) c.verdict = Verdict::refuted;
        nlohmann::json e = {{"branch", std::string(1, rc.label)}, {"polynomial_is_zero", P.is_zero()}, {"degree_checked", 7}};
        if (!P.is_zero()) e["sup_abs_u_prime_dot_v_bound"] = sup_bound(rc.A, rc.W);
        if (src.double_run) {
            QR Ad[3], Wd[3];
            e["double_curve_sup_abs_u_prime_dot_v_bound"] = detail::double_solution(src, rc.label, Ad, Wd) ? sup_bound(Ad, Wd) : nlohmann::json();
        }
        ev.push_back(e);
    }
    c.evidence = {{"branches", ev}, {"identity", "U' . V = 2 |B|^2 (B* B')_i (MATH-NOTES 6)"}};
    return c;
}

}  // namespace rmdf
