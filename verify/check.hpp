// What the kinds of certificate share (private to verify/): the statement's options and input,
// the parsed section, the annotations every kind holds, and the checks of the other kinds.
#pragma once

#include <string>

#include "segment.hpp"
#include "rmdf/verify/verify.hpp"

namespace rmdf::verify_detail {

/// statement.options: {"tolerance": decimal text, "max_degree": integer, "parametrization": "paper" | "balanced"}.
Segment_statement read_options(Reader& rd, const Jv& statement, const std::string& path);
/// The recorded digests against the sections' own, an edited section named as such.
void compare_digests(Reader& rd, const Jv& recorded, const Jv& derived);
/// statement.<key>: a text of at most 4 MiB (the reader's limit for input files).
std::string read_input_text(Reader& rd, const Jv& statement, const std::string& path, const char* key);
/// The parsed section of a segment: each coordinate's canonical exact text.
Jv parsed_of(const Segment_input& in);
void check_toolkit(Reader& rd, const Jv& v, const std::string& path);
void check_stages(Reader& rd, const Jv& v, const std::string& path);

/// "n signs decided in the exact tower" (1 sign).
inline std::string exact_signs_text(long n) { return std::to_string(n) + (n == 1 ? " sign" : " signs") + " decided in the exact tower"; }

void check_spline_certificate(Reader& rd, Verification& v, const Jv& root);
void check_audit_certificate(Reader& rd, Verification& v, const Jv& root);

}  // namespace rmdf::verify_detail
