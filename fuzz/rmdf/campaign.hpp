// `rmdf fuzz`: a campaign of degenerate data near o_f = +-i, each case run through
// the double pipeline and the certified one, one JSON line per case.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "rmdf/certify.hpp"

namespace rmdf {

struct Campaign_options {
    std::string near = "both";  ///< "+i", "-i" or "both" (alternating)
    long cases = 100;
    std::uint64_t seed = 1;
    int jobs = 1;
    long shard = 0, shards = 1;  ///< this run takes the cases with index % shards == shard
    double eps_min = 1e-12, eps_max = 1e-1;
    std::string out;             ///< JSONL file; empty: standard output
    bool progress = false;       ///< a progress bar on standard error
    Parametrization parametrization = Parametrization::paper;  ///< of the certified and the double runs
};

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

/// Runs the campaign; lines are written in case order and flushed as they are done (an
/// interrupt keeps every line already written).  Returns the number of lines written.
long run_campaign(const Campaign_options& o);

/// `rmdf fuzz-report`: by decade of eps and pole, the rates and errors, the conditioning
/// (forced error against the double run's), and with `before` (an earlier campaign's lines) a
/// before/after table; optional SVG in HTML.  \throws Input_error for a line that is not one of rmdf fuzz.
std::string campaign_report(const std::string& jsonl, std::string* html, const std::string* before = nullptr);

}  // namespace rmdf
