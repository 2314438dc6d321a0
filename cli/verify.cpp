// `rmdf verify`: the independent check of a certificate (exit 0: valid, 7: rejected).
#include "common.hpp"
#include "rmdf/proofs/certificate.hpp"

namespace rmdf::cli {

CLI::App* add_verify(CLI::App& app, Options& o) {
    CLI::App* ver = app.add_subcommand("verify", "check a certificate independently (exit 0: valid, 7: rejected)");
    ver->add_option("CERT", o.file, "certificate (JSON)")->required();
    ver->add_option("--trust", o.trust, "accept only a certificate signed (Ed25519) by the key of this PEM file");
    return ver;
}

int run_verify(const Options& o) {
    std::string text;
    try {
        text = read_file_limited(o.file, std::size_t(1) << 26);
    } catch (const Input_error& e) {
        std::fprintf(stderr, "rmdf: bad input: %s\n", one_line(e.what()).c_str());
        return exit_bad_input;
    }
    Verification v;
    try {
        v = api::verify(text, o.trust);
    } catch (const Input_error& e) {  // an unreadable --trust key
        std::fprintf(stderr, "rmdf: bad input: %s\n", one_line(e.what()).c_str());
        return exit_bad_input;
    }
    for (const std::string& c : v.checked) std::printf("checked: %s\n", c.c_str());
    for (const std::string& r : v.recorded) std::printf("recorded, not re-derived: %s\n", r.c_str());
    if (!v.signer.empty() && o.trust.empty())
        std::printf("signed: by the Ed25519 key %s (give --trust PUBLIC.pem to require it)\n", v.signer.c_str());
    for (const std::string& f : v.failures) std::fprintf(stderr, "rmdf: certificate rejected: %s\n", one_line(f).c_str());
    if (v.ok()) std::printf("certificate valid\n");
    return v.ok() ? exit_ok : exit_rejected;
}

}  // namespace rmdf::cli
