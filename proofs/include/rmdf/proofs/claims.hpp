// The certifiers, one per claim.  Each claim id of a certificate names the file that
// proves it (proofs/<id>.cpp) and the function (prove_<id>, with '-' written '_'); the
// checker that re-derives it is check_<id> in verify/verify.cpp.
#pragma once

#include "rmdf/proofs/certify.hpp"
#include "rmdf/exact/core_exact.hpp"

namespace rmdf {

/// What a curve claim may compare the emitted curves with: in `certify` the enclosures of the
/// true interpolants (curves[n] is the emitted curve of certified->c.solution[n]) and the double
/// run; in `audit` neither.
struct Curve_sources {
    const Certified_construction* certified = nullptr;
    const Double_run* double_run = nullptr;
};

/// data: o_f != o_i and c_i > 0 (the scheme's hypotheses), exactly; the frames' defect.
Claim prove_data(const Exact_data& ex, const Double_run& d);
/// lemma-1: w, w x i, w1, w2, g_i x (w1 x w2) nonzero for each admissible beta (Lemma 1).
Claim prove_lemma_1(const Certified_construction& cc);
/// proposition-1, -3, -4: which case the data are in, whether its hypotheses hold, and its
/// conclusion (exactly one admissible beta) on the certified construction.
Claim prove_proposition_1(const Exact_data& ex, const Certified_construction& cc);
Claim prove_proposition_3(const Exact_data& ex, const Certified_construction& cc);
Claim prove_proposition_4(const Exact_data& ex, const Certified_construction& cc);
/// interpolants: how many interpolants the data admit, and that every one is in the certificate.
Claim prove_interpolants(const Certified_construction& cc, const std::vector<Rational_curve>& curves, const Certify_options& opt);
/// constraint-12: (12) exactly over Q for each curve.
Claim prove_constraint_12(const std::vector<Rational_curve>& curves, const Curve_sources& src = {});
/// omega-dot-o: U' . V == 0 in Q[t] through (B* B')_i == 0 (MATH-NOTES 6).
Claim prove_omega_dot_o(const std::vector<Rational_curve>& curves, const Curve_sources& src = {});
/// r-nonvanishing: |A(t)|^2 > 0 on [0, 1] (Proposition 2), exactly.
Claim prove_r_nonvanishing(const std::vector<Rational_curve>& curves);
/// rho-positive: rho(t) > 0 on [0, 1], exactly; whether k is the least degree.
Claim prove_rho_positive(const std::vector<Rational_curve>& curves, const Curve_sources& src = {});
/// Enclosures of the misses of the end data by a curve: position_0, position_1 (relative to the
/// larger distance), u_0, v_0, o_1, u_1, v_1, tangent_0 (unit vectors), against the enclosed data p.
std::array<Interval, 8> interpolation_misses(const Rational_curve& rc, const Prepared<Interval>& p);
/// interpolation: certified upper bounds of the misses of the end data, against the threshold.
Claim prove_interpolation(const std::vector<Rational_curve>& curves, const Certified_construction& cc,
                          const Certify_options& opt);
/// double-agreement: the double run found the certified interpolants (proved difference: refuted).
Claim prove_double_agreement(const Exact_data& ex, const Certified_construction& cc, const Double_run& d);

/// A claim that needs the certified construction, which stayed undecided.
Claim undecided_for_construction(const std::string& id, const std::string& statement, const Certified_construction& cc);

}  // namespace rmdf
