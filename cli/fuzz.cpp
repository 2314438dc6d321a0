// `rmdf fuzz` and `rmdf fuzz-report`: the campaign of degenerate data near o_f = +-i.
#include <unistd.h>

#include "common.hpp"

namespace rmdf::cli {

CLI::App* add_fuzz(CLI::App& app, Options& o) {
    Campaign_options& fz = o.fuzz;
    CLI::App* fuz = app.add_subcommand("fuzz", "campaign of degenerate data near o_f = +-i: double against certified, one JSON line per case");
    fuz->add_option("--near", fz.near, "+i, -i or both")->check(CLI::IsMember({"+i", "-i", "both"}));
    fuz->add_option("--cases", fz.cases, "number of cases")->check(CLI::Range(1L, 100000000L));
    fuz->add_option("--seed", fz.seed, "seed");
    fuz->add_option("--jobs", fz.jobs, "worker processes (the output does not depend on it)")->check(CLI::Range(1, 256));
    fuz->add_option("--shard", o.shard, "K/M: this run takes the cases with index % M == K");
    fuz->add_option("--out", fz.out, "JSONL file (appended to); default standard output");
    fuz->add_option("--eps-min", fz.eps_min, "smallest angular distance from the pole")->check(CLI::Range(1e-300, 1.0));
    fuz->add_option("--eps-max", fz.eps_max, "largest angular distance from the pole")->check(CLI::Range(1e-300, 1.5));
    fuz->add_option("--parametrization", o.parametrization, "paper (default) or balanced: of the certified and the double runs")
        ->check(CLI::IsMember({"paper", "balanced"}));
    fuz->add_option("--write-case", o.write_case, "write the input file (segment JSON) of case N of this seed to --out (or stdout) and stop")
        ->check(CLI::Range(0L, 100000000L));
    return fuz;
}

int run_fuzz(Options& o) {
    Campaign_options& fz = o.fuzz;
    if (!o.shard.empty()) {
        const auto slash = o.shard.find('/');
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
    fz.parametrization = parametrization(o, false);
    if (o.write_case >= 0)
        return guarded([&]() -> int {
            double eps = 0;
            std::string near;
            const json data = campaign_case_data(fz, o.write_case, eps, near);
            const std::string text = data.dump(1) + "\n";
            if (fz.out.empty()) return print(text);
            return write_outputs({{&fz.out, text}}) ? exit_ok : exit_bad_input;
        });
    return guarded([&]() -> int {
        run_campaign(fz);
        return exit_ok;
    });
}

CLI::App* add_fuzz_report(CLI::App& app, Options& o) {
    CLI::App* fzr = app.add_subcommand("fuzz-report", "summarise a fuzz campaign by decade of eps");
    fzr->add_option("FILE", o.file, "JSONL from rmdf fuzz")->required();
    fzr->add_option("--html", o.html, "write an HTML report with a plot of error against eps");
    fzr->add_option("--before", o.before, "an earlier campaign's JSONL (same seed and cases): add a before/after table");
    return fzr;
}

int run_fuzz_report(const Options& o) {
    return guarded([&]() -> int {
        std::string html;
        const std::string before = o.before.empty() ? std::string() : read_file_limited(o.before, std::size_t(1) << 30);
        const std::string t = campaign_report(read_file_limited(o.file, std::size_t(1) << 30), o.html.empty() ? nullptr : &html,
                                              o.before.empty() ? nullptr : &before);
        if (!o.html.empty() && !write_atomically(o.html, html)) throw Input_error(o.html, "cannot write this file");
        std::fwrite(t.data(), 1, t.size(), stdout);
        return exit_ok;
    });
}

}  // namespace rmdf::cli
