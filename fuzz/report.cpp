// `rmdf fuzz-report`: a campaign summarised by pole and decade of eps.
#include "rmdf/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "rmdf/errors.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

struct Bucket {
    long n = 0, wrong = 0, undecided = 0, label = 0;
    long conditioned = 0;     ///< cases with a conditioning measurement (an interpolant exists)
    long count_changes = 0;   ///< the number of interpolants changes under one-ulp data perturbations
    long wrong_well = 0;      ///< double wrong although the problem is well conditioned there
    std::vector<double> coef, point, forced, measured, excess;
    double seconds = 0;
};
using Buckets = std::map<std::pair<std::string, int>, Bucket>;
struct Point {
    std::string pole;
    double eps, coef, forced;
};

Buckets read_buckets(const std::string& jsonl, std::vector<Point>* points) {
    Buckets b;
    std::istringstream in(jsonl);
    std::string l;
    long lines = 0;
    while (std::getline(in, l)) {
        if (l.empty()) continue;
        json j;
        try {
            j = json::parse(l);
        } catch (const std::exception&) {
            throw Input_error("line " + std::to_string(lines + 1), "not a JSON line of rmdf fuzz");
        }
        ++lines;
        if (!j.is_object() || !j.contains("eps") || !j["eps"].is_number() || !(j["eps"].get<double>() > 0))
            throw Input_error("line " + std::to_string(lines) + ".eps", "missing or not a positive number");
        const double eps = j["eps"].get<double>();
        const int dec = static_cast<int>(std::floor(std::log10(eps)));
        Bucket& k = b[{j.value("near", "?"), dec}];
        ++k.n;
        k.seconds += j.value("seconds", 0.0);
        if (j.value("verdict", "") == "undecided" || j.value("verdict", "") == "error") ++k.undecided;
        // wrong: the certificate proves the double run's result different (an undecided agreement is not counted)
        const bool wrong = j.contains("verdicts") && j["verdicts"].is_object() && j["verdicts"].contains("double-agreement")
                               ? j["verdicts"]["double-agreement"] == "refuted"
                               : !j.value("double_agrees", true);
        if (wrong) ++k.wrong;
        bool lab = false;
        if (j.contains("disagreements"))
            for (const json& d : j["disagreements"]) lab = lab || d.contains("label");
        if (lab) ++k.label;
        double c = -1;  // the double run's coefficient error, when it has one (a double solution matched)
        if (j.contains("double_errors") && j["double_errors"].is_object()) {
            const json& de = j["double_errors"];
            if (de.contains("coefficients") && de["coefficients"].is_number()) k.coef.push_back(c = de["coefficients"].get<double>());
            if (de.contains("end_point") && de["end_point"].is_number()) k.point.push_back(de["end_point"].get<double>());
        }
        const bool has_curve = j.contains("certified") && j["certified"].value("count", 0) > 0;
        if (has_curve && j.contains("conditioning") && j["conditioning"].contains("forced_coefficients")) {
            ++k.conditioned;
            const bool changes = j["conditioning"].value("count_changes", false);
            const double f = j["conditioning"].value("forced_coefficients", 0.0);
            const json& cj = j["conditioning"];
            const double dm = cj.contains("double_coefficients") && cj["double_coefficients"].is_number() ? cj["double_coefficients"].get<double>() : -1;
            if (changes) ++k.count_changes;
            else {
                k.forced.push_back(f);
                if (dm >= 0) {
                    k.measured.push_back(dm);
                    k.excess.push_back(std::max(dm, 1e-17) / std::max(f, 1e-17));
                }
                if (wrong && f < 1e-8) ++k.wrong_well;
            }
            if (points && (dm >= 0 || c >= 0)) points->push_back({j.value("near", "?"), eps, dm >= 0 ? dm : c, changes ? 1.0 : f});
        } else if (points && c >= 0)
            points->push_back({j.value("near", "?"), eps, c, -1});
    }
    return b;
}

double median(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
double worst(const std::vector<double>& v) { return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end()); }
double pct(long a, long n) { return n ? 100.0 * a / n : 0.0; }

}  // namespace

std::string campaign_report(const std::string& jsonl, std::string* html, const std::string* before) {
    std::vector<Point> points;
    const Buckets b = read_buckets(jsonl, &points);
    std::string out;
    char row[600];
    std::snprintf(row, sizeof row, "%-4s %-7s %6s %8s %8s %8s %10s %10s %10s %8s\n", "pole", "decade", "cases", "wrong", "labels",
                  "undec.", "coef med", "coef worst", "point max", "ms/case");
    out += row;
    for (const auto& [key, k] : b) {
        std::snprintf(row, sizeof row, "%-4s 1e%-5d %6ld %7.2f%% %7.2f%% %7.2f%% %10.2e %10.2e %10.2e %8.2f\n", key.first.c_str(), key.second,
                      k.n, pct(k.wrong, k.n), pct(k.label, k.n), pct(k.undecided, k.n), median(k.coef), worst(k.coef),
                      worst(k.point), 1000 * k.seconds / k.n);
        out += row;
    }
    out += "wrong: the double run's interpolants are proved to differ from the certified ones (number, k, or coefficients\n"
           "certainly beyond 1e-6);\n"
           "labels: it labels an interpolant A/B differently; coef: its largest coefficient error (certified bound, relative\n"
           "to max(1, |coefficient|)); point: its relative miss of p_f.\n\n";
    // the conditioning section: the error the problem forces against the error the formulas add
    out += "Conditioning: how far the exact solution moves when the exact data move by one ulp (MPFR, 60 digits)\n";
    std::snprintf(row, sizeof row, "%-4s %-7s %6s %9s %10s %10s %10s %10s %11s\n", "pole", "decade", "cases", "n changes", "forced med",
                  "forced max", "double med", "excess med", "wrong, w.c.");
    out += row;
    for (const auto& [key, k] : b) {
        std::snprintf(row, sizeof row, "%-4s 1e%-5d %6ld %8.2f%% %10.2e %10.2e %10.2e %10.2f %10.2f%%\n", key.first.c_str(), key.second,
                      k.conditioned, pct(k.count_changes, k.conditioned), median(k.forced), worst(k.forced), median(k.measured),
                      median(k.excess), pct(k.wrong_well, k.n));
        out += row;
    }
    out += "n changes: the number of interpolants changes under such a perturbation (a decision no arithmetic on rounded\n"
           "data can make right); forced: the solution's movement (same measure as coef); double: the double run's error\n"
           "against the same MPFR solution (coef is a certified bound that also holds the enclosure's width);\n"
           "excess: double / forced per case\n"
           "(about 1: the double path loses no more than the problem forces; much more: the formulas add error);\n"
           "wrong, w.c.: double wrong where the problem is well conditioned (forced < 1e-8, no count change).\n";
    if (before) {
        const Buckets a = read_buckets(*before, nullptr);
        out += "\nBefore / after (the first file is after)\n";
        std::snprintf(row, sizeof row, "%-4s %-7s %10s %10s %10s %10s %9s %9s %10s %10s\n", "pole", "decade", "double med", "double med",
                      "double max", "double max", "wrong", "wrong", "excess med", "excess med");
        out += row;
        std::snprintf(row, sizeof row, "%-4s %-7s %10s %10s %10s %10s %9s %9s %10s %10s\n", "", "", "before", "after", "before", "after",
                      "before", "after", "before", "after");
        out += row;
        for (const auto& [key, k] : b) {
            auto it = a.find(key);
            if (it == a.end()) continue;
            const Bucket& o = it->second;
            std::snprintf(row, sizeof row, "%-4s 1e%-5d %10.2e %10.2e %10.2e %10.2e %8.2f%% %8.2f%% %10.2f %10.2f\n", key.first.c_str(),
                          key.second, median(o.measured), median(k.measured), worst(o.measured), worst(k.measured), pct(o.wrong, o.n), pct(k.wrong, k.n),
                          median(o.excess), median(k.excess));
            out += row;
        }
    }
    if (html) {
        std::ostringstream h;
        h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rmdf fuzz report</title></head>"
             "<body style=\"font-family:sans-serif\"><h1>Double arithmetic near o_f = +-i</h1><pre>"
          << out << "</pre><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"720\" height=\"440\" viewBox=\"0 0 720 440\">"
          << "<rect width=\"720\" height=\"440\" fill=\"#fbfbfb\" stroke=\"#ccc\"/><text x=\"10\" y=\"18\" font-size=\"13\">"
             "log10 coefficient error (vertical, -18..0) against log10 eps (horizontal, -13..0)</text>"
             "<text x=\"10\" y=\"36\" font-size=\"12\">filled: the double run (blue +i, red -i); hollow grey: "
             "the error one ulp of the data forces</text>";
        auto X = [](double eps) { return 40 + 660 * (std::log10(eps) + 13) / 13; };
        auto Y = [](double err) { return 420 - 370 * (std::min(0.0, std::log10(std::max(err, 1e-18))) + 18) / 18; };
        for (const Point& p : points)
            if (p.forced >= 0)
                h << "<circle cx=\"" << X(p.eps) << "\" cy=\"" << Y(p.forced) << "\" r=\"2.5\" fill=\"none\" stroke=\"#999\"/>";
        for (const Point& p : points)
            h << "<circle cx=\"" << X(p.eps) << "\" cy=\"" << Y(p.coef) << "\" r=\"1.6\" fill=\"" << (p.pole == "+i" ? "#2e86c1" : "#c0392b") << "\"/>";
        h << "</svg></body></html>\n";
        *html = h.str();
    }
    return out;
}

}  // namespace rmdf
