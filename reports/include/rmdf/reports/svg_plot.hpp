// A small SVG plot for the reports: axes with ticks and units (decade ticks on log
// axes), the legend inside the plot, a least range so that noise is not magnified, series
// clipped to the plot area.  Self-contained SVG text, no script.
#pragma once

#include <string>
#include <vector>

namespace rmdf {

struct Plot_axis {
    std::string label;     ///< with its unit: "time (s)", "excess roll (rad)"
    bool log = false;      ///< decade ticks; values <= 0 are not drawn (and counted in the legend)
    double min_range = 0;  ///< linear axes: the least span shown, centred on the data
    bool fixed = false;    ///< use lo, hi as given instead of the data's range
    double lo = 0, hi = 1;
    explicit Plot_axis(std::string label_ = "") : label(std::move(label_)) {}
};

struct Plot_series {
    std::string name;  ///< in the legend
    std::string color = "#2e86c1";
    std::vector<double> x, y;
    bool line = true;     ///< a polyline; else dots
    bool hollow = false;  ///< dots drawn as rings
    double radius = 3;    ///< of dots
    Plot_series(std::string name_, std::string color_, std::vector<double> x_ = {}, std::vector<double> y_ = {})
        : name(std::move(name_)), color(std::move(color_)), x(std::move(x_)), y(std::move(y_)) {}
};

/// An SVG element of width x height pixels.
std::string svg_plot(const std::string& title, Plot_axis x, Plot_axis y, const std::vector<Plot_series>& series, int width = 760, int height = 380);

/// x in scientific notation with `digits` significant digits ("1.31e+15"): a table cell that
/// keeps its width whatever the magnitude.
std::string sci_text(double x, int digits = 3);

/// s as HTML text: < > & " escaped (for every text of a report that comes from its input).
std::string html_text(const std::string& s);

}  // namespace rmdf
