#include "rmdf/track.hpp"

#include <cmath>
#include <sstream>

#include "rmdf/errors.hpp"
#include "rmdf/input.hpp"
#include "rmdf/svg_plot.hpp"

namespace rmdf {

using json = nlohmann::json;
using V = Vec3<double>;
using Q = Quat<double>;

namespace {

double num(const json& j, const std::string& f) {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
        try {
            std::size_t n = 0;
            const double d = std::stod(j.get<std::string>(), &n);
            if (n == j.get<std::string>().size() && std::isfinite(d)) return d;
        } catch (const std::exception&) {
        }
    }
    throw Input_error(f, "expected a finite number");
}

/// Signed angle from a to b about the unit axis n (a, b orthogonal to n).
double angle_about(const V& a, const V& b, const V& n) { return std::atan2(dot(cross(a, b), n), dot(a, b)); }

}  // namespace

std::vector<Track_sample> read_track(const std::string& text, const std::string& format, const std::string& camera, const std::string& base_dir) {
    std::vector<Track_sample> s;
    if (format == "csv") {
        std::istringstream in(text);
        std::string line;
        int n = 0;
        while (std::getline(in, line)) {
            ++n;
            if (line.empty() || (n == 1 && !std::isdigit(static_cast<unsigned char>(line[0])) && line[0] != '-')) continue;
            double v[8];
            std::istringstream ls(line);
            std::string cell;
            int k = 0;
            while (k < 8 && std::getline(ls, cell, ',')) v[k++] = num(json(cell), "line " + std::to_string(n));
            if (k != 8) throw Input_error("line " + std::to_string(n), "expected t,x,y,z,qw,qx,qy,qz");
            s.push_back({v[0], V(v[1], v[2], v[3]), Q(v[4], v[5], v[6], v[7])});
        }
    } else if (format == "json") {
        const json j = parse_json_keeping_numbers(text);
        if (!j.contains("samples") || !j["samples"].is_array()) throw Input_error("samples", "expected an array of samples");
        for (std::size_t k = 0; k < j["samples"].size(); ++k) {
            const json& x = j["samples"][k];
            const std::string f = "samples[" + std::to_string(k) + "]";
            if (!x.is_object() || !x.contains("t") || !x.contains("position") || !x.contains("rotation"))
                throw Input_error(f, "expected {\"t\", \"position\": [x, y, z], \"rotation\": [w, x, y, z]}");
            const json& p = x["position"];
            const json& r = x["rotation"];
            if (!p.is_array() || p.size() != 3) throw Input_error(f + ".position", "expected [x, y, z]");
            if (!r.is_array() || r.size() != 4) throw Input_error(f + ".rotation", "expected [w, x, y, z]");
            s.push_back({num(x["t"], f + ".t"), V(num(p[0], f + ".position"), num(p[1], f + ".position"), num(p[2], f + ".position")),
                         Q(num(r[0], f + ".rotation"), num(r[1], f + ".rotation"), num(r[2], f + ".rotation"), num(r[3], f + ".rotation"))});
        }
    } else {
        s = read_gltf_track(text, base_dir, camera);
    }
    if (s.size() < 3) throw Input_error("track", "needs at least 3 samples");
    for (std::size_t k = 0; k < s.size(); ++k) {
        if (!(norm(s[k].position) > 0)) throw Input_error("track sample " + std::to_string(k), "the camera is at the origin");
        const double n = std::sqrt(norm2(s[k].rotation));
        if (!(n > 0.5 && n < 2)) throw Input_error("track sample " + std::to_string(k), "rotation is not a unit quaternion");
        s[k].rotation = s[k].rotation / n;
        if (k > 0 && !(s[k].t > s[k - 1].t)) throw Input_error("track sample " + std::to_string(k), "times must increase");
    }
    return s;
}

Track_audit audit_track(const std::vector<Track_sample>& s, double half_fov) {
    Track_audit a;
    a.half_fov = half_fov;
    a.method = "parallel transport of u along the great-circle arcs between the sampled polar directions o_k = p_k/|p_k| "
               "(minimal rotation o_k -> o_{k+1}); O(h^2) from the RMDF of the sampled path";
    V o = s[0].position / norm(s[0].position);
    // initial RM frame: the camera's own u, made orthogonal to o
    V cu = sandwich(s[0].rotation, V::i());
    V u = cu - dot(cu, o) * o;
    u = u / norm(u);
    double unwrap = 0, prev = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
        const V ok = s[k].position / norm(s[k].position);
        if (k > 0) {
            // minimal rotation taking o to ok, applied to u (Rodrigues)
            const V axis = cross(o, ok);
            const double sn = norm(axis), cs = dot(o, ok);
            if (sn > 0) {
                const V n = axis / sn;
                u = cs * u + sn * cross(n, u) + (1 - cs) * dot(n, u) * n;
            }
            u = u - dot(u, ok) * ok;
            u = u / norm(u);
            o = ok;
        }
        const V cam_u = sandwich(s[k].rotation, V::i()), cam_z = sandwich(s[k].rotation, V::k());
        // off-axis angle: the camera looks along -Z; the origin is along -o
        a.off_axis.push_back(std::atan2(norm(cross(cam_z, o)), dot(cam_z, o)));  // accurate near 0, unlike acos
        V pu = cam_u - dot(cam_u, o) * o;
        const double roll = angle_about(u, pu / norm(pu), o);
        if (k == 0) prev = roll;
        double d = roll - prev;
        while (d > 3.141592653589793) d -= 2 * 3.141592653589793;
        while (d < -3.141592653589793) d += 2 * 3.141592653589793;
        unwrap += d;
        prev = roll;
        a.t.push_back(s[k].t);
        a.excess_roll.push_back(unwrap);
        if (k > 0) a.total_variation += std::abs(d);
    }
    const std::size_t n = s.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t lo = k == 0 ? 0 : k - 1, hi = k + 1 == n ? n - 1 : k + 1;
        a.roll_rate.push_back((a.excess_roll[hi] - a.excess_roll[lo]) / (a.t[hi] - a.t[lo]));
    }
    a.total_excess = std::abs(a.excess_roll.back());
    for (double x : a.off_axis) a.max_off_axis = std::max(a.max_off_axis, x);
    a.keeps_origin_in_view = a.max_off_axis < half_fov;
    return a;
}

json track_json(const Track_audit& a) {
    return {{"method", a.method},
            {"samples", a.t.size()},
            {"total_excess_roll", a.total_excess},
            {"total_variation_of_excess_roll", a.total_variation},
            {"mean_excess_roll_rate", a.mean_rate()},
            {"max_off_axis_angle", a.max_off_axis},
            {"half_field_of_view", a.half_fov},
            {"keeps_origin_in_view", a.keeps_origin_in_view},
            {"t", a.t},
            {"excess_roll", a.excess_roll},
            {"excess_roll_rate", a.roll_rate}};
}

std::string track_table(const Track_audit& a) {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "%12s %16s %16s %14s\n", "t", "excess roll", "rate", "off-axis");
    out += line;
    const std::size_t step = std::max<std::size_t>(1, a.t.size() / 16);
    for (std::size_t k = 0; k < a.t.size(); k += step) {
        std::snprintf(line, sizeof line, "%12.6g %16.6e %16.6e %14.6e\n", a.t[k], a.excess_roll[k], a.roll_rate[k], a.off_axis[k]);
        out += line;
    }
    std::snprintf(line, sizeof line,
                  "total excess roll %.6e rad, total variation %.6e rad, mean rate %.6e rad/s; origin %s (max off-axis %.4g rad, half fov %.4g)\n",
                  a.total_excess, a.total_variation, a.mean_rate(),
                  a.keeps_origin_in_view ? "in view" : "NOT in view", a.max_off_axis, a.half_fov);
    out += line;
    return out + "method: " + a.method + "\n";
}

std::string track_html(const Track_audit& a) {
    double lo = 0, hi = 0;
    for (double x : a.excess_roll) lo = std::min(lo, x), hi = std::max(hi, x);
    const double t0 = a.t.front(), t1 = a.t.back();
    Plot_axis tx{"time (s)"}, ry{"excess roll (rad)"};
    ry.min_range = 0.01;  // about half a degree: float noise of a rotation-minimizing track stays flat
    Plot_series roll{"excess roll about the optical axis", "#8e44ad", a.t, a.excess_roll};
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rmdf audit-track</title>"
         "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}table{border-collapse:collapse}"
         "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right;font-variant-numeric:tabular-nums}th{text-align:left}"
         "figure{margin:12px 0}figcaption{max-width:760px;font-size:13px}p{max-width:1000px}"
         ".ok{color:#1e8449;font-weight:bold}.bad{color:#c0392b;font-weight:bold}</style></head><body>\n"
      << "<h1>Excess roll of a camera track</h1>\n<h2>Summary</h2>\n<table>"
      << "<tr><th>samples</th><td>" << a.t.size() << " from t = " << sci_text(t0) << " s to " << sci_text(t1) << " s</td></tr>"
      << "<tr><th>total excess roll</th><td>" << sci_text(a.total_excess) << " rad</td></tr>"
      << "<tr><th>total variation of the excess roll</th><td>" << sci_text(a.total_variation) << " rad</td></tr>"
      << "<tr><th>mean excess roll rate</th><td>" << sci_text(a.mean_rate()) << " rad/s</td></tr>"
      << "<tr><th>largest angle between the optical axis and the origin</th><td>" << sci_text(a.max_off_axis) << " rad</td></tr>"
      << "<tr><th>origin in view (half field of view " << sci_text(a.half_fov) << " rad)</th><td class=\"" << (a.keeps_origin_in_view ? "ok\">yes" : "bad\">no")
      << "</td></tr></table>\n<h2>Excess roll against time</h2>\n<figure>"
      << svg_plot("Excess roll against time", tx, ry, {roll})
      << "<figcaption>The camera's roll about its optical axis beyond the rotation-minimizing directed frame, from t = " << sci_text(t0)
      << " s to " << sci_text(t1) << " s; it ranges over [" << sci_text(lo) << ", " << sci_text(hi)
      << "] rad (the vertical scale shows at least 0.01 rad, so that rounding noise is not magnified).</figcaption></figure>\n"
      << "<h2>Samples</h2>\n<table><tr><th>t (s)</th><th>excess roll (rad)</th><th>rate (rad/s)</th><th>off-axis (rad)</th></tr>\n";
    const std::size_t every = std::max<std::size_t>(1, (a.t.size() + 24) / 25);
    for (std::size_t k = 0; k < a.t.size(); k += every)
        h << "<tr><td>" << sci_text(a.t[k], 4) << "</td><td>" << sci_text(a.excess_roll[k]) << "</td><td>" << sci_text(a.roll_rate[k]) << "</td><td>"
          << sci_text(a.off_axis[k]) << "</td></tr>\n";
    h << "</table>\n<p>" << (every > 1 ? "Every " + std::to_string(every) + "th sample of " + std::to_string(a.t.size()) + "; the JSON output (--json) has them all." : "")
      << "</p>\n<h2>Method</h2>\n<p>" << static_cast<char>(std::toupper(static_cast<unsigned char>(a.method[0]))) << a.method.substr(1) << ".</p>\n</body></html>\n";
    return h.str();
}

}  // namespace rmdf
