// `rmdf construct` and `rmdf sample`: the interpolants of one segment, and samples of them.
#include "common.hpp"

#include <cerrno>
#include "rmdf/api/api.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>

namespace rmdf::cli {

CLI::App* add_construct(CLI::App& app, Options& o, bool sample) {
    CLI::App* sc =
        sample ? app.add_subcommand("sample", "print N samples of position and frame of each interpolant (a spline: of the whole motion, in time)")
               : app.add_subcommand("construct", "construct the interpolants of one segment and print them as JSON");
    sc->add_option("FILE", o.file, sample ? "segment or spline input (JSON; - for standard input)" : "segment input (JSON; - for standard input)")
        ->required();
    sc->add_option("--arith", o.arith, "arithmetic: double, mpfr, interval (certified enclosures) or exact (the emitted rational curve)")
        ->check(CLI::IsMember({"double", "mpfr", "interval", "exact"}));
    sc->add_option("--digits", o.digits, "decimal digits for --arith mpfr (>= 50 recommended)")->check(whole_range(10, 10000))->capture_default_str();
    sc->add_option("--tolerance", o.tolerance, "tolerance of the frame checks (default 1e-5, at most 1e-3)")->check(finite_range(0.0, 1e-3));
    add_construction_options(sc, o, "paper");
    if (sample) {
        sc->add_option("--n", o.samples, "number of samples at t = j/(N-1) (up to 1e8 in double, streamed; 1e6 otherwise; a spline: 1e7)")
            ->check(whole_range(1, 100000000))
            ->capture_default_str();
        sc->add_option("--format", o.sample_format, "json (default), csv or npy (float64, shape (interpolants, N, 13)); csv and npy in double")
            ->check(CLI::IsMember({"json", "csv", "npy"}));
        sc->add_option("-o,--output", o.output, "write the samples to this file (streamed, then renamed into place) instead of stdout");
        sc->add_option("--duration", o.duration, "a spline whose nodes carry no times: its span in seconds (chord-length spacing; default 5)")
            ->check(finite_range(0.001, 1e6));
    }
    sc->add_option("--exact-seconds", o.exact_seconds, "time budget of the exact (CORE) stage, in total (default 3 s)")
        ->check(finite_range(0.1, 86400.0));
    return sc;
}

namespace {

/// `rmdf sample`: streamed (memory independent of --n) to stdout or, through a temporary
/// file renamed into place, to -o FILE: nothing half-written.
int run_sample(const Options& o, const std::string& text, const api::Warn& warn) {
    if (o.output.empty() || o.output == "-") {  // "-": standard output
        if (o.sample_format == "npy" && isatty(fileno(stdout))) {
            std::fprintf(stderr, "rmdf: usage error: --format npy is binary: give -o FILE or redirect stdout\n");
            return exit_usage;
        }
        // sample_stream raises bad input and "no interpolant" before it writes a byte
        std::fflush(stdout);
        try {
            api::sample_stream(text, api_options(o), o.sample_format, std::cout, warn);
        } catch (const Write_error& e) {
            throw Write_error("-", e.err ? e.err : EIO);
        }
        finish_stdout();
        return exit_ok;
    }
    // a device or a pipe in place; a file through a temporary beside it, renamed when complete
    check_outputs({&o.output});
    stream_to(o.output, [&](std::ostream& out) { api::sample_stream(text, api_options(o), o.sample_format, out, warn); });
    return exit_ok;
}

}  // namespace

int run_construct(const Options& o, bool sample) {
    return guarded([&]() -> int {
        const api::Warn warn = [](const std::string& w) { std::fprintf(stderr, "rmdf: warning: %s\n", one_line(w).c_str()); };
        const std::string text = read_json_file(o.file);
        if (sample) return run_sample(o, text, warn);
        return print(api::construct(text, api_options(o), warn).dump(2) + "\n");
    });
}

}  // namespace rmdf::cli
