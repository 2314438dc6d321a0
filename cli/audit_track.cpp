// `rmdf audit-track`: the roll of a camera track beyond the rotation-minimizing minimum.
#include "common.hpp"
#include "rmdf/track.hpp"

namespace rmdf::cli {

CLI::App* add_audit_track(CLI::App& app, Options& o) {
    CLI::App* trk = app.add_subcommand("audit-track", "measure a camera track's roll beyond the rotation-minimizing minimum");
    trk->add_option("TRACK", o.file, "the track (glTF camera animation, CSV or JSON samples)")->required();
    trk->add_option("--format", o.track_format, "gltf, csv or json (default: from the file name)")->check(CLI::IsMember({"gltf", "csv", "json"}));
    trk->add_option("--html", o.html, "write an HTML report with a plot");
    trk->add_option("--half-fov", o.half_fov, "half field of view for the in-view check (radians)")->check(CLI::Range(0.0, 3.2));
    trk->add_flag("--json", o.json_out, "print the result as JSON instead of the table");
    return trk;
}

int run_audit_track(const Options& o) {
    return guarded([&]() -> int {
        std::string fmt = o.track_format;
        if (fmt.empty()) {
            const std::string& f = o.file;
            fmt = f.size() >= 4 && f.substr(f.size() - 4) == ".csv" ? "csv" : (f.size() >= 5 && f.substr(f.size() - 5) == ".json" ? "json" : "gltf");
        }
        const Track_audit a = audit_track(read_track(read_file_limited(o.file, std::size_t(1) << 26), fmt), o.half_fov);
        if (!write_outputs({{&o.html, o.html.empty() ? "" : track_html(a)}})) return exit_bad_input;
        return print(o.json_out ? track_json(a).dump(2) + "\n" : track_table(a));
    });
}

}  // namespace rmdf::cli
