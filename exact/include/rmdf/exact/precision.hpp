// The precision schedule of the exact stage, in one place: the decimal digits at which an
// enclosure is tried before exact arithmetic, and the bounds that keep a hostile input from
// exhausting time or memory (docs/trusted-base.md states them).  Filter, then escalate: a sign is
// tried at each digit count of `filter`; where the operands are large (an enclosure wide in
// absolute terms) the digits are raised to what their magnitude needs; only then is the exact
// tower (quadratic_tower.hpp) asked, within its own work limit.  Past any bound the answer is
// Lazy_undecidable -- the checker's "cannot verify", the certifier's "undecided" -- never a guess.
#pragma once

#include <algorithm>
#include <cmath>

namespace rmdf::precision {

/// The filter: decimal digits of the enclosures tried in turn.
inline constexpr unsigned filter[] = {20, 40, 80, 160, 320};
inline constexpr unsigned filter_last = 320;

/// A sign whose enclosure at `likely_zero_digits` holds 0 and is narrower than `likely_zero_width`
/// (operands of ordinary size: the width is about 10^-digits of them) is asked of the exact tower
/// before the filter's higher precisions, which cannot settle an exact zero; if the tower cannot
/// answer, the filter goes on.
inline constexpr unsigned likely_zero_digits = 40;
inline constexpr double likely_zero_width = 1e-30;

/// After the exact tower has passed its limit: the digits that settle a nonzero sign far below its
/// operands (a value of 1e-600 among operands of size 1).
inline constexpr unsigned deep[] = {640, 1280, 2560, 5120};

/// The digits of the interval runs that take exactly decided signs (after the Lazy or CORE stage):
/// data near a pole need more digits for finite enclosures of the solution (q of (46) divides by a
/// nearly vanishing c_i).
inline constexpr unsigned after_exact[] = {40, 160, 320, 640, 1280, 2560, 5120, 10240};

/// The digits of the enclosures of the data-level predicates (and of the interval reading of the
/// data when the double run fails).
inline constexpr unsigned data_predicates = 40;

/// An escalation of its own (a decimal rounding that stays on a boundary, the minimum of a rho,
/// the refinement of an emitted curve): the digits double from `first` while at most `last`.
inline constexpr unsigned next(unsigned digits) { return 2 * digits; }
inline constexpr unsigned rounding_last = 20480;  ///< decimal rounding (rmdf/exact/decimal.hpp)
inline constexpr unsigned minimum_last = 1280;    ///< the minimum of a rho of (45)-(47), the emission's refinement

/// The most decimal digits any enclosure may be asked for (about 332,000 bits: an evaluation of a
/// data-level expression at this precision takes milliseconds).
inline constexpr unsigned max_digits = 100000;

/// The digits needed to know a value of magnitude 10^log10_magnitude to `after` digits after the
/// point (0 when beyond max_digits: the caller then goes exact or gives up).
inline unsigned for_magnitude(double log10_magnitude, unsigned after) {
    const double d = std::max(0.0, log10_magnitude) + after + 10;
    if (!(d <= max_digits)) return 0;
    return std::max(filter[0], static_cast<unsigned>(std::ceil(d)));
}

}  // namespace rmdf::precision
