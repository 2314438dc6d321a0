// UTF-8 for messages that quote input (input/utf8.cpp).
#pragma once

#include <string>

namespace rmdf {

/// The longest prefix of `s` of at most `max` bytes that ends on a UTF-8 character boundary (a
/// message quoting input is cut there, so that it stays valid UTF-8 and --json valid JSON).
std::string utf8_prefix(const std::string& s, std::size_t max);
/// `s` with every byte that is not part of a well-formed UTF-8 sequence replaced by '?'.
std::string utf8_clean(const std::string& s);

}  // namespace rmdf
