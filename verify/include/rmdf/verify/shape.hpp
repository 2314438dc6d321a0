// The shape of a spline's motion, measured on its certificate's witness (annotations.shape and
// annotations.segments[j].deviations): the writer records these numbers and the checker measures
// them again from the verified witness curves, with this same code, and requires them equal to
// within shape_tolerance.  A report can then show them as checked: they are what the certified
// curves measure, not what someone wrote.  Measured in double on the exact curves' coefficients:
//   length, sweep: integrals of |rho'(t)| and |o'(t)| over each segment (16-point Gauss-Legendre,
//   8 points on each half); horizon_tilt (the largest angle between u and the plane z = 0),
//   lowest_z: at t = q/64, q = 0..64, of each segment; chord, great_circle: of the keys (the nodes'
//   p); deviation of a curve: max |o(t) . n| at the same 65 samples, n the unit normal of the plane
//   of its segment's p_i, p_f (the great circle, section 5 of the paper).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rmdf/verify/json.hpp"

namespace rmdf {

/// A recorded measure must lie within this of the one measured here, relative to max(1, |value|).
inline constexpr double shape_tolerance = 1e-9;

/// The shape measures of a spline's chosen witness curves (witness.segments, as a certificate holds
/// them) through the keys (each node's p, in double): an object of finite numbers, or null when
/// the motion is not measured (a rho of degree above 2^40, or a value that is not finite).
/// \throws std::invalid_argument when the witness does not read as such curves.
Jv shape_measures(const Jv& witness_segments, const std::vector<std::array<double, 3>>& keys);

/// The great-circle deviation of each curve of a segment's witness ({"curves": [...]}), p_i and p_f
/// the segment's end points: an array of numbers (empty when p_i, p_f are parallel).
Jv deviations(const Jv& witness_segment, const std::array<double, 3>& p_i, const std::array<double, 3>& p_f);

/// The number a measure holds (nlohmann's shortest text of a double), for both sides.
Jv measure_number(double x);

/// Whether `recorded` holds the measures of `derived` (the same keys, each number within
/// shape_tolerance); `why` says which differs.
bool same_measures(const Jv& recorded, const Jv& derived, std::string& why);

}  // namespace rmdf
