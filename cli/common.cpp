#include "common.hpp"

#include <sys/stat.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "rmdf/numeric/utf8.hpp"
#include "rmdf/platform/output.hpp"
#include "rmdf/reports/html_report.hpp"
#include "rmdf/verify/format.hpp"
#include "rmdf/verify/signature.hpp"

namespace rmdf::cli {

std::string one_line(std::string s) { return terminal_line(s); }

api::Options api_options(const Options& o) {
    api::Options a;
    a.arith = o.arith;
    a.digits = o.digits;
    a.tolerance = o.tolerance;
    a.max_degree = o.max_degree;
    a.parametrization = o.parametrization;
    a.samples = o.samples;
    a.exact_seconds = o.exact_seconds;
    a.duration = o.duration;
    return a;
}

Construct_options construct_options(const Options& o, bool spline) { return api::construct_options(api_options(o), spline); }
Certify_options certify_options(const Options& o, bool spline) { return api::certify_options(api_options(o), spline); }

void add_construction_options(CLI::App* sc, Options& o, const char* default_parametrization) {
    sc->add_option("--parametrization", o.parametrization,
                   std::string("paper (the paper's, as its table) or balanced (a Moebius reparametrization whose end speeds agree within a factor of "
                               "about 2); default ") +
                       default_parametrization)
        ->check(CLI::IsMember({"paper", "balanced"}));
    sc->add_option("--max-degree", o.max_degree, "refuse an interpolant whose rho needs a degree k above K (default: no limit)")
        ->check(whole_range(2, static_cast<long long>(format::max_degree_option)));
}

CLI::Validator finite_range(double lo, double hi) {
    return CLI::Validator(
        [lo, hi](std::string& text) -> std::string {
            // (decimal only, as JSON writes numbers: ' 1e-5' and 0x1p-20 were read, '1e-5 ' refused)
            if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) || text.find_first_of("xXpP") != std::string::npos)
                return "'" + text + "' is not a decimal number";
            char* end = nullptr;
            errno = 0;
            const double x = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0') return "'" + text + "' is not a number";
            if (!std::isfinite(x) || errno == ERANGE && std::abs(x) > 1) return "'" + text + "' is not a finite number";
            if (!(x >= lo && x <= hi)) {
                std::ostringstream m;
                m << "'" << text << "' is outside [" << lo << ", " << hi << "]";
                return m.str();
            }
            return std::string();
        },
        [lo, hi] {
            std::ostringstream d;
            d << "FINITE in [" << lo << ", " << hi << "]";
            return d.str();
        }());
}

CLI::Validator whole_range(long long lo, long long hi) {
    // (CLI::Range said "Value 1e3 not in range 1 to 100000000" of 1e3, 2.5 and abc alike: the twelfth run-through's F4)
    return CLI::Validator(
        [lo, hi](std::string& text) -> std::string {
            const std::size_t digits = text.find_first_not_of("0123456789", text[0] == '-' || text[0] == '+' ? 1 : 0);
            if (text.empty() || digits != std::string::npos || (text.size() == 1 && (text[0] == '-' || text[0] == '+')))
                return "'" + text + "' is not a whole number (digits only, as 1000)";
            errno = 0;
            const long long x = std::strtoll(text.c_str(), nullptr, 10);
            if (errno == ERANGE || x < lo || x > hi) return "'" + text + "' is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
            return std::string();
        },
        "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

std::string read_json_file(const std::string& path) {
    const std::string text = read_file_limited(path);  // ("-": standard input)
    try {
        parse_json_keeping_numbers(text);
    } catch (const Input_error& e) {
        if (e.field == "json") throw Input_error(path == "-" ? std::string("standard input") : path, std::string(e.what()).substr(6));
        throw;
    }
    return text;
}

int exit_for(const std::string& verdict) { return verdict == "proved" ? exit_ok : (verdict == "refuted" ? exit_refuted : exit_undecided); }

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
    } catch (const Undecided_by_choice& e) {
        std::fprintf(stderr, "rmdf: %s\n", one_line(e.what()).c_str());
        return exit_undecided;
    } catch (const Cannot_certify& e) {
        std::fprintf(stderr, "rmdf: %s\n", one_line(e.what()).c_str());
        return exit_cannot_verify;
    } catch (const Usage_error& e) {
        std::fprintf(stderr, "rmdf: usage error: %s\n", one_line(e.what()).c_str());
        return exit_usage;
    } catch (const Double_limit& e) {
        std::fprintf(stderr, "rmdf: the double run cannot: %s\n", one_line(e.what()).c_str());
        return exit_double_limit;
    } catch (const Write_error& e) {
        std::fprintf(stderr, "rmdf: %s\n", one_line(e.what()).c_str());
        return exit_write_failed;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rmdf: internal error: %s\n", one_line(e.what()).c_str());
        return exit_internal;
    }
}

namespace {
bool stdout_taken = false;             // an output written to "-": the command's summary then goes to standard error
std::vector<std::string> input_paths;  // the command's input files (note_inputs)
bool stdin_is_input = false;           // standard input ("-") is one of them

/// The directory entry a path names: its folder's real path and its name, however the folder is spelled (./, //,
/// ../, absolute: the sixteenth red team's O1b wrote -o d/./r.md --md d/r.md to one file); the path itself where
/// the folder does not exist (the write then fails).  An output replaces this entry by a rename.
std::string entry_of(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    const std::string r = real_path(dir);
    if (r.empty()) return path;
    return (r == "/" ? r : r + "/") + base;
}
/// What an output or an input names, compared with the others: its directory entry (an output replaces the entry
/// by a rename; "" for a descriptor and a character device, /dev/null, which takes any number of outputs) and, for
/// an existing regular file, its device and inode (behind a link, /dev/stdout, or a descriptor: standard output
/// and standard input).  The seventeenth red team's O1c: -o - --md c.md > c.md lost the certificate, certify -
/// --md in.json < in.json the input.
struct File_id {
    std::string entry;
    bool file = false;
    dev_t dev{};
    ino_t ino{};
    bool same(const File_id& o) const { return (!entry.empty() && entry == o.entry) || (file && o.file && dev == o.dev && ino == o.ino); }
};
File_id id_of(const struct stat& st, std::string entry) {
    File_id f;
    f.entry = std::move(entry);
    if (S_ISREG(st.st_mode)) f.file = true, f.dev = st.st_dev, f.ino = st.st_ino;
    return f;
}
File_id path_id(const std::string& path) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) return File_id{entry_of(path)};
    return id_of(st, S_ISCHR(st.st_mode) ? std::string() : entry_of(path));
}
File_id descriptor_id(int fd) {
    struct stat st {};
    return fstat(fd, &st) == 0 ? id_of(st, "") : File_id{};
}
}  // namespace

void note_inputs(const std::vector<std::string>& paths) {
    for (const std::string& p : paths) {
        if (p == "-") stdin_is_input = true;
        else if (!p.empty()) input_paths.push_back(p);
    }
}

namespace {
/// Refuses two outputs of one file, and an output over one of the command's inputs (Usage_error).
void check_output_names(std::vector<std::string> names) {
    int dashes = stdout_taken ? 1 : 0;
    for (const std::string& n : names) dashes += n == "-";
    if (dashes > 1) throw Usage_error("-: only one output can be standard output");
    // (two outputs of one file: the later would replace the earlier, and the command say it wrote both -- the
    // fifteenth red team's O1: -o r.figure-1a.svg --md r.md left no certificate; an output over the command's
    // input replaced it: certify in.json --md in.json, audit-track t.glb --html t.glb, and the eighteenth's O2:
    // certify --sign key.pem -o key.pem, sample in.json -o in.json, fuzz-merge s.jsonl -o s.jsonl)
    std::vector<std::pair<std::string, File_id>> outs, ins;
    for (const std::string& n : names)
        if (!n.empty()) outs.emplace_back(n, n == "-" ? descriptor_id(1) : path_id(n));
    if (stdout_taken) outs.emplace_back("-", descriptor_id(1));  // (written by an earlier call)
    for (const std::string& in : input_paths) ins.emplace_back(in, path_id(in));
    if (stdin_is_input) ins.emplace_back("-", descriptor_id(0));
    const auto named = [](const std::string& a, const std::string& b) {
        return a == "-" ? b + " and -" : b == "-" ? a + " and -" : a + (a == b ? "" : " and " + b);
    };
    for (std::size_t a = 0; a < outs.size(); ++a) {
        const std::string& na = outs[a].first;
        for (std::size_t b = a + 1; b < outs.size(); ++b)
            if (outs[a].second.same(outs[b].second))
                throw Usage_error(named(na, outs[b].first) + ": two outputs of this command would be written to this one file" +
                                  (na == "-" || outs[b].first == "-" ? " (standard output is " + (na == "-" ? outs[b].first : na) + ")" : ""));
        for (const auto& [in, id] : ins)
            if (na != "-" && outs[a].second.same(id))
                throw Usage_error(na + ": an output of this command would replace its input " + (in == "-" ? "(standard input is " + na + ")" : in));
    }
}
}  // namespace

std::string stdout_is_input() {
    const File_id out = descriptor_id(1);
    if (!out.file) return "";
    for (const std::string& in : input_paths)
        if (out.same(path_id(in))) return in;
    return "";
}

void check_outputs(std::initializer_list<const std::string*> outputs) {
    std::vector<std::string> names;
    for (const std::string* o : outputs) names.push_back(*o);
    check_output_names(names);
}

void write_outputs(std::initializer_list<std::pair<const std::string*, std::string>> outputs,
                   const std::vector<std::pair<std::string, std::string>>& more) {
    Output_set set;
    std::vector<std::string> names;
    for (const auto& out : outputs) names.push_back(*out.first);
    for (const auto& out : more) names.push_back(out.first);
    check_output_names(names);
    for (const auto& out : outputs) set.add(*out.first, out.second);
    for (const auto& out : more) set.add(out.first, out.second);
    set.commit();
    for (const auto& out : outputs) stdout_taken = stdout_taken || *out.first == "-";
}

std::string markdown_output(const std::string& path, const std::string& certificate_text, std::vector<std::pair<std::string, std::string>>& figures) {
    if (path.empty()) return "";
    if (path == "-" || special_file(path)) return markdown_report(certificate_text);
    Markdown_report r = markdown_report_files(certificate_text, figure_stem(path));
    figures = std::move(r.figures);
    return r.text;
}

int print(const std::string& text) {
    if (stdout_taken) {  // (the summary, when standard output holds an output)
        std::fwrite(text.data(), 1, text.size(), stderr);
        return exit_ok;
    }
    errno = 0;
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) throw Write_error("-", errno ? errno : EIO);
    return exit_ok;
}

std::string shape_summary(const nlohmann::json& shape, bool rolls_chosen) {
    if (!shape.is_object()) return "shape: not measured (no double motion through every node)\n";
    char line[400], sweep[120];
    // (no ratio where the keys' great-circle angles sum to less than 1e-6 rad: their rounding would decide it)
    if (shape["sweep_over_great_circle"].is_number())
        std::snprintf(sweep, sizeof sweep, "%.3f x the great-circle angles", shape["sweep_over_great_circle"].get<double>());
    else std::snprintf(sweep, sizeof sweep, "%.3g rad (the keys' directions within 1e-6 rad: no ratio)", shape["sweep"].get<double>());
    std::snprintf(line, sizeof line,
                  "shape: length %.4g = %.3f x the chord polyline, view sweep %s, horizon tilt up to %.1f deg, %.3g below the lowest key\n",
                  shape["length"].get<double>(), shape["length_over_chord"].get<double>(), sweep,
                  shape["horizon_tilt"].get<double>() * 57.29577951308232, shape["below_lowest_key"].get<double>());
    if (shape["length_over_chord"].get<double>() > 1.5)
        std::fprintf(stderr, "rmdf: warning: the motion is long: %.2f x the chord polyline through the keys (%s)\n",
                     shape["length_over_chord"].get<double>(),
                     rolls_chosen ? "the least rmdf found over the rolls it was left to choose" : "free the rolls: give later nodes p only");
    if (shape["below_lowest_key"].get<double>() > 0)
        std::fprintf(stderr, "rmdf: warning: the motion dips %.3g below the lowest key\n", shape["below_lowest_key"].get<double>());
    return line;
}

}  // namespace rmdf::cli
