// The audited curve of `rmdf audit`: how the statement's curve text reads (the same for the
// certifier, proofs/audit.cpp, and the checker, verify/audit.cpp).
//
// {"A": [[w,x,y,z] x3], "W"?: [...], "rho": R, "frame": "standard" (with "rotation_quaternion":
// [w,x,y,z], user = R(q) x = q x q*/|q|^2 of the standard coordinates, or "rotation_matrix": rows)
// or "user"}, every number exact (a JSON number, read as the decimal it spells, or a rational
// expression); or {"control_points": [5 x [x,y,z]], "rho": R} in the user's coordinates (A is then
// recovered by the certifier, exact/recover.hpp, and checked).  R is the list of rho's Bernstein
// coefficients (2 to max_listed + 1; two are elevated to degree 2) or the compact form of
// (45)-(47), {"k", "rho0", "rho1", "rhof"}.  A rotation matrix orthogonal only to within the
// tolerance is accepted: the curve audited is then that of R(q), q from Shepperd's table.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmdf/exact/quaternion_poly.hpp"

namespace rmdf {

struct Audited_curve {
    bool by_control_points = false;
    QR A[3], W[3];  ///< (9), (14) in the standard frame (by_control_points: none)
    bool W_given = false;
    QR q{1, 0, 0, 0};  ///< the rotation to the user's coordinates
    bool from_matrix = false;
    Rational matrix_defect, matrix_distance;  ///< max |M M^T - I| and max |R(q) - M|, exactly
    VR control_points[5];                     ///< by_control_points
    // rho: the compact form (list empty) or the listed Bernstein coefficients
    mpz_class k = 2;
    Rational rho0, rho1, rhof;
    std::vector<Rational> rho_list;
    static constexpr std::size_t max_listed = 64;
    /// The bits of one number of the curve, numerator and denominator (a budget: the exact claims on
    /// a curve of 10,000-bit numbers took seconds; docs/trusted-base.md).
    static constexpr std::size_t max_number_bits = 4096;
    /// The bits of A, W (when given) and q as integers over one denominator each (integer_bits: the lcm of a
    /// quaternion's or a coefficient list's denominators times its numbers), summed: the exact claims' work
    /// grows with them, and twelve independent 4,000-bit numbers in A (15 KB) took the checker 24-28 s (the
    /// sixteenth red team's R2), where one common denominator of 2,000 bits takes 2 s.
    static constexpr std::size_t max_integer_bits = 4096;
    /// The bits of all the numbers of A, W (when given) and q, numerators and denominators, summed: twelve 4,080-bit
    /// integers in A passed max_integer_bits and took the checker 5.3 s, 7.4 s with 65 long rho coefficients (the
    /// seventeenth red team's R2c).  Twelve doubles hold at most 13,000 bits, a curve under a Moebius factor near
    /// its budget (2^-512 .. 2^512, audit.cpp) about 24,000; at this budget, with rho's 65 coefficients of 600
    /// digits, audit 3.3 s and the checker 2.2 s of CPU at a load of 6.  The same budget holds for rho's listed
    /// coefficients on their own: 65 of 2,030 bits beside A at its budget took rmdf audit 6.8 s (the eighteenth
    /// red team's R2d).
    static constexpr std::size_t max_total_bits = 24576;
};

/// \throws Input_error naming the field ("curve.A[1][2]", "curve.rotation_matrix", ...).
Audited_curve read_audited_curve(const nlohmann::json& curve, double tolerance);
/// The same from the curve file's text (parsed keeping every number's text).
Audited_curve read_audited_curve(const std::string& curve_text, double tolerance);

/// The audited curve as the section "parsed" of an audit certificate holds it, every number exact
/// ("p/q"): A, W (derived from A by (14) when not given), the rotation (and, from a matrix, its
/// orthogonality defect and the distance max |R(q) - M|), rho; or the control points and rho.
nlohmann::json parsed_json(const Audited_curve& c);

}  // namespace rmdf
