// `rmdf audit-track`: the roll of a camera track beyond the rotation-minimizing minimum.
#include "common.hpp"
#include "rmdf/reports/track_report.hpp"

namespace rmdf::cli {

CLI::App* add_audit_track(CLI::App& app, Options& o) {
    CLI::App* trk = app.add_subcommand("audit-track", "measure a camera track's roll beyond the rotation-minimizing minimum");
    trk->add_option("TRACK", o.file, "the track (glTF or GLB camera animation, CSV or JSON samples)")->required();
    trk->add_option("--format", o.track_format, "gltf (also .glb), csv or json (default: from the file name)")
        ->check(CLI::IsMember({"gltf", "glb", "csv", "json"}));
    trk->add_option("--camera", o.camera, "the camera (its name, or its node's) in a glTF file with several");
    trk->add_option("--html", o.html, "write an HTML report with a plot");
    trk->add_option("--half-fov", o.half_fov, "half field of view for the in-view check (radians)")
        ->check(finite_range(0.0, 3.2))
        ->capture_default_str();
    CLI::Option* t = trk->add_option("--target", o.target, "the point the camera images, X,Y,Z (default the origin)")
                         ->delimiter(',')
                         ->expected(3)
                         ->check(finite_range(-1e300, 1e300));
    trk->add_option("--target-node", o.target_node, "in a glTF file: the node whose position at each sample is the target")->excludes(t);
    trk->add_flag("--json", o.json_out, "print the result as JSON instead of the table");
    return trk;
}

int run_audit_track(const Options& o) {
    return guarded([&]() -> int {
        const Vec3<double> target = o.target.size() == 3 ? Vec3<double>(o.target[0], o.target[1], o.target[2]) : Vec3<double>();
        Track_audit a = api::audit_track_file(o.file, o.track_format, o.half_fov, o.camera, target, o.target_node);
        a.source = o.file + (o.camera.empty() ? "" : " (camera '" + o.camera + "')");
        for (const std::string& w : a.warnings) std::fprintf(stderr, "rmdf: warning: %s\n", w.c_str());
        write_outputs({{&o.html, o.html.empty() ? "" : track_html(a)}});
        return print(o.json_out ? track_json(a).dump(2) + "\n" : track_table(a));
    });
}

}  // namespace rmdf::cli
