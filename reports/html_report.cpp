// Human reports of a certificate: one self-contained HTML file (inline SVG, no
// external assets) or Markdown, with the figures of the paper's Figures 1-3: the
// polar indicatrix o(t) on the unit sphere, the curve rho(t) with the initial and
// final camera frames, and the camera motion sampled along the path.
#include <cmath>
#include <sstream>

#include "rmdf/reports/html_report.hpp"
#include "rmdf/proofs/certificate.hpp"
#include <gmpxx.h>

#include "rmdf/numeric/bernstein.hpp"
#include "rmdf/numeric/quaternion.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

using Q = Quat<double>;
using V = Vec3<double>;

double num(const json& s) {
    mpq_class q(s.get<std::string>(), 10);
    q.canonicalize();
    return q.get_d();
}

struct Curve {
    std::string label;
    Q A[3], W[3], q;
    std::vector<double> rho;  ///< the Bernstein coefficients (version 1, or a general rho)
    Rho<double> compact;      ///< the compact form (version 2), used when rho is empty
};

Curve curve(const json& c) {
    Curve r;
    r.label = c["branch"];
    for (int j = 0; j < 3; ++j) {
        r.A[j] = Q(num(c["A"][j][0]), num(c["A"][j][1]), num(c["A"][j][2]), num(c["A"][j][3]));
        r.W[j] = Q(num(c["W"][j][0]), num(c["W"][j][1]), num(c["W"][j][2]), num(c["W"][j][3]));
    }
    r.q = Q(num(c["rotation_quaternion"][0]), num(c["rotation_quaternion"][1]), num(c["rotation_quaternion"][2]),
            num(c["rotation_quaternion"][3]));
    const json& rj = c["rho"];
    if (rj.is_array()) {
        for (const json& x : rj) r.rho.push_back(num(x));
    } else if (rj.contains("bernstein")) {
        for (const json& x : rj["bernstein"]) r.rho.push_back(num(x));
    } else {
        r.compact.k = std::stod(rj["k"].get<std::string>());
        r.compact.rho0 = num(rj["rho0"]);
        r.compact.rho1 = num(rj["rho1"]);
        r.compact.rhof = num(rj["rhof"]);
    }
    return r;
}

struct Pose {
    V p, o, u, v;
};

Pose pose(const Curve& c, double t) {
    auto b2 = [&](const Q (&k)[3]) { return ((1 - t) * (1 - t)) * k[0] + (2 * (1 - t) * t) * k[1] + (t * t) * k[2]; };
    const Q A = b2(c.A), W = b2(c.W), B = A * W.conj();
    const double n = norm2(B), qn = norm2(c.q);
    auto rot = [&](const V& x) { return sandwich(c.q, x) / qn; };
    Pose p;
    p.o = rot(sandwich(B, V::i()) / n);
    p.u = rot(sandwich(B, V::j()) / n);
    p.v = rot(sandwich(B, V::k()) / n);
    if (c.rho.empty()) {
        p.p = c.compact.value(t) * p.o;  // (44)-(47) in closed form
        return p;
    }
    // rho(t) by de Casteljau
    std::vector<double> b = c.rho;
    for (std::size_t r = 1; r < b.size(); ++r)
        for (std::size_t j = 0; j + r < b.size(); ++j) b[j] = (1 - t) * b[j] + t * b[j + 1];
    p.p = b[0] * p.o;
    return p;
}

/// A fixed oblique view: screen axes e1, e2 orthogonal to the view direction.
struct View {
    V d, e1, e2;  ///< d towards the viewer
    double s = 1, cx = 0, cy = 0;
    View() {
        d = V(1.0, 0.8, 0.6) / norm(V(1.0, 0.8, 0.6));
        e1 = cross(V::k(), d) / norm(cross(V::k(), d));
        e2 = cross(d, e1);
    }
    bool front(const V& p) const { return dot(p, d) >= 0; }
    double x(const V& p) const { return 200 + s * (dot(p, e1) - cx); }
    double y(const V& p) const { return 200 - s * (dot(p, e2) - cy); }
    void fit(const std::vector<V>& pts) {
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (const V& p : pts) {
            x0 = std::min(x0, dot(p, e1)); x1 = std::max(x1, dot(p, e1));
            y0 = std::min(y0, dot(p, e2)); y1 = std::max(y1, dot(p, e2));
        }
        cx = (x0 + x1) / 2;
        cy = (y0 + y1) / 2;
        s = 300 / std::max({x1 - x0, y1 - y0, 1e-9});  // 50 px of margin each side for labels and the legend
    }
};

std::string f2(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", x);
    return b;
}

std::string polyline(const View& w, const std::vector<V>& pts, const std::string& style) {
    std::string s = "<polyline fill=\"none\" " + style + " points=\"";
    for (const V& p : pts) s += f2(w.x(p)) + "," + f2(w.y(p)) + " ";
    return s + "\"/>\n";
}
std::string line(const View& w, const V& a, const V& b, const std::string& color, double width = 2) {
    return "<line x1=\"" + f2(w.x(a)) + "\" y1=\"" + f2(w.y(a)) + "\" x2=\"" + f2(w.x(b)) + "\" y2=\"" + f2(w.y(b)) +
           "\" stroke=\"" + color + "\" stroke-width=\"" + f2(width) + "\"/>\n";
}
/// A labelled point; the label has a white halo (drawn last, it stays readable over any line).
std::string dot_at(const View& w, const V& p, const std::string& color, const std::string& label, std::string& labels) {
    labels += "<text x=\"" + f2(w.x(p) + 6) + "\" y=\"" + f2(w.y(p) - 6) + "\" font-size=\"13\" stroke=\"#fff\" stroke-width=\"3\" "
              "paint-order=\"stroke\">" + label + "</text>\n";
    return "<circle cx=\"" + f2(w.x(p)) + "\" cy=\"" + f2(w.y(p)) + "\" r=\"4\" fill=\"" + color + "\"/>\n";
}
/// A polyline on the unit sphere, its hidden half (facing away from the viewer) fainter and dashed.
std::string sphere_polyline(const View& w, const std::vector<V>& pts, const std::string& color, double width) {
    std::string out;
    std::vector<V> run;
    bool front = !pts.empty() && w.front(pts[0]);
    auto flush = [&]() {
        if (run.size() >= 2)
            out += polyline(w, run, "stroke=\"" + color + "\" stroke-width=\"" + f2(front ? width : 0.6 * width) + "\"" +
                                        (front ? std::string() : " stroke-opacity=\"0.35\" stroke-dasharray=\"4 3\""));
        run.clear();
    };
    for (const V& p : pts) {
        if (w.front(p) != front) {
            run.push_back(p);
            flush();
            front = !front;
        }
        run.push_back(p);
    }
    flush();
    return out;
}
/// The x, y, z axes of the view, small, in the lower left corner.
std::string axis_triad(const View& w) {
    std::string out;
    const char* names[3] = {"x", "y", "z"};
    const V e[3] = {V::i(), V::j(), V::k()};
    for (int a = 0; a < 3; ++a) {
        const double dx = 22 * dot(e[a], w.e1), dy = -22 * dot(e[a], w.e2);
        out += "<line x1=\"40\" y1=\"360\" x2=\"" + f2(40 + dx) + "\" y2=\"" + f2(360 + dy) + "\" stroke=\"#555\" stroke-width=\"1.5\"/>"
               "<text x=\"" + f2(40 + 1.45 * dx - 4) + "\" y=\"" + f2(360 + 1.45 * dy + 4) + "\" font-size=\"11\" fill=\"#555\">" + names[a] + "</text>\n";
    }
    return out;
}
/// A legend box inside the figure, top right: (colour, text) rows.
std::string legend(const std::vector<std::pair<std::string, std::string>>& rows) {
    std::size_t wide = 0;
    for (const auto& r : rows) wide = std::max(wide, r.second.size());
    const double width = 30 + 6.2 * static_cast<double>(wide), x = 394 - width;
    std::string out = "<rect x=\"" + f2(x) + "\" y=\"6\" width=\"" + f2(width) + "\" height=\"" + f2(8 + 15.0 * static_cast<double>(rows.size())) +
                      "\" fill=\"#fff\" fill-opacity=\"0.9\" stroke=\"#bbb\"/>\n";
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const double y = 19 + 15.0 * static_cast<double>(k);
        out += "<line x1=\"" + f2(x + 6) + "\" y1=\"" + f2(y - 4) + "\" x2=\"" + f2(x + 22) + "\" y2=\"" + f2(y - 4) + "\" stroke=\"" + rows[k].first +
               "\" stroke-width=\"2.5\"/><text x=\"" + f2(x + 26) + "\" y=\"" + f2(y) + "\" font-size=\"11\">" + rows[k].second + "</text>\n";
    }
    return out;
}
/// A camera frame: the optical axis -o (towards the origin) red, u green, v blue.
std::string triad(const View& w, const Pose& p, double len) {
    return line(w, p.p, p.p - len * p.o, "#c0392b") + line(w, p.p, p.p + len * p.u, "#27ae60") +
           line(w, p.p, p.p + len * p.v, "#2e86c1");
}

std::string svg_open(const std::string& id, const std::string& title) {
    return "<figure><svg id=\"" + id + "\" xmlns=\"http://www.w3.org/2000/svg\" width=\"400\" height=\"400\" viewBox=\"0 0 400 400\">"
           "<rect width=\"400\" height=\"400\" fill=\"#fbfbfb\" stroke=\"#ccc\"/>\n" +
           "<title>" + title + "</title>\n";
}

std::string figures(const json& cert) {
    std::string out;
    int n = 0;
    for (const json& cj : cert["curves"]) {
        const Curve c = curve(cj);
        const int N = 96;
        std::vector<Pose> ps;
        for (int j = 0; j <= N; ++j) ps.push_back(pose(c, double(j) / N));
        const std::string id = std::to_string(n++);
        // Figure 1: the polar indicatrix on the unit sphere (the hidden half fainter)
        View w;
        w.s = 150;
        w.cx = w.cy = 0;
        std::string labels;
        out += svg_open("indicatrix-" + id, "polar indicatrix o(t), branch " + c.label);
        out += "<circle cx=\"200\" cy=\"200\" r=\"150\" fill=\"#eef3f8\" stroke=\"#888\"/>\n";
        for (int k = -2; k <= 2; ++k) {  // parallels and meridians
            std::vector<V> par, mer;
            for (int j = 0; j <= 72; ++j) {
                const double a = 2 * 3.141592653589793 * j / 72, z = 0.33 * k, r = std::sqrt(1 - z * z);
                par.push_back(V(r * std::cos(a), r * std::sin(a), z));
                const double m = 3.141592653589793 * (k + 2) / 5;
                mer.push_back(V(std::cos(a) * std::cos(m), std::cos(a) * std::sin(m), std::sin(a)));
            }
            out += sphere_polyline(w, par, "#b8c6d6", 1) + sphere_polyline(w, mer, "#b8c6d6", 1);
        }
        std::vector<V> o;
        for (const Pose& p : ps) o.push_back(p.o);
        out += sphere_polyline(w, o, "#8e44ad", 3);
        out += dot_at(w, ps.front().o, "#000", "o_i", labels) + dot_at(w, ps.back().o, "#000", "o_f", labels);
        out += axis_triad(w) + legend({{"#8e44ad", "o(t), front half"}, {"#c9a6d9", "o(t), behind the sphere"}}) + labels;
        out += "</svg><figcaption>Figure 1" + std::string(1, char('a' + n - 1)) + ": the polar indicatrix o(t) = r(t)/|r(t)| on the unit sphere (branch " +
               c.label + "); the half of the sphere facing away is drawn dashed and faint.</figcaption></figure>\n";
        // Figure 2: the curve with the initial and final camera frames; the fit holds the frames' axes too
        double size = 0;
        for (const Pose& p : ps) size = std::max(size, norm(p.p));
        std::vector<V> path, fit{V(0, 0, 0)};
        for (const Pose& p : ps) path.push_back(p.p), fit.push_back(p.p);
        for (const Pose* p : {&ps.front(), &ps.back()})
            for (const V& e : {V(-p->o), p->u, p->v}) fit.push_back(p->p + 0.25 * size * e);
        // Figure 3's frames at equal arc length along the path (not equal t: the samples bunch up)
        std::vector<double> arc{0};
        for (std::size_t j = 1; j < ps.size(); ++j) arc.push_back(arc.back() + norm(ps[j].p - ps[j - 1].p));
        std::vector<Pose> even;
        for (int k = 0; k <= 12; ++k) {
            const double target = arc.back() * k / 12;
            std::size_t j = 1;
            while (j + 1 < arc.size() && arc[j] < target) ++j;
            const double f = arc[j] > arc[j - 1] ? (target - arc[j - 1]) / (arc[j] - arc[j - 1]) : 0;
            even.push_back(pose(c, (static_cast<double>(j - 1) + f) / N));
            for (const V& e : {V(-even.back().o), even.back().u, even.back().v}) fit.push_back(even.back().p + 0.15 * size * e);
        }
        View w2;
        w2.fit(fit);
        const std::vector<std::pair<std::string, std::string>> frame_legend = {
            {"#c0392b", "optical axis -o"}, {"#27ae60", "u (image x)"}, {"#2e86c1", "v (image y)"}};
        labels.clear();
        out += svg_open("path-" + id, "camera path rho(t) with end frames, branch " + c.label);
        out += polyline(w2, path, "stroke=\"#34495e\" stroke-width=\"2.5\"");
        out += dot_at(w2, V(0, 0, 0), "#e67e22", "object", labels);
        out += triad(w2, ps.front(), 0.25 * size) + triad(w2, ps.back(), 0.25 * size);
        out += dot_at(w2, ps.front().p, "#34495e", "p_i", labels) + dot_at(w2, ps.back().p, "#34495e", "p_f", labels);
        out += axis_triad(w2) + legend(frame_legend) + labels;
        out += "</svg><figcaption>Figure 2" + std::string(1, char('a' + n - 1)) +
               ": the camera path rho(t) = rho(t) o(t) with the initial and final camera frames.</figcaption></figure>\n";
        // Figure 3: the camera motion sampled along the path
        labels.clear();
        out += svg_open("motion-" + id, "camera motion sampled along the path, branch " + c.label);
        out += polyline(w2, path, "stroke=\"#95a5a6\" stroke-width=\"1.5\"");
        out += dot_at(w2, V(0, 0, 0), "#e67e22", "object", labels);
        for (const Pose& p : even) out += triad(w2, p, 0.15 * size);
        out += axis_triad(w2) + legend(frame_legend) + labels;
        out += "</svg><figcaption>Figure 3" + std::string(1, char('a' + n - 1)) +
               ": the camera frames at 13 points of equal arc length along the path, oriented by the rational RMDF.</figcaption></figure>\n";
    }
    return out;
}

std::string esc(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '&') o += "&amp;";
        else if (c == '"') o += "&quot;";
        else o += c;
    }
    return o;
}

}  // namespace

std::string html_report(const json& cert) {
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rmdf certificate report</title>\n"
         "<style>body{font-family:sans-serif;max-width:1300px;margin:2em auto;color:#222}table{border-collapse:collapse}"
         "td,th{border:1px solid #bbb;padding:3px 8px;text-align:left;vertical-align:top}.proved{color:#1e8449;font-weight:bold}"
         ".refuted{color:#c0392b;font-weight:bold}.undecided{color:#b9770e;font-weight:bold}figure{display:inline-block;margin:8px}"
         "figcaption{max-width:400px;font-size:13px}pre{background:#f4f4f4;padding:8px;white-space:pre-wrap}</style></head><body>\n";
    h << "<h1>rmdf certificate: <span class=\"" << cert["verdict"].get<std::string>() << "\">" << cert["verdict"].get<std::string>()
      << "</span></h1>\n<p>Toolkit " << esc(cert["toolkit"]["name"]) << " " << esc(cert["toolkit"]["version"])
      << ", certificate format version " << cert["version"] << ". Scheme: Farouki, Giannelli, Sestini (2011).</p>\n";
    h << "<h2>Claims</h2>\n<table><tr><th>claim</th><th>verdict</th><th>method</th><th>statement</th></tr>\n";
    for (const json& c : cert["claims"])
        h << "<tr><td>" << esc(c["id"]) << "</td><td class=\"" << c["verdict"].get<std::string>() << "\">" << esc(c["verdict"])
          << "</td><td>" << esc(c["method"]) << "</td><td>" << esc(c["statement"]) << "</td></tr>\n";
    h << "</table>\n<h2>The case decided, and why</h2>\n<ul>\n";
    for (const json& c : cert["claims"])
        if (c["id"].get<std::string>().rfind("proposition-", 0) == 0) {
            h << "<li>" << esc(c["statement"]) << " (" << esc(c["method"]) << ")";
            if (c["evidence"]["applies"] == true && c["evidence"]["signs"].is_object()) {
                h << ", decided from the exact signs ";
                bool first = true;
                for (auto it = c["evidence"]["signs"].begin(); it != c["evidence"]["signs"].end(); ++it, first = false) {
                    const json& v = it.value();
                    const std::string shown = v.is_boolean() ? (v.get<bool>() ? "true" : "false")
                                              : v.is_number() ? (v.get<double>() > 0 ? "&gt; 0" : v.get<double>() < 0 ? "&lt; 0" : "= 0") : esc(v.dump());
                    h << (first ? "" : ", ") << esc(it.key()) << (v.is_boolean() ? ": " : " ") << shown;
                }
            }
            h << "</li>\n";
        }
    h << "</ul>\n<h2>Where the double run disagreed</h2>\n";
    bool any = false;
    for (const json& c : cert["claims"])
        if (c["id"] == "double-agreement" && c["evidence"].contains("disagreements"))
            for (const json& d : c["evidence"]["disagreements"]) {
                if (!any) h << "<ul>\n";
                any = true;
                h << "<li>" << esc(d.dump()) << "</li>\n";
            }
    h << (any ? "</ul>\n" : "<p>Nowhere: every decision of the double run matched the certified one.</p>\n");
    h << "<h2>Figures</h2>\n" << figures(cert);
    h << "<h2>Data</h2>\n<p>As given:</p><pre>" << esc(cert["input"]["given_text"]) << "</pre>\n<p>As parsed (exact):</p><table>";
    for (auto it = cert["input"]["parsed"].begin(); it != cert["input"]["parsed"].end(); ++it)
        h << "<tr><td>" << esc(it.key()) << "</td><td>" << esc(it.value().dump()) << "</td></tr>";
    h << "</table>\n<h2>The emitted exact curves</h2>\n";
    for (const json& c : cert["curves"]) h << "<p>Branch " << esc(c["branch"]) << ":</p><pre>" << esc(c.dump(1)) << "</pre>\n";
    h << "</body></html>\n";
    return h.str();
}

std::string markdown_report(const json& cert) {
    std::ostringstream m;
    m << "# rmdf certificate: " << cert["verdict"].get<std::string>() << "\n\n| claim | verdict | method | statement |\n| --- | --- | --- | --- |\n";
    for (const json& c : cert["claims"])
        m << "| " << c["id"].get<std::string>() << " | " << c["verdict"].get<std::string>() << " | " << c["method"].get<std::string>()
          << " | " << c["statement"].get<std::string>() << " |\n";
    m << "\n## Where the double run disagreed\n\n";
    bool any = false;
    for (const json& c : cert["claims"])
        if (c["id"] == "double-agreement")
            for (const json& d : c["evidence"]["disagreements"]) {
                m << "- `" << d.dump() << "`\n";
                any = true;
            }
    if (!any) m << "Nowhere.\n";
    m << "\n## Data\n\n```json\n" << cert["input"]["given_text"].get<std::string>() << "```\n\n## Figures\n\n" << figures(cert) << "\n";
    return m.str();
}

}  // namespace rmdf
