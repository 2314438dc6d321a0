#include "common.hpp"

#include "rmdf/verify/signature.hpp"

namespace rmdf::cli {

std::string one_line(std::string s) {
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 32) c = '?';
    return s;
}


api::Options api_options(const Options& o) {
    api::Options a;
    a.arith = o.arith;
    a.digits = o.digits;
    a.tolerance = o.tolerance;
    a.max_degree = o.max_degree;
    a.parametrization = o.parametrization;
    a.samples = o.samples;
    a.exact_seconds = o.exact_seconds;
    return a;
}

Construct_options construct_options(const Options& o, bool spline) { return api::construct_options(api_options(o), spline); }
Certify_options certify_options(const Options& o, bool spline) { return api::certify_options(api_options(o), spline); }

void add_construction_options(CLI::App* sc, Options& o, const char* default_parametrization) {
    sc->add_option("--parametrization", o.parametrization,
                   std::string("paper (the paper's, as its table) or balanced (a Moebius reparametrization with equal end speeds); default ") +
                       default_parametrization)
        ->check(CLI::IsMember({"paper", "balanced"}));
    sc->add_option("--max-degree", o.max_degree, "refuse an interpolant whose rho needs a degree k above K (default: no limit)")
        ->check(CLI::Range(2L, 4000000000000000000L));
}

int guarded(const std::function<int()>& f) {
    try {
        return f();
    } catch (const Input_error& e) {
        std::fprintf(stderr, "rmdf: bad input: %s\n", one_line(e.what()).c_str());
        return exit_bad_input;
    } catch (const Signature_error& e) {
        std::fprintf(stderr, "rmdf: bad input: %s\n", one_line(e.what()).c_str());
        return exit_bad_input;
    } catch (const No_interpolant& e) {
        std::fprintf(stderr, "rmdf: %s\n", one_line(e.what()).c_str());
        return exit_no_interpolant;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rmdf: internal error: %s\n", one_line(e.what()).c_str());
        return exit_internal;
    }
}

bool write_atomically(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return false;
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fclose(f) == 0;
    if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

bool write_outputs(std::initializer_list<std::pair<const std::string*, std::string>> outputs) {
    for (const auto& out : outputs)
        if (!out.first->empty() && !write_atomically(*out.first, out.second)) {
            std::fprintf(stderr, "rmdf: bad input: %s: cannot write this file\n", one_line(*out.first).c_str());
            return false;
        }
    return true;
}

int print(const std::string& text) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return std::fflush(stdout) == 0 ? exit_ok : exit_internal;
}

}  // namespace rmdf::cli
