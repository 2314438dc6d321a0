// `rmdf export`: the camera motion of a spline (or segment) as glTF 2.0 or CSV keys.
#include "common.hpp"

#include <cctype>

namespace rmdf::cli {

CLI::App* add_export(CLI::App& app, Options& o) {
    CLI::App* exp = app.add_subcommand("export", "export the camera motion to glTF 2.0 (.gltf, .glb) or CSV");
    exp->add_option("FILE", o.file, "spline or segment input (JSON)")->required();
    exp->add_option("--format", o.format, "gltf (JSON, buffer embedded), glb (binary glTF) or csv (default: from the output's name, else gltf)")
        ->check(CLI::IsMember({"gltf", "glb", "csv"}));
    exp->add_option("--fps", o.fps, "frames per second (every key time is a sample too)")->check(finite_range(0.01, 10000.0));
    exp->add_option("--duration", o.duration, "seconds, when the nodes carry no times (default 5)")->check(finite_range(0.001, 1e6));
    exp->add_option("--by", o.by,
                    "keys (default: each node at its \"time\", else spaced by chord length over --duration; C1 at every key), "
                    "or t or arclength (uniform over --duration; the speed jumps at the keys)")
        ->check(CLI::IsMember({"keys", "t", "arclength"}));
    exp->add_option("--up", o.up, "the input's up axis: z (default; glTF and GLB are written +Y up, (x, y, z) -> (x, z, -y)) or y")
        ->check(CLI::IsMember({"z", "y"}));
    exp->add_option("-o,--output", o.output, "output file")->required();
    add_construction_options(exp, o, "balanced");
    return exp;
}

int run_export(const Options& o) {
    return guarded([&]() -> int {
        const api::Warn warn = [](const std::string& w) { std::fprintf(stderr, "rmdf: warning: %s\n", one_line(w).c_str()); };
        const std::vector<Keyframe> keys = api::keys(read_json_file(o.file), api_options(o), o.fps, o.duration, o.by, nullptr, warn);
        // (no --format: the output's extension says it -- a .glb got glTF's JSON text, the tenth run-through)
        std::string format = o.format;
        if (!o.format_given) {
            const std::size_t dot = o.output.find_last_of('.');
            std::string ext = dot == std::string::npos ? "" : o.output.substr(dot + 1);
            for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
            if (ext == "glb" || ext == "csv") format = ext;
        }
        const std::string bytes = api::export_bytes(keys, format, o.up);
        write_outputs({{&o.output, bytes}});
        return print("wrote " + std::to_string(keys.size()) + " keys to " + (o.output == "-" ? std::string("standard output") : o.output) + "\n");
    });
}

}  // namespace rmdf::cli
