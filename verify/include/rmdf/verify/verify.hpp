// The independent checker of certificates (verify/): what it re-derives and how it reports.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmdf/input/expr.hpp"
#include "rmdf/input/input.hpp"
#include "rmdf/numeric/interval.hpp"
#include "rmdf/numeric/vec3.hpp"

namespace rmdf {

/// Canonical exact text of an input expression: "p/q" when rational, else the
/// fully parenthesised tree with every number as "p/q".
std::string canonical(const Expr& e);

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

/// A spline certificate: checks each segment's certificate and re-derives the joints; with `trusted_key_pem`, the spline
/// certificate must be signed by that key.
Verification verify_spline_certificate(const nlohmann::json& cert, const std::string& trusted_key_pem = "");

}  // namespace rmdf
