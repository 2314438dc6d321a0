// The certificate writer: the JSON of a certification, of a spline's and of an audit
// (documented in reports/CERTIFICATE.md).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <array>

#include "rmdf/verify/verify.hpp"
#include "rmdf/numeric/interval.hpp"
#include "rmdf/numeric/vec3.hpp"

namespace rmdf {

struct Certificate;
struct Certify_options;
struct Segment_input;
struct Double_run;
struct Certified_construction;
struct Rational_curve;

/// The JSON of a certification: verdict, claims, curves, stages, enclosures, double_run.
nlohmann::json certificate_json(const Certificate& c);
/// Its sections: the double run's values, the enclosures of the true interpolants, one curve.
nlohmann::json double_run_json(const Double_run& d);
nlohmann::json enclosures_json(const Certified_construction& cc);
nlohmann::json curve_json(const Rational_curve& c);
struct Exact_rho;
/// rho as {"k", "rho0", "rho1", "rhof"} (the compact form), or {"bernstein": [...]}.
nlohmann::json rho_json(const Exact_rho& r);

/// The certificate file, version 2 (version 1 stored rho as its list of Bernstein coefficients;
/// verify reads both).  `given_text` is the input file as read.  The same input gives the same
/// bytes (no times, no paths, sorted keys).
nlohmann::json certificate_file(const Certificate& c, const std::string& given_text, const Segment_input& in,
                              const Certify_options& opt);

/// A G1 spline: each segment certified (segment j + 1 starting with the exact final
/// unit direction of segment j's emitted curve, as rationals, and pinned to its end),
/// the interpolant of each segment chosen by the least great-circle deviation (double
/// evaluation of the exact curves), and the joints: position and frame continuity
/// exactly in Q, tangent continuity by a certified bound.
struct Spline_input;
/// The spline certificate: {"format": "rmdf-spline-certificate", "version": 1,
/// "segments": [certificate v1 ...], "chosen": [...], "joints": [claims], "verdict"}.
nlohmann::json certify_spline(const Spline_input& in, const Certify_options& opt);
/// `rmdf audit`: a curve computed elsewhere, given as {"A": [[w,x,y,z] x3], "W"?: [...],
/// "rho": [...], "frame": "standard" (with "rotation_quaternion": [w,x,y,z], user = R(q), or
/// "rotation_matrix": rows, exactly or nearly orthogonal) or "user"}, every number exact (a
/// JSON number or a rational expression).  The claims (12), omega . o (with a rigorous bound
/// of sup |omega . o|), |A|^2 > 0, rho > 0, the interpolation misses and the match with the
/// certified interpolants, in a certificate of the same schema (verified by `rmdf verify`).
/// Or {"control_points": [5 x [x,y,z]], "rho": [...]}: A is recovered exactly over Q(i)
/// (exact/recover.hpp) and turned so that u(0) = u_i, and then the same claims are made
/// (claim "pythagorean" first); when no A exists (|r|^2 not a square in Q[t]) the claim is
/// refuted, when A is not rational it is undecided, and the claims that need A are
/// undecided.  \throws Input_error naming the field.
nlohmann::json audit_curve(const std::string& data_text, const nlohmann::json& curve, const Certify_options& opt);

}  // namespace rmdf
