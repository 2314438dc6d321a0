// `rmdf construct` and `rmdf sample`: the interpolants of one segment, and samples of them.
#include "common.hpp"
#include "rmdf/api.hpp"

namespace rmdf::cli {


CLI::App* add_construct(CLI::App& app, Options& o, bool sample) {
    CLI::App* sc = sample ? app.add_subcommand("sample", "print N samples of position and frame of each interpolant")
                          : app.add_subcommand("construct", "construct the interpolants of one segment and print them as JSON");
    sc->add_option("FILE", o.file, "segment input (JSON)")->required();
    sc->add_option("--arith", o.arith, "arithmetic: double, mpfr, interval (certified enclosures) or exact (the emitted rational curve)")->check(CLI::IsMember({"double", "mpfr", "interval", "exact"}));
    sc->add_option("--digits", o.digits, "decimal digits for --arith mpfr (>= 50 recommended)")->check(CLI::Range(10, 10000));
    sc->add_option("--tolerance", o.tolerance, "tolerance of the frame checks (default 1e-5)")->check(CLI::Range(0.0, 1.0));
    add_construction_options(sc, o, "paper");
    if (sample) sc->add_option("--n", o.samples, "number of samples at t = j/(N-1)")->check(CLI::Range(1, 1000000));
    sc->add_option("--exact-seconds", o.exact_seconds, "time budget of the exact (CORE) stage")->check(CLI::Range(0.1, 86400.0));
    return sc;
}

int run_construct(const Options& o, bool sample) {
    return guarded([&]() -> int {
        const api::Warn warn = [](const std::string& w) { std::fprintf(stderr, "rmdf: warning: %s\n", one_line(w).c_str()); };
        const std::string text = read_file_limited(o.file);
        return print((sample ? api::sample(text, api_options(o), warn) : api::construct(text, api_options(o), warn)).dump(2) + "\n");
    });
}

}  // namespace rmdf::cli
