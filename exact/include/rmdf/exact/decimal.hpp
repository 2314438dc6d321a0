// Decimal text of exact numbers, rounded in a stated direction: the one form in which a
// certificate writes a number that its checker re-derives (rmdf/verify/format.hpp).
//
// decimal_text(x, d, r) is the d-significant-digit decimal next to x in the direction r, written
// "m.mmmmmme+XX" ("0" for zero, and exactly x when x is such a decimal), so that two programs that
// know x exactly -- or enclose it tightly enough -- print the same text.  For a Lazy x the
// enclosures are refined until both ends round alike; a tie (x itself such a decimal) is
// settled by the exact value.  Never a guess: Lazy_undecidable when neither settles it.
#pragma once

#include <string>

#include "rmdf/exact/lazy.hpp"

namespace rmdf {

enum class Rounding {
    up,    ///< toward +infinity: an upper bound
    down,  ///< toward -infinity: a lower bound
    away,  ///< away from zero: |text| >= |x|, the sign kept
};

/// \pre digits in [1, 30].
std::string decimal_text(const Rational& q, int digits, Rounding r);
/// \throws Lazy_undecidable.
std::string decimal_text(const Lazy& x, int digits, Rounding r);

/// q rounded to the nearest binary number of `bits` significant bits (ties to even), exactly: how a
/// spline hands a segment's final direction to the next (proofs/ and verify/ alike).
Rational round_to_bits(const Rational& q, int bits);

/// The value of such a text (or of any decimal "d.ddd", "d.ddde-N", "0"), exactly; false when it is
/// not a decimal number.
bool decimal_value(const std::string& text, Rational& q);

}  // namespace rmdf
