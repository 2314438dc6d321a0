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
