// `rmdf verify`: the checker (the same library and output as the program rmdf-verify).
#include "common.hpp"
#include "rmdf/verify/verify.hpp"

namespace rmdf::cli {

CLI::App* add_verify(CLI::App& app, Options& o) {
    CLI::App* ver = app.add_subcommand("verify", "check a certificate (exit 0: valid, 7: invalid, 10: cannot verify); also the program rmdf-verify");
    ver->add_option("CERT", o.file, "certificate (JSON; - for standard input)")->required();
    ver->add_option("--trust", o.trust, "accept only a certificate signed (Ed25519) by the key of this PEM file");
    ver->add_flag("--json", o.json_out, "print the verification as one JSON object");
    return ver;
}

int run_verify(const Options& o) {
    std::vector<const char*> argv = {"rmdf", o.file.c_str()};  // (its messages start "rmdf: ")
    if (!o.trust.empty()) argv.insert(argv.end(), {"--trust", o.trust.c_str()});
    if (o.json_out) argv.push_back("--json");
    return verify_main(static_cast<int>(argv.size()), argv.data());
}

}  // namespace rmdf::cli
