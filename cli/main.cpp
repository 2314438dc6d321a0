// The `rmdf` command.  Exit codes: see rmdf/errors.hpp and the README.
#include <cstdio>
#include <unistd.h>
#include <iostream>

#include <CLI/CLI.hpp>

#include "motion.hpp"
#include "output.hpp"
#include "rmdf/certificate.hpp"
#include "rmdf/certify.hpp"
#include "rmdf/core_exact.hpp"
#include "rmdf/campaign.hpp"
#include "rmdf/input.hpp"
#include "rmdf/track.hpp"

namespace {

using namespace rmdf;
using json = nlohmann::json;

struct Options {
    std::string file;
    std::string arith = "double";
    int digits = 50;
    double tolerance = 1e-5;
    int max_degree = 1000;
    int samples = 11;
    std::string output, html, md, curve, track_format, before;
    double half_fov = 0.4;
    bool json_out = false;
    double exact_seconds = 30;
    double helix_r = 2, helix_k = 1, theta_max = 2 * 3.14159265358979323846, fps = 30, duration = 5;
    int helix_samples = 4;
    std::string format = "gltf", by = "t";
};

/// Messages stay on one line whatever the input held.
std::string one_line(std::string s) {
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 32) c = '?';
    return s;
}

Segment_input load(const std::string& path) {
    return read_segment(parse_json_keeping_numbers(read_file_limited(path)));
}

template <class T>
struct Run {
    Prepared<T> p;
    Construction<T> c;
};

template <class T>
Run<T> run(const Segment<T>& seg, const Options& o) {
    Run<T> r;
    r.p = prepare(seg, o.tolerance);
    Context<T> ctx;
    construct(r.p.data, ctx, r.c, o.max_degree);
    if (r.c.count == 0) {
        if (r.c.branch[0].degree_limited || r.c.branch[1].degree_limited)
            throw No_interpolant("the degree k of rho needed for rho_1 > 0 in (46) exceeds --max-degree " +
                                 std::to_string(o.max_degree));
        throw No_interpolant("condition (35), o_f . f_i cos(beta) + o_f . g_i sin(beta) > 0, fails for both beta_A and beta_B");
    }
    return r;
}

template <class T>
json construct_or_sample(const Segment<T>& seg, const Options& o, bool sample, int digits) {
    Run<T> r = run(seg, o);
    cli::Writer<T> w;
    w.digits = digits;
    return sample ? cli::sample_json(r.p, r.c, o.samples, w) : cli::construct_json(r.p, r.c, w);
}

/// --arith interval and exact: the certified construction (intervals, escalating to exact signs).
json certified_output(const Segment_input& in, const Options& o, bool sample) {
    // validate exactly as the double path does (same errors, same order)
    prepare(evaluate_double(in), o.tolerance);
    Certify_options co;
    co.tolerance = o.tolerance;
    co.max_degree = o.max_degree;
    co.exact_seconds = o.exact_seconds;
    const Exact_data ex = exact_data(in);
    if (ex.o_f_equals_o_i) throw Input_error("p_f", "o_f equals o_i exactly (the scheme needs o_f != o_i)");
    const Certified_construction cc = certified_construction(in, co, ex.known);
    if (!cc.decided) throw std::runtime_error("the certified construction stayed undecided at " + cc.undecided_at);
    if (cc.c.count == 0) throw No_interpolant("condition (35) fails for both beta_A and beta_B (certified)");
    const Interval_precision prec(cc.digits10);
    if (o.arith == "exact") {
        const std::vector<Rational_curve> curves = emit_curves(cc);
        return sample ? cli::exact_sample_json(curves, o.samples) : cli::exact_construct_json(curves);
    }
    cli::Writer<Interval> w;
    json j = sample ? cli::sample_json(cc.p, cc.c, o.samples, w) : cli::construct_json(cc.p, cc.c, w);
    j["stages"] = cc.stages;
    return j;
}

json execute(const Options& o, bool sample) {
    const Segment_input in = load(o.file);
    if (o.arith == "double") return construct_or_sample(evaluate_double(in), o, sample, 17);
    if (o.arith == "interval" || o.arith == "exact") return certified_output(in, o, sample);
    // MPFR: the working precision carries 10 guard digits beyond those printed.
    Mpfr::default_precision(static_cast<unsigned>(o.digits + 10));
    return construct_or_sample(evaluate_mpfr(in), o, sample, o.digits);
}

/// Runs f, mapping the errors a user can cause to their documented exit codes.
template <class F>
int guarded(F&& f) {
    try {
        return f();
    } catch (const Input_error& e) {
        std::fprintf(stderr, "rmdf: bad input: %s\n", one_line(e.what()).c_str());
        return exit_bad_input;
    } catch (const No_interpolant& e) {
        std::fprintf(stderr, "rmdf: %s\n", one_line(e.what()).c_str());
        return exit_no_interpolant;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rmdf: internal error: %s\n", one_line(e.what()).c_str());
        return exit_internal;
    }
}

/// Writes text to path atomically (temporary file, then rename).
bool write_atomically(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return false;
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fclose(f) == 0;
    if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

std::string table(const Certificate& c) {
    std::string out;
    char line[512];
    std::snprintf(line, sizeof line, "%-18s %-10s %-16s %s\n", "claim", "verdict", "method", "statement");
    out += line;
    for (const Claim& cl : c.claims) {
        std::snprintf(line, sizeof line, "%-18s %-10s %-16s %s\n", cl.id.c_str(), to_string(cl.verdict), cl.method.c_str(),
                      cl.statement.c_str());
        out += line;
    }
    for (const Claim& cl : c.claims)
        if (cl.id == "double-agreement")
            for (const json& d : cl.evidence["disagreements"]) {
                std::string what;
                for (auto it = d.begin(); it != d.end(); ++it) what += (what.empty() ? "" : ", ") + it.key() + " " + it.value().dump();
                out += "  double run disagreed: " + what + "\n";
            }
    out += std::string("overall: ") + to_string(c.overall()) + "\n";
    return out;
}

int run_motion(const Options& o, CLI::App* spl, CLI::App* hel, CLI::App* study, CLI::App* exp) {
    return guarded([&]() -> int {
        const Helix h{o.helix_r, o.helix_k};
        std::string text;
        if (spl->parsed()) text = cli::spline_json(cli::load_spline(o.file, o.tolerance, o.max_degree)).dump(2) + "\n";
        if (hel->parsed()) text = cli::helix_input(h, o.theta_max, o.helix_samples).dump(1) + "\n";
        if (study->parsed()) text = cli::helix_study(h, o.theta_max, o.tolerance);
        if (exp->parsed()) {
            const auto sp = cli::load_spline(o.file, o.tolerance, o.max_degree);
            const std::vector<Keyframe> keys = keyframes(sp, o.fps, o.duration, o.by == "arclength");
            const std::string out = o.format == "gltf" ? to_gltf(keys) : to_csv(keys);
            if (!write_atomically(o.output, out)) {
                std::fprintf(stderr, "rmdf: bad input: %s: cannot write this file\n", one_line(o.output).c_str());
                return exit_bad_input;
            }
            text = "wrote " + std::to_string(keys.size()) + " keys to " + o.output + "\n";
        }
        std::fwrite(text.data(), 1, text.size(), stdout);
        return std::fflush(stdout) == 0 ? exit_ok : exit_internal;
    });
}

int run_track(const Options& o) {
    return guarded([&]() -> int {
        std::string fmt = o.track_format;
        if (fmt.empty()) {
            const std::string& f = o.file;
            fmt = f.size() >= 4 && f.substr(f.size() - 4) == ".csv" ? "csv" : (f.size() >= 5 && f.substr(f.size() - 5) == ".json" ? "json" : "gltf");
        }
        const Track_audit a = audit_track(read_track(read_file_limited(o.file, std::size_t(1) << 26), fmt), o.half_fov);
        if (!o.html.empty() && !write_atomically(o.html, track_html(a))) {
            std::fprintf(stderr, "rmdf: bad input: %s: cannot write this file\n", one_line(o.html).c_str());
            return exit_bad_input;
        }
        const std::string text = o.json_out ? track_json(a).dump(2) + "\n" : track_table(a);
        std::fwrite(text.data(), 1, text.size(), stdout);
        return std::fflush(stdout) == 0 ? exit_ok : exit_internal;
    });
}

int run_audit(const Options& o) {
    return guarded([&]() -> int {
        Certify_options co;
        co.tolerance = o.tolerance;
        co.max_degree = o.max_degree;
        co.exact_seconds = o.exact_seconds;
        const json cert = audit_curve(read_file_limited(o.file), parse_json_keeping_numbers(read_file_limited(o.curve)), co);
        const std::string text = cert.dump(2) + "\n";
        const std::pair<const std::string*, std::string> outputs[] = {{&o.output, text}, {&o.html, o.html.empty() ? "" : html_report(cert)}};
        for (const auto& out : outputs)
            if (!out.first->empty() && !write_atomically(*out.first, out.second)) {
                std::fprintf(stderr, "rmdf: bad input: %s: cannot write this file\n", one_line(*out.first).c_str());
                return exit_bad_input;
            }
        std::string table;
        char line[600];
        for (const json& c : cert["claims"]) {
            std::snprintf(line, sizeof line, "%-20s %-10s %-15s %s\n", c["id"].get<std::string>().c_str(), c["verdict"].get<std::string>().c_str(),
                          c["method"].get<std::string>().c_str(), c["statement"].get<std::string>().c_str());
            table += line;
        }
        table += "overall: " + cert["verdict"].get<std::string>() + "\n";
        const std::string& shown = o.json_out ? text : table;
        std::fwrite(shown.data(), 1, shown.size(), stdout);
        std::fflush(stdout);
        return cert["verdict"] == "proved" ? exit_ok : (cert["verdict"] == "refuted" ? exit_refuted : exit_undecided);
    });
}

int run_verify(const Options& o) {
    std::string text;
    try {
        text = read_file_limited(o.file, std::size_t(1) << 26);
    } catch (const Input_error& e) {
        std::fprintf(stderr, "rmdf: bad input: %s\n", one_line(e.what()).c_str());
        return exit_bad_input;
    }
    Verification v;
    json parsed;
    try {
        parsed = json::parse(text);
    } catch (const std::exception&) {
    }
    if (parsed.is_object() && parsed.contains("format") && parsed["format"] == "rmdf-spline-certificate")
        v = verify_spline_certificate(parsed);
    else
        v = verify_certificate(text);
    for (const std::string& c : v.checked) std::printf("checked: %s\n", c.c_str());
    for (const std::string& f : v.failures) std::fprintf(stderr, "rmdf: certificate rejected: %s\n", one_line(f).c_str());
    if (v.ok()) std::printf("certificate valid\n");
    return v.ok() ? exit_ok : exit_rejected;
}

int run_certify_spline(const Options& o, const json& raw) {
    if (!o.html.empty() || !o.md.empty()) {
        std::fprintf(stderr, "rmdf: usage error: --html and --md report on one segment; certify the segments' files for reports\n");
        return exit_usage;
    }
    Certify_options co;
    co.tolerance = o.tolerance;
    co.max_degree = o.max_degree;
    co.exact_seconds = o.exact_seconds;
    const json cert = certify_spline(read_spline(raw), co);
    const std::string text = cert.dump(2) + "\n";
    if (!o.output.empty() && !write_atomically(o.output, text)) {
        std::fprintf(stderr, "rmdf: bad input: %s: cannot write this file\n", one_line(o.output).c_str());
        return exit_bad_input;
    }
    std::string out;
    char line[512];
    for (std::size_t j = 0; j < cert["segments"].size(); ++j) {
        std::snprintf(line, sizeof line, "segment %-4zu %-10s", j, cert["segments"][j]["verdict"].get<std::string>().c_str());
        out += line;
        for (const json& c : cert["segments"][j]["claims"])
            if (c["verdict"] != "proved") out += " " + c["id"].get<std::string>() + ":" + c["verdict"].get<std::string>();
        out += "\n";
    }
    for (const json& j : cert["joints"]) {
        std::snprintf(line, sizeof line, "%-12s %-10s %s\n", j["id"].get<std::string>().c_str(), j["verdict"].get<std::string>().c_str(),
                      j["evidence"].dump().c_str());
        out += line;
    }
    out += "overall: " + cert["verdict"].get<std::string>() + "\n";
    const std::string shown = o.json_out ? text : out;
    std::fwrite(shown.data(), 1, shown.size(), stdout);
    std::fflush(stdout);
    return cert["verdict"] == "proved" ? exit_ok : (cert["verdict"] == "refuted" ? exit_refuted : exit_undecided);
}

int run_certify(const Options& o) {
    return guarded([&]() -> int {
        const json raw = parse_json_keeping_numbers(read_file_limited(o.file));
        if (raw.is_object() && raw.contains("nodes")) return run_certify_spline(o, raw);
        const Segment_input in = load(o.file);
        Certify_options co;
        co.tolerance = o.tolerance;
        co.max_degree = o.max_degree;
        co.exact_seconds = o.exact_seconds;
        const Certificate c = certify(in, co);
        const json j = certificate_v1(c, read_file_limited(o.file), in, co);
        const std::string text = j.dump(2) + "\n";
        const std::pair<const std::string*, std::string> outputs[] = {
            {&o.output, text}, {&o.html, o.html.empty() ? "" : html_report(j)}, {&o.md, o.md.empty() ? "" : markdown_report(j)}};
        for (const auto& out : outputs)
            if (!out.first->empty() && !write_atomically(*out.first, out.second)) {
                std::fprintf(stderr, "rmdf: bad input: %s: cannot write this file\n", one_line(*out.first).c_str());
                return exit_bad_input;
            }
        const std::string shown = o.json_out ? text : table(c);
        std::fwrite(shown.data(), 1, shown.size(), stdout);
        std::fflush(stdout);
        switch (c.overall()) {
            case Verdict::proved: return exit_ok;
            case Verdict::refuted: return exit_refuted;
            default: return exit_undecided;
        }
    });
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"rmdf: rational rotation-minimizing directed frames for camera motion (Farouki, Giannelli, Sestini 2011)"};
    app.require_subcommand(1);
    Options o;
    bool sample = false;
    auto common = [&](CLI::App* sc) {
        sc->add_option("FILE", o.file, "segment input (JSON)")->required();
        sc->add_option("--arith", o.arith, "arithmetic: double, mpfr, interval (certified enclosures) or exact (the emitted rational curve)")->check(CLI::IsMember({"double", "mpfr", "interval", "exact"}));
        sc->add_option("--digits", o.digits, "decimal digits for --arith mpfr (>= 50 recommended)")->check(CLI::Range(10, 10000));
        sc->add_option("--tolerance", o.tolerance, "tolerance of the frame checks (default 1e-5)")->check(CLI::Range(0.0, 1.0));
        sc->add_option("--max-degree", o.max_degree, "largest degree k of rho accepted")->check(CLI::Range(2, 100000));
    };
    CLI::App* construct = app.add_subcommand("construct", "construct the interpolants of one segment and print them as JSON");
    common(construct);
    CLI::App* samp = app.add_subcommand("sample", "print N samples of position and frame of each interpolant");
    common(samp);
    samp->add_option("--n", o.samples, "number of samples at t = j/(N-1)")->check(CLI::Range(1, 1000000));
    CLI::App* cert = app.add_subcommand("certify", "prove, refute or leave undecided every claim on one segment");
    cert->add_option("FILE", o.file, "segment input (JSON)")->required();
    cert->add_option("-o,--output", o.output, "write the certificate (JSON) to this file");
    cert->add_flag("--json", o.json_out, "print the certificate as JSON instead of the table");
    cert->add_option("--html", o.html, "write a self-contained HTML report");
    cert->add_option("--md", o.md, "write a Markdown report");
    CLI::App* ver = app.add_subcommand("verify", "check a certificate independently (exit 0: valid, 7: rejected)");
    ver->add_option("CERT", o.file, "certificate (JSON)")->required();
    cert->add_option("--tolerance", o.tolerance, "tolerance of the frame checks (default 1e-5)")->check(CLI::Range(0.0, 1.0));
    cert->add_option("--max-degree", o.max_degree, "largest degree k of rho accepted")->check(CLI::Range(2, 100000));
    CLI::App* aud = app.add_subcommand("audit", "certified verdicts on a curve computed elsewhere");
    aud->add_option("DATA", o.file, "segment input (JSON)")->required();
    aud->add_option("CURVE", o.curve, "the curve: {\"A\", \"W\"?, \"rho\", \"frame\", \"rotation_quaternion\" or \"rotation_matrix\"} or {\"control_points\", \"rho\"}")->required();
    aud->add_option("-o,--output", o.output, "write the certificate (JSON)");
    aud->add_option("--html", o.html, "write an HTML report");
    aud->add_flag("--json", o.json_out, "print the certificate as JSON instead of the table");
    CLI::App* trk = app.add_subcommand("audit-track", "measure a camera track's roll beyond the rotation-minimizing minimum");
    trk->add_option("TRACK", o.file, "the track (glTF camera animation, CSV or JSON samples)")->required();
    trk->add_option("--format", o.track_format, "gltf, csv or json (default: from the file name)")->check(CLI::IsMember({"gltf", "csv", "json"}));
    trk->add_option("--html", o.html, "write an HTML report with a plot");
    trk->add_option("--half-fov", o.half_fov, "half field of view for the in-view check (radians)")->check(CLI::Range(0.0, 3.2));
    trk->add_flag("--json", o.json_out, "print the result as JSON instead of the table");
    Campaign_options fz;
    std::string shard;
    CLI::App* fuz = app.add_subcommand("fuzz", "campaign of degenerate data near o_f = +-i: double against certified, one JSON line per case");
    fuz->add_option("--near", fz.near, "+i, -i or both")->check(CLI::IsMember({"+i", "-i", "both"}));
    fuz->add_option("--cases", fz.cases, "number of cases")->check(CLI::Range(1L, 100000000L));
    fuz->add_option("--seed", fz.seed, "seed");
    fuz->add_option("--jobs", fz.jobs, "worker processes (the output does not depend on it)")->check(CLI::Range(1, 256));
    fuz->add_option("--shard", shard, "K/M: this run takes the cases with index % M == K");
    fuz->add_option("--out", fz.out, "JSONL file (appended to); default standard output");
    fuz->add_option("--eps-min", fz.eps_min, "smallest angular distance from the pole")->check(CLI::Range(1e-300, 1.0));
    fuz->add_option("--eps-max", fz.eps_max, "largest angular distance from the pole")->check(CLI::Range(1e-300, 1.5));
    CLI::App* fzr = app.add_subcommand("fuzz-report", "summarise a fuzz campaign by decade of eps");
    fzr->add_option("FILE", o.file, "JSONL from rmdf fuzz")->required();
    fzr->add_option("--html", o.html, "write an HTML report with a plot of error against eps");
    fzr->add_option("--before", o.before, "an earlier campaign's JSONL (same seed and cases): add a before/after table");
    CLI::App* spl = app.add_subcommand("spline", "construct a G1 spline motion through keyed camera poses");
    spl->add_option("FILE", o.file, "spline input (JSON): {\"nodes\": [{\"p\", \"u\", \"v\"}, ...], \"t_i\"}")->required();
    spl->add_option("--tolerance", o.tolerance, "tolerance of the frame checks")->check(CLI::Range(0.0, 1.0));
    CLI::App* hel = app.add_subcommand("helix", "write spline input sampled from the helix (R cos th, R sin th, K th) and its RMDF");
    CLI::App* study = app.add_subcommand("helix-study", "convergence of the spline to the helix and its RMDF (Example 4)");
    for (CLI::App* sc : {hel, study}) {
        sc->add_option("--r", o.helix_r, "radius R")->check(CLI::Range(1e-6, 1e6));
        sc->add_option("--k", o.helix_k, "pitch K")->check(CLI::Range(-1e6, 1e6));
        sc->add_option("--theta-max", o.theta_max, "last angle")->check(CLI::Range(1e-6, 1e3));
    }
    hel->add_option("--samples", o.helix_samples, "number of nodes")->check(CLI::Range(2, 100000));
    CLI::App* exp = app.add_subcommand("export", "export the camera motion to glTF 2.0 or CSV");
    exp->add_option("FILE", o.file, "spline or segment input (JSON)")->required();
    exp->add_option("--format", o.format, "gltf or csv")->check(CLI::IsMember({"gltf", "csv"}));
    exp->add_option("--fps", o.fps, "keys per second")->check(CLI::Range(0.01, 10000.0));
    exp->add_option("--duration", o.duration, "seconds")->check(CLI::Range(0.001, 1e6));
    exp->add_option("--by", o.by, "parameter that runs uniformly in time: t or arclength")->check(CLI::IsMember({"t", "arclength"}));
    exp->add_option("-o,--output", o.output, "output file")->required();
    for (CLI::App* sc : {construct, samp, cert})
        sc->add_option("--exact-seconds", o.exact_seconds, "time budget of the exact (CORE) stage")->check(CLI::Range(0.1, 86400.0));
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "rmdf: usage error: %s (try rmdf --help)\n", one_line(e.what()).c_str());
        return exit_usage;
    }
    sample = samp->parsed();
    if (cert->parsed()) return run_certify(o);
    if (ver->parsed()) return run_verify(o);
    if (aud->parsed()) return run_audit(o);
    if (trk->parsed()) return run_track(o);
    if (fuz->parsed()) {
        if (!shard.empty()) {
            const auto slash = shard.find('/');
            try {
                fz.shard = std::stol(shard.substr(0, slash));
                fz.shards = std::stol(shard.substr(slash + 1));
            } catch (const std::exception&) {
                fz.shards = 0;
            }
            if (slash == std::string::npos || fz.shards < 1 || fz.shard < 0 || fz.shard >= fz.shards) {
                std::fprintf(stderr, "rmdf: usage error: --shard: expected K/M with 0 <= K < M\n");
                return exit_usage;
            }
        }
        if (!(fz.eps_min <= fz.eps_max)) {
            std::fprintf(stderr, "rmdf: usage error: --eps-min must not exceed --eps-max\n");
            return exit_usage;
        }
        fz.progress = isatty(2);
        return guarded([&]() -> int {
            run_campaign(fz);
            return exit_ok;
        });
    }
    if (fzr->parsed())
        return guarded([&]() -> int {
            std::string html;
            const std::string before = o.before.empty() ? std::string() : read_file_limited(o.before, std::size_t(1) << 30);
            const std::string t = campaign_report(read_file_limited(o.file, std::size_t(1) << 30), o.html.empty() ? nullptr : &html,
                                                  o.before.empty() ? nullptr : &before);
            if (!o.html.empty() && !write_atomically(o.html, html)) throw Input_error(o.html, "cannot write this file");
            std::fwrite(t.data(), 1, t.size(), stdout);
            return exit_ok;
        });
    if (spl->parsed() || hel->parsed() || study->parsed() || exp->parsed()) return run_motion(o, spl, hel, study, exp);
    return guarded([&]() -> int {
        const json out = execute(o, sample);
        const std::string text = out.dump(2) + "\n";
        std::fwrite(text.data(), 1, text.size(), stdout);
        return std::fflush(stdout) == 0 ? exit_ok : exit_internal;
    });
}
