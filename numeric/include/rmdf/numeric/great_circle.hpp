// Whether two keys' directions from the object fix a great circle, decided once for the spline's pick
// (spline.hpp: the interpolant of least great-circle deviation) and the checker's shape measures
// (verify/shape.cpp: the deviations and the sweep's ratio to the great circle), so that both decide alike.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace rmdf::great_circle {

using D3 = std::array<double, 3>;

/// Keys' directions closer than this (rad; or as close to opposite) fix no plane, nor a great circle shorter
/// than it a ratio: their rounding to double (1e-16 of each) turns the plane's normal by 1e-16 / angle, past the
/// checker's shape tolerance (the fourteenth and fifteenth red teams' A1 and P1).
constexpr double least_angle = 1e-6;

inline double dot(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
/// |a| without underflow or overflow of |a|^2 (a scene scaled by 1e-200 or 1e200 measures as it would
/// at size 1): the scaled form (std::hypot) runs only where a . a leaves the normal range.
inline double len(const D3& a) {
    const double n2 = dot(a, a);
    if (n2 > 0x1p-1000 && n2 < 0x1p1000) return std::sqrt(n2);
    return std::hypot(a[0], a[1], a[2]);
}
inline D3 unit(const D3& a) {
    const double l = len(a);
    return {a[0] / l, a[1] / l, a[2] / l};
}
/// a b - c d to within about an ulp of the result (Kahan's difference of products: the rounding error of
/// c d recovered by an fma): for keys nearly opposite or nearly the same direction a x b cancels, and the
/// plain products left it wrong by 1e-16 / sin(angle) (the eleventh red team's deviations 5e-7 off)
inline double dop(double a, double b, double c, double d) {
    const double w = c * d;
    return std::fma(a, b, -w) + std::fma(-c, d, w);
}
inline D3 cross(const D3& a, const D3& b) { return D3{dop(a[1], b[2], a[2], b[1]), dop(a[2], b[0], a[0], b[2]), dop(a[0], b[1], a[1], b[0])}; }

/// Whether the directions of the keys a and b fix a great circle: both nonzero, and the sine of their angle
/// |a/|a| x b/|b|| at least least_angle (neither within it of the same nor of the opposite direction).
inline bool fixed_by(const D3& a, const D3& b) { return len(a) > 0 && len(b) > 0 && len(cross(unit(a), unit(b))) >= least_angle; }

/// How far a motion dips below its lowest key, lowest_key - lowest, where that exceeds the shape's rounding: a
/// key's own height evaluated again comes out an ulp below it, and the double motion and the certified curves
/// differ by rounding (1e-12 of the keys' size: certify warned of a 1.63e-12 dip that rmdf spline called 0).  One
/// rule for rmdf spline's shape (motion_choice.cpp) and the checker's (verify/shape.cpp), within the checker's
/// shape tolerance 1e-9 of the keys' size (their mean distance, or the lowest key's height).
inline double dip_below(double lowest_key, double lowest, double mean_distance) {
    const double d = lowest_key - lowest;
    return d > 1e-9 * std::max(mean_distance, std::abs(lowest_key)) ? d : 0.0;
}

}  // namespace rmdf::great_circle
