// The certificate format, version 4 (reports/CERTIFICATE.md): its names, its constants and the
// words of its claims.  Shared by the writer (proofs/) and the checker (verify/): a constant of the
// format is never a field a certificate could raise, and a statement's text is a function of what
// the checker derives, so that it can require it word for word.
#pragma once

#include <string>

#include <gmpxx.h>

#include "rmdf/numeric/branch_points.hpp"

namespace rmdf::format {

inline constexpr const char* name = "rmdf-certificate";
inline constexpr int version = 4;

/// The frame checks' tolerance (statement.options.tolerance) is at most this: a frame defect
/// larger than 1e-3 is no camera frame, and a statement may not define it away.  The option is
/// written as the shortest decimal that reads back as its double (one text per value).
inline mpq_class max_tolerance() { return mpq_class(1, 1000); }
inline constexpr double max_tolerance_double = 1e-3;

/// The degree k of rho is written with at most this many digits: the exact stage takes floors only
/// below 10^100000 (rmdf/exact/precision.hpp), and past that the least degree is undecided.
inline constexpr std::size_t max_degree_digits = 100001;
/// The largest max_degree a statement can give (certify's --max-degree: 2 to this, or 0 for no limit).
inline constexpr long long max_degree_option = 1000000000000000LL;

/// Significant digits of every decimal a claim's evidence holds (rmdf/exact/decimal.hpp).
inline constexpr int digits = 7;

/// The emitted curve meets every end datum within this (relative to max(d_i, d_f) for points).
inline mpq_class interpolation_threshold() { return mpq_class(1, 1000000000); }
inline constexpr const char* interpolation_threshold_text = "1e-09";
/// double-agreement: the double run's coefficients within this of the emitted curve's, relative
/// to max(1, the largest |coefficient|).
inline mpq_class agreement_threshold() { return mpq_class(1, 1000000); }
/// A spline's joints: unit tangents within this.
inline mpq_class tangent_gap_threshold() { return mpq_class(1, 1000000000); }
/// Bytes of numbers and strings in a spline's witness curves, all segments together: each segment is pinned
/// to the end of the one before, so its rationals grow along the spline and the exact work with their
/// square; past this the checker says it cannot verify within a second, and the certifier stops (64 helix keys hold 0.9 MB and
/// verify in about 2 s; 256 hold 14 MB and took 52 s).
inline constexpr std::size_t max_spline_witness_bytes = std::size_t(1) << 20;
/// The balanced parametrization: end speeds |o'(0)|, |o'(1)| within a factor 2.1 (their squares 4.41).
inline mpq_class balance_limit2() { return mpq_class(441, 100); }
/// audit's matches-interpolant: frames and paths within this at 65 samples.
inline mpq_class match_threshold() { return mpq_class(1, 1000000); }

// ---- claims: ids, in the order a certificate lists them, and their statements

inline std::string data_statement() { return "o_f != o_i and c_i > 0 in (3) (the scheme's hypotheses on the data)"; }
inline std::string lemma_1_statement() { return "for each admissible beta, w, w x i, w1, w2 and g_i x (w1 x w2) are nonzero (Lemma 1)"; }
/// \param not_applying  why it does not apply (its case's condition that fails)
inline std::string proposition_statement(int prop, bool applies, bool hypotheses, const std::string& not_applying) {
    const std::string p = "Proposition " + std::to_string(prop);
    if (!applies) return p + " does not apply: " + not_applying;
    if (hypotheses) return p + " applies and its hypotheses hold: exactly one of beta_A, beta_B satisfies (35)";
    return p + " applies but its hypotheses fail; the number of admissible beta is certified";
}
/// Why Proposition `prop` does not apply, from the signs of o_f . f_i and o_f . g_i.
inline std::string proposition_not_applying(int prop, int of_dot_f, int of_dot_g) {
    if (prop == 1) return of_dot_g == 0 ? "o_f . g_i = 0" : "o_f . f_i = 0";
    if (prop == 3) return "o_f . g_i != 0";
    return of_dot_f != 0 ? "o_f . f_i != 0" : "o_f . g_i = 0 (Proposition 3's case)";
}
inline std::string interpolants_statement(int n) {
    if (n == 0) return "the data admit an interpolant";
    return "the data admit exactly " + std::to_string(n) + (n == 1 ? " interpolant" : " interpolants") +
           " ((35) holds for exactly that many of beta_A, beta_B), and the certificate holds every one";
}
inline std::string constraint_12_statement() { return "the emitted curve satisfies (12) A1 i A1* = vect(A2 i A0*) exactly over Q"; }
inline std::string omega_dot_o_statement() { return "the RMDF (13) of the emitted curve is rotation-minimizing: U' . V == 0 in Q[t]"; }
inline std::string r_nonvanishing_statement() { return "|A(t)|^2 = |r(t)| > 0 on [0, 1] for the emitted curve (Proposition 2)"; }
inline std::string rho_positive_statement() { return "rho(t) > 0 on [0, 1] for the emitted curve"; }
inline std::string interpolation_statement() {
    return std::string("the emitted curve meets the end points, end frames and initial tangent to within ") + interpolation_threshold_text +
           " (relative to the distances for points; the end frames as completed from the data: o = p/|p|, u projected, v = o x u, "
           "see data.evidence.frame_defect)";
}
inline std::string double_agreement_statement() {
    return "the double run returns the certified interpolants (same number, same degrees k, coefficients within 1e-06 of the emitted "
           "curves', relative to the largest)";
}
inline std::string joint_statement(std::size_t left) {
    return "segments " + std::to_string(left) + " and " + std::to_string(left + 1) +
           " meet with equal position and frame (exactly, in Q) and unit tangents within " + interpolation_threshold_text;
}
// audit: the same claims on the given curve
inline std::string audit_statement(const std::string& id) {
    if (id == "pythagorean") return "the control points are those of a P quartic r = A i A* (8), with A recovered exactly";
    if (id == "constraint-12") return "the given curve satisfies (12) exactly over Q";
    if (id == "omega-dot-o") return "the frame (13) of the given coefficients is rotation-minimizing: U' . V == 0 in Q[t]";
    if (id == "r-nonvanishing") return "|A(t)|^2 > 0 on [0, 1] for the given curve";
    if (id == "rho-positive") return "rho(t) > 0 on [0, 1] for the given curve";
    if (id == "interpolation")
        return std::string("the given curve meets the end points, end frames and initial tangent to within ") + interpolation_threshold_text +
               " (relative to the distances for points)";
    return "the given curve is one of the certified interpolants of the data up to a Moebius reparametrization t -> a t / ((1 - t) + "
           "a t): its frames match at 65 samples to 1e-06, and its rho the rho of (45)-(47) for that a";
}

/// The misses of the end data that `interpolation` bounds, in order.
inline constexpr const char* miss_names[8] = {"position_0", "position_1", "u_0", "v_0", "o_1", "u_1", "v_1", "tangent_0"};

/// The data-level branch points of the construction that double-agreement compares (the rest,
/// "rho_1 > 0 at k" and at k - 1, follow from k, which it compares itself).
inline constexpr const char* compared_decisions[6] = {branch_names[0], branch_names[1], branch_names[2],
                                                      branch_names[3], branch_names[4], branch_names[5]};

/// Why an audit's matches-interpolant is undecided when the Moebius factor is past its budget.
inline std::string moebius_beyond_reason() {
    return "the Moebius factor that would map the interpolant onto the curve has a^2 beyond 2^-512 .. 2^512, or the curve's rho "
           "and the interpolant's are of different degrees past the budget of their elevation to one degree (docs/trusted-base.md): "
           "not compared";
}

/// The methods: the arithmetic in which a decided claim is decided (an undecided claim has none).
inline constexpr const char* exact_rational = "exact-rational";
inline constexpr const char* exact_algebraic = "exact-algebraic";
inline constexpr const char* interval = "interval";

}  // namespace rmdf::format
