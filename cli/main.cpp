// The `rmdf` command: wiring only.  Each command lives in cli/<command>.cpp; exit codes are
// those of cli/include/rmdf/cli/exit_codes.hpp (README, "Exit codes").
#include "common.hpp"

#include <algorithm>
#include <cctype>
#include <csignal>

int main(int argc, char** argv) {
    using namespace rmdf;
    using namespace rmdf::cli;
    // a file-size limit (ulimit -f) makes a write fail with EFBIG, said like a full disk, not a kill by SIGXFSZ
    std::signal(SIGXFSZ, SIG_IGN);
    // a closed pipe (rmdf sample ... | head) makes a write fail with EPIPE: exit 11 naming standard output, as the
    // README's table says, not a silent kill by SIGPIPE (exit 141; the eleventh run-through's F4)
    std::signal(SIGPIPE, SIG_IGN);
    CLI::App app{"rmdf: rational rotation-minimizing directed frames for camera motion (Farouki, Giannelli, Sestini 2011)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "rmdf " + api::version());
    Options o;
    CLI::App* construct = add_construct(app, o, false);
    CLI::App* sample = add_construct(app, o, true);
    CLI::App* certify = add_certify(app, o);
    CLI::App* verify = add_verify(app, o);
    CLI::App* audit = add_audit(app, o);
    CLI::App* track = add_audit_track(app, o);
    CLI::App* fuzz = add_fuzz(app, o);
    CLI::App* fuzz_report = add_fuzz_report(app, o);
    CLI::App* fuzz_merge = add_fuzz_merge(app, o);
    CLI::App* spline = add_spline(app, o);
    CLI::App* helix = add_helix(app, o);
    CLI::App* study = add_helix_study(app, o);
    CLI::App* exp = add_export(app, o);
    if (argc > 1 && argv[1][0] != '-') {  // a command rmdf does not have: named, with the ones it has
        std::string names;
        bool known = false;
        for (const CLI::App* sc : app.get_subcommands([](const CLI::App*) { return true; })) {
            names += (names.empty() ? "" : ", ") + sc->get_name();
            known = known || sc->get_name() == argv[1];
        }
        if (!known) {
            std::fprintf(stderr, "rmdf: usage error: unknown command '%s' (commands: %s; try rmdf --help)\n", one_line(argv[1]).c_str(),
                         names.c_str());
            return exit_usage;
        }
    }
    if (argc > 1 && argv[1][0] != '-') {
        // an option the command does not have is named first (CLI11 would first say that a required
        // option is missing, and a user who mistyped "--ouput" would add a second --output)
        const CLI::App* sc = app.get_subcommand(argv[1]);
        for (int k = 2; k < argc; ++k) {
            const std::string a = argv[k];
            if (a == "--") break;  // (the rest is positional)
            if (k > 2) {           // the value of the option before ("--near -i") is not an option
                const std::string b = argv[k - 1];
                const CLI::Option* prev = b.size() > 1 && b[0] == '-' && b.find('=') == std::string::npos ? sc->get_option_no_throw(b) : nullptr;
                if (prev && prev->get_type_size_max() > 0) continue;
            }
            const bool long_name = a.size() > 2 && a[0] == '-' && a[1] == '-';
            const bool short_name = a.size() > 1 && a[0] == '-' && a[1] != '-' && std::isalpha(static_cast<unsigned char>(a[1]));
            if (!long_name && !short_name) continue;
            const std::string name = long_name ? a.substr(0, a.find('=')) : a.substr(0, 2);
            if (sc->get_option_no_throw(name) || app.get_option_no_throw(name)) continue;
            std::fprintf(stderr, "rmdf: usage error: rmdf %s has no option %s (try rmdf %s --help)\n", argv[1], one_line(name).c_str(), argv[1]);
            return exit_usage;
        }
    }
    // what went to standard output must have arrived there (a full disk, a closed pipe): else the
    // command failed, whatever it computed -- its help and version too
    auto arrived = [](int code) {
        if (code != exit_write_failed) try {
                finish_stdout();
            } catch (const Write_error& e) {
                std::fprintf(stderr, "rmdf: %s\n", one_line(e.what()).c_str());
                return static_cast<int>(exit_write_failed);
            }
        return code;
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return arrived(app.exit(e));
    } catch (const CLI::CallForVersion& e) {
        return arrived(app.exit(e));
    } catch (const CLI::ParseError& e) {
        // (the subcommand's own help where one was named: the thirteenth run-through's F16)
        std::string named;
        for (const CLI::App* sc : app.get_subcommands({}))
            if (argc > 1 && sc->get_name() == argv[1]) named = sc->get_name() + " ";
        std::fprintf(stderr, "rmdf: usage error: %s (try rmdf %s--help)\n", one_line(e.what()).c_str(), named.c_str());
        return exit_usage;
    }
    // an option given an empty value (-o '', --md ''): an empty path meant "not given", and the command wrote
    // nothing and said nothing (the eighteenth red team's C8)
    for (const CLI::App* sc : app.get_subcommands())
        for (const CLI::Option* opt : sc->get_options())
            for (const std::string& r : opt->results())
                if (r.empty() && opt->get_type_size() > 0) {
                    std::fprintf(stderr, "rmdf: usage error: %s: an empty value (try rmdf %s --help)\n", opt->get_name().c_str(),
                                 sc->get_name().c_str());
                    return exit_usage;
                }
    // --digits is MPFR's: with another arithmetic it was ignored without a word (the thirteenth run-through's F12)
    for (const CLI::App* sc : app.get_subcommands())
        if (const CLI::Option* d = sc->get_option_no_throw("--digits"); d && d->count() > 0 && o.arith != "mpfr") {
            std::fprintf(stderr, "rmdf: usage error: --digits: the digits of --arith mpfr, and the arithmetic is %s (try rmdf %s --help)\n",
                         o.arith.c_str(), sc->get_name().c_str());
            return exit_usage;
        }
    int code = exit_usage;
    {
        std::vector<std::string> inputs = o.files;
        inputs.push_back(o.file);
        inputs.push_back(o.curve);
        inputs.push_back(o.sign);  // (certify --sign key.pem -o key.pem replaced the private key: the eighteenth red team's O2)
        inputs.push_back(o.trust);
        inputs.push_back(o.before);
        if (std::count(inputs.begin(), inputs.end(), std::string("-")) > 1) {  // (audit - - read the data, then nothing)
            std::fprintf(stderr, "rmdf: usage error: -: standard input can be only one of the command's inputs (try rmdf --help)\n");
            return exit_usage;
        }
        note_inputs(inputs);
        // standard output that is one of the inputs (1<>key.pem, >> in.json: not truncated by the shell) would be
        // overwritten by what the command prints (the nineteenth red team's O3)
        if (const std::string in = stdout_is_input(); !in.empty()) {
            std::fprintf(stderr, "rmdf: usage error: -: standard output is the input %s: what the command prints would overwrite it\n",
                         one_line(in).c_str());
            return exit_usage;
        }
    }
    if (construct->parsed()) code = run_construct(o, false);
    else if (sample->parsed()) code = run_construct(o, true);
    else if (certify->parsed()) code = run_certify(o);
    else if (verify->parsed()) code = run_verify(o);
    else if (audit->parsed()) code = run_audit(o);
    else if (track->parsed()) code = run_audit_track(o);
    else if (fuzz->parsed()) code = run_fuzz(o);
    else if (fuzz_report->parsed()) code = run_fuzz_report(o);
    else if (fuzz_merge->parsed()) code = run_fuzz_merge(o);
    else if (spline->parsed()) code = run_spline(o);
    else if (helix->parsed()) code = run_helix(o);
    else if (study->parsed()) code = run_helix_study(o);
    else if (exp->parsed()) {
        o.format_given = exp->get_option("--format")->count() > 0;
        code = run_export(o);
    }
    return arrived(code);
}
