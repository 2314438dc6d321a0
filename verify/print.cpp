// How the checker's verdict is shown (rmdf-verify and `rmdf verify` alike).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <iterator>

#include "rmdf/input/input.hpp"
#include "rmdf/numeric/utf8.hpp"
#include "rmdf/verify/signature.hpp"
#include "rmdf/verify/verify.hpp"

namespace rmdf {

namespace {
std::string one_line(std::string s) { return terminal_line(s); }
}  // namespace

const char* to_string(Verification::Status s) {
    return s == Verification::Status::valid ? "valid" : s == Verification::Status::invalid ? "invalid" : "cannot-verify";
}

nlohmann::json verification_json(const Verification& v) {
    return {{"status", to_string(v.status)},
            {"valid", v.ok()},
            {"kind", v.kind},
            {"verdict", v.verdict},
            {"failures", v.failures},
            {"checked", v.checked},
            {"annotations", v.annotations},
            {"undecidable", v.undecidable},
            {"signer", v.signer}};
}

namespace {
/// The name messages start with: "rmdf" for `rmdf verify`, "rmdf-verify" for the program of its own.
std::string g_program = "rmdf-verify";
}  // namespace

int print_verification(const Verification& v, bool json) {
    const int code = v.ok() ? verify_valid : v.status == Verification::Status::cannot_verify ? verify_cannot_verify : verify_invalid;
    if (json) {
        // (every message is valid UTF-8 already; replacing is the guard that --json stays JSON)
        std::printf("%s\n", verification_json(v).dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
        return code;
    }
    if (v.ok()) {
        for (const std::string& c : v.checked) std::printf("checked: %s\n", one_line(c).c_str());
        for (const std::string& a : v.annotations) std::printf("annotation (recorded, checked for consistency): %s\n", one_line(a).c_str());
        if (v.signer_trusted) std::printf("signed: by the Ed25519 key %s, the key --trust requires\n", v.signer.c_str());
        else if (!v.signer.empty()) std::printf("signed: by the Ed25519 key %s (give --trust PUBLIC.pem to require it)\n", v.signer.c_str());
        std::printf("certificate valid (%s; its verdict: %s)\n", v.kind.c_str(), v.verdict.c_str());
    } else if (v.status == Verification::Status::cannot_verify) {
        std::fprintf(stderr, "%s: cannot verify: %s\n", g_program.c_str(), one_line(v.undecidable).c_str());
    } else {
        for (const std::string& f : v.failures) std::fprintf(stderr, "%s: certificate rejected: %s\n", g_program.c_str(), one_line(f).c_str());
    }
    return code;
}

namespace {
/// With --json every outcome is one JSON object on stdout, a file that cannot be read and a usage
/// error too (status "bad-input" or "usage", the message in failures, as a rejection's are: without the
/// "rmdf-verify: bad input: " of the line); the line on stderr in either case.
int refuse(bool json, const char* status, const std::string& message, int code, std::size_t prefix = 0) {
    if (json) {
        const nlohmann::json j = {{"status", status},
                                  {"valid", false},
                                  {"kind", ""},
                                  {"verdict", ""},
                                  {"failures", {utf8_clean(message.substr(std::min(prefix, message.size())))}},
                                  {"checked", nlohmann::json::array()},
                                  {"annotations", nlohmann::json::array()},
                                  {"undecidable", ""},
                                  {"signer", ""}};
        std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    }
    std::fprintf(stderr, "%s\n", one_line(message).c_str());
    return code;
}
}  // namespace

int verify_main(int argc, const char* const* argv) {
    std::string file, trust, usage;
    bool json = false, trust_given = false;
    {
        const std::string a0 = argc > 0 && argv[0] ? argv[0] : "rmdf-verify";
        g_program = a0.substr(a0.find_last_of('/') + 1) == "rmdf" ? "rmdf" : "rmdf-verify";
    }
    const std::string P = g_program + ": ";
    for (int a = 1; a < argc; ++a) {
        const std::string s = argv[a];
        if (s == "--trust" && a + 1 < argc) {
            // (an empty key named no signer and a second --trust replaced the first: an unsigned certificate was
            // valid under --trust '', the nineteenth red team's V1)
            if (trust_given && usage.empty()) usage = "--trust given twice (one key is required: give it once)";
            trust_given = true;
            trust = argv[++a];
            if (trust.empty() && usage.empty()) usage = "--trust: an empty file name (the public key that must have signed)";
        } else if (s == "--json") json = true;
        else if (s == "--version") {
            std::printf("rmdf-verify %s\n", RMDF_VERSION);
            if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
                std::fprintf(stderr, "%sstandard output: cannot be written: %s\n", P.c_str(), std::strerror(errno ? errno : EIO));
                return verify_write_failed;
            }
            return verify_valid;
        } else if (s == "-h" || s == "--help") {
            std::printf(
                "usage: rmdf-verify CERT.json [--trust PUBLIC.pem] [--json] (--version: its version)\n"
                "Checks an rmdf certificate (CERT \"-\": standard input).\n"
                "Exit codes: 0 valid, 2 usage, 3 the file or key cannot be read, 7 invalid (each failure on stderr, naming its\n"
                "field), 10 cannot verify, 11 standard output cannot be written.  With --json, every outcome is one JSON object\n"
                "on stdout.\n");
            if (std::fflush(stdout) != 0 || std::ferror(stdout)) {  // (as below: the help must have arrived too)
                std::fprintf(stderr, "%sstandard output: cannot be written: %s\n", P.c_str(), std::strerror(errno ? errno : EIO));
                return verify_write_failed;
            }
            return verify_valid;
        } else if (file.empty() && (s == "-" || s.empty() || s[0] != '-')) file = s;
        else if (usage.empty()) usage = "unexpected argument \"" + s + "\"";
    }
    if (usage.empty() && file.empty()) usage = "no certificate given";
    if (!usage.empty())
        return refuse(json, "usage", P + "usage error: " + usage + " (rmdf-verify CERT.json [--trust PUBLIC.pem] [--json])", verify_usage);
    std::string text;
    try {
        text = read_file_limited(file, Jv::max_bytes);  // ("-": standard input, read up to the limit, not past it)
        Verification v = verify_certificate(text, trust);
        // a file that is not a JSON document at all is said of the file ("c.json: json: not valid JSON at ...")
        for (std::string& f : v.failures)
            if (f.rfind("json: ", 0) == 0) f = (file == "-" ? std::string("standard input") : file) + ": " + f;
        const int code = print_verification(v, json);
        // what went to standard output must have arrived (a full disk, a closed pipe)
        if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
            std::fprintf(stderr, "%sstandard output: cannot be written: %s\n", P.c_str(), std::strerror(errno ? errno : EIO));
            return verify_write_failed;
        }
        return code;
    } catch (const Input_error& e) {
        return refuse(json, "bad-input", P + "bad input: " + e.what(), verify_bad_input, (P + "bad input: ").size());
    } catch (const Signature_error& e) {
        return refuse(json, "bad-input", P + "bad input: --trust: " + e.what(), verify_bad_input, (P + "bad input: ").size());
    }
}

}  // namespace rmdf
