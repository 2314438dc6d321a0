// `rmdf fuzz`: a campaign of degenerate data near o_f = +-i, each case run through
// the double pipeline and the certified one, one JSON line per case.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmdf/proofs/certify.hpp"

namespace rmdf {

struct Campaign_options {
    std::string near = "both";  ///< "+i", "-i" or "both" (alternating)
    long cases = 100;
    std::uint64_t seed = 1;
    int jobs = 1;
    long shard = 0, shards = 1;  ///< this run takes the cases with index % shards == shard
    double eps_min = 1e-12, eps_max = 1e-1;
    std::string out;                                           ///< JSONL file; empty: standard output
    bool progress = false;                                     ///< a progress bar on standard error
    Parametrization parametrization = Parametrization::paper;  ///< of the certified and the double runs
    bool resume = false;                                       ///< skip the cases `out` already holds (and gather a killed run's worker files)
    /// The conditioning (eight MPFR constructions of moved data: most of a case's time) is measured on
    /// a stated sample (1: every case): the cases with index % conditioning_every == 0, and with near
    /// "both", whose poles alternate with the index, the pairs (2m, 2m + 1) with m % conditioning_every
    /// == 0 (the index alone, for an even N, picked only the cases near +i).
    long conditioning_every = 4;
};

/// Whether case `index` of the campaign measures the conditioning (Campaign_options::conditioning_every).
inline bool conditioning_sampled(const Campaign_options& o, long index) { return (o.near == "both" ? index / 2 : index) % o.conditioning_every == 0; }

/// The campaign a line belongs to: every option that changes a line (seed, cases, near, the eps
/// range, the parametrization) and the version of rmdf.  Every line carries it as "campaign";
/// shards of one campaign have the same identity (the shard is recorded apart, as "shard").
nlohmann::json campaign_identity(const Campaign_options& o);

/// The exact data of case `index`: o_f at angular distance about eps from +-i (in the
/// standard frame), a random end frame, tangent and user frame, all rational.  The same
/// (seed, index) gives the same case whatever the number of jobs or shards.
nlohmann::json campaign_case_data(const Campaign_options& o, long index, double& eps, std::string& near);

/// The conditioning of case `index`: the largest relative movement of the solution's
/// coefficients (matched by the curve, relative to max(1, |coefficient|), as the double run's
/// error) and of its camera frames (o, u, v at matched parameters) when every coordinate of the
/// exact data moves by one ulp of its double (four sign patterns: two random ones, each also
/// with the final data's signs flipped) and when the data are rounded to double (what the double
/// run is given), in MPFR at 60 digits; whether the number of interpolants or a degree k changes; and, given the double run `dbl`, its error against the same MPFR
/// solution (same measures).  `known`: the exact data-level decisions and the certified choice
/// of the Moebius factor, taken by the unmoved solution.
nlohmann::json campaign_conditioning(const Segment_input& in, const Campaign_options& o, long index, double tolerance,
                                     const Double_run* dbl = nullptr, const Decision_log* known = nullptr);

/// One JSON line (without the trailing newline) for case `index`.
std::string campaign_case(const Campaign_options& o, long index);

struct Campaign_run {
    long written = 0;           ///< lines written by this run
    long already = 0;           ///< cases of this shard the output held before (--resume; with the recovered ones)
    long recovered = 0;         ///< lines gathered from the worker files of a killed run (--resume)
    long remaining = 0;         ///< cases of this shard not written (an interrupted run)
    int signal = 0;             ///< the signal that stopped the run (SIGINT, SIGTERM), 0 if none
    std::string failure;        ///< a worker that died (the run is incomplete)
    bool write_failed = false;  ///< a worker could not write its file (a full disk): --resume continues
    bool complete() const { return remaining == 0 && failure.empty(); }
};

/// Runs the campaign (this shard; with `resume`, without the cases `out` holds).  Lines are
/// written in case order and flushed as they are done.  SIGINT and SIGTERM stop every worker
/// after its case in progress; then every complete line is appended (those past a gap out of
/// order) and the run returns with `signal` set.  \throws Input_error for an output that holds
/// lines of another campaign (resume) or cannot be written.
Campaign_run run_campaign(const Campaign_options& o);

/// The lines of one campaign gathered from many files (shards, resumed or repeated runs).
struct Campaign_set {
    struct Ref {
        long index = 0;            ///< the case
        std::size_t file = 0;      ///< in `files`
        std::uint64_t offset = 0;  ///< of the line in its file
        std::size_t digest = 0;    ///< of the line without its timing and shard
    };
    nlohmann::json identity;  ///< of the first line (null: lines of an rmdf that recorded none)
    std::vector<std::string> files;
    std::vector<Ref> cases;                      ///< sorted by case, one line per case
    long lines = 0;                              ///< complete lines read
    long repeated = 0;                           ///< identical repetitions of a case (dropped)
    long unfinished = 0;                         ///< last lines without their newline (a run killed while writing; ignored)
    long conflict_count = 0;                     ///< cases with two different results, and lines of another campaign
    std::vector<std::string> conflicts;          ///< the first of them, each naming file:line
    std::vector<std::pair<long, long>> missing;  ///< ranges [a, b] of the campaign's cases that no file holds
    std::vector<std::pair<long, long>> shards;   ///< (K, M) of the shards seen
    long expected() const;                       ///< the campaign's number of cases (-1: unknown)
    long missing_count() const;
    bool complete() const { return conflict_count == 0 && missing.empty() && !identity.is_null(); }
    /// "campaign seed 1, 400 cases, near both, eps [1e-12, 0.1], paper, rmdf 0.1.0: 4 files, ..."
    std::string summary() const;
};

/// Reads every line of `paths` (a path with * ? [ is expanded as a glob), keeps one line per
/// case, and finds the cases missing from 0 .. cases-1, the repeated ones and the conflicts.
/// `each` is called with the first line of every case and where it is ("FILE:LINE").  \throws Input_error for a file that cannot
/// be read or a line that is not one of rmdf fuzz (naming file:line).
Campaign_set gather_campaign(const std::vector<std::string>& paths,
                             const std::function<void(const nlohmann::json&, const std::string& where)>& each = {});

/// Writes every case's line once, in case order (read again from the files of `set`).
void write_merged(const Campaign_set& set, std::ostream& out);

/// `rmdf fuzz-report`: by decade of eps and pole, the rates and errors, the conditioning
/// (forced error against the double run's), and with `before` (an earlier campaign's files) a
/// before/after table; optional SVG in HTML.  The first line names the campaign and whether it is
/// complete (`gathered` receives the set).  \throws Input_error for a line that is not one of rmdf fuzz.
std::string campaign_report(const std::vector<std::string>& files, std::string* html, const std::vector<std::string>* before = nullptr,
                            Campaign_set* gathered = nullptr);

/// A line of a campaign file as JSON, refused (std::invalid_argument) when nested deeper than 64 or holding more
/// than 2^20 values before any document is made (the fifteenth red team: a line nested 100,000 deep crashed
/// fuzz-report and fuzz-merge, its document's destruction recursing past the stack).
nlohmann::json parse_campaign_line(const std::string& line);

}  // namespace rmdf
