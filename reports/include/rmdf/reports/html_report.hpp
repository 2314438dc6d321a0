// Human reports of a certificate (of any kind: segment, spline, audit): HTML with inline SVG
// figures in the manner of the paper's Figures 1-3, and Markdown.  The certificate is read
// through the checker, whose verdict comes first; annotations are shown apart from claims.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace rmdf {

/// A self-contained HTML report of the certificate file's text.
std::string html_report(const std::string& certificate_text);
std::string html_report(const nlohmann::json& cert);
/// The same as Markdown, the figures as inline SVG (for a stream: standard output, a pipe).
std::string markdown_report(const std::string& certificate_text);
std::string markdown_report(const nlohmann::json& cert);

/// A Markdown report whose figures are SVG files beside it (Markdown viewers, GitHub's among them,
/// show an image, not an inline <svg>): `text` links each figure by its file name, and `figures`
/// holds (path, SVG) for each, the path `stem` + ".figure-1a.svg" (and 2a, 3a, 1b, ...).
struct Markdown_report {
    std::string text;
    std::vector<std::pair<std::string, std::string>> figures;
};
Markdown_report markdown_report_files(const std::string& certificate_text, const std::string& stem);
/// One disagreement of annotations.double_agreement as a line ("degree k of rho (branch B): certified 13,
/// double 12"), as the reports and rmdf certify print it.
std::string disagreement_line(const nlohmann::json& disagreement);
/// The stem of a report's figure files for a Markdown report written to `path` (path less its extension).
std::string figure_stem(const std::string& path);

}  // namespace rmdf
