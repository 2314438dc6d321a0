// `rmdf certify`: every claim on one segment (or on every segment and joint of a spline)
// proved, refuted or undecided; the certificate, the reports and the table of verdicts.
#include "common.hpp"
#include "rmdf/reports/html_report.hpp"
#include "rmdf/proofs/certificate.hpp"

namespace rmdf::cli {

namespace {

std::string table(const Certificate& c) {
    std::string out;
    char line[512];
    std::snprintf(line, sizeof line, "%-18s %-10s %-16s %s\n", "claim", "verdict", "method", "statement");
    out += line;
    for (const Claim& cl : c.claims) {
        std::snprintf(line, sizeof line, "%-18s %-10s %-16s %s\n", cl.id.c_str(), to_string(cl.verdict), cl.method.c_str(), cl.statement.c_str());
        out += line;
    }
    if (c.double_agreement) {  // an annotation: it does not enter the overall verdict nor the exit code
        const Verdict v = c.double_agreement->verdict;
        const std::string failure = c.double_agreement->evidence.value("double_failure", std::string());
        if (!failure.empty())  // (it did not run: "proved to differ" said it had computed something else, the eleventh run-through's F8)
            out += "annotation: the double run failed (" + failure + "): it gives " +
                   (v == Verdict::proved ? "no interpolant, as the certificate" : "none of the certified interpolants") +
                   " (no part of the verdict)\n";
        else
            out += std::string("annotation: the double run ") +
                   (v == Verdict::proved    ? "agrees with"
                    : v == Verdict::refuted ? "is proved to differ from"
                                            : "was not decided against") +
                   " the certified interpolants (no part of the verdict)\n";
        for (const json& d : c.double_agreement->evidence.value("disagreements", json::array()))
            out += "  double run disagreed: " + disagreement_line(d) + "\n";  // (as the reports say it)
    }
    out += std::string("overall: ") + to_string(c.overall()) + "\n";
    return out;
}

int certify_spline_file(const Options& o, const std::string& text) {
    const api::Certified r = api::certify(text, api_options(o), o.sign);
    const json& cert = r.certificate;
    const std::string& out_text = r.text;
    std::vector<std::pair<std::string, std::string>> figures;
    const std::string md = markdown_output(o.md, out_text, figures);
    write_outputs({{&o.output, out_text}, {&o.html, o.html.empty() ? "" : html_report(out_text)}, {&o.md, md}}, figures);
    std::string out;
    char line[512];
    for (std::size_t j = 0; j < cert["segments"].size(); ++j) {
        std::snprintf(line, sizeof line, "segment %-4zu %-10s", j, cert["segments"][j]["verdict"].get<std::string>().c_str());
        out += line;
        for (const json& c : cert["segments"][j]["claims"])
            if (c["verdict"] != "proved") out += " " + c["id"].get<std::string>() + ":" + c["verdict"].get<std::string>();
        while (!out.empty() && out.back() == ' ') out.pop_back();  // (no claim left open: no empty column)
        out += "\n";
    }
    for (std::size_t k = 0; k < cert["joints"].size(); ++k) {
        const json& j = cert["joints"][k];  // (joint k + 1: where segments k and k + 1 meet, at node k + 1)
        std::snprintf(line, sizeof line, "%-12s %-10s %s\n", (j["id"].get<std::string>() + " " + std::to_string(k + 1)).c_str(),
                      j["verdict"].get<std::string>().c_str(), j["evidence"].dump().c_str());
        out += line;
    }
    const json& choice = cert["witness"]["choice"];
    if (!choice["t_i"].is_null() || !choice["frames"].empty())
        out += "chosen by rmdf: " + std::to_string(choice["frames"].size()) + " free roll(s)" + (choice["t_i"].is_null() ? "" : " and t_i") +
               " (the least path length over the chord polyline; witness.choice)\n";
    out += shape_summary(cert["annotations"]["shape"], !choice["frames"].empty());
    out += "overall: " + cert["verdict"].get<std::string>() + "\n";
    print(o.json_out ? out_text : out);
    return exit_for(cert["verdict"]);
}

}  // namespace

CLI::App* add_certify(CLI::App& app, Options& o) {
    CLI::App* cert =
        app.add_subcommand("certify", "prove, refute or leave undecided every claim on one segment, or on every segment and joint of a spline");
    cert->add_option("FILE", o.file, "segment or spline input (JSON; - for standard input)")->required();
    cert->add_option("-o,--output", o.output, "write the certificate (JSON) to this file");
    cert->add_flag("--json", o.json_out, "print the certificate as JSON instead of the table");
    cert->add_option("--html", o.html, "write a self-contained HTML report");
    cert->add_option("--md", o.md, "write a Markdown report");
    cert->add_option("--sign", o.sign, "sign the certificate (Ed25519) with the private key of this PEM file");
    cert->add_option("--tolerance", o.tolerance, "tolerance of the frame checks (default 1e-5, at most 1e-3)")->check(finite_range(0.0, 1e-3));
    add_construction_options(cert, o, "paper for a segment, balanced for a spline");
    cert->add_option("--exact-seconds", o.exact_seconds, "time budget of the exact (CORE) stage, in total (default 3 s)")
        ->check(finite_range(0.1, 86400.0));
    return cert;
}

int run_certify(const Options& o) {
    return guarded([&]() -> int {
        const std::string input = read_json_file(o.file);
        const json raw = parse_json_keeping_numbers(input);
        if (raw.is_object() && raw.contains("nodes")) return certify_spline_file(o, input);
        const api::Certified r = api::certify(input, api_options(o), o.sign);
        const Certificate& c = *r.segment;
        const std::string& text = r.text;
        std::vector<std::pair<std::string, std::string>> figures;
        const std::string md = markdown_output(o.md, text, figures);
        write_outputs({{&o.output, text}, {&o.html, o.html.empty() ? "" : html_report(text)}, {&o.md, md}}, figures);
        print(o.json_out ? text : table(c));
        return exit_for(to_string(c.overall()));
    });
}

}  // namespace rmdf::cli
