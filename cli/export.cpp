// `rmdf export`: the camera motion of a spline (or segment) as glTF 2.0 or CSV keys.
#include "common.hpp"
#include "motion.hpp"

namespace rmdf::cli {

CLI::App* add_export(CLI::App& app, Options& o) {
    CLI::App* exp = app.add_subcommand("export", "export the camera motion to glTF 2.0 or CSV");
    exp->add_option("FILE", o.file, "spline or segment input (JSON)")->required();
    exp->add_option("--format", o.format, "gltf or csv")->check(CLI::IsMember({"gltf", "csv"}));
    exp->add_option("--fps", o.fps, "keys per second")->check(CLI::Range(0.01, 10000.0));
    exp->add_option("--duration", o.duration, "seconds")->check(CLI::Range(0.001, 1e6));
    exp->add_option("--by", o.by, "parameter that runs uniformly in time: t or arclength")->check(CLI::IsMember({"t", "arclength"}));
    exp->add_option("-o,--output", o.output, "output file")->required();
    add_construction_options(exp, o, "balanced");
    return exp;
}

int run_export(const Options& o) {
    return guarded([&]() -> int {
        const auto sp = load_spline(o.file, o.tolerance, construct_options(o, true));
        const std::vector<Keyframe> keys = keyframes(sp, o.fps, o.duration, o.by == "arclength");
        if (!write_outputs({{&o.output, o.format == "gltf" ? to_gltf(keys) : to_csv(keys)}})) return exit_bad_input;
        return print("wrote " + std::to_string(keys.size()) + " keys to " + o.output + "\n");
    });
}

}  // namespace rmdf::cli
