// Human reports of a certificate: one self-contained HTML file (inline SVG, no external assets)
// or Markdown.  The certificate is read through the checker (verify/: its strict reader, and its
// verdict is the report's first line); checked claims and annotations are shown apart.  Figures
// in the manner of the paper's Figures 1-3: the polar indicatrix o(t) on the unit sphere, the
// curve rho(t) with the initial and final camera frames, the camera motion sampled along the
// path; for a spline, the whole motion in one figure.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include <gmpxx.h>

#include "rmdf/numeric/bernstein.hpp"
#include "rmdf/numeric/quaternion.hpp"
#include "rmdf/reports/html_report.hpp"
#include "rmdf/verify/json.hpp"
#include "rmdf/verify/verify.hpp"

namespace rmdf {

namespace {

using Q = Quat<double>;
using V = Vec3<double>;

// ---- reading the certificate (it may be invalid: every access is safe, a missing part shows as empty)

const Jv& at(const Jv& j, const char* key) {
    static const Jv none;
    const Jv* m = j.find(key);
    return m ? *m : none;
}
const Jv& at(const Jv& j, std::size_t k) {
    static const Jv none;
    return j.is(Jv::Kind::array) && k < j.items.size() ? j.items[k] : none;
}
std::string str(const Jv& j) { return j.is(Jv::Kind::string) ? j.text : (j.is(Jv::Kind::null) ? std::string() : canonical(j)); }
double num(const Jv& s) {
    if (!s.is(Jv::Kind::string) || s.text.empty() || s.text.size() > 20000) return 0;
    mpq_class q;
    if (q.set_str(s.text, 10) != 0 || q.get_den() == 0) return 0;
    q.canonicalize();
    return q.get_d();
}

struct Curve {
    std::string label;
    Q A[3], W[3], q{1, 0, 0, 0};
    std::vector<double> rho;  ///< the Bernstein coefficients of a listed rho
    Rho<double> compact;      ///< the compact form, used when rho is empty
};

mpq_class exact_num(const Jv& s) {
    mpq_class q;
    if (!s.is(Jv::Kind::string) || s.text.empty() || s.text.size() > 20000 || q.set_str(s.text, 10) != 0 || q.get_den() == 0) return 0;
    q.canonicalize();
    return q;
}
/// A quaternion scaled by its largest component first (exactly), so that a rotation quaternion of
/// huge components (a spline's pinned curves) gives finite doubles; A and W are read unscaled.
Q quat(const Jv& j, bool scaled = false) {
    mpq_class c[4], m = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        c[k] = exact_num(at(j, k));
        m = std::max(m, mpq_class(abs(c[k])));
    }
    if (scaled && m != 0)
        for (mpq_class& x : c) x /= m;
    return Q(c[0].get_d(), c[1].get_d(), c[2].get_d(), c[3].get_d());
}

void read_rho(const Jv& rj, Curve& r) {
    if (rj.is(Jv::Kind::array)) {
        for (const Jv& x : rj.items) r.rho.push_back(num(x));
        return;
    }
    r.compact.k = std::max(2.0, std::strtod(str(at(rj, "k")).c_str(), nullptr));
    r.compact.rho0 = num(at(rj, "rho0"));
    r.compact.rho1 = num(at(rj, "rho1"));
    r.compact.rhof = num(at(rj, "rhof"));
}

/// A witness curve ({"branch", "A", "W", "rho", "rotation_quaternion", ...}) or an audited one.
Curve curve(const Jv& c, const std::string& label) {
    Curve r;
    r.label = label;
    for (std::size_t j = 0; j < 3; ++j) {
        r.A[j] = quat(at(at(c, "A"), j));
        r.W[j] = quat(at(at(c, "W"), j));
    }
    r.q = quat(at(c, "rotation_quaternion"), true);
    if (norm2(r.q) == 0) r.q = Q(1, 0, 0, 0);
    read_rho(at(c, "rho"), r);
    return r;
}

struct Pose {
    V p, o, u, v;
};

Pose pose(const Curve& c, double t) {
    auto b2 = [&](const Q(&k)[3]) { return ((1 - t) * (1 - t)) * k[0] + (2 * (1 - t) * t) * k[1] + (t * t) * k[2]; };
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
    View() : View(V(1.0, 0.8, 0.6)) {}
    /// From direction `towards` (not along z: +z stays up on the screen).
    explicit View(const V& towards) {
        d = towards / norm(towards);
        e1 = cross(V::k(), d) / norm(cross(V::k(), d));
        e2 = cross(d, e1);
    }
    bool front(const V& p) const { return dot(p, d) >= 0; }
    double x(const V& p) const { return 200 + s * (dot(p, e1) - cx); }
    double y(const V& p) const { return 200 - s * (dot(p, e2) - cy); }
    void fit(const std::vector<V>& pts) {
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (const V& p : pts) {
            x0 = std::min(x0, dot(p, e1));
            x1 = std::max(x1, dot(p, e1));
            y0 = std::min(y0, dot(p, e2));
            y1 = std::max(y1, dot(p, e2));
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
    return "<line x1=\"" + f2(w.x(a)) + "\" y1=\"" + f2(w.y(a)) + "\" x2=\"" + f2(w.x(b)) + "\" y2=\"" + f2(w.y(b)) + "\" stroke=\"" + color +
           "\" stroke-width=\"" + f2(width) + "\"/>\n";
}
/// A point's label, placed once the figure's strokes are drawn (place_labels).
struct Label {
    double x, y;  ///< the dot, on the screen
    std::string text;
};
/// A box on the screen (a placed label).
struct Box {
    double x0, y0, x1, y1;
};
/// A labelled point: the dot now, its label later (place_labels).
std::string dot_at(const View& w, const V& p, const std::string& color, const std::string& label, std::vector<Label>& labels) {
    labels.push_back({w.x(p), w.y(p), label});
    return "<circle cx=\"" + f2(w.x(p)) + "\" cy=\"" + f2(w.y(p)) + "\" r=\"4\" fill=\"" + color + "\"/>\n";
}

/// The segments of the strokes in `svg` (its <line>s and <polyline>s, as this file writes them; not the
/// faint grid, class "grid") and its dots (<circle>s of radius 4), on the screen.
void strokes_of(const std::string& svg, std::vector<Box>& segments, std::vector<Box>& dots) {
    auto attr = [&](std::size_t at, std::size_t end, const char* name, double& v) {
        const std::size_t k = svg.find(std::string(" ") + name + "=\"", at);
        if (k == std::string::npos || k > end) return false;
        v = std::strtod(svg.c_str() + k + std::strlen(name) + 3, nullptr);
        return true;
    };
    for (std::size_t at = svg.find('<'); at != std::string::npos; at = svg.find('<', at + 1)) {
        const std::size_t end = svg.find('>', at);
        if (end == std::string::npos) break;
        const std::string tag = svg.substr(at + 1, svg.find_first_of(" >", at) - at - 1);
        if (svg.find("class=\"grid\"", at) < end) continue;
        Box b{};
        if (tag == "line" && attr(at, end, "x1", b.x0) && attr(at, end, "y1", b.y0) && attr(at, end, "x2", b.x1) && attr(at, end, "y2", b.y1))
            segments.push_back(b);
        else if (tag == "circle" && svg.find(" r=\"4\"", at) < end && attr(at, end, "cx", b.x0) && attr(at, end, "cy", b.y0))
            dots.push_back({b.x0 - 4, b.y0 - 4, b.x0 + 4, b.y0 + 4});
        else if (tag == "polyline") {
            const std::size_t k = svg.find(" points=\"", at);
            if (k == std::string::npos || k > end) continue;
            const char* c = svg.c_str() + k + 9;
            double px = 0, py = 0;
            bool first = true;
            for (;;) {
                char* e = nullptr;
                const double x = std::strtod(c, &e);
                if (e == c || *e != ',') break;
                const double y = std::strtod(e + 1, &e);
                if (!first) segments.push_back({px, py, x, y});
                px = x, py = y, first = false;
                c = e;
            }
        }
    }
}
/// Whether the segment crosses the box (Liang-Barsky).
bool crosses(const Box& s, const Box& b) {
    double t0 = 0, t1 = 1;
    const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
    const double p[4] = {-dx, dx, -dy, dy}, q[4] = {s.x0 - b.x0, b.x1 - s.x0, s.y0 - b.y0, b.y1 - s.y0};
    for (int k = 0; k < 4; ++k) {
        if (p[k] == 0) {
            if (q[k] < 0) return false;
        } else {
            const double r = q[k] / p[k];
            if (p[k] < 0) t0 = std::max(t0, r);
            else t1 = std::min(t1, r);
            if (t0 > t1) return false;
        }
    }
    return true;
}
bool overlap(const Box& a, const Box& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }

/// The labels' text, each beside its dot where its box (13 px type, white halo) crosses none of the strokes and
/// dots of `svg` and no label placed before it, inside the figure: of eight places around the dot the first that
/// does (then of eight 12 px farther out), else the one that crosses fewest.  The boxes taken are added to `placed` (the legend keeps clear of them).
std::string place_labels(const std::string& svg, const std::vector<Label>& labels, std::vector<Box>& placed) {
    std::vector<Box> segments, dots;
    strokes_of(svg, segments, dots);
    std::string out;
    for (const Label& l : labels) {
        const double w = 7.4 * static_cast<double>(l.text.size()), x = l.x, y = l.y;  // (about 0.57 em a character)
        // the text's start and baseline: NE, E, SE, S, SW, W, NW, N beside the dot, then 12 px farther out
        double at[16][2];
        for (int r = 0; r < 2; ++r) {
            const double d = 12.0 * r;
            const double ring[8][2] = {{x + 6 + d, y - 6 - d},      {x + 8 + d, y + 4},     {x + 6 + d, y + 16 + d},    {x - w / 2, y + 19 + d},
                                       {x - 6 - w - d, y + 16 + d}, {x - 8 - w - d, y + 4}, {x - 6 - w - d, y - 6 - d}, {x - w / 2, y - 9 - d}};
            for (int k = 0; k < 8; ++k) at[8 * r + k][0] = ring[k][0], at[8 * r + k][1] = ring[k][1];
        }
        int best = 0;
        std::size_t fewest = static_cast<std::size_t>(-1);
        for (int k = 0; k < 16; ++k) {
            const Box b{at[k][0] - 1, at[k][1] - 12, at[k][0] + w + 1, at[k][1] + 4};
            std::size_t n = (b.x0 < 2 || b.y0 < 2 || b.x1 > 398 || b.y1 > 398) ? 1000 : 0;
            for (const Box& s : segments) n += crosses(s, b);
            for (const Box& d : dots) n += overlap(d, b);
            for (const Box& p : placed) n += 10 * overlap(p, b);
            if (n < fewest) fewest = n, best = k;
            if (n == 0) break;
        }
        placed.push_back({at[best][0] - 1, at[best][1] - 12, at[best][0] + w + 1, at[best][1] + 4});
        out += "<text x=\"" + f2(at[best][0]) + "\" y=\"" + f2(at[best][1]) +
               "\" font-size=\"13\" stroke=\"#fff\" stroke-width=\"3\" paint-order=\"stroke\">" + l.text + "</text>\n";
    }
    return out;
}
/// A polyline on the unit sphere, its hidden half (facing away from the viewer) fainter and dashed.
std::string sphere_polyline(const View& w, const std::vector<V>& pts, const std::string& color, double width, bool grid = false) {
    std::string out;
    std::vector<V> run;
    bool front = !pts.empty() && w.front(pts[0]);
    auto flush = [&]() {
        if (run.size() >= 2)
            out +=
                polyline(w, run,
                         std::string(grid ? "class=\"grid\" " : "") + "stroke=\"" + color + "\" stroke-width=\"" + f2(front ? width : 0.6 * width) +
                             "\"" + (front ? std::string() : " stroke-opacity=\"0.35\" stroke-dasharray=\"4 3\""));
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
        out += "<line x1=\"40\" y1=\"360\" x2=\"" + f2(40 + dx) + "\" y2=\"" + f2(360 + dy) +
               "\" stroke=\"#555\" stroke-width=\"1.5\"/>"
               "<text x=\"" +
               f2(40 + 1.45 * dx - 4) + "\" y=\"" + f2(360 + 1.45 * dy + 4) + "\" font-size=\"11\" fill=\"#555\">" + names[a] + "</text>\n";
    }
    return out;
}
/// A legend box inside the figure: (colour, text) rows, in the corner (top right, top left, bottom
/// right; the axis triad holds the bottom left) that the fewest of `avoid` (the figure's points and
/// dots, projected by w) fall into and no placed label crosses, top right on a tie.
std::string legend(const std::vector<std::pair<std::string, std::string>>& rows, const View* w = nullptr, const std::vector<V>& avoid = {},
                   const std::vector<Box>& labels = {}) {
    std::size_t wide = 0;
    for (const auto& r : rows) wide = std::max(wide, r.second.size());
    const double width = 30 + 6.2 * static_cast<double>(wide), height = 8 + 15.0 * static_cast<double>(rows.size());
    const double corners[3][2] = {{394 - width, 6}, {6, 6}, {394 - width, 394 - height}};
    double x = corners[0][0], top = corners[0][1];
    std::size_t fewest = static_cast<std::size_t>(-1);
    for (const auto& c : corners) {
        std::size_t inside = 0;
        if (w)
            for (const V& p : avoid) {
                const double px = w->x(p), py = w->y(p);
                inside += px > c[0] - 8 && px < c[0] + width + 8 && py > c[1] - 8 && py < c[1] + height + 8;
            }
        for (const Box& b : labels) inside += 100 * overlap(b, {c[0] - 4, c[1] - 4, c[0] + width + 4, c[1] + height + 4});  // (a label hidden)
        if (inside < fewest) fewest = inside, x = c[0], top = c[1];
    }
    std::string out = "<rect x=\"" + f2(x) + "\" y=\"" + f2(top) + "\" width=\"" + f2(width) + "\" height=\"" + f2(height) +
                      "\" fill=\"#fff\" fill-opacity=\"0.9\" stroke=\"#bbb\"/>\n";
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const double y = top + 13 + 15.0 * static_cast<double>(k);
        // (a colour written "COLOUR dashed": the line as the figure draws that curve)
        const std::size_t sp = rows[k].first.find(' ');
        const std::string colour = rows[k].first.substr(0, sp), dash = sp == std::string::npos ? "" : " stroke-dasharray=\"4 3\"";
        out += "<line x1=\"" + f2(x + 6) + "\" y1=\"" + f2(y - 4) + "\" x2=\"" + f2(x + 22) + "\" y2=\"" + f2(y - 4) + "\" stroke=\"" + colour +
               "\" stroke-width=\"2.5\"" + dash + "/><text x=\"" + f2(x + 26) + "\" y=\"" + f2(y) + "\" font-size=\"11\">" + rows[k].second +
               "</text>\n";
    }
    return out;
}
/// A camera frame: the optical axis -o (towards the origin) red, u green, v blue.
std::string triad(const View& w, const Pose& p, double len) {
    return line(w, p.p, p.p - len * p.o, "#c0392b") + line(w, p.p, p.p + len * p.u, "#27ae60") + line(w, p.p, p.p + len * p.v, "#2e86c1");
}

std::string svg_open(const std::string& id, const std::string& title) {
    return "<figure><svg id=\"" + id +
           "\" xmlns=\"http://www.w3.org/2000/svg\" width=\"400\" height=\"400\" viewBox=\"0 0 400 400\" font-family=\"sans-serif\">"
           "<rect width=\"400\" height=\"400\" fill=\"#fbfbfb\" stroke=\"#ccc\"/>\n" +
           "<title>" + title + "</title>\n";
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

std::string verdict_span(const std::string& v) { return "<span class=\"" + esc(v) + "\">" + esc(v) + "</span>"; }

}  // namespace

namespace {

/// The three figures of one curve (the paper's Figures 1-3), numbered by `n` (a, b, ...).
std::string curve_figures(const Curve& c, int n) {
    std::string out;
    const int N = 96;
    std::vector<Pose> ps;
    for (int j = 0; j <= N; ++j) ps.push_back(pose(c, double(j) / N));
    const std::string id = std::to_string(n), letter(1, char('a' + n));
    // Figure 1: the polar indicatrix on the unit sphere (the hidden half fainter)
    View w;
    w.s = 150;
    w.cx = w.cy = 0;
    std::vector<Label> labels;
    std::vector<Box> placed;
    std::size_t fig = out.size();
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
        out += sphere_polyline(w, par, "#b8c6d6", 1, true) + sphere_polyline(w, mer, "#b8c6d6", 1, true);
    }
    std::vector<V> o;
    for (const Pose& p : ps) o.push_back(p.o);
    out += sphere_polyline(w, o, "#8e44ad", 3);
    out += dot_at(w, ps.front().o, "#000", "o_i", labels) + dot_at(w, ps.back().o, "#000", "o_f", labels);
    out += axis_triad(w);
    std::string text = place_labels(out.substr(fig), labels, placed);
    out += legend({{"#8e44ad", "o(t), front half"}, {"#c9a6d9 dashed", "o(t), behind the sphere"}}) + text;
    out += "</svg><figcaption>Figure 1" + letter + ": the polar indicatrix o(t) = r(t)/|r(t)| on the unit sphere (branch " + c.label +
           "); the half of the sphere facing away is drawn dashed and faint.</figcaption></figure>\n";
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
    placed.clear();
    fig = out.size();
    out += svg_open("path-" + id, "camera path rho(t) with end frames, branch " + c.label);
    out += polyline(w2, path, "stroke=\"#34495e\" stroke-width=\"2.5\"");
    out += dot_at(w2, V(0, 0, 0), "#e67e22", "object", labels);
    out += triad(w2, ps.front(), 0.25 * size) + triad(w2, ps.back(), 0.25 * size);
    out += dot_at(w2, ps.front().p, "#34495e", "p_i", labels) + dot_at(w2, ps.back().p, "#34495e", "p_f", labels);
    // (what the legend must not cover: the path, the frames' ends, the object and the labels beside the dots)
    std::vector<V> avoid = fit;
    avoid.push_back(V(0, 0, 0));
    out += axis_triad(w2);
    text = place_labels(out.substr(fig), labels, placed);
    out += legend(frame_legend, &w2, avoid, placed) + text;
    out += "</svg><figcaption>Figure 2" + letter +
           ": the camera path r(t) = rho(t) o(t) with the initial and final camera frames.</figcaption></figure>\n";
    // Figure 3: the camera motion sampled along the path
    labels.clear();
    placed.clear();
    fig = out.size();
    out += svg_open("motion-" + id, "camera motion sampled along the path, branch " + c.label);
    out += polyline(w2, path, "stroke=\"#95a5a6\" stroke-width=\"1.5\"");
    out += dot_at(w2, V(0, 0, 0), "#e67e22", "object", labels);
    for (const Pose& p : even) out += triad(w2, p, 0.15 * size);
    out += axis_triad(w2);
    text = place_labels(out.substr(fig), labels, placed);
    out += legend(frame_legend, &w2, avoid, placed) + text;
    out += "</svg><figcaption>Figure 3" + letter +
           ": the camera frames at 13 points of equal arc length along the path, oriented by the rational RMDF.</figcaption></figure>\n";
    return out;
}

/// A spline's whole motion in one figure: every chosen curve, its nodes and frames along it.
std::string spline_figure(const std::vector<Curve>& cs) {
    std::vector<Pose> all;
    std::vector<V> path, fit{V(0, 0, 0)}, nodes;
    double size = 0;
    for (const Curve& c : cs)
        for (int j = 0; j <= 48; ++j) {
            all.push_back(pose(c, j / 48.0));
            size = std::max(size, norm(all.back().p));
        }
    for (const Pose& p : all) path.push_back(p.p), fit.push_back(p.p);
    std::vector<Pose> frames;
    for (std::size_t k = 0; k < all.size(); k += 12) {
        frames.push_back(all[k]);
        for (const V& e : {V(-all[k].o), all[k].u, all[k].v}) fit.push_back(all[k].p + 0.12 * size * e);
    }
    // the default oblique view, unless the object falls on (or near) the path there, as it does for a
    // path around it: then a view of elevations 20-50 degrees all round that keeps the object 24 px off
    // the path on the screen (else the one that keeps it farthest)
    auto clearance = [&](const View& v) {
        const double ox = v.x(V(0, 0, 0)), oy = v.y(V(0, 0, 0));
        double c = 1e300;
        for (std::size_t k = 0; k + 1 < path.size(); ++k) {
            const double ax = v.x(path[k]), ay = v.y(path[k]), dx = v.x(path[k + 1]) - ax, dy = v.y(path[k + 1]) - ay, l2 = dx * dx + dy * dy;
            const double t = l2 > 0 ? std::clamp(((ox - ax) * dx + (oy - ay) * dy) / l2, 0.0, 1.0) : 0.0;
            c = std::min(c, std::hypot(ax + t * dx - ox, ay + t * dy - oy));
        }
        return c;
    };
    View w;
    w.fit(fit);
    // among the views that keep it 24 px off, the one that foreshortens the segments least (the least
    // ratio of a segment's drawn chord to its chord: a view along a segment draws it a few pixels long)
    std::vector<V> ends;
    for (const Curve& c : cs) ends.push_back(pose(c, 0).p);
    if (!cs.empty()) ends.push_back(pose(cs.back(), 1).p);
    auto foreshortening = [&](const View& v) {
        double r = 1;
        for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
            const V d = ends[k + 1] - ends[k];
            if (norm(d) > 0) r = std::min(r, std::hypot(dot(d, v.e1), dot(d, v.e2)) / norm(d));
        }
        return r;
    };
    if (clearance(w) < 24) {
        View best = w;
        double most = clearance(w), flattest = -1;
        // (the axis triad's labels 1.45 x 22 px from its corner: at least 14 px apart, so none hides another)
        auto triad_readable = [](const View& v) {
            const V e[3] = {V::i(), V::j(), V::k()};
            for (int a = 0; a < 3; ++a)
                for (int b = a + 1; b < 3; ++b)
                    if (32 * std::hypot(dot(e[a] - e[b], v.e1), dot(e[a] - e[b], v.e2)) < 14) return false;
            return true;
        };
        for (int e = 20; e <= 50; e += 10)
            for (int a = 0; a < 360; a += 15) {
                const double el = e * 3.14159265358979323846 / 180, az = a * 3.14159265358979323846 / 180;
                View v(V(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)));
                if (!triad_readable(v)) continue;
                v.fit(fit);
                const double c = clearance(v), f = foreshortening(v);
                if (c >= 24 ? (most < 24 || f > flattest + 1e-9) : (most < 24 && c > most + 1e-9)) most = c, flattest = f, best = v;
            }
        w = best;
    }
    std::vector<Label> labels;
    std::vector<Box> placed;
    std::string out = svg_open("spline", "the spline motion");
    out += polyline(w, path, "stroke=\"#34495e\" stroke-width=\"2.5\"");
    out += dot_at(w, V(0, 0, 0), "#e67e22", "object", labels);
    for (const Pose& p : frames) out += triad(w, p, 0.12 * size);
    for (std::size_t k = 0; k < cs.size(); ++k) out += dot_at(w, pose(cs[k], 0).p, "#34495e", "node " + std::to_string(k), labels);
    if (!cs.empty()) out += dot_at(w, pose(cs.back(), 1).p, "#34495e", "node " + std::to_string(cs.size()), labels);
    out += axis_triad(w);
    const std::string text = place_labels(out, labels, placed);
    std::vector<V> avoid = fit;
    avoid.push_back(V(0, 0, 0));
    out += legend({{"#c0392b", "optical axis -o"}, {"#27ae60", "u (image x)"}, {"#2e86c1", "v (image y)"}}, &w, avoid, placed) + text;
    return out +
           "</svg><figcaption>The whole motion: every segment's chosen curve, with the camera frames every quarter segment.</figcaption></figure>\n";
}

struct Report {
    Jv cert;
    Verification check;
    std::string kind;
};

Report read(const std::string& text) {
    Report r;
    std::string error;
    if (!parse_json_strict(text, r.cert, error)) r.cert = Jv::object();
    r.check = verify_certificate(text);
    r.kind = str(at(r.cert, "kind"));
    return r;
}

std::string claims_table(const Jv& claims) {
    std::string h = "<table><tr><th>claim</th><th>verdict</th><th>method</th><th>statement</th></tr>\n";
    for (const Jv& c : claims.items)
        h += "<tr><td>" + esc(str(at(c, "id"))) + "</td><td>" + verdict_span(str(at(c, "verdict"))) + "</td><td>" + esc(str(at(c, "method"))) +
             "</td><td>" + esc(str(at(c, "statement"))) + "</td></tr>\n";
    return h + "</table>\n";
}

std::string case_section(const Jv& claims) {
    std::string h = "<ul>\n";
    for (const Jv& c : claims.items) {
        if (str(at(c, "id")).rfind("proposition-", 0) != 0) continue;
        h += "<li>" + esc(str(at(c, "statement")));
        const Jv& signs = at(at(c, "evidence"), "signs");
        if (at(at(c, "evidence"), "applies").boolean && signs.is(Jv::Kind::object)) {
            h += ", decided from the exact signs ";
            bool first = true;
            for (const auto& m : signs.members) {
                // (a fact named as an inequality, "v_f != k2", shown as what holds: "v_f = k2" where it is false)
                const std::size_t ne = m.first.find(" != ");
                if (m.second.is(Jv::Kind::boolean) && ne != std::string::npos) {
                    h += (first ? "" : ", ") + esc(m.second.boolean ? m.first : m.first.substr(0, ne) + " = " + m.first.substr(ne + 4));
                    first = false;
                    continue;
                }
                const std::string shown = m.second.is(Jv::Kind::boolean) ? (m.second.boolean ? ": true" : ": false")
                                          : m.second.text == "1"         ? " &gt; 0"
                                          : m.second.text == "-1"        ? " &lt; 0"
                                                                         : " = 0";
                h += (first ? "" : ", ") + esc(m.first) + shown;
                first = false;
            }
        }
        h += "</li>\n";
    }
    return h + "</ul>\n";
}

/// annotations.double_agreement (an annotation: where the plain double run disagreed with the
/// certified interpolants; no part of any verdict)
/// One disagreement of the double run as a line ("degree k of rho (branch B): certified 13, double 12"), as
/// rmdf certify prints it: what differs, with its subject, then the certified and the double value.
std::string disagreement_text(const Jv& d) {
    auto text = [](const Jv& x) { return x.is(Jv::Kind::string) ? x.text : canonical(x); };
    std::string what, certified, dbl;
    bool sign = false;
    for (const auto& m : d.members) {
        if (m.first == "certified" || m.first == "certified_sign") certified = text(m.second), sign = sign || m.first == "certified_sign";
        else if (m.first == "double" || m.first == "double_sign") dbl = text(m.second);
        else {
            const std::string v = text(m.second);
            what += (what.empty() ? "" : ", ") + m.first + (v == "A" || v == "B" ? " (branch " + v + ")" : " " + v);
        }
    }
    if (certified.empty() && dbl.empty()) return what;
    return what + ": certified " + (sign ? "sign " : "") + certified + ", double " + (sign ? "sign " : "") + dbl;
}

std::string disagreements(const Jv& agreement) {
    if (!agreement.is(Jv::Kind::object)) return "<p>Not compared: the certificate records no double run to compare.</p>\n";
    std::string h;
    for (const Jv& d : at(at(agreement, "evidence"), "disagreements").items) h += "<li>" + esc(disagreement_text(d)) + "</li>\n";
    const std::string head =
        "<p>An annotation, no part of the verdict, derived by the checker from the double run the certificate records (a record of "
        "what a plain double implementation computed: the checker does not run it again): " +
        esc(str(at(agreement, "statement"))) + " &mdash; " + (at(agreement, "agrees").boolean ? "it does" : "it does not") + ".</p>\n";
    return head + (h.empty() ? "<p>Nowhere: every decision of the double run matched the certified one.</p>\n" : "<ul>\n" + h + "</ul>\n");
}

std::string checker_section(const Verification& v) {
    if (v.ok()) {
        std::string h =
            "<p class=\"proved\">Checked: the checker (rmdf-verify) derives every claim below from the statement and the witness, field for "
            "field.</p>\n<ul>";
        for (const std::string& c : v.checked) h += "<li>" + esc(c) + "</li>";
        return h + "</ul>\n";
    }
    if (v.status == Verification::Status::cannot_verify)
        return "<p class=\"undecided\">The checker cannot verify this certificate: " + esc(v.undecidable) + "</p>\n";
    std::string h = "<p class=\"refuted\">The checker rejects this certificate: nothing below is established.</p>\n<ul>";
    for (std::size_t k = 0; k < v.failures.size() && k < 40; ++k) h += "<li>" + esc(v.failures[k]) + "</li>";
    return h + "</ul>\n";
}

/// A segment's annotations; `toolkit` the certificate's own (annotations.toolkit: a spline's and an audit's are
/// at the top, not in each segment's or the reference's).
std::string annotations_section(const Jv& ann, const Jv& toolkit) {
    std::string h =
        "<p><b>Annotations</b>: what the certifier wrote beside the claims; no verdict above rests on them. The double run's "
        "k, A and W are a record of what it computed, not proved (the checker derives the residual of (12) and the bound of "
        "sup |u' &middot; v| from that A and requires them equal); each enclosure of the true values is checked to contain "
        "the checker's own; the stages are read, not used; the toolkit that wrote the certificate: ";
    h += esc(str(at(toolkit, "name"))) + " " + esc(str(at(toolkit, "version"))) + ".</p>\n";
    const Jv& dr = at(ann, "double_run");
    if (dr.is(Jv::Kind::object)) {
        h += "<p>The double run: " +
             (at(dr, "failure").is(Jv::Kind::null) ? std::to_string(at(dr, "solutions").items.size()) + " solution(s)"
                                                   : "failed: " + esc(str(at(dr, "failure")))) +
             ".</p>\n<ul>";
        for (const Jv& s : at(dr, "solutions").items)
            h += "<li>branch " + esc(str(at(s, "branch"))) + ": k = " + esc(str(at(s, "k"))) + ", residual of (12) " +
                 esc(str(at(s, "residual_12_max_abs"))) + ", sup |u' &middot; v| &lt;= " + esc(str(at(s, "sup_abs_u_prime_dot_v_bound"))) + "</li>";
        h += "</ul>\n";
    }
    const Jv& st = at(ann, "stages");
    if (!st.is(Jv::Kind::null)) h += "<p>Stages:</p><pre>" + esc(canonical(st)) + "</pre>\n";
    return h;
}

const char* style =
    "<style>body{font-family:sans-serif;max-width:1300px;margin:2em auto;padding:0 1.5em;color:#222}table{border-collapse:collapse}"
    "td,th{border:1px solid #bbb;padding:3px 8px;text-align:left;vertical-align:top}.proved{color:#1e8449;font-weight:bold}"
    ".refuted{color:#c0392b;font-weight:bold}.undecided{color:#b9770e;font-weight:bold}figure{display:inline-block;margin:8px}"
    "figcaption{max-width:400px;font-size:13px}pre{background:#f4f4f4;padding:8px;white-space:pre-wrap;overflow-wrap:anywhere}</style>";

std::string segment_body(const Jv& cert) {
    std::string h = "<h2>Claims</h2>\n" + claims_table(at(cert, "claims"));
    h += "<h2>The case decided, and why</h2>\n" + case_section(at(cert, "claims"));
    h += "<h2>Where the double run disagreed</h2>\n" + disagreements(at(at(cert, "annotations"), "double_agreement"));
    h += "<h2>Figures</h2>\n";
    int n = 0;
    for (const Jv& c : at(at(cert, "witness"), "curves").items) h += curve_figures(curve(c, str(at(c, "branch"))), n++);
    if (n == 0) h += "<p>None: the certificate holds no curve (no interpolant of these data is emitted).</p>\n";
    return h;
}

/// witness.choice (what rmdf chose for the free parameters) and annotations.shape (measured on the
/// witness; the checker measures it again, rmdf/verify/shape.hpp).
std::string motion_section(const Jv& choice, const Jv& shape) {
    const std::size_t rolls = at(choice, "frames").items.size();
    const bool t = at(choice, "t_i").is(Jv::Kind::array);
    std::string h = rolls == 0 && !t ? "<p>Every roll and the initial tangent as given.</p>\n"
                                     : "<p>Chosen by rmdf (the witness; the least path length over the chord polyline through the keys): " +
                                           std::to_string(rolls) + " free roll(s)" + (t ? " and the initial tangent" : "") + ".</p>\n";
    if (!shape.is(Jv::Kind::object)) return h + "<p>Shape: not measured.</p>\n";
    auto num = [&](const char* k) { return std::strtod(str(at(shape, k)).c_str(), nullptr); };
    char line[700], sweep[160];
    if (at(shape, "sweep_over_great_circle").is(Jv::Kind::number))
        std::snprintf(sweep, sizeof sweep, "%.3f&times; the great-circle angles between the keys", num("sweep_over_great_circle"));
    else std::snprintf(sweep, sizeof sweep, "%.3g rad (the keys' directions lie within 1e-6 rad: no ratio to their great circle)", num("sweep"));
    std::snprintf(line, sizeof line,
                  "<p>Shape (measured in double on the certified curves; the checker measures it again and finds the same to 1e-9): length %.4g, "
                  "%.3f&times; the chord polyline through the keys; the view sweeps "
                  "%s; horizon tilt up to %.1f&deg;; %s.</p>\n",
                  num("length"), num("length_over_chord"), sweep, num("horizon_tilt") * 57.29577951308232,
                  num("below_lowest_key") > 0 ? ("dips " + std::to_string(num("below_lowest_key")).substr(0, 6) + " below the lowest key").c_str()
                                              : "never below the lowest key");
    return h + line;
}

/// A report's HTML sentence as plain text (the Markdown report's): tags dropped, the entities this file writes decoded.
std::string plain_text(const std::string& h) {
    std::string out;
    for (std::size_t k = 0; k < h.size(); ++k) {
        if (h[k] == '<') {
            const std::size_t e = h.find('>', k);
            if (e == std::string::npos) break;
            if (h.compare(k, 4, "</p>") == 0) out += ' ';
            k = e;
            continue;
        }
        if (h[k] == '&') {
            static const std::pair<const char*, const char*> entities[] = {{"&times;", "x"}, {"&deg;", " deg"}, {"&middot;", "."}, {"&mdash;", "--"},
                                                                           {"&gt;", ">"},    {"&lt;", "<"},     {"&amp;", "&"}};
            bool done = false;
            for (const auto& en : entities)
                if (h.compare(k, std::strlen(en.first), en.first) == 0) {
                    out += en.second;
                    k += std::strlen(en.first) - 1;
                    done = true;
                    break;
                }
            if (done) continue;
        }
        out += h[k] == '\n' ? ' ' : h[k];
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

std::string spline_body(const Jv& cert) {
    std::string h =
        "<h2>Segments and joints</h2>\n<table><tr><th>segment</th><th>verdict</th><th>claims not proved</th><th>branch (great-circle "
        "deviation)</th></tr>\n";
    const Jv& asegs = at(at(cert, "annotations"), "segments");
    std::vector<Curve> chosen;
    const Jv& ws = at(at(cert, "witness"), "segments");
    for (std::size_t j = 0; j < at(cert, "segments").items.size(); ++j) {
        const Jv& s = at(at(cert, "segments"), j);
        std::string weak;
        for (const Jv& c : at(s, "claims").items)
            if (str(at(c, "verdict")) != "proved") weak += esc(str(at(c, "id"))) + ": " + verdict_span(str(at(c, "verdict"))) + " ";
        const Jv& w = at(ws, j);
        const long pick = std::strtol(str(at(w, "chosen")).c_str(), nullptr, 10);
        const Jv& c = at(at(w, "curves"), static_cast<std::size_t>(std::max(0L, pick)));
        // the pick and the deviations the checker measured again (a pick of larger deviation is the witness's: said so)
        std::string branch = c.is(Jv::Kind::object) ? esc(str(at(c, "branch"))) : "none";
        const Jv& dev = at(at(asegs, j), "deviations");
        if (dev.is(Jv::Kind::array) && dev.items.size() == 2 && (pick == 0 || pick == 1)) {
            const double mine = std::strtod(str(at(dev, static_cast<std::size_t>(pick))).c_str(), nullptr),
                         other = std::strtod(str(at(dev, static_cast<std::size_t>(1 - pick))).c_str(), nullptr);
            char b[96];
            std::snprintf(b, sizeof b, " (%.3g; the other %.3g%s)", mine, other, mine > other ? ": not the least" : "");
            branch += b;
        } else if (dev.is(Jv::Kind::array) && dev.items.size() == 1) {
            char b[64];
            std::snprintf(b, sizeof b, " (%.3g; the only interpolant)", std::strtod(str(at(dev, std::size_t(0))).c_str(), nullptr));
            branch += b;
        }
        h += "<tr><td>" + std::to_string(j) + " (nodes " + std::to_string(j) + " -&gt; " + std::to_string(j + 1) + ")</td><td>" +
             verdict_span(str(at(s, "verdict"))) + "</td><td>" + (weak.empty() ? "none" : weak) + "</td><td>" + branch + "</td></tr>\n";
        if (c.is(Jv::Kind::object)) chosen.push_back(curve(c, str(at(c, "branch"))));
    }
    h += "</table>\n<p>Joints:</p>" + claims_table(at(cert, "joints"));
    h += "<h2>The motion</h2>\n" + motion_section(at(at(cert, "witness"), "choice"), at(at(cert, "annotations"), "shape"));
    h += "<h2>Figure</h2>\n" + spline_figure(chosen);
    for (std::size_t j = 0; j < at(cert, "segments").items.size(); ++j)
        h += "<h2>Segment " + std::to_string(j) + "</h2>\n" + claims_table(at(at(at(cert, "segments"), j), "claims"));
    return h;
}

std::string audit_body(const Jv& cert) {
    std::string h = "<h2>Claims on the audited curve</h2>\n" + claims_table(at(cert, "claims"));
    h += "<h2>The certified interpolants of the data (the reference)</h2>\n" + claims_table(at(at(cert, "reference"), "claims"));
    h += "<h2>Figures</h2>\n";
    const Jv& pc = at(at(cert, "parsed"), "curve");
    const Jv& rec = at(at(cert, "witness"), "recovered");
    Jv g = pc;
    if (rec.is(Jv::Kind::object)) {
        g.set("A", at(rec, "A"));
        g.set("W", Jv::array());  // recomputed below from A
    }
    if (at(g, "A").is(Jv::Kind::array)) {
        Curve c = curve(g, "audited");
        if (rec.is(Jv::Kind::object)) {  // W of (14) from the recovered A
            const Q a01(c.A[0].conj() * c.A[1]), a12(c.A[1].conj() * c.A[2]);
            const Q p01(a01.w, a01.x, 0, 0), p12(a12.w, a12.x, 0, 0);
            c.W[0] = Q(1, 0, 0, 0);
            c.W[1] = p01 / norm2(c.A[0]);
            c.W[2] = (p01 * p12) / norm2(p01);
        }
        h += curve_figures(c, 0);
    }
    return h;
}

/// The statement's options as "name value" pairs, max_degree 0 said to be no limit (the format's
/// spelling of "no --max-degree given").
std::string options_text(const Jv& options) {
    std::string out;
    for (const auto& [k, v] : options.members) {
        const std::string value = v.is(Jv::Kind::string) ? v.text : canonical(v);
        // (the format writes "no --max-degree" as 0, which the command never takes: said as what it means, the
        // thirteenth run-through's F18)
        out += (out.empty() ? "" : ", ") + k + " " + (k == "max_degree" && value == "0" ? std::string("none (no limit)") : value);
    }
    return out.empty() ? canonical(options) : out;
}

std::string data_section(const Jv& cert) {
    std::string h = "<h2>Statement</h2>\n<p>The input as given:</p><pre>" + esc(str(at(at(cert, "statement"), "input"))) + "</pre>\n";
    if (at(at(cert, "statement"), "curve").is(Jv::Kind::string))
        h += "<p>The audited curve as given:</p><pre>" + esc(str(at(at(cert, "statement"), "curve"))) + "</pre>\n";
    h += "<p>Options: " + esc(options_text(at(at(cert, "statement"), "options"))) + "</p>\n";
    if (!at(cert, "parsed").is(Jv::Kind::null)) h += "<p>As parsed (exact):</p><pre>" + esc(canonical(at(cert, "parsed"))) + "</pre>\n";
    return h;
}

}  // namespace

std::string html_report(const std::string& text) {
    const Report r = read(text);
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rmdf certificate report</title>\n" << style << "</head><body>\n";
    h << "<h1>rmdf certificate (" << esc(r.kind) << "): " << verdict_span(str(at(r.cert, "verdict"))) << "</h1>\n";
    h << "<p>Certificate format version " << esc(str(at(r.cert, "version"))) << ". Scheme: Farouki, Giannelli, Sestini (2011).</p>\n";
    h << checker_section(r.check);
    if (r.kind == "spline") h << spline_body(r.cert);
    else if (r.kind == "audit") h << audit_body(r.cert);
    else h << segment_body(r.cert);
    h << data_section(r.cert);
    h << "<h2>Annotations</h2>\n";
    const Jv& toolkit = at(at(r.cert, "annotations"), "toolkit");
    if (r.kind == "spline") {
        for (std::size_t j = 0; j < at(at(r.cert, "annotations"), "segments").items.size(); ++j)
            h << "<h3>Segment " << j << "</h3>\n" << annotations_section(at(at(at(r.cert, "annotations"), "segments"), j), toolkit);
    } else if (r.kind == "audit") {
        h << annotations_section(at(at(r.cert, "annotations"), "reference"), toolkit);
    } else {
        h << annotations_section(at(r.cert, "annotations"), toolkit);
    }
    h << "</body></html>\n";
    return h.str();
}

std::string disagreement_line(const nlohmann::json& disagreement) {
    Jv d;
    std::string error;
    if (!parse_json_strict(disagreement.dump(), d, error)) return disagreement.dump();  // (cannot happen: nlohmann's own text)
    return disagreement_text(d);
}

namespace {
/// The Markdown report; its figures inline, or as files of `stem` (figures gets them) when `files`.
std::string markdown_text(const std::string& text, bool files, const std::string& stem, std::vector<std::pair<std::string, std::string>>& figures) {
    const Report r = read(text);
    std::ostringstream m;
    // every text of the certificate is written as text: a table cell holds no bare "|" (|A(t)|^2 in a
    // statement would split the row), no line break (which would end the table and let a forged
    // certificate add its own "Checked" heading) and no HTML (a Markdown viewer renders it)
    auto cell = [](const std::string& x) {
        std::string out;
        for (const char ch : x)
            out += ch == '|'                  ? std::string("\\|")
                   : ch == '\n' || ch == '\r' ? std::string(" ")
                   : ch == '<'                ? std::string("&lt;")  // (no tag opens; '>' alone opens nothing in a cell)
                   : ch == '&'                ? std::string("&amp;")
                                              : std::string(1, ch);
        return out;
    };
    // the title says what the checker found: the certificate's own verdict only when the checker accepts it
    m << "# rmdf certificate (" << cell(r.kind) << "): "
      << (r.check.ok()                                            ? cell(str(at(r.cert, "verdict")))
          : r.check.status == Verification::Status::cannot_verify ? std::string("not verified (the checker cannot verify it)")
                                                                  : std::string("rejected by the checker"))
      << "\n\n";
    m << (r.check.ok()                                            ? "Checked: the checker derives every claim below, field for field.\n"
          : r.check.status == Verification::Status::cannot_verify ? "The checker cannot verify this certificate: " + cell(r.check.undecidable) + "\n"
                                                                  : "The checker rejects this certificate: nothing below is established.\n");
    auto table = [&](const Jv& claims) {
        m << "\n| claim | verdict | method | statement |\n| --- | --- | --- | --- |\n";
        for (const Jv& c : claims.items)
            m << "| " << cell(str(at(c, "id"))) << " | " << cell(str(at(c, "verdict"))) << " | " << cell(str(at(c, "method"))) << " | "
              << cell(str(at(c, "statement"))) << " |\n";
    };
    auto disagreed = [&](const Jv& ann, const std::string& heading) {
        m << "\n" << heading << " (an annotation derived from the recorded double run; no part of the verdict)\n\n";
        bool any = false;
        for (const Jv& d : at(at(at(ann, "double_agreement"), "evidence"), "disagreements").items) {
            m << "- " << cell(disagreement_text(d)) << "\n";
            any = true;
        }
        if (!any) m << "Nowhere.\n";
    };
    if (r.kind == "spline") {
        for (std::size_t j = 0; j < at(r.cert, "segments").items.size(); ++j) {
            m << "\n## Segment " << j << "\n";
            table(at(at(at(r.cert, "segments"), j), "claims"));
            disagreed(at(at(at(r.cert, "annotations"), "segments"), j), "### Where the double run disagreed on segment " + std::to_string(j));
        }
        m << "\n## Joints\n";
        table(at(r.cert, "joints"));
        m << "\n## The motion\n\n"
          << cell(plain_text(motion_section(at(at(r.cert, "witness"), "choice"), at(at(r.cert, "annotations"), "shape")))) << "\n";
    } else {
        table(at(r.cert, "claims"));
        disagreed(at(r.cert, "annotations"), "## Where the double run disagreed");
    }
    {
        // a fence longer than any run of backticks in the input (which would close a shorter one)
        const std::string input = str(at(at(r.cert, "statement"), "input"));
        std::size_t run = 0, longest = 0;
        for (const char ch : input) longest = std::max(longest, run = ch == '`' ? run + 1 : 0);
        const std::string fence(std::max<std::size_t>(3, longest + 1), '`');
        m << "\n## Data\n\n" << fence << "json\n" << input << (input.empty() || input.back() != '\n' ? "\n" : "") << fence << "\n";
    }
    // the figures: inline, or each <figure><svg>...</svg><figcaption>C</figcaption></figure> as a file and an
    // image with C below it ("Figure 2a: ..." names the file stem.figure-2a.svg; another caption `name`)
    auto emit = [&](const std::string& f, const std::string& name) {
        if (!files) {
            m << f;
            return;
        }
        const std::string base = stem.substr(stem.find_last_of('/') == std::string::npos ? 0 : stem.find_last_of('/') + 1);
        for (std::size_t at0 = f.find("<figure>"); at0 != std::string::npos; at0 = f.find("<figure>", at0 + 1)) {
            const std::size_t s0 = f.find("<svg", at0), s1 = f.find("</svg>", at0), c0 = f.find("<figcaption>", at0),
                              c1 = f.find("</figcaption>", at0);
            if (s1 == std::string::npos || c1 == std::string::npos) break;
            const std::string caption = f.substr(c0 + 12, c1 - c0 - 12);
            const std::string number = caption.rfind("Figure ", 0) == 0 ? caption.substr(7, caption.find(':') - 7) : name;
            const std::string file = ".figure-" + number + ".svg";
            figures.emplace_back(stem + file, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + f.substr(s0, s1 + 6 - s0) + "\n");
            m << "![Figure " << number << "](" << base << file << ")\n\n" << caption << "\n\n";
        }
    };
    if (r.kind == "segment") {
        m << "\n## Figures\n\n";
        int n = 0;
        for (const Jv& c : at(at(r.cert, "witness"), "curves").items) emit(curve_figures(curve(c, str(at(c, "branch"))), n++), "");
        if (n == 0) m << "None: the certificate holds no curve (no interpolant of these data is emitted).\n";
    } else if (r.kind == "spline") {
        std::vector<Curve> chosen;
        const Jv& ws = at(at(r.cert, "witness"), "segments");
        for (const Jv& w : ws.items) {
            const long pick = std::strtol(str(at(w, "chosen")).c_str(), nullptr, 10);
            const Jv& c = at(at(w, "curves"), static_cast<std::size_t>(std::max(0L, pick)));
            if (c.is(Jv::Kind::object)) chosen.push_back(curve(c, str(at(c, "branch"))));
        }
        m << "\n## Figure\n\n";
        emit(spline_figure(chosen), "spline");
    }
    return m.str();
}
}  // namespace

std::string markdown_report(const std::string& text) {
    std::vector<std::pair<std::string, std::string>> none;
    return markdown_text(text, false, "", none);
}

Markdown_report markdown_report_files(const std::string& text, const std::string& stem) {
    Markdown_report r;
    r.text = markdown_text(text, true, stem, r.figures);
    return r;
}

std::string figure_stem(const std::string& path) {
    const std::size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
    return dot != std::string::npos && dot > 0 && (slash == std::string::npos || dot > slash + 1) ? path.substr(0, dot) : path;
}

std::string html_report(const nlohmann::json& cert) { return html_report(cert.dump(2) + "\n"); }
std::string markdown_report(const nlohmann::json& cert) { return markdown_report(cert.dump(2) + "\n"); }

}  // namespace rmdf
