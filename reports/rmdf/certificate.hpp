// Certificate file, version 1 (documented in reports/CERTIFICATE.md and
// reports/certificate-v1.schema.json), and its independent checker.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <array>

#include "rmdf/expr.hpp"
#include "rmdf/interval.hpp"
#include "rmdf/vec3.hpp"

namespace rmdf {

struct Certificate;
struct Certify_options;
struct Segment_input;
struct Double_run;
struct Certified_construction;
struct Rational_curve;

/// Canonical exact text of an input expression: "p/q" when rational, else the
/// fully parenthesised tree with every number as "p/q".
std::string canonical(const Expr& e);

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

/// SHA-256 digests of every section (and of each claim).  They make any edit
/// visible; they prove nothing by themselves (anyone can recompute them), which
/// is why verify also re-derives every mathematical claim it can.
nlohmann::json section_digests(const nlohmann::json& cert);

/// The end data of a curve (user's coordinates, exact): rho(0), rho(1), u(0), v(0),
/// o(1), u(1), v(1) and rho'(0).
struct End_data {
    Vec3<Rational> p0, p1, u0, v0, o1, u1, v1, t0;
};
/// Enclosures (at the current interval precision) of its misses of the exact data:
/// position_0, position_1 (relative to max(d_i, d_f)), u_0, v_0, o_1, u_1, v_1 (against the
/// completed frames), tangent_0 (unit tangent against t_i/|t_i|).
std::array<Interval, 8> end_data_misses(const Segment_input& in, const End_data& e);
inline const char* const end_data_names[8] = {"position_0", "position_1", "u_0", "v_0", "o_1", "u_1", "v_1", "tangent_0"};

struct Verification {
    std::vector<std::string> failures;  ///< each names the field ("curves[0].W[1][2]: ...")
    std::vector<std::string> checked;   ///< what was re-derived and agreed
    std::vector<std::string> recorded;  ///< what is recorded and not re-derived (checked for consistency at most)
    std::string signer;                 ///< the hex public key of a valid signature, when signed
    bool ok() const { return failures.empty(); }
};

/// Checks a certificate with a small trusted base: the input reader, exact
/// rational arithmetic and outward-rounded intervals.  It does not use the
/// construction: it re-derives (12), U' . V == 0 (in its degree-15 form),
/// positivity of |A|^2 and rho, W from A, the interpolation bounds, the input
/// parse, the overall verdict and the digests.
Verification verify_certificate(const std::string& text);
/// The same, and the certificate must carry a valid Ed25519 signature by the key of the PEM file
/// `trusted_key_pem` (a forged certificate can recompute the digests, not the signature).
Verification verify_certificate(const std::string& text, const std::string& trusted_key_pem);

/// A G1 spline: each segment certified (segment j + 1 starting with the exact final
/// unit direction of segment j's emitted curve, as rationals, and pinned to its end),
/// the interpolant of each segment chosen by the least great-circle deviation (double
/// evaluation of the exact curves), and the joints: position and frame continuity
/// exactly in Q, tangent continuity by a certified bound.
struct Spline_input;
/// The spline certificate: {"format": "rmdf-spline-certificate", "version": 1,
/// "segments": [certificate v1 ...], "chosen": [...], "joints": [claims], "verdict"}.
nlohmann::json certify_spline(const Spline_input& in, const Certify_options& opt);
/// Checks each segment's certificate and re-derives the joints; with `trusted_key_pem`, the spline
/// certificate must be signed by that key.
Verification verify_spline_certificate(const nlohmann::json& cert, const std::string& trusted_key_pem = "");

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

/// A self-contained HTML report (inline SVG figures as in the paper's Figures 1-3).
std::string html_report(const nlohmann::json& cert);
/// The same as Markdown (the figures as inline SVG).
std::string markdown_report(const nlohmann::json& cert);

}  // namespace rmdf
