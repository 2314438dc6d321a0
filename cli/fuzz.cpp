// `rmdf fuzz`, `rmdf fuzz-report` and `rmdf fuzz-merge`: the campaign of degenerate data near
// o_f = +-i, run in shards, interrupted and resumed, gathered and checked.
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include <fstream>
#include <iostream>

#include "common.hpp"

#include <limits>

#include <cerrno>

namespace rmdf::cli {

CLI::App* add_fuzz(CLI::App& app, Options& o) {
    Campaign_options& fz = o.fuzz;
    CLI::App* fuz = app.add_subcommand("fuzz", "campaign of degenerate data near o_f = +-i: double against certified, one JSON line per case");
    fuz->add_option("--near", fz.near, "+i, -i or both")->check(CLI::IsMember({"+i", "-i", "both"}))->capture_default_str();
    fuz->add_option("--cases", fz.cases, "number of cases")->check(whole_range(1, 100000000))->capture_default_str();
    // (-1, 2^64 and 1e23 all ran seed 2^64 - 1: the nineteenth red team's C9)
    fuz->add_option("--seed", fz.seed, "seed")->check(whole_range(0, std::numeric_limits<long long>::max()))->capture_default_str();
    fuz->add_option("--jobs", fz.jobs, "worker processes (the output does not depend on it)")->check(whole_range(1, 256));
    fuz->add_option("--shard", o.shard, "K/M: this run takes the cases with index % M == K");
    fuz->add_option("--out", fz.out, "JSONL file (appended to); default standard output");
    fuz->add_option("--eps-min", fz.eps_min, "smallest angular distance from the pole")->check(finite_range(1e-300, 1.0))->capture_default_str();
    fuz->add_option("--eps-max", fz.eps_max, "largest angular distance from the pole")->check(finite_range(1e-300, 1.5))->capture_default_str();
    fuz->add_option("--conditioning-every", fz.conditioning_every,
                    "measure the conditioning (eight MPFR constructions of moved data) on every N-th case, with --near both every N-th pair (default "
                    "4; 1: all)")
        ->check(whole_range(1, 1000000));
    fuz->add_option("--parametrization", o.parametrization, "paper (default) or balanced: of the certified and the double runs")
        ->check(CLI::IsMember({"paper", "balanced"}));
    fuz->add_flag("--resume", fz.resume, "skip the cases --out already holds (a stopped or killed run continues where it was)");
    fuz->add_option("--write-case", o.write_case, "write the input file (segment JSON) of case N of this seed to --out (or stdout) and stop")
        ->check(whole_range(0, 100000000));
    return fuz;
}

int run_fuzz(Options& o) {
    Campaign_options& fz = o.fuzz;
    if (!o.shard.empty()) {
        const auto slash = o.shard.find('/');
        // (digits on both sides and nothing else: 1/2garbage, '0/1 x', 1/2/3 and 0x0/1 were read, the nineteenth red team's C9)
        const auto digits = [](const std::string& x) {
            return !x.empty() && x.size() <= 9 && x.find_first_not_of("0123456789") == std::string::npos;
        };
        if (slash == std::string::npos || !digits(o.shard.substr(0, slash)) || !digits(o.shard.substr(slash + 1))) {
            std::fprintf(stderr, "rmdf: usage error: --shard: expected K/M with 0 <= K < M (whole numbers)\n");
            return exit_usage;
        }
        try {
            fz.shard = std::stol(o.shard.substr(0, slash));
            fz.shards = std::stol(o.shard.substr(slash + 1));
        } catch (const std::exception&) {
            fz.shards = 0;
        }
        if (slash == std::string::npos || fz.shards < 1 || fz.shard < 0 || fz.shard >= fz.shards) {
            std::fprintf(stderr, "rmdf: usage error: --shard: expected K/M with 0 <= K < M\n");
            return exit_usage;
        }
    }
    if (!(fz.eps_min <= fz.eps_max)) {
        std::fprintf(stderr, "rmdf: usage error: --eps-min must not exceed --eps-max\n");
        return exit_usage;
    }
    fz.progress = isatty(2);
    fz.parametrization = api::parametrization(api_options(o), false);
    if (o.write_case >= 0)
        return guarded([&]() -> int {
            double eps = 0;
            std::string near;
            const json data = campaign_case_data(fz, o.write_case, eps, near);
            const std::string text = data.dump(1) + "\n";
            if (fz.out.empty() || fz.out == "-") return print(text);
            write_outputs({{&fz.out, text}});
            return exit_ok;
        });
    if (fz.out == "-") {  // (standard output, as everywhere: it wrote a file named "-", the eighteenth red team's C8)
        if (fz.resume) {
            std::fprintf(stderr, "rmdf: usage error: --resume needs --out FILE (standard output cannot be resumed)\n");
            return exit_usage;
        }
        fz.out.clear();
    }
    if (fz.resume && fz.out.empty()) {
        std::fprintf(stderr, "rmdf: usage error: --resume needs --out (the file to resume)\n");
        return exit_usage;
    }
    return guarded([&]() -> int {
        const Campaign_run r = run_campaign(fz);
        const std::string where = fz.out.empty() ? std::string("standard output") : fz.out;
        if (r.recovered) std::fprintf(stderr, "rmdf: fuzz: %ld lines recovered from the worker files of an earlier run\n", r.recovered);
        if (!r.failure.empty()) {
            std::fprintf(stderr, "rmdf: fuzz: %s; %ld of the shard's cases are not in %s (run again with --resume)\n", r.failure.c_str(), r.remaining,
                         where.c_str());
            return r.write_failed ? exit_write_failed : exit_internal;
        }
        if (r.signal) {
            std::fprintf(stderr, "rmdf: fuzz: interrupted by %s: %ld cases written to %s, %ld not run (run again with --resume)\n",
                         r.signal == SIGINT    ? "SIGINT"
                         : r.signal == SIGTERM ? "SIGTERM"
                                               : strsignal(r.signal),
                         r.already + r.written, where.c_str(), r.remaining);
            return exit_interrupted;
        }
        return exit_ok;
    });
}

namespace {

/// Prints the campaign's summary on stderr when it is not complete; the exit code it deserves.
int judge(const Campaign_set& set, bool allow_missing, const char* command) {
    if (set.conflict_count) {
        std::fprintf(
            stderr, "rmdf: %s: %s: %s\n", command, set.files.size() == 1 ? set.files[0].c_str() : "the files",
            (std::to_string(set.conflict_count) + " conflicting lines (another campaign, or a case with two results): " + set.conflicts.front())
                .c_str());
        return exit_incomplete;
    }
    if (set.identity.is_null())
        std::fprintf(stderr, "rmdf: %s: the lines record no campaign (an older rmdf): completeness is not checked\n", command);
    else if (!set.missing.empty()) {
        std::fprintf(stderr, "rmdf: %s: incomplete campaign: %ld of %ld cases missing%s\n", command, set.missing_count(), set.expected(),
                     allow_missing ? " (--allow-missing)" : "");
        if (!allow_missing) return exit_incomplete;
    }
    if (set.repeated) std::fprintf(stderr, "rmdf: %s: %ld repeated lines with identical results dropped\n", command, set.repeated);
    return exit_ok;
}

}  // namespace

CLI::App* add_fuzz_report(CLI::App& app, Options& o) {
    CLI::App* fzr = app.add_subcommand("fuzz-report", "summarise a fuzz campaign (one or many files: shards, resumed runs) by decade of eps");
    fzr->add_option("FILES", o.files, "JSONL files of rmdf fuzz, or glob patterns ('shards/*.jsonl')")->required();
    fzr->add_option("--html", o.html, "write an HTML report with a plot of error against eps");
    fzr->add_option("--before", o.before, "an earlier campaign's JSONL (a file or a glob; same seed and cases): add a before/after table");
    fzr->add_flag("--allow-missing", o.allow_missing, "exit 0 for a campaign with cases missing (the report says which)");
    return fzr;
}

int run_fuzz_report(const Options& o) {
    return guarded([&]() -> int {
        std::string html;
        const std::vector<std::string> before{o.before};
        Campaign_set set;
        const std::string t = campaign_report(o.files, o.html.empty() ? nullptr : &html, o.before.empty() ? nullptr : &before, &set);
        if (set.conflict_count) return judge(set, o.allow_missing, "fuzz-report");
        write_outputs({{&o.html, html}});
        if (print(t) != exit_ok) return exit_internal;
        return judge(set, o.allow_missing, "fuzz-report");
    });
}

CLI::App* add_fuzz_merge(CLI::App& app, Options& o) {
    CLI::App* m =
        app.add_subcommand("fuzz-merge", "merge the shards of one campaign into one file in case order, checking that every case is there once");
    m->add_option("FILES", o.files, "JSONL files of rmdf fuzz, or glob patterns ('shards/*.jsonl')")->required();
    m->add_option("-o,--output", o.output, "the merged JSONL (written atomically); default standard output");
    m->add_flag("--allow-missing", o.allow_missing, "write the merge although cases are missing");
    return m;
}

int run_fuzz_merge(const Options& o) {
    return guarded([&]() -> int {
        const Campaign_set set = gather_campaign(o.files);
        // the summary on stderr after the merge is written (a failed write is then the one line said)
        const bool writes = !set.conflict_count && (set.identity.is_null() || set.missing.empty() || o.allow_missing);
        auto summary = [&] {
            std::fprintf(stderr, "%s", set.summary().c_str());
            return judge(set, o.allow_missing, "fuzz-merge");
        };
        if (!writes) return summary();
        if (o.output.empty() || o.output == "-") {
            write_merged(set, std::cout);
            finish_stdout();
            return summary();
        }
        // streamed to a temporary file next to the output, renamed when complete: nothing half-written
        check_outputs({&o.output});
        stream_to(o.output, [&](std::ostream& f) { write_merged(set, f); });
        return summary();
    });
}

}  // namespace rmdf::cli
