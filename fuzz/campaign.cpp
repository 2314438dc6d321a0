#include "rmdf/campaign.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "rmdf/certify.hpp"
#include "rmdf/exact_input.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

std::uint64_t splitmix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

json vec(const VR& v) { return json::array({to_string(v.x), to_string(v.y), to_string(v.z)}); }

double as_double(const json& j) {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
        try {
            return std::stod(j.get<std::string>());
        } catch (const std::exception&) {
        }
    }
    return std::nan("");
}

/// How far the solutions of y are from those of x (the reference): for each solution of x the
/// nearest of y, by the largest coefficient difference of A relative to max(1, |coefficient of x|),
/// and the worst of these (the measure of double-agreement, without the enclosure).  \pre y.count > 0.
template <class T>
double coefficient_distance(const Construction<Mpfr>& x, const Construction<T>& y) {
    using Tr = Scalar_traits<Mpfr>;
    double worst = 0;
    for (int n = 0; n < x.count; ++n) {
        double scale = 1, best = HUGE_VAL;
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k) scale = std::max(scale, std::abs(Tr::to_double(x.solution[n].A[j][k])));
        for (int m = 0; m < y.count; ++m) {
            double dist = 0;
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 4; ++k)
                    dist = std::max(dist, std::abs(Tr::to_double(Mpfr(x.solution[n].A[j][k] - Mpfr(y.solution[m].A[j][k])))) / scale);
            best = std::min(best, dist);
        }
        worst = std::max(worst, best);
    }
    return worst;
}

}  // namespace

json campaign_case_data(const Campaign_options& o, long index, double& eps, std::string& near) {
    std::mt19937_64 rng(splitmix(o.seed * 0x100000001B3ull + static_cast<std::uint64_t>(index)));
    std::uniform_real_distribution<double> u01(0, 1);
    std::uniform_int_distribution<int> small(-5, 5), pos(1, 6);
    near = o.near == "both" ? (index % 2 ? "-i" : "+i") : o.near;
    const double e = std::exp(std::log(o.eps_min) + u01(rng) * (std::log(o.eps_max) - std::log(o.eps_min)));
    // o_f = ((1 - s^2), 2 s a, 2 s b) / (1 + s^2), (a, b) a rational point of the unit circle,
    // s a double (an exact rational): the angle from +-i is exactly 2 atan(s).
    const double sd = std::tan(e / 2);
    eps = 2 * std::atan(sd);
    const Rational s = exact(sd);
    Rational w(small(rng), pos(rng));
    w.canonicalize();
    const Rational ca = (1 - w * w) / (1 + w * w), cb = 2 * w / (1 + w * w);
    const Rational sx = near == "+i" ? 1 : -1;
    const VR of(sx * (1 - s * s) / (1 + s * s), 2 * s * ca / (1 + s * s), 2 * s * cb / (1 + s * s));
    // the rotation taking i to o_f, then a random roll about i: the final frame R(q)(i, j, k)
    QR q(1 + of.x, 0, -of.z, of.y);
    if (norm2(q) == 0) q = QR(0, 0, 1, 0);  // o_f = -i exactly: a half turn about j
    int r1 = small(rng), r2 = small(rng);
    if (r1 == 0 && r2 == 0) r1 = 1;
    q = q * QR(r1, r2, 0, 0);
    const VR uf = rotate(q, VR(0, 1, 0)), vf = rotate(q, VR(0, 0, 1));
    VR t(small(rng), small(rng), small(rng));
    if (t.y == 0 && t.z == 0) t.y = 1;
    const Rational di(pos(rng), 2), df(pos(rng), 2);
    QR Q(small(rng), small(rng), small(rng), small(rng));
    if (norm2(Q) == 0) Q = QR(1, 0, 0, 0);
    auto R = [&](const VR& x) { return rotate(Q, x); };
    return {{"p_i", vec(di * R(VR(1, 0, 0)))}, {"u_i", vec(R(VR(0, -1, 0)))}, {"v_i", vec(R(VR(0, 0, -1)))},
            {"p_f", vec(df * R(of))},          {"u_f", vec(R(uf))},           {"v_f", vec(R(vf))},
            {"t_i", vec(R(t))}};
}

json campaign_conditioning(const Segment_input& in, const Campaign_options& o, long index, double tolerance,
                           const Construction<double>* dbl) {
    // The exact data moved by one unit in the last place of their doubles (each coordinate, a random
    // sign), as rounding the data to double does; the movement of the solution is then forced by the
    // problem, whatever formulas compute it.  Both solutions in MPFR at 60 digits, matched by the curve.
    const Interval_precision prec(60);
    using Tr = Scalar_traits<Mpfr>;
    const Segment<Mpfr> s0 = evaluate_mpfr(in);
    Context<Mpfr> c0;
    Construction<Mpfr> x0;
    construct(prepare(s0, tolerance).data, c0, x0);
    std::mt19937_64 rng(splitmix(o.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(index) + 0xC0FFEEull));
    double forced = 0;
    bool count_changes = false;
    // Two random sign patterns, each also with the signs of the final data (p_f, u_f, v_f) flipped: near
    // o_f = +i the solution is sensitive to the direction of o_f relative to o_i, and a pattern that moves
    // p_i and p_f alike (they are nearly parallel there) would hide that; one of each pair does not.
    int sign[21] = {};
    for (int trial = 0; trial < 4; ++trial) {
        if (trial % 2 == 0)
            for (int& x : sign) x = (rng() & 1) ? 1 : -1;
        else
            for (int f = 9; f < 18; ++f) sign[f] = -sign[f];
        Segment<Mpfr> s1 = s0;
        int f = 0;
        for (Vec3<Mpfr>* v : {&s1.p_i, &s1.u_i, &s1.v_i, &s1.p_f, &s1.u_f, &s1.v_f, &s1.t_i})
            for (int k = 0; k < 3; ++k, ++f) {
                const double d = std::abs(Tr::to_double((*v)[k]));
                const double ulp = std::nextafter(d, HUGE_VAL) - d;
                (*v)[k] += Mpfr(sign[f] * ulp);
            }
        Context<Mpfr> c1;
        Construction<Mpfr> x1;
        construct(prepare(s1, tolerance).data, c1, x1);
        if (x1.count != x0.count) {
            count_changes = true;
            continue;
        }
        if (x0.count > 0) forced = std::max(forced, coefficient_distance(x0, x1));
    }
    json out = {{"count_changes", count_changes}, {"digits", 60}, {"perturbations", 4}};
    if (x0.count > 0) out["forced_coefficients"] = forced;  // (no solution: nothing to move)
    // the double run's own error against the same MPFR solution (the certified bound of double-agreement also holds the
    // width of the enclosure, which near -i is far wider than the double run's error)
    if (dbl && dbl->count > 0 && x0.count > 0) out["double_coefficients"] = coefficient_distance(x0, *dbl);
    return out;
}

std::string campaign_case(const Campaign_options& o, long index) {
    double eps = 0;
    std::string near;
    const json data = campaign_case_data(o, index, eps, near);
    json line = {{"case", index}, {"seed", o.seed}, {"near", near}, {"eps", eps}};
    const auto t0 = std::chrono::steady_clock::now();
    try {
        const Segment_input in = read_segment(parse_json_keeping_numbers(data.dump()));
        Certify_options opt;
        opt.exact_seconds = 5;
        const Certificate c = certify(in, opt);
        const json cj = c.to_json();
        json verdicts = json::object();
        json certified = {{"count", c.curves.size()}, {"labels", json::array()}, {"k", json::array()}};
        for (const Rational_curve& rc : c.curves) {
            certified["labels"].push_back(std::string(1, rc.label));
            certified["k"].push_back(rc.k());
        }
        json dbl = {{"count", cj["double_run"]["count"]}, {"labels", json::array()}, {"k", json::array()}};
        for (const json& s : cj["double_run"]["solutions"]) {
            dbl["labels"].push_back(s["branch"]);
            dbl["k"].push_back(s["k"]);
        }
        json errors = json::object();
        for (const json& cl : cj["claims"]) {
            const std::string id = cl["id"];
            verdicts[id] = cl["verdict"];
            if (id.rfind("proposition-", 0) == 0 && cl["evidence"].value("applies", false)) certified["proposition"] = id;
            if (id == "double-agreement") {
                line["disagreements"] = cl["evidence"].value("disagreements", json::array());
                // only when a double solution was matched to a certified one (absent otherwise, not 0)
                double worst = -1;
                for (const json& s : cl["evidence"].value("solutions", json::array()))
                    if (s.contains("max_coefficient_error_bound")) worst = std::max(worst, as_double(s["max_coefficient_error_bound"]));
                if (worst >= 0) errors["coefficients"] = worst;
            }
            // (an undecided claim has no branches in its evidence, only a reason)
            const json& ev = cl["evidence"];
            const bool branches = ev.is_object() && ev.contains("branches") && ev["branches"].is_array() && !ev["branches"].empty();
            if (id == "constraint-12" && branches)
                errors["constraint_12_residual"] = as_double(ev["branches"][0].value("double_run_residual_max_abs", json()));
            if (id == "omega-dot-o" && branches)
                errors["sup_u_prime_dot_v"] = as_double(ev["branches"][0].value("double_curve_sup_abs_u_prime_dot_v_bound", json()));
        }
        // the double run (again, for its solutions themselves), and its misses of the end data
        // (against the data in MPFR at 40 digits)
        const Prepared<double> pd = prepare(evaluate_double(in), opt.tolerance);
        Context<double> ctx;
        Construction<double> cd;
        construct(pd.data, ctx, cd);
        {
            const unsigned saved = Mpfr::default_precision();
            Mpfr::default_precision(40);
            const Prepared<Mpfr> pm = prepare(evaluate_mpfr(in), opt.tolerance);
            double point = 0, frame = 0;
            for (int n = 0; n < cd.count; ++n) {
                const Frame_jet<double> e = evaluate(cd.solution[n], 1.0);
                const Vec3<double> p = pd.R * e.position, uu = pd.R * e.u, vv = pd.R * e.v;
                auto gap = [](const Vec3<double>& a, const Vec3<Mpfr>& b) {
                    return Scalar_traits<Mpfr>::to_double(norm(Vec3<Mpfr>(Mpfr(a.x) - b.x, Mpfr(a.y) - b.y, Mpfr(a.z) - b.z)));
                };
                point = std::max(point, gap(p, Vec3<Mpfr>(pm.final_.d * pm.final_.o)) / Scalar_traits<Mpfr>::to_double(pm.final_.d));
                frame = std::max({frame, gap(uu, pm.final_.u), gap(vv, pm.final_.v)});
            }
            Mpfr::default_precision(saved);
            if (cd.count > 0) {
                errors["end_point"] = point;
                errors["end_frame"] = frame;
            }
        }
        try {
            line["conditioning"] = campaign_conditioning(in, o, index, opt.tolerance, &cd);
        } catch (const std::exception& e) {
            line["conditioning"] = {{"error", e.what()}};
        }
        line["certified"] = certified;
        line["double"] = dbl;
        line["double_errors"] = errors;
        line["verdicts"] = verdicts;
        line["verdict"] = cj["verdict"];
        line["double_agrees"] = verdicts.value("double-agreement", "undecided") == "proved";
    } catch (const std::exception& e) {
        line["verdict"] = "error";
        line["error"] = e.what();
    }
    line["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return line.dump();
}

long run_campaign(const Campaign_options& o) {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::vector<long> mine;
    for (long i = 0; i < o.cases; ++i)
        if (i % o.shards == o.shard) mine.push_back(i);
    std::ofstream file;
    if (!o.out.empty()) file.open(o.out, std::ios::app);
    std::ostream& out = o.out.empty() ? std::cout : file;
    auto bar = [&](long done) {
        if (!o.progress) return;
        const int w = 40, f = mine.empty() ? w : static_cast<int>(w * done / static_cast<long>(mine.size()));
        std::fprintf(stderr, "\r[%s%s] %ld/%zu", std::string(static_cast<std::size_t>(f), '#').c_str(),
                     std::string(static_cast<std::size_t>(w - f), '.').c_str(), done, mine.size());
        std::fflush(stderr);
    };
    long written = 0;
    if (o.jobs <= 1) {
        for (long i : mine) {
            if (g_stop) break;
            out << campaign_case(o, i) << "\n" << std::flush;
            bar(++written);
        }
    } else {
        // J worker processes, worker w taking every J-th case; each writes its own file, and
        // the parent appends the lines in case order as soon as they are all there.
        const std::string base = (o.out.empty() ? std::string("/tmp/rmdf-fuzz") : o.out) + ".part" + std::to_string(getpid());
        std::vector<pid_t> pids;
        for (int w = 0; w < o.jobs; ++w) {
            const pid_t pid = fork();
            if (pid == 0) {
                std::ofstream part(base + std::to_string(w));
                for (std::size_t k = static_cast<std::size_t>(w); k < mine.size(); k += static_cast<std::size_t>(o.jobs)) {
                    if (g_stop) break;
                    part << campaign_case(o, mine[k]) << "\n" << std::flush;
                }
                _exit(0);
            }
            pids.push_back(pid);
        }
        std::vector<std::ifstream> parts(static_cast<std::size_t>(o.jobs));
        std::size_t next = 0;
        auto drain = [&](bool final) {
            // append every line whose turn has come
            for (;;) {
                if (next >= mine.size()) return;
                std::ifstream& p = parts[next % static_cast<std::size_t>(o.jobs)];
                if (!p.is_open()) p.open(base + std::to_string(next % static_cast<std::size_t>(o.jobs)));
                const auto pos = p.tellg();
                std::string l;
                if (p.is_open() && std::getline(p, l) && !p.eof()) {
                    out << l << "\n" << std::flush;
                    ++next;
                    bar(++written);
                } else {
                    p.clear();
                    if (pos >= 0) p.seekg(pos);
                    if (!final) return;
                    return;
                }
            }
        };
        int alive = o.jobs;
        while (alive > 0) {
            int status;
            const pid_t r = waitpid(-1, &status, WNOHANG);
            if (r > 0) --alive;
            else usleep(50000);
            drain(false);
        }
        drain(true);
        for (int w = 0; w < o.jobs; ++w) std::remove((base + std::to_string(w)).c_str());
    }
    if (o.progress) std::fprintf(stderr, "\n");
    return written;
}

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
