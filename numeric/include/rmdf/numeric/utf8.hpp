// UTF-8 for messages that quote input (input/utf8.cpp).
#pragma once

#include <string>

namespace rmdf {

/// The longest prefix of `s` of at most `max` bytes that ends on a UTF-8 character boundary (a
/// message quoting input is cut there, so that it stays valid UTF-8 and --json valid JSON).
std::string utf8_prefix(const std::string& s, std::size_t max);
/// `s` with every byte that is not part of a well-formed UTF-8 sequence replaced by '?'.
std::string utf8_clean(const std::string& s);
/// One line that a terminal shows as text: a line break becomes a space, every other control character
/// (C0, DEL, and C1 as UTF-8, U+0080..U+009F) '?' -- a key or a value of the input quoted in a message could
/// otherwise move the cursor, erase the line and print "certificate valid" over a rejection.
std::string terminal_line(const std::string& s);

}  // namespace rmdf
