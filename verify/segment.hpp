// One segment of a certificate, checked (private to verify/): its statement's facts derived
// (data_facts.hpp), its witness curves read and held to what the statement implies, and the
// complete list of claims a certificate must carry for it derived, field for field.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "curve.hpp"
#include "rmdf/input/input.hpp"
#include "rmdf/verify/data_facts.hpp"

namespace rmdf::verify_detail {

struct Segment_statement {
    Segment_input in;
    Rational tolerance;
    long long max_degree = 0;               ///< 0: no limit
    bool balanced = false;                  ///< the parametrization: balanced (else the paper's)
    std::string field = "statement.input";  ///< where a fault of the statement is reported
    bool spline = false;                    ///< a spline's segment: its witness also names the chosen curve
};

/// A spline's segment j > 0 starts where the previous chosen curve ends.
struct Pin {
    bool on = false;
    Ends prev;
};

struct Segment_result {
    std::vector<Curve> curves;  ///< the witness curves, A before B
    std::vector<Ends> ends;     ///< their end data
    Jv claims;                  ///< what the certificate must say: the derived claims
    std::string verdict;        ///< refuted if a claim is, else undecided if one is, else proved
    bool has_interpolant = false;
    bool double_agrees = false;  ///< annotations.double_agreement.agrees (false when there is none)
};

/// \param witness      the segment's witness: {"curves": [...], "refused": [...]}
/// \param ann          its annotations object, holding "double_run" (read strictly),
///                     "double_agreement" (derived from the double run and the witness: an
///                     annotation, no part of the verdict) and "enclosures" (checked for
///                     consistency; an array when there are curves)
/// Failures go to the reader, each naming its field under `wpath` (witness) or `apath` (annotations).
/// \throws Rejected (a failure that ends the check), Lazy_undecidable.
Segment_result check_segment(Reader& rd, const Segment_statement& st, const Pin& pin, const Jv& witness, const Jv& ann, const std::string& wpath,
                             const std::string& apath, std::vector<std::string>& checked);

/// A claim as the format writes it: id, statement, verdict, method (for a decided verdict only),
/// evidence.
Jv make_claim(const std::string& id, const std::string& statement, const std::string& verdict, const char* method, Jv evidence);
/// The overall verdict of a list of claims.
std::string overall(const Jv& claims);

/// The five claims on curves -- constraint-12, omega-dot-o, r-nonvanishing, rho-positive,
/// interpolation (against the data) -- with the segment's statements, or the audit's; `only_rho`:
/// rho-positive alone (an audited curve without A).
/// The turn of the frame claims of an audited curve by control points (data_facts.hpp: Frame_turn).
using Turn = Frame_turn;
/// The turn of the frame (u0, v0) at t = 0 that points u along the data's u_i in the image plane
/// (none when u_i is along o(0)).  \pre a Lazy_arena is current.
Turn turn_to_data(const Data_facts& facts, const VR& u0, const VR& v0);

/// `faults` (when given): for each curve, the first of these claims it refutes and why, or "".
/// `turn` (when given): the frame claims on the turned frame.  `open` (when given): for each curve,
/// the first claim the checker leaves undecided for it (a positivity beyond the exact stage), or "".
void curve_claims(const std::vector<Curve>& curves, const std::vector<Ends>& ends, const Data_facts& facts, bool audit, Jv& claims,
                  bool only_rho = false, std::vector<std::string>* faults = nullptr, const Turn* turn = nullptr,
                  std::vector<std::string>* open = nullptr);

/// Compares what a certificate says with what the checker derives: every key, every value;
/// each difference is a failure naming its path.
void compare(Reader& rd, const Jv& recorded, const Jv& derived, const std::string& path);

/// Reads one witness curve of a segment (A, W, rho, parametrization, rotation) exactly.
Curve read_curve(Reader& rd, const Jv& v, const std::string& path);

/// The exact text of a decided decimal (rmdf/exact/decimal.hpp) at the format's digits, up.
std::string up(const Lazy& x);
std::string up(const Rational& x);

}  // namespace rmdf::verify_detail
