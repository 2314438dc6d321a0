// Human reports of a certificate: HTML (inline SVG figures in the manner of the paper's
// Figures 1-3) and Markdown.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace rmdf {

/// A self-contained HTML report (inline SVG figures as in the paper's Figures 1-3).
std::string html_report(const nlohmann::json& cert);
/// The same as Markdown (the figures as inline SVG).
std::string markdown_report(const nlohmann::json& cert);

}  // namespace rmdf
