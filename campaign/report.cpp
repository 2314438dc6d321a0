// `rmdf fuzz-report`: a campaign summarised by parametrization, pole and decade of eps.
#include "rmdf/campaign/campaign.hpp"
#include "rmdf/reports/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "rmdf/numeric/errors.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

/// What one line of `rmdf fuzz` says, as the report needs it (absent values are negative).
struct Case {
    std::string parametrization = "paper", pole = "?";
    double eps = 0, seconds = 0;
    bool undecided = false, wrong = false, label = false, wrong_camera = false;
    double coef = -1, point = -1, frames = -1, kmax = -1;
    bool conditioned = false, count_changes = false, degree_changes = false;
    double forced = -1, measured = -1, forced_frames = -1, measured_frames = -1;
};

double number(const json& j) {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) try {
            return std::stod(j.get<std::string>());
        } catch (const std::exception&) {}
    return -1;
}

double member(const json& j, const char* key) { return j.is_object() && j.contains(key) ? number(j[key]) : -1; }

/// The members a report reads, of the type rmdf fuzz writes them (absent: `dflt`); another type is a line rmdf fuzz
/// did not write, named with its field (nlohmann's value() would throw a type_error: "internal error").
std::string text_member(const json& j, const char* key, const char* dflt, const std::string& where) {
    if (!j.is_object() || !j.contains(key)) return dflt;
    if (!j[key].is_string()) throw Input_error(where + "." + key, "not a string (not a line of rmdf fuzz)");
    return j[key].get<std::string>();
}
bool flag_member(const json& j, const char* key, bool dflt, const std::string& where) {
    if (!j.is_object() || !j.contains(key)) return dflt;
    if (!j[key].is_boolean()) throw Input_error(where + "." + key, "not true or false (not a line of rmdf fuzz)");
    return j[key].get<bool>();
}
int count_member(const json& j, const char* key, const std::string& where) {
    if (!j.is_object() || !j.contains(key)) return 0;
    const json& x = j[key];
    if (!x.is_number_integer() || x.get<long long>() < 0 || x.get<long long>() > 1000)
        throw Input_error(where + "." + key, "not an integer in [0, 1000] (not a line of rmdf fuzz)");
    return x.get<int>();
}

Case read_case(const json& j, const std::string& where) {
    if (!j.is_object() || !j.contains("eps") || !j["eps"].is_number() || !(j["eps"].get<double>() > 0))
        throw Input_error(where + ".eps", "missing or not a positive number");
    Case c;
    c.eps = j["eps"].get<double>();
    c.pole = text_member(j, "near", "?", where);
    c.parametrization = text_member(j, "parametrization", "paper", where);
    if (j.contains("seconds") && !j["seconds"].is_number()) throw Input_error(where + ".seconds", "not a number (not a line of rmdf fuzz)");
    c.seconds = j.contains("seconds") ? j["seconds"].get<double>() : 0.0;
    const std::string verdict = text_member(j, "verdict", "", where);  // (one of four: check_line)
    c.undecided = verdict == "undecided" || verdict == "error";
    // wrong: the certificate proves the double run's result different (an undecided agreement is not counted)
    c.wrong = j.contains("double_disagrees") ? flag_member(j, "double_disagrees", false, where) : !flag_member(j, "double_agrees", true, where);
    if (j.contains("disagreements") && j["disagreements"].is_array())
        for (const json& d : j["disagreements"]) c.label = c.label || (d.is_object() && d.contains("label"));
    const json& de = j.contains("double_errors") ? j["double_errors"] : json();
    c.coef = member(de, "coefficients");
    c.point = member(de, "end_point");
    c.frames = member(de, "frames");
    if (j.contains("certified") && j["certified"].is_object() && j["certified"].contains("k")) {
        if (!j["certified"]["k"].is_array()) throw Input_error(where + ".certified.k", "not an array of degrees (not a line of rmdf fuzz)");
        for (const json& k : j["certified"]["k"]) c.kmax = std::max(c.kmax, number(k));
    }
    const int ccount = j.contains("certified") ? count_member(j["certified"], "count", where + ".certified") : 0;
    const int dcount = j.contains("double") ? count_member(j["double"], "count", where + ".double") : 0;
    // wrong as a camera: a different number of interpolants, or frames that differ by more than 1e-6
    c.wrong_camera = !c.undecided && (ccount != dcount || c.frames > 1e-6);
    const json& cj = j.contains("conditioning") ? j["conditioning"] : json();
    if (ccount > 0 && cj.is_object() && cj.contains("forced_coefficients")) {
        c.conditioned = true;
        c.count_changes = flag_member(cj, "count_changes", false, where + ".conditioning");
        c.degree_changes = flag_member(cj, "degree_changes", false, where + ".conditioning");
        c.forced = member(cj, "forced_coefficients");
        c.measured = member(cj, "double_coefficients");
        c.forced_frames = member(cj, "forced_frames");
        c.measured_frames = member(cj, "double_frames");
    }
    return c;
}

/// The cases of a campaign gathered from its files (one per case; `set` says what was found).
std::vector<Case> read_cases(const std::vector<std::string>& files, Campaign_set& set) {
    std::vector<Case> out;
    set = gather_campaign(files, [&](const json& j, const std::string& where) { out.push_back(read_case(j, where)); });
    return out;
}

using Key = std::tuple<std::string, std::string, int>;  // parametrization, pole, decade
Key key_of(const Case& c) { return {c.parametrization, c.pole, static_cast<int>(std::floor(std::log10(c.eps)))}; }

double median(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !(x >= 0); }), v.end());
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
double worst(const std::vector<double>& v) {
    double m = std::nan("");
    for (double x : v)
        if (x >= 0 && !(x <= m)) m = x;
    return m;
}
double pct(long a, long n) { return n ? 100.0 * a / n : 0.0; }

/// A number in a fixed width: scientific, so that any magnitude keeps the columns aligned.
std::string sci(double x) {
    char b[32];
    if (std::isnan(x)) return "         -";
    std::snprintf(b, sizeof b, "%10.2e", x);
    return b;
}

struct Group {
    std::vector<const Case*> cases;
    template <class F> std::vector<double> values(F f) const {
        std::vector<double> v;
        for (const Case* c : cases) v.push_back(f(*c));
        return v;
    }
    template <class F> long count(F f) const {
        long n = 0;
        for (const Case* c : cases) n += f(*c) ? 1 : 0;
        return n;
    }
};

std::map<Key, Group> group(const std::vector<Case>& cases) {
    std::map<Key, Group> g;
    for (const Case& c : cases) g[key_of(c)].cases.push_back(&c);
    return g;
}

std::string label(const Key& k) {
    char b[64];
    std::snprintf(b, sizeof b, "%-8s %-4s 1e%-4d", std::get<0>(k).c_str(), std::get<1>(k).c_str(), std::get<2>(k));
    return b;
}

std::string results_table(const std::map<Key, Group>& groups) {
    std::string out;
    char row[400];
    std::snprintf(row, sizeof row, "%-19s %6s %7s %7s %7s %7s %10s %10s %10s %10s %10s %8s\n", "param.   pole decade", "cases", "wrong", "camera",
                  "labels", "undec.", "coef med", "coef worst", "frame med", "frame max", "k max", "ms/case");
    out += row;
    for (const auto& [key, g] : groups) {
        const long n = static_cast<long>(g.cases.size());
        double secs = 0;
        for (const Case* c : g.cases) secs += c->seconds;
        std::snprintf(row, sizeof row, "%s %6ld %6.2f%% %6.2f%% %6.2f%% %6.2f%% %s %s %s %s %s %8.2f\n", label(key).c_str(), n,
                      pct(g.count([](const Case& c) { return c.wrong; }), n), pct(g.count([](const Case& c) { return c.wrong_camera; }), n),
                      pct(g.count([](const Case& c) { return c.label; }), n), pct(g.count([](const Case& c) { return c.undecided; }), n),
                      sci(median(g.values([](const Case& c) { return c.coef; }))).c_str(),
                      sci(worst(g.values([](const Case& c) { return c.coef; }))).c_str(),
                      sci(median(g.values([](const Case& c) { return c.frames; }))).c_str(),
                      sci(worst(g.values([](const Case& c) { return c.frames; }))).c_str(),
                      sci(worst(g.values([](const Case& c) { return c.kmax; }))).c_str(), 1000 * secs / std::max(n, 1L));
        out += row;
    }
    out +=
        "wrong: the double run's interpolants are proved to differ from the certified ones (number, k, or coefficients\n"
        "certainly beyond 1e-6); camera: a different number of interpolants, or camera frames (o, u, v) farther than\n"
        "1e-6 from the certified (emitted exact) curve's at 47 matched parameters; labels: it labels an interpolant A/B\n"
        "differently; coef: its largest coefficient error (certified bound, relative to max(1, |coefficient|)); frame:\n"
        "its largest frame distance; k max: the largest certified degree of rho.\n";
    return out;
}

std::string conditioning_table(const std::map<Key, Group>& groups) {
    std::string out = "\nConditioning: how far the exact solution moves when the exact data move by one ulp (MPFR, 60 digits)\n";
    char row[400];
    std::snprintf(row, sizeof row, "%-19s %6s %9s %10s %10s %10s %10s %10s %10s %10s %9s %9s\n", "param.   pole decade", "cases", "n changes",
                  "forced med", "forced max", "double med", "excess med", "fr. forced", "fr. double", "fr. excess", "wrong w.c", "cam. w.c.");
    out += row;
    for (const auto& [key, g] : groups) {
        std::vector<double> forced, measured, excess, fforced, fmeasured, fexcess;
        long conditioned = 0, changes = 0, wrong_well = 0, camera_well = 0;
        for (const Case* c : g.cases) {
            if (!c->conditioned) continue;
            ++conditioned;
            if (c->count_changes) {
                ++changes;
                continue;
            }
            forced.push_back(c->forced);
            fforced.push_back(c->forced_frames);
            if (c->measured >= 0) {
                measured.push_back(c->measured);
                excess.push_back(std::max(c->measured, 1e-17) / std::max(c->forced, 1e-17));
            }
            if (c->measured_frames >= 0) {
                fmeasured.push_back(c->measured_frames);
                fexcess.push_back(std::max(c->measured_frames, 1e-17) / std::max(c->forced_frames, 1e-17));
            }
            if (c->wrong && c->forced < 1e-8 && !c->degree_changes) ++wrong_well;
            if (c->wrong_camera && c->forced_frames >= 0 && c->forced_frames < 1e-8) ++camera_well;
        }
        const long n = static_cast<long>(g.cases.size());
        std::snprintf(row, sizeof row, "%s %6ld %8.2f%% %s %s %s %s %s %s %s %8.2f%% %8.2f%%\n", label(key).c_str(), conditioned,
                      pct(changes, conditioned), sci(median(forced)).c_str(), sci(worst(forced)).c_str(), sci(median(measured)).c_str(),
                      sci(median(excess)).c_str(), sci(median(fforced)).c_str(), sci(median(fmeasured)).c_str(), sci(median(fexcess)).c_str(),
                      pct(wrong_well, n), pct(camera_well, n));
        out += row;
    }
    out +=
        "n changes: the number of interpolants changes under such a perturbation (a decision no arithmetic on rounded\n"
        "data can make right); forced: the solution's movement (coefficients, same measure as coef; fr.: camera frames);\n"
        "double: the double run's error against the same MPFR solution; excess: double / forced per case (about 1: the\n"
        "double path loses no more than the problem forces; much more: the formulas add error); wrong w.c., cam. w.c.:\n"
        "double wrong (by coefficients, as a camera) where the problem is well conditioned (forced < 1e-8, no change of the\n"
        "number of interpolants, nor, by coefficients, of a degree k); the perturbations: the data rounded to double, the\n"
        "final frame rolled by +-2^-53 rad, and four sign patterns of one ulp.\n";
    return out;
}

std::string before_after_table(const std::map<Key, Group>& after, const std::map<Key, Group>& before) {
    std::string out = "\nBefore / after (the first file is after)\n";
    char row[400];
    std::snprintf(row, sizeof row, "%-19s %21s %21s %17s %17s %21s\n", "param.   pole decade", "double med (coef)", "double max (coef)", "wrong",
                  "camera", "frames med");
    out += row;
    std::snprintf(row, sizeof row, "%-19s %10s %10s %10s %10s %8s %8s %8s %8s %10s %10s\n", "", "before", "after", "before", "after", "before",
                  "after", "before", "after", "before", "after");
    out += row;
    for (const auto& [key, a] : after) {
        auto it = before.find(key);
        if (it == before.end()) continue;
        const Group& b = it->second;
        auto med = [](const Group& g) { return median(g.values([](const Case& c) { return c.conditioned && !c.count_changes ? c.measured : -1; })); };
        auto mx = [](const Group& g) { return worst(g.values([](const Case& c) { return c.conditioned && !c.count_changes ? c.measured : -1; })); };
        auto wr = [](const Group& g) { return pct(g.count([](const Case& c) { return c.wrong; }), static_cast<long>(g.cases.size())); };
        auto cam = [](const Group& g) { return pct(g.count([](const Case& c) { return c.wrong_camera; }), static_cast<long>(g.cases.size())); };
        auto fr = [](const Group& g) { return median(g.values([](const Case& c) { return c.frames; })); };
        std::snprintf(row, sizeof row, "%s %s %s %s %s %7.2f%% %7.2f%% %7.2f%% %7.2f%% %s %s\n", label(key).c_str(), sci(med(b)).c_str(),
                      sci(med(a)).c_str(), sci(mx(b)).c_str(), sci(mx(a)).c_str(), wr(b), wr(a), cam(b), cam(a), sci(fr(b)).c_str(),
                      sci(fr(a)).c_str());
        out += row;
    }
    return out;
}

std::string plot_html(const std::vector<Case>& cases, const std::string& tables) {
    Plot_axis x{"angular distance eps of o_f from the pole (rad)"}, y{"largest coefficient error (relative)"};
    x.log = y.log = true;
    Plot_series forced{"the error one ulp of the data forces (a count change drawn at 1)", "#888"}, plus{"double run, near +i", "#2e86c1"},
        minus{"double run, near -i", "#c0392b"};
    forced.line = plus.line = minus.line = false;
    forced.hollow = true;
    forced.radius = 3.5;
    plus.radius = minus.radius = 2.5;
    for (const Case& c : cases) {
        if (c.conditioned && c.forced >= 0) {
            forced.x.push_back(c.eps);
            forced.y.push_back(c.count_changes ? 1.0 : std::max(c.forced, 1e-18));
        }
        const double e = c.measured >= 0 ? c.measured : c.coef;
        if (e >= 0) {
            Plot_series& p = c.pole == "+i" ? plus : minus;
            p.x.push_back(c.eps);
            p.y.push_back(std::max(e, 1e-18));  // an error below 1e-18 (exact agreement) is drawn at 1e-18
        }
    }
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rmdf fuzz report</title>"
         "<style>body{font-family:sans-serif;max-width:1300px;margin:2em auto;padding:0 "
         "1.5em;color:#222}pre{background:#f4f4f4;padding:8px;overflow-x:auto}"
         "figcaption{max-width:900px;font-size:13px}</style></head><body><h1>Double arithmetic near o_f = +-i</h1><pre>"
      << html_text(tables) << "</pre><figure>" << svg_plot("Coefficient error of the double run against eps", x, y, {forced, plus, minus}, 960, 520)
      << "<figcaption>Each dot is one case: the double run's largest coefficient error relative to the certified solution (against the "
         "MPFR solution of the same rounded data where the conditioning was measured), and, as rings, the error that moving every "
         "coordinate of the data by one ulp forces on the exact solution. Errors below 1e-18 are drawn at "
         "1e-18.</figcaption></figure></body></html>\n";
    return h.str();
}

}  // namespace

std::string campaign_report(const std::vector<std::string>& files, std::string* html, const std::vector<std::string>* before,
                            Campaign_set* gathered) {
    Campaign_set set;
    const std::vector<Case> cases = read_cases(files, set);
    const std::map<Key, Group> groups = group(cases);
    std::string out = set.summary() + "\n" + results_table(groups) + conditioning_table(groups);
    if (before) {
        Campaign_set earlier_set;
        const std::vector<Case> earlier = read_cases(*before, earlier_set);
        out += before_after_table(groups, group(earlier));
    }
    if (html) *html = plot_html(cases, out);
    if (gathered) *gathered = std::move(set);
    return out;
}

}  // namespace rmdf
