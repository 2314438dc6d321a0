// The audit-track report (HTML).
#pragma once

#include <string>

#include "rmdf/io/track.hpp"

namespace rmdf {

std::string track_html(const Track_audit& a);

}  // namespace rmdf
