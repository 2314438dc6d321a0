// The `rmdf` command.  Exit codes: see rmdf/errors.hpp and the README.
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "output.hpp"
#include "rmdf/input.hpp"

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

json execute(const Options& o, bool sample) {
    const Segment_input in = load(o.file);
    if (o.arith == "double") return construct_or_sample(evaluate_double(in), o, sample, 17);
    // MPFR: the working precision carries 10 guard digits beyond those printed.
    Mpfr::default_precision(static_cast<unsigned>(o.digits + 10));
    return construct_or_sample(evaluate_mpfr(in), o, sample, o.digits);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"rmdf: rational rotation-minimizing directed frames for camera motion (Farouki, Giannelli, Sestini 2011)"};
    app.require_subcommand(1);
    Options o;
    bool sample = false;
    auto common = [&](CLI::App* sc) {
        sc->add_option("FILE", o.file, "segment input (JSON)")->required();
        sc->add_option("--arith", o.arith, "arithmetic: double or mpfr")->check(CLI::IsMember({"double", "mpfr"}));
        sc->add_option("--digits", o.digits, "decimal digits for --arith mpfr (>= 50 recommended)")->check(CLI::Range(10, 10000));
        sc->add_option("--tolerance", o.tolerance, "tolerance of the frame checks (default 1e-5)")->check(CLI::Range(0.0, 1.0));
        sc->add_option("--max-degree", o.max_degree, "largest degree k of rho accepted")->check(CLI::Range(2, 100000));
    };
    CLI::App* construct = app.add_subcommand("construct", "construct the interpolants of one segment and print them as JSON");
    common(construct);
    CLI::App* samp = app.add_subcommand("sample", "print N samples of position and frame of each interpolant");
    common(samp);
    samp->add_option("--n", o.samples, "number of samples at t = j/(N-1)")->check(CLI::Range(1, 1000000));
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "rmdf: usage error: %s (try rmdf --help)\n", one_line(e.what()).c_str());
        return exit_usage;
    }
    sample = samp->parsed();
    try {
        const json out = execute(o, sample);
        const std::string text = out.dump(2) + "\n";
        std::fwrite(text.data(), 1, text.size(), stdout);
        return std::fflush(stdout) == 0 ? exit_ok : exit_internal;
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
