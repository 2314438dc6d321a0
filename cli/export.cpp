// `rmdf export`: the camera motion of a spline (or segment) as glTF 2.0 or CSV keys.
#include "common.hpp"

namespace rmdf::cli {

CLI::App* add_export(CLI::App& app, Options& o) {
    CLI::App* exp = app.add_subcommand("export", "export the camera motion to glTF 2.0 (.gltf, .glb) or CSV");
    exp->add_option("FILE", o.file, "spline or segment input (JSON)")->required();
    exp->add_option("--format", o.format, "gltf (JSON, buffer embedded), glb (binary glTF) or csv")->check(CLI::IsMember({"gltf", "glb", "csv"}));
    exp->add_option("--fps", o.fps, "keys per second")->check(finite_range(0.01, 10000.0));
    exp->add_option("--duration", o.duration, "seconds")->check(finite_range(0.001, 1e6));
    exp->add_option("--by", o.by, "parameter that runs uniformly in time: t or arclength")->check(CLI::IsMember({"t", "arclength"}));
    exp->add_option("-o,--output", o.output, "output file")->required();
    add_construction_options(exp, o, "balanced");
    return exp;
}

int run_export(const Options& o) {
    return guarded([&]() -> int {
        const std::vector<Keyframe> keys = api::keys(read_json_file(o.file), api_options(o), o.fps, o.duration, o.by == "arclength");
        const std::string bytes = o.format == "gltf" ? to_gltf(keys) : (o.format == "glb" ? to_glb(keys) : to_csv(keys));
        write_outputs({{&o.output, bytes}});
        return print("wrote " + std::to_string(keys.size()) + " keys to " + (o.output == "-" ? std::string("standard output") : o.output) + "\n");
    });
}

}  // namespace rmdf::cli
