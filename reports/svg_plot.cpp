#include "rmdf/reports/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace rmdf {

namespace {

std::string esc(const std::string& s) { return html_text(s); }

std::string num(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", x);
    return b;
}

/// A tick label: short, exact for the tick values of nice_ticks.
std::string tick_text(double v, double step) {
    char b[32];
    if (v == 0) return "0";
    const double a = std::abs(v);
    if (a >= 1e5 || a < 1e-3) std::snprintf(b, sizeof b, "%.3g", v);
    else {
        const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
        std::snprintf(b, sizeof b, "%.*f", decimals, v);
    }
    return b;
}

struct Scale {
    bool log = false;
    double lo = 0, hi = 1;  // in data units (log: exponents)
    double p0 = 0, p1 = 1;  // pixels
    double at(double v) const {
        const double u = log ? std::log10(v) : v;
        return p0 + (p1 - p0) * (u - lo) / (hi - lo);
    }
};

/// The range of an axis: its data, widened to the least range, then to nice tick multiples.
Scale scale(const Plot_axis& a, const std::vector<Plot_series>& s, bool is_x, std::vector<double>& ticks, std::vector<std::string>& labels) {
    Scale sc;
    sc.log = a.log;
    double lo = 1e300, hi = -1e300;
    if (a.fixed) lo = a.lo, hi = a.hi;
    else
        for (const Plot_series& p : s)
            for (double v : is_x ? p.x : p.y)
                if (std::isfinite(v) && (!a.log || v > 0)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (lo > hi) lo = a.log ? 1e-3 : 0, hi = a.log ? 1 : 1;
    if (a.log) {
        lo = std::floor(std::log10(lo));
        hi = std::ceil(std::log10(hi));
        if (hi <= lo) hi = lo + 1;
        const int every = static_cast<int>(std::ceil((hi - lo) / 10));
        for (double e = lo; e <= hi + 1e-9; e += every) {
            ticks.push_back(e);
            char b[16];
            std::snprintf(b, sizeof b, "1e%d", static_cast<int>(e));
            labels.push_back(e == 0 ? "1" : b);
        }
    } else {
        const double need = std::max(a.min_range, hi - lo);
        if (need > hi - lo) {
            const double mid = (lo + hi) / 2;
            lo = mid - need / 2, hi = mid + need / 2;
        }
        if (hi <= lo) hi = lo + 1;
        const double raw = (hi - lo) / 6, mag = std::pow(10, std::floor(std::log10(raw)));
        const double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
        lo = std::floor(lo / step + 1e-9) * step;
        hi = std::ceil(hi / step - 1e-9) * step;
        for (double v = lo; v <= hi + step * 1e-6; v += step) {
            const double t = std::abs(v) < step * 1e-9 ? 0 : v;
            ticks.push_back(t);
            labels.push_back(tick_text(t, step));
        }
    }
    sc.lo = lo, sc.hi = hi;
    return sc;
}

}  // namespace

std::string sci_text(double x, int digits) {
    if (!std::isfinite(x)) return x != x ? "nan" : (x > 0 ? "inf" : "-inf");
    char b[40];
    std::snprintf(b, sizeof b, "%.*e", std::max(0, digits - 1), x);
    return b;
}

std::string svg_plot(const std::string& title, Plot_axis xa, Plot_axis ya, const std::vector<Plot_series>& series, int width, int height) {
    const double L = 78, R = width - 16.0, T = 34, B = height - 48.0;  // the plot area
    std::vector<double> xt, yt;
    std::vector<std::string> xl, yl;
    Scale X = scale(xa, series, true, xt, xl), Y = scale(ya, series, false, yt, yl);
    X.p0 = L, X.p1 = R, Y.p0 = B, Y.p1 = T;
    static int id = 0;
    const std::string clip = "rmdfclip" + std::to_string(++id);
    std::ostringstream h;
    // (the legend below the plot, not over it: inside it hid the worst points of a campaign, the ninth run-through)
    const double total = height + 18.0 * static_cast<double>(series.size()) + 8;
    h << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << total << "\" viewBox=\"0 0 " << width << " " << total
      << "\" font-family=\"sans-serif\" font-size=\"12\">"
      << "<rect x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << total << "\" fill=\"#fff\"/>"
      << "<defs><clipPath id=\"" << clip << "\"><rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << R - L << "\" height=\"" << B - T
      << "\"/></clipPath></defs>"
      << "<text x=\"" << L << "\" y=\"20\" font-size=\"14\" font-weight=\"bold\">" << esc(title) << "</text>"
      << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << R - L << "\" height=\"" << B - T << "\" fill=\"#fbfbfb\" stroke=\"#888\"/>";
    for (std::size_t k = 0; k < xt.size(); ++k) {
        const double px = X.p0 + (X.p1 - X.p0) * (xt[k] - X.lo) / (X.hi - X.lo);
        h << "<line x1=\"" << num(px) << "\" y1=\"" << T << "\" x2=\"" << num(px) << "\" y2=\"" << B + 5 << "\" class=\"grid\" stroke=\"#e3e3e3\"/>"
          << "<line x1=\"" << num(px) << "\" y1=\"" << B << "\" x2=\"" << num(px) << "\" y2=\"" << B + 5 << "\" stroke=\"#555\"/>"
          << "<text x=\"" << num(px) << "\" y=\"" << B + 18 << "\" text-anchor=\"middle\">" << xl[k] << "</text>";
    }
    for (std::size_t k = 0; k < yt.size(); ++k) {
        const double py = Y.p0 + (Y.p1 - Y.p0) * (yt[k] - Y.lo) / (Y.hi - Y.lo);
        h << "<line x1=\"" << L - 5 << "\" y1=\"" << num(py) << "\" x2=\"" << R << "\" y2=\"" << num(py) << "\" class=\"grid\" stroke=\"#e3e3e3\"/>"
          << "<line x1=\"" << L - 5 << "\" y1=\"" << num(py) << "\" x2=\"" << L << "\" y2=\"" << num(py) << "\" stroke=\"#555\"/>"
          << "<text x=\"" << L - 8 << "\" y=\"" << num(py + 4) << "\" text-anchor=\"end\">" << yl[k] << "</text>";
    }
    h << "<text x=\"" << (L + R) / 2 << "\" y=\"" << height - 10 << "\" text-anchor=\"middle\">" << esc(xa.label) << "</text>"
      << "<text x=\"16\" y=\"" << (T + B) / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 " << (T + B) / 2 << ")\">" << esc(ya.label)
      << "</text><g clip-path=\"url(#" << clip << ")\">";
    std::vector<long> hidden(series.size(), 0);
    for (std::size_t s = 0; s < series.size(); ++s) {
        const Plot_series& p = series[s];
        std::ostringstream pts;
        for (std::size_t k = 0; k < p.x.size() && k < p.y.size(); ++k) {
            if (!std::isfinite(p.x[k]) || !std::isfinite(p.y[k]) || (xa.log && p.x[k] <= 0) || (ya.log && p.y[k] <= 0)) {
                ++hidden[s];
                continue;
            }
            const double px = X.at(p.x[k]), py = Y.at(p.y[k]);
            if (p.line) pts << num(px) << "," << num(py) << " ";
            else
                h << "<circle cx=\"" << num(px) << "\" cy=\"" << num(py) << "\" r=\"" << p.radius << "\" "
                  << (p.hollow ? "fill=\"none\" stroke=\"" + p.color + "\"" : "fill=\"" + p.color + "\" fill-opacity=\"0.75\"") << "/>";
        }
        if (p.line) h << "<polyline fill=\"none\" stroke=\"" << p.color << "\" stroke-width=\"2\" points=\"" << pts.str() << "\"/>";
    }
    h << "</g>";
    // the legend, below the plot area and its axis label
    const double ly = height - 2;
    for (std::size_t s = 0; s < series.size(); ++s) {
        const Plot_series& p = series[s];
        const double cy = ly + 14 + 18.0 * static_cast<double>(s);
        if (p.line)
            h << "<line x1=\"" << L + 14 << "\" y1=\"" << cy - 4 << "\" x2=\"" << L + 30 << "\" y2=\"" << cy - 4 << "\" stroke=\"" << p.color
              << "\" stroke-width=\"2\"/>";
        else
            h << "<circle cx=\"" << L + 22 << "\" cy=\"" << cy - 4 << "\" r=\"4\" "
              << (p.hollow ? "fill=\"none\" stroke=\"" + p.color + "\"" : "fill=\"" + p.color + "\"") << "/>";
        h << "<text x=\"" << L + 36 << "\" y=\"" << cy << "\">" << esc(p.name)
          << (hidden[s] ? " (" + std::to_string(hidden[s]) + " not drawn: <= 0)" : "") << "</text>";
    }
    h << "</svg>";
    return h.str();
}

std::string html_text(const std::string& s) {
    std::string o;
    for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
    return o;
}

}  // namespace rmdf
