// The `rmdf` command: wiring only.  Each command lives in cli/<command>.cpp; exit codes are
// those of cli/include/rmdf/cli/exit_codes.hpp (README, "Exit codes").
#include "common.hpp"

int main(int argc, char** argv) {
    using namespace rmdf;
    using namespace rmdf::cli;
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
            std::fprintf(stderr, "rmdf: usage error: unknown command '%s' (commands: %s; try rmdf --help)\n", one_line(argv[1]).c_str(), names.c_str());
            return exit_usage;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "rmdf: usage error: %s (try rmdf --help)\n", one_line(e.what()).c_str());
        return exit_usage;
    }
    if (construct->parsed()) return run_construct(o, false);
    if (sample->parsed()) return run_construct(o, true);
    if (certify->parsed()) return run_certify(o);
    if (verify->parsed()) return run_verify(o);
    if (audit->parsed()) return run_audit(o);
    if (track->parsed()) return run_audit_track(o);
    if (fuzz->parsed()) return run_fuzz(o);
    if (fuzz_report->parsed()) return run_fuzz_report(o);
    if (fuzz_merge->parsed()) return run_fuzz_merge(o);
    if (spline->parsed()) return run_spline(o);
    if (helix->parsed()) return run_helix(o);
    if (study->parsed()) return run_helix_study(o);
    if (exp->parsed()) return run_export(o);
    return exit_usage;
}
