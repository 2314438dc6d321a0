// Claim `constraint-12`: the emitted curve satisfies the rational-RMDF condition (12)
// A1 i A1* = vect(A2 i A0*) exactly over Q (it was enforced by construction, MATH-NOTES 4,
// and is checked here).  Evidence: an enclosure of the residual of the true interpolant and
// the residual of the double run's coefficients.
#include "double_solution.hpp"

namespace rmdf {

Claim prove_constraint_12(const std::vector<Rational_curve>& curves, const Curve_sources& src) {
    Claim c{"constraint-12", "the emitted curve satisfies (12) A1 i A1* = vect(A2 i A0*) exactly over Q", Verdict::proved,
            "exact-rational", nlohmann::json::object()};
    nlohmann::json ev = nlohmann::json::array();
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const Rational_curve& rc = curves[n];
        const VR res = constraint12_residual(rc.A);
        const bool zero = res.x == 0 && res.y == 0 && res.z == 0;
        if (!zero) c.verdict = Verdict::refuted;
        nlohmann::json e = {{"branch", std::string(1, rc.label)}, {"emitted_residual_zero", zero},
                            {"emitted_residual_max_abs", upper_decimal(detail::max_abs(res))}};
        if (src.certified) {
            const Solution<Interval>& si = src.certified->c.solution[n];
            const Vec3<Interval> res_true = sandwich(si.A[1], Vec3<Interval>::i()) -
                                            (si.A[2] * Quat<Interval>::pure(Vec3<Interval>::i()) * si.A[0].conj()).vect();
            e["true_interpolant_residual_bound"] = upper_decimal(Scalar_traits<Interval>::sqrt_nonneg(norm2(res_true)));
        }
        if (src.double_run) {
            QR Ad[3], Wd[3];
            e["double_run_residual_max_abs"] =
                detail::double_solution(src, rc.label, Ad, Wd) ? nlohmann::json(upper_decimal(detail::max_abs(constraint12_residual(Ad)))) : nlohmann::json();
        }
        ev.push_back(e);
    }
    c.evidence = {{"branches", ev}};
    return c;
}

}  // namespace rmdf
