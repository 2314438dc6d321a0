// The audit-track report: a self-contained HTML page with the excess roll plotted against time.
#include <cctype>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "rmdf/io/track.hpp"
#include "rmdf/reports/svg_plot.hpp"
#include "rmdf/reports/track_report.hpp"

namespace rmdf {

namespace {
std::string esc(const std::string& s) {  // (HTML text: a file name may hold < > &)
    std::string o;
    for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
    return o;
}
/// A time in seconds (or an angle of view) as a person writes it: up to 6 significant digits, no exponent (0, 1.25, 120).
std::string seconds_text(double t) {
    char b[64];
    std::snprintf(b, sizeof b, "%.6g", t);
    if (std::strchr(b, 'e')) std::snprintf(b, sizeof b, "%.6f", t);
    return b;
}
}  // namespace

std::string track_html(const Track_audit& a) {
    double lo = 0, hi = 0;
    for (double x : a.excess_roll) lo = std::min(lo, x), hi = std::max(hi, x);
    const double t0 = a.t.front(), t1 = a.t.back();
    Plot_axis tx{"time (s)"}, ry{"excess roll (rad)"};
    ry.min_range = 0.01;  // about half a degree: float noise of a rotation-minimizing track stays flat
    Plot_series roll{"excess roll about the optical axis", "#8e44ad", a.t, a.excess_roll};
    char tb[160];
    std::snprintf(tb, sizeof tb, "(%.6g, %.6g, %.6g)", a.target.x, a.target.y, a.target.z);
    const std::string target = a.target_node.empty() ? std::string(tb) : "the node '" + a.target_node + "' of the file, at each sample";
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rmdf audit-track</title>"
         "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1.5em;color:#222}table{border-collapse:collapse}"
         "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right;font-variant-numeric:tabular-nums}th{text-align:left}"
         "figure{margin:12px 0}figcaption{max-width:760px;font-size:13px}p{max-width:1000px}"
         ".ok{color:#1e8449;font-weight:bold}.bad{color:#c0392b;font-weight:bold}</style></head><body>\n"
      << "<h1>Excess roll of a camera track</h1>\n<h2>Summary</h2>\n<table>"
      << (a.source.empty() ? std::string() : "<tr><th>track</th><td>" + esc(a.source) + "</td></tr>") << "<tr><th>target (the point imaged)</th><td>"
      << esc(target) << "</td></tr>"
      << "<tr><th>samples</th><td>" << a.t.size() << " from t = " << seconds_text(t0) << " s to " << seconds_text(t1) << " s</td></tr>"
      << "<tr><th>excess roll at the end (signed; its absolute value is the total excess roll)</th><td>" << sci_text(a.excess_roll.back())
      << " rad</td></tr>"
      << "<tr><th>total variation of the excess roll</th><td>" << sci_text(a.total_variation) << " rad</td></tr>"
      << "<tr><th>mean excess roll rate</th><td>" << sci_text(a.mean_rate()) << " rad/s</td></tr>"
      << "<tr><th>largest angle between the optical axis and the target</th><td>" << sci_text(a.max_off_axis) << " rad</td></tr>"
      << "<tr><th>target in view (half field of view " << seconds_text(a.half_fov) << " rad)</th><td class=\""
      << (a.keeps_target_in_view ? "ok\">yes" : "bad\">no") << "</td></tr></table>\n<h2>Excess roll against time</h2>\n<figure>"
      << svg_plot("Excess roll against time", tx, ry, {roll})
      << "<figcaption>The camera's roll about its optical axis beyond the rotation-minimizing directed frame, from t = " << seconds_text(t0)
      << " s to " << seconds_text(t1) << " s; it ranges over [" << sci_text(lo) << ", " << sci_text(hi)
      << "] rad (the vertical scale shows at least 0.01 rad, so that rounding noise is not magnified).</figcaption></figure>\n"
      << "<h2>Samples</h2>\n<table><tr><th>t (s)</th><th>excess roll (rad)</th><th>rate (rad/s)</th><th>off-axis (rad)</th></tr>\n";
    const std::size_t every = std::max<std::size_t>(1, (a.t.size() + 24) / 25);
    for (std::size_t k = 0; k < a.t.size(); k += every)
        h << "<tr><td>" << seconds_text(a.t[k]) << "</td><td>" << sci_text(a.excess_roll[k]) << "</td><td>" << sci_text(a.roll_rate[k]) << "</td><td>"
          << sci_text(a.off_axis[k]) << "</td></tr>\n";
    h << "</table>\n<p>"
      << (every > 1 ? "Every " + std::to_string(every) + "th sample of " + std::to_string(a.t.size()) + "; the JSON output (--json) has them all."
                    : "")
      << "</p>\n<h2>Method</h2>\n<p>" << static_cast<char>(std::toupper(static_cast<unsigned char>(a.method[0]))) << a.method.substr(1)
      << ".</p>\n</body></html>\n";
    return h.str();
}

}  // namespace rmdf
