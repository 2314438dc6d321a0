// Human reports of a certificate (of any kind: segment, spline, audit): HTML with inline SVG
// figures in the manner of the paper's Figures 1-3, and Markdown.  The certificate is read
// through the checker, whose verdict comes first; annotations are shown apart from claims.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace rmdf {

/// A self-contained HTML report of the certificate file's text.
std::string html_report(const std::string& certificate_text);
std::string html_report(const nlohmann::json& cert);
/// The same as Markdown (the figures as inline SVG).
std::string markdown_report(const std::string& certificate_text);
std::string markdown_report(const nlohmann::json& cert);

}  // namespace rmdf
