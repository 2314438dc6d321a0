// The certificate writer: the JSON of a certification, of a spline's and of an audit
// (documented in reports/CERTIFICATE.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmdf/input/input.hpp"
#include "rmdf/numeric/motion_choice.hpp"

#include <array>

#include "rmdf/verify/verify.hpp"
#include "rmdf/numeric/interval.hpp"
#include "rmdf/numeric/vec3.hpp"

namespace rmdf {

struct Certificate;
struct Claim;
struct Certify_options;
struct Segment_input;
struct Double_run;
struct Certified_construction;
struct Rational_curve;

/// The sections of a certificate (reports/CERTIFICATE.md): the claims, the double run's values and
/// the enclosures of the true interpolants (annotations), one emitted curve, a segment's witness
/// (its curves, and the branches refused by max_degree with their Moebius factor), the options
/// and the parsed input (the statement).
nlohmann::json claims_json(const std::vector<Claim>& claims);
nlohmann::json double_run_json(const Double_run& d);
/// Empty, or why the double run's values cannot be recorded (a value that overflowed): the
/// certifier then treats the run as failed, as the annotation records it.
std::string double_run_overflow(const Double_run& d);
nlohmann::json enclosures_json(const Certified_construction& cc);
/// {"statement", "agrees", "evidence"}, or null (an annotation: see Certificate::double_agreement).
nlohmann::json double_agreement_json(const std::optional<Claim>& d);
nlohmann::json curve_json(const Rational_curve& c);
nlohmann::json witness_json(const Certificate& c);
nlohmann::json options_json(const Certify_options& opt);
nlohmann::json parsed_json(const Segment_input& in);
struct Exact_rho;
/// rho as {"k", "rho0", "rho1", "rhof"} (the compact form), or {"bernstein": [...]}.
nlohmann::json rho_json(const Exact_rho& r);
/// What wrote the certificate.
nlohmann::json toolkit_json();

/// Completes a certificate: its digests, as the checker derives them.
void seal(nlohmann::json& cert);

/// The certificate file of a segment (format version 4).  `given_text` is the input file as read.
/// The same input gives the same bytes (no times, no paths, sorted keys).
nlohmann::json certificate_file(const Certificate& c, const std::string& given_text, const Segment_input& in, const Certify_options& opt);

/// A G1 spline: each segment certified (segment j + 1 starting with the exact final
/// unit direction of segment j's emitted curve, as rationals, and pinned to its end),
/// the interpolant of each segment chosen by the least great-circle deviation (double
/// evaluation of the exact curves), and the joints: position and frame continuity
/// exactly in Q, tangent continuity by a certified bound.
/// The spline certificate (kind "spline"): the spline's statement (the input as given), the
/// witness (rmdf's choice of the free parameters, each segment's curves and the one chosen), the
/// segments' claims, the joints, and the annotations (each segment's double run, the motion's shape).
/// `resolved` is `in` with the free parameters filled from `choice` (rmdf/input/input.hpp); where
/// two interpolants are admissible segment j takes the one labelled labels[j] when given, else the
/// one of least great-circle deviation.
nlohmann::json certify_spline(const std::string& given_text, const Spline_input& in, const Spline_input& resolved,
                              const std::optional<Spline_choice>& choice, const std::vector<char>& labels, const Certify_options& opt);
/// A spline with nothing free.  \throws Input_error when `in` leaves a roll or t_i to rmdf.
nlohmann::json certify_spline(const std::string& given_text, const Spline_input& in, const Certify_options& opt);
/// witness.choice: {"t_i": null or [x, y, z], "frames": [{"node", "u", "v"}]} (decimal text).
nlohmann::json choice_json(const std::optional<Spline_choice>& c);
/// annotations.shape: the measures of Motion_shape (rmdf/numeric/motion_choice.hpp).
nlohmann::json shape_json(const Motion_shape& s);
/// `rmdf audit`: a curve computed elsewhere (its text: rmdf/verify/audit_curve.hpp), certified as
/// a certificate of kind "audit": (12), omega . o, |A|^2 > 0, rho > 0, the interpolation misses,
/// and whether it is one of the certified interpolants of the data (the reference, certified here
/// and recorded in the certificate).  By control points, A is recovered exactly over Q(i)
/// (exact/recover.hpp) and turned so that u(0) = u_i (claim "pythagorean" first); when no A exists
/// the claim is refuted, when A is not rational it is undecided, and the claims that need A are
/// undecided.  \throws Input_error naming the field.
nlohmann::json audit_curve(const std::string& data_text, const std::string& curve_text, const Certify_options& opt);

}  // namespace rmdf
