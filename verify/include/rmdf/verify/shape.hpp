// The shape of a spline's motion, measured on its certificate's witness (annotations.shape and
// annotations.segments[j].deviations): the writer records these numbers and the checker measures
// them again from the verified witness curves, with this same code, and requires them equal to
// within shape_tolerance.  A report can then show them as checked: they are what the certified
// curves measure, not what someone wrote.  Measured in double on the exact curves' coefficients:
//   length, sweep: integrals of |rho'(t)| and |o'(t)| over each segment (8-point Gauss-Legendre on
//   [0, 1/2] and [1/2, 1], [0, 1/2] cut at t = 2^-m inside rho's boundary layer when k > 16, each
//   piece halved until its halves agree with it to 1e-12 of the whole); horizon_tilt (the largest
//   angle between u and the plane z = 0) and lowest_z: at t = q/64, q = 0..64, and those 2^-m, then
//   a golden-section search between the neighbours of each sample that is a local extreme of them
//   (at most 32 a curve); chord, great_circle: of the keys (the nodes' p; each angle atan2(|a x b|, a . b));
//   sweep_over_great_circle null when great_circle < 1e-6 (the keys' rounding decides it); deviation of a curve:
//   max |o(t) . n| the same way from the 65 samples q/64, n the unit normal of the plane of its
//   segment's p_i, p_f (the great circle, section 5).  An extreme narrower than the samples'
//   spacing, with no local extreme of the samples beside it, can still be missed.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rmdf/verify/json.hpp"

namespace rmdf {

/// A recorded measure must lie within this of the one measured here, relative to max(1, |value|) --
/// a length (length, chord, lowest_key_z, lowest_z, below_lowest_key) relative to max(chord, |value|),
/// the scene's own size, so that a scene of size 1e-200 is compared as one of size 1.
inline constexpr double shape_tolerance = 1e-9;

/// The shape measures of a spline's chosen witness curves (witness.segments, as a certificate holds
/// them) through the keys (each node's p, in double): an object of finite numbers, or null when
/// the motion is not measured (a segment without interpolant, a rho of degree above 2^40, a value that is not finite).
/// \throws std::invalid_argument when the witness does not read as such curves.
Jv shape_measures(const Jv& witness_segments, const std::vector<std::array<double, 3>>& keys);

/// The great-circle deviation of each curve of a segment's witness ({"curves": [...]}), p_i and p_f
/// the segment's end points: an array of numbers (empty when the directions of p_i, p_f are within
/// 1e-6 rad of the same or of the opposite: no plane their doubles fix).
Jv deviations(const Jv& witness_segment, const std::array<double, 3>& p_i, const std::array<double, 3>& p_f);

/// The number a measure holds (nlohmann's shortest text of a double), for both sides.
Jv measure_number(double x);

/// Whether `recorded` holds the measures of `derived` (the same keys, each number within
/// shape_tolerance of max(scale, |value|), a length of max(chord, |value|)); `why` says which differs.
bool same_measures(const Jv& recorded, const Jv& derived, std::string& why, double scale = 1);

}  // namespace rmdf
