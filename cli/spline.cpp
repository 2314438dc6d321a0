// `rmdf spline`, `rmdf helix` and `rmdf helix-study`: G1 spline motions (Example 4).
#include "common.hpp"
#include "rmdf/api/motion.hpp"

namespace rmdf::cli {

namespace {
/// (helix-study's theta-max at most 200: it samples at up to 16 (theta-max / 2 + 1) nodes, and 1000 took 4.5 s)
void helix_options(CLI::App* sc, Options& o, double theta_limit) {
    sc->add_option("--r", o.helix_r, "radius R")->check(finite_range(1e-6, 1e6))->capture_default_str();
    sc->add_option("--k", o.helix_k, "pitch K (|K| / R at most 1e6)")->check(finite_range(-1e6, 1e6))->capture_default_str();
    sc->add_option("--theta-max", o.theta_max, "last angle (the cost grows with it: one quadrature pass over [0, theta-max])")
        ->check(finite_range(1e-6, theta_limit))
        ->capture_default_str();
}
}  // namespace

CLI::App* add_spline(CLI::App& app, Options& o) {
    CLI::App* spl = app.add_subcommand("spline", "construct a G1 spline motion through keyed camera poses");
    spl->add_option("FILE", o.file,
                    "spline input (JSON): {\"nodes\": [{\"p\", \"u\", \"v\"}, ...], \"t_i\"}; a later node with p only, or no t_i: rmdf chooses")
        ->required();
    spl->add_option("--tolerance", o.tolerance, "tolerance of the frame checks")->check(finite_range(0.0, 1e-3))->capture_default_str();
    add_construction_options(spl, o, "balanced");
    return spl;
}

int run_spline(const Options& o) {
    return guarded([&]() -> int {
        const api::Warn warn = [](const std::string& w) { std::fprintf(stderr, "rmdf: warning: %s\n", one_line(w).c_str()); };
        const json j = api::spline_json(read_json_file(o.file), api_options(o), warn);
        print(j.dump(2) + "\n");
        const bool chosen = j.contains("choice") && !j["choice"]["frames"].empty();
        std::fputs(shape_summary(j["shape"], chosen).c_str(), stderr);  // (stdout holds the JSON; the summary once it is written)
        return exit_ok;
    });
}

CLI::App* add_helix(CLI::App& app, Options& o) {
    CLI::App* hel = app.add_subcommand("helix", "write spline input sampled from the helix (R cos th, R sin th, K th) and its RMDF");
    helix_options(hel, o, 1e3);
    hel->add_option("--samples", o.helix_samples, "number of nodes")->check(whole_range(2, 100000))->capture_default_str();
    return hel;
}

int run_helix(const Options& o) {
    return guarded([&]() -> int { return print(api::helix_input(Helix{o.helix_r, o.helix_k}, o.theta_max, o.helix_samples).dump(1) + "\n"); });
}

CLI::App* add_helix_study(CLI::App& app, Options& o) {
    CLI::App* study = app.add_subcommand("helix-study", "convergence of the spline to the helix and its RMDF (Example 4)");
    helix_options(study, o, 200);
    return study;
}

int run_helix_study(const Options& o) {
    return guarded([&]() -> int { return print(api::helix_study(Helix{o.helix_r, o.helix_k}, o.theta_max, o.tolerance)); });
}

}  // namespace rmdf::cli
