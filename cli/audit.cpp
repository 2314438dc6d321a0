// `rmdf audit`: certified verdicts on a curve computed elsewhere.
#include "common.hpp"
#include "rmdf/reports/html_report.hpp"
#include "rmdf/proofs/certificate.hpp"

namespace rmdf::cli {

CLI::App* add_audit(CLI::App& app, Options& o) {
    CLI::App* aud = app.add_subcommand("audit", "certified verdicts on a curve computed elsewhere");
    aud->add_option("DATA", o.file, "segment input (JSON)")->required();
    aud->add_option("CURVE", o.curve,
                    "the curve: {\"A\", \"W\"?, \"rho\", \"frame\", \"rotation_quaternion\" or \"rotation_matrix\"} or {\"control_points\", \"rho\"}")
        ->required();
    aud->add_option("-o,--output", o.output, "write the certificate (JSON)");
    aud->add_option("--html", o.html, "write an HTML report");
    // (docs/audit.md's rounded rotation matrix is accepted to within it; the data's frame checks as certify's: the
    // thirteenth run-through's F3 found the option missing)
    aud->add_option("--tolerance", o.tolerance, "tolerance of the frame checks and of a rotation matrix's orthogonality (default 1e-5, at most 1e-3)")
        ->check(finite_range(0.0, 1e-3));
    aud->add_flag("--json", o.json_out, "print the certificate as JSON instead of the table");
    return aud;
}

int run_audit(const Options& o) {
    return guarded([&]() -> int {
        const json cert = api::audit(read_json_file(o.file), read_json_file(o.curve), api_options(o));
        const std::string text = cert.dump(2) + "\n";
        write_outputs({{&o.output, text}, {&o.html, o.html.empty() ? "" : html_report(text)}});
        char line[600];
        // (a header, and the method column as wide as its longest word: "exact-algebraic" ran into the statement,
        // the twelfth run-through's F7)
        std::snprintf(line, sizeof line, "%-20s %-10s %-16s %s\n", "claim", "verdict", "method", "statement");
        std::string table = line;
        for (const json& c : cert["claims"]) {
            std::snprintf(line, sizeof line, "%-20s %-10s %-16s %s\n", c["id"].get<std::string>().c_str(), c["verdict"].get<std::string>().c_str(),
                          c.value("method", "").c_str(), c["statement"].get<std::string>().c_str());
            table += line;
        }
        table += "overall: " + cert["verdict"].get<std::string>() + "\n";
        print(o.json_out ? text : table);
        return exit_for(cert["verdict"].get<std::string>());
    });
}

}  // namespace rmdf::cli
