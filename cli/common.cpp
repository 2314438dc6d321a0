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

namespace {
bool stdout_taken = false;  // an output written to "-": the command's summary then goes to standard error
}  // namespace

bool write_atomically(const std::string& path, const std::string& text) {
    if (path == "-") {  // standard output
        if (stdout_taken) return false;
        stdout_taken = true;
        return std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0;
    }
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
    int dashes = 0;
    for (const auto& out : outputs) dashes += *out.first == "-";
    if (dashes > 1) {
        std::fprintf(stderr, "rmdf: bad input: -: only one output can be standard output\n");
        return false;
    }
    for (const auto& out : outputs)
        if (!out.first->empty() && !write_atomically(*out.first, out.second)) {
            std::fprintf(stderr, "rmdf: bad input: %s: cannot write this file\n", one_line(*out.first).c_str());
            return false;
        }
    return true;
}

int print(const std::string& text) {
    FILE* f = stdout_taken ? stderr : stdout;
    std::fwrite(text.data(), 1, text.size(), f);
    return std::fflush(f) == 0 ? exit_ok : exit_internal;
}

std::string shape_summary(const nlohmann::json& shape) {
    if (!shape.is_object()) return "shape: not measured (no double motion through every node)\n";
    char line[400];
    std::snprintf(line, sizeof line,
                  "shape: length %.4g = %.3f x the chord polyline, view sweep %.3f x the great-circle angles, horizon tilt up to %.1f deg, "
                  "%.3g below the lowest key\n",
                  shape["length"].get<double>(), shape["length_over_chord"].get<double>(), shape["sweep_over_great_circle"].get<double>(),
                  shape["horizon_tilt"].get<double>() * 57.29577951308232, shape["below_lowest_key"].get<double>());
    if (shape["length_over_chord"].get<double>() > 1.5)
        std::fprintf(stderr, "rmdf: warning: the motion is long: %.2f x the chord polyline through the keys (free the rolls: give later nodes p only)\n",
                     shape["length_over_chord"].get<double>());
    if (shape["below_lowest_key"].get<double>() > 0)
        std::fprintf(stderr, "rmdf: warning: the motion dips %.3g below the lowest key\n", shape["below_lowest_key"].get<double>());
    return line;
}

}  // namespace rmdf::cli
