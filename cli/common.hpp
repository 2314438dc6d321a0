// What the commands of `rmdf` share: their options, the mapping of errors to the documented
// exit codes (cli/include/rmdf/cli/exit_codes.hpp, README "Exit codes"), and atomic output files.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "rmdf/api/api.hpp"
#include "rmdf/cli/exit_codes.hpp"
#include "rmdf/campaign/campaign.hpp"
#include "rmdf/proofs/certify.hpp"
#include "rmdf/input/input.hpp"
#include "rmdf/platform/output.hpp"

namespace rmdf::cli {

using json = nlohmann::json;

/// Every option of every command (each command reads the ones it declares).
struct Options {
    std::string file;
    std::string arith = "double";
    int digits = 50;
    double tolerance = 1e-5;
    std::vector<double> target;   ///< audit-track --target X,Y,Z
    std::string target_node;      ///< audit-track --target-node NAME
    long max_degree = 0;          ///< 0: no limit (--max-degree K refuses larger degrees of rho)
    std::string parametrization;  ///< "paper" or "balanced"; empty: the command's default
    int samples = 11;
    std::string output, html, md, curve, track_format, before;
    double half_fov = 0.4;
    bool json_out = false;
    double exact_seconds = 3;
    double helix_r = 2, helix_k = 1, theta_max = 2 * 3.14159265358979323846, fps = 30, duration = 5;
    int helix_samples = 4;
    std::string format = "gltf", by = "keys", up = "z";
    bool format_given = false;  ///< (export: --format given; else the output's extension says it)
    Campaign_options fuzz;
    std::string shard;
    std::vector<std::string> files;  ///< fuzz-report, fuzz-merge: the campaign's files (or glob patterns)
    bool allow_missing = false;
    long write_case = -1;
    std::string camera;                  ///< audit-track --camera NAME
    std::string sample_format = "json";  ///< sample --format json|csv|npy
    std::string sign, trust;             ///< certify --sign KEY.pem, verify --trust PUBLIC.pem
};

/// Messages stay on one line whatever the input held.
std::string one_line(std::string s);

/// The library's options (api/include/rmdf/api/api.hpp) of the command line.
api::Options api_options(const Options& o);
/// The construction and certification options of the command line.
Construct_options construct_options(const Options& o, bool spline);
Certify_options certify_options(const Options& o, bool spline = false);
/// A number option's check: a finite decimal in [lo, hi] ("nan", "inf" and "1e999" are refused,
/// where CLI::Range lets NaN through).
CLI::Validator finite_range(double lo, double hi);
/// A whole number (decimal digits) in [lo, hi], said so of 1e3, 2.5 and abc.
CLI::Validator whole_range(long long lo, long long hi);

/// Declares --parametrization and --max-degree on a command.
void add_construction_options(CLI::App* sc, Options& o, const char* default_parametrization);

/// The text of an input file, checked to be JSON: a syntax error names the file ("ex.json: not
/// valid JSON at line 3, column 7: ..."), not the parser.  \throws Input_error.
std::string read_json_file(const std::string& path);
/// The command's input files, which no output may replace (write_outputs refuses it, a usage error).
void note_inputs(const std::vector<std::string>& paths);
/// Refuses (Usage_error) outputs that are one file, or one of the inputs note_inputs was given: for an output
/// written by stream_to (write_outputs checks its own).
void check_outputs(std::initializer_list<const std::string*> outputs);
/// The input (of note_inputs) that standard output is the file of, or "" (sample in.json 1<>in.json).
std::string stdout_is_input();

/// A command line that asks for what cannot be done (two outputs on standard output): exit_usage.
struct Usage_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Runs f, mapping the errors a user can cause to their documented exit codes (one line on stderr).
int guarded(const std::function<int()>& f);
/// The exit code of a certificate's overall verdict (certify, audit): 0, 5 (refuted) or 6 (undecided).
int exit_for(const std::string& verdict);

/// Writes each (path, text) whose path is not empty, all or none (rmdf/platform/output.hpp: each
/// file through a temporary beside it, renamed when every one was written; a device or a pipe in
/// place).  "-" is standard output (once per command; print() then writes to standard error).
/// \throws Write_error naming the file and the cause (guarded() exits with exit_write_failed).
void write_outputs(std::initializer_list<std::pair<const std::string*, std::string>> outputs,
                   const std::vector<std::pair<std::string, std::string>>& more = {});
/// The Markdown report for `path` ("" when path is empty); its figures' files go to `figures`
/// (none for standard output or a device: the figures are then inline SVG).
std::string markdown_output(const std::string& path, const std::string& certificate_text, std::vector<std::pair<std::string, std::string>>& figures);
/// Prints text on stdout (on stderr when an output took stdout); exit_ok.  \throws Write_error.
int print(const std::string& text);
/// The motion's shape (annotations.shape, api::spline_json's "shape") in a line, and a warning on
/// standard error when it is long (length over chord above 1.5) or dips below the lowest key.
/// The shape line of a motion; warns of a long motion (advising to free the rolls unless rmdf chose them) and a dip.
std::string shape_summary(const nlohmann::json& shape, bool rolls_chosen);

/// The commands, one file each (cli/<command>.cpp): `add_*` declares the subcommand and its
/// options, `run_*` executes it once parsed.
CLI::App* add_construct(CLI::App& app, Options& o, bool sample);
int run_construct(const Options& o, bool sample);
CLI::App* add_certify(CLI::App& app, Options& o);
int run_certify(const Options& o);
CLI::App* add_verify(CLI::App& app, Options& o);
int run_verify(const Options& o);
CLI::App* add_audit(CLI::App& app, Options& o);
int run_audit(const Options& o);
CLI::App* add_audit_track(CLI::App& app, Options& o);
int run_audit_track(const Options& o);
CLI::App* add_spline(CLI::App& app, Options& o);
int run_spline(const Options& o);
CLI::App* add_helix(CLI::App& app, Options& o);
int run_helix(const Options& o);
CLI::App* add_helix_study(CLI::App& app, Options& o);
int run_helix_study(const Options& o);
CLI::App* add_export(CLI::App& app, Options& o);
int run_export(const Options& o);
CLI::App* add_fuzz(CLI::App& app, Options& o);
int run_fuzz(Options& o);
CLI::App* add_fuzz_report(CLI::App& app, Options& o);
int run_fuzz_report(const Options& o);
CLI::App* add_fuzz_merge(CLI::App& app, Options& o);
int run_fuzz_merge(const Options& o);

}  // namespace rmdf::cli
