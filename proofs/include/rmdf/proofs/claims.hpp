// The certifiers, one per claim.  Each claim id of a certificate names the file that proves it
// (proofs/<id>.cpp) and the function (prove_<id>, with '-' written '_'); the checker derives the
// same claims in verify/segment.cpp.  Statements, methods and thresholds are the format's
// (rmdf/verify/format.hpp); the curve claims take another statement for audits.
#pragma once

#include "rmdf/exact_core/core_exact.hpp"
#include "rmdf/exact/lazy.hpp"
#include "rmdf/proofs/certify.hpp"
#include "rmdf/verify/data_facts.hpp"

namespace rmdf {

/// The data of a segment as Lazy numbers, completed as the construction completes them
/// (complete_frame): what the claims that compare with the exact data use.  \pre a Lazy_arena is
/// current.  \throws Input_error as complete_frame does.
struct Lazy_data {
    Completed_frame<Lazy> initial, final_;
    Vec3<Lazy> p_i, p_f, t_unit;
};
Lazy_data lazy_data(const Segment_input& in, double tolerance);

/// data: o_f != o_i and c_i > 0 (the scheme's hypotheses), exactly; the given frames' defects.
Claim prove_data(const Exact_data& ex, const Lazy_data& data);
/// lemma-1: w, w x i, w1, w2, g_i x (w1 x w2) nonzero for each admissible beta (Lemma 1).
Claim prove_lemma_1(const Certified_construction& cc);
/// proposition-1, -3, -4: which case the data are in, whether its hypotheses hold, and its
/// conclusion (exactly one admissible beta) on the certified construction.
Claim prove_proposition_1(const Exact_data& ex, const Certified_construction& cc);
Claim prove_proposition_3(const Exact_data& ex, const Certified_construction& cc);
Claim prove_proposition_4(const Exact_data& ex, const Certified_construction& cc);
/// interpolants: how many interpolants the data admit, and that every one is in the certificate.
Claim prove_interpolants(const Certified_construction& cc, const std::vector<Rational_curve>& curves, const Certify_options& opt);
/// The Moebius factor the certified construction chose for branch b (1: the paper's).
Rational refused_factor(const Certified_construction& cc, int b);
/// constraint-12: (12) exactly over Q for each curve.
Claim prove_constraint_12(const std::vector<Rational_curve>& curves, const std::string& statement = "");
/// omega-dot-o: U' . V == 0 in Q[t] through (B* B')_i == 0 (docs/derivations.md, 6).
Claim prove_omega_dot_o(const std::vector<Rational_curve>& curves, const std::string& statement = "");
/// A rigorous bound of sup |u' . v| on [0, 1] and a value attained (within 2x), for a curve given by A, W.
nlohmann::json sup_abs_u_prime_dot_v(const QR (&A)[3], const QR (&W)[3]);
/// r-nonvanishing: |A(t)|^2 > 0 on [0, 1] (Proposition 2), exactly.
Claim prove_r_nonvanishing(const std::vector<Rational_curve>& curves, const std::string& statement = "");
/// rho-positive: rho(t) > 0 on [0, 1], exactly, and its degree k.
Claim prove_rho_positive(const std::vector<Rational_curve>& curves, const std::string& statement = "");
/// Enclosures of the misses of the end data by a curve: position_0, position_1 (relative to the
/// larger distance), u_0, v_0, o_1, u_1, v_1, tangent_0 (unit vectors), against the enclosed data p
/// (the emission's refinement loop).
std::array<Interval, 8> interpolation_misses(const End_jets& ends, const Prepared<Interval>& p);
/// The turn of rc's frame at t = 0 toward the data's u_i (rmdf/verify/data_facts.hpp: Frame_turn).
Frame_turn turn_to_data(const Rational_curve& rc, const Lazy_data& data);
/// The same misses as exact (Lazy) numbers (the frame turned by `turn`, when on).
std::array<Lazy, 8> interpolation_misses(const End_jets& ends, const Lazy_data& data, const Frame_turn& turn = {});
/// interpolation: each miss rounded up, against the format's threshold.  `ends`, when given, holds
/// end_jets of each curve (the emission has them already).
Claim prove_interpolation(const std::vector<Rational_curve>& curves, const Lazy_data& data, const std::string& statement = "",
                          const Frame_turn& turn = {}, const std::vector<End_jets>* ends = nullptr);
/// double-agreement: the double run found the emitted interpolants (count, k, coefficients).
/// \param certified  the certified construction's decisions (its data-level branch points)
Claim prove_double_agreement(const Exact_data& ex, const Decision_log& certified, const std::vector<Rational_curve>& curves, const Double_run& d);

/// A claim that needs the certified construction, which stayed undecided.
Claim undecided_for_construction(const std::string& id, const std::string& statement, const Certified_construction& cc);

/// The largest |component| of a rational vector.
Rational max_abs(const VR& v);

}  // namespace rmdf
