// Certification of one segment: every claim proved, refuted or undecided, with
// the method that decided it and its evidence.
//
// Pipeline ("filter, then escalate"; proofs/pipeline.cpp):
//  1. the double run (what an ordinary implementation computes);
//  2. the data-level predicates decided exactly (exact_data(): shallow forms);
//  3. the construction over intervals (MPFI) at 64, 128, 256, 512, 1024 bits,
//     each undecided branch point escalating to the next precision, then to the
//     construction over CORE::Expr (signs only, in a child process with a time
//     budget) (proofs/certified_construction.cpp);
//  4. the emitted rational curve of each certified interpolant (docs/derivations.md, 7),
//     checked exactly over Q (proofs/emit.cpp);
//  5. the claims, one certifier per claim, each in the file named by its claim id
//     (proofs/<id>.cpp, declared in rmdf/claims.hpp).
// The certificate's serialization (JSON) lives in reports/.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmdf/input/exact_input.hpp"
#include "rmdf/numeric/predicates.hpp"
#include "rmdf/proofs/rational_curve.hpp"

namespace rmdf {

enum class Verdict { proved, refuted, undecided };
const char* to_string(Verdict v);

struct Claim {
    std::string id;         ///< "data", "lemma-1", "proposition-1", ...
    std::string statement;  ///< what is claimed, in words
    Verdict verdict = Verdict::undecided;
    std::string method;  ///< "exact-rational", "exact-algebraic", "interval"
    nlohmann::json evidence = nlohmann::json::object();
};

struct Certify_options {
    double tolerance = 1e-5;  ///< frame checks, as for construct
    Parametrization parametrization = Parametrization::paper;
    long max_degree = 0;       ///< refuse (leave out, with the reason) an interpolant whose rho needs a larger k (0: none)
    double exact_seconds = 3;  ///< time budget of the CORE stage, in total for the certification (each child gets what is left)
    /// (set by certify(): when the CORE stage's budget runs out, steady_clock seconds; 0 before)
    double core_deadline = 0;
    /// When set (splines), every emitted curve starts exactly where this one ends:
    /// its rotation quaternion becomes q B(1) (-i) and its rho_0 the other's rho_k, so that
    /// position and frame are continuous in Q; the claims are made on the pinned curves.
    const Rational_curve* pin_start = nullptr;
};

/// What is left of the CORE stage's budget (exact_seconds from the start of the certification), at
/// least 0.1 s so that a child can say why it stopped.
double core_budget(const Certify_options& opt);

/// Step 1: what an ordinary implementation computes (the construction in double).
struct Double_run {
    Prepared<double> p;
    Construction<double> c;
    Data_predicates<double> predicates;
    /// Empty, or why the double run failed on data that are valid exactly (e.g. o_f rounds to o_i
    /// in double when the exact data are 1e-30 apart); c is then empty.
    std::string failure;
};
/// \throws Input_error for bad input (the same errors as `rmdf construct`).
Double_run run_double(const Segment_input& in, const Certify_options& opt);

/// Steps 2-3: the certified interval construction, exposed for `construct --arith interval`.
struct Certified_construction {
    unsigned digits10 = 0;  ///< precision of the run that succeeded
    Prepared<Interval> p;
    Construction<Interval> c;
    nlohmann::json stages;  ///< every attempt: stage, digits, result, where it stayed undecided
    bool decided = false;   ///< false: some branch point stayed undecided (see stages)
    std::string undecided_at;
    Undecided_reason undecided_reason = Undecided_reason::data_sign;  ///< what kind of branch point (the escalation's choice)
};
Certified_construction certified_construction(const Segment_input& in, const Certify_options& opt, const Decision_log& known);
/// The construction options that certification uses.
Construct_options construct_options(const Certify_options& opt);

struct Certificate {
    std::vector<Claim> claims;
    std::vector<Rational_curve> curves;                  ///< the emitted exact curves, A before B
    nlohmann::json stages;                               ///< how the data and the construction were decided
    std::optional<Double_run> double_run;                ///< step 1 (absent in an audit)
    std::optional<Certified_construction> construction;  ///< steps 2-3: the enclosures (absent in an audit)
    Decision_log data_decisions;                         ///< step 2: the data-level decisions, exactly
    /// Whether the double run found the certified interpolants: an annotation, not a claim (the
    /// double run is recorded, not proved), so it has no part in overall(); absent when the data
    /// claim does not hold.  (Its verdict reads proved: agrees, refuted: disagrees.)
    std::optional<Claim> double_agreement;
    Verdict overall() const;
};

/// \throws Input_error for bad input (as construct does); never for undecided claims.
Certificate certify(const Segment_input& in, const Certify_options& opt);

/// The same at one precision, taking every decision from `decisions` (a complete log: no
/// branch point is undecided then) -- a finer enclosure of a certified construction.
Certified_construction certified_construction_at(const Segment_input& in, const Certify_options& opt, const Decision_log& decisions, unsigned digits);

/// Step 4: the emitted curves of a certified construction (docs/derivations.md, 7; proofs/emit.cpp), pinned
/// to the end of opt.pin_start when it is set, rounded finely enough that they interpolate the
/// data to within the format's threshold (rmdf/verify/format.hpp).  Each refinement is recorded in `stages`;
/// `ends`, when given, receives end_jets of each emitted curve.
std::vector<Rational_curve> emit_curves(const Certified_construction& cc, const Segment_input& in, const Certify_options& opt,
                                        nlohmann::json* stages = nullptr, std::vector<End_jets>* ends = nullptr);

/// Pins c to start where prev ends (see Certify_options::pin_start).
void pin_to_end_of(Rational_curve& c, const Rational_curve& prev);

}  // namespace rmdf
