// Benchmarks of `rmdf certify`: one segment with all claims, and its stages.
#include <benchmark/benchmark.h>

#include "rmdf/proofs/claims.hpp"
#include "rmdf/exact_core/core_exact.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/verify/verify.hpp"
#include "rmdf/numeric/stage_clock.hpp"
#include "rmdf/api/api.hpp"

#include <cstring>
#include <filesystem>

using namespace rmdf;

namespace {

Segment_input example(int n) {
    return read_segment(
        parse_json_keeping_numbers(read_file_limited(std::string(RMDF_SOURCE_DIR) + "/examples/example" + std::to_string(n) + ".json")));
}
Segment_input data_file(const char* name) {
    return read_segment(parse_json_keeping_numbers(read_file_limited(std::string(RMDF_SOURCE_DIR) + "/tests/data/" + name)));
}

void BM_certify(benchmark::State& st) {
    const Segment_input in = st.range(0) > 0 ? example(static_cast<int>(st.range(0))) : data_file("prop1_violated.json");
    for (auto _ : st) {
        const Certificate c = certify(in, Certify_options{});
        benchmark::DoNotOptimize(c.claims.size());
    }
}

void BM_exact_data(benchmark::State& st) {
    const Segment_input in = example(static_cast<int>(st.range(0)));
    for (auto _ : st) benchmark::DoNotOptimize(exact_data(in).signs.of_dot_f);
}

void BM_interval_construction(benchmark::State& st) {
    const Segment_input in = example(static_cast<int>(st.range(0)));
    const Exact_data ex = exact_data(in);
    for (auto _ : st) benchmark::DoNotOptimize(certified_construction(in, Certify_options{}, ex.known).c.count);
}

void BM_exact_curve_checks(benchmark::State& st) {
    const std::vector<Rational_curve> curves = certify(example(static_cast<int>(st.range(0))), Certify_options{}).curves;
    for (auto _ : st) {
        benchmark::DoNotOptimize(prove_constraint_12(curves).verdict);
        benchmark::DoNotOptimize(prove_omega_dot_o(curves).verdict);
        benchmark::DoNotOptimize(positive_on_unit_interval(A_norm2(curves[0].A)).positive);
    }
}

/// The checker on a segment certificate (rmdf-verify's work, in process): written once, checked
/// in the loop.
void BM_verify(benchmark::State& st) {
    const std::string path = std::string(RMDF_SOURCE_DIR) + "/examples/example" + std::to_string(st.range(0)) + ".json";
    const std::string text = read_file_limited(path);
    const Segment_input in = read_segment(parse_json_keeping_numbers(text));
    const std::string cert = certificate_file(certify(in, Certify_options{}), text, in, Certify_options{}).dump(2) + "\n";
    for (auto _ : st) {
        const Verification v = verify_certificate(cert);
        if (!v.ok()) st.SkipWithError("the certificate does not verify");
        benchmark::DoNotOptimize(v.checked.size());
    }
}

/// The stages of a run, in microseconds per iteration (counters of the benchmark's JSON, so that
/// scripts/bench_table.py can print where the time goes).
void report_stages(benchmark::State& st, const Stage_clock& clock) {
    for (const auto& s : clock.seconds) st.counters[s.first] = benchmark::Counter(s.second * 1e6 / static_cast<double>(st.iterations()));
}

/// certify with its per-stage, per-claim breakdown.
void BM_certify_stages(benchmark::State& st) {
    const Segment_input in = st.range(0) > 0 ? example(static_cast<int>(st.range(0))) : data_file("prop1_violated.json");
    Stage_clock clock;
    Stage_clock::current() = &clock;
    for (auto _ : st) {
        const Certificate c = certify(in, Certify_options{});
        benchmark::DoNotOptimize(c.claims.size());
    }
    Stage_clock::current() = nullptr;
    report_stages(st, clock);
}

/// The checker with its per-stage breakdown.
void BM_verify_stages(benchmark::State& st) {
    const std::string path = std::string(RMDF_SOURCE_DIR) + "/examples/example" + std::to_string(st.range(0)) + ".json";
    const std::string text = read_file_limited(path);
    const Segment_input in = read_segment(parse_json_keeping_numbers(text));
    const std::string cert = certificate_file(certify(in, Certify_options{}), text, in, Certify_options{}).dump(2) + "\n";
    Stage_clock clock;
    Stage_clock::current() = &clock;
    for (auto _ : st) {
        const Verification v = verify_certificate(cert);
        if (!v.ok()) st.SkipWithError("the certificate does not verify");
        benchmark::DoNotOptimize(v.checked.size());
    }
    Stage_clock::current() = nullptr;
    report_stages(st, clock);
}

/// The cost-growth inputs (scripts/cost_growth.py writes them): `--growth-dir=DIR` registers, for
/// each DIR/NAME.json, the command's certify (api::certify: the certifier and its self-check, as
/// `rmdf certify` runs them) and the checker alone (api::verify) on its certificate; a NAME
/// containing ".balanced" is certified in the balanced parametrization.  Counters: the degree k of
/// each branch (segments) and the certificate's size.
void register_growth(const std::string& dir) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        const std::string name = f.stem().string();
        api::Options o;
        if (name.find(".balanced") != std::string::npos) o.parametrization = "balanced";
        const std::string text = read_file_limited(f.string());
        auto cert = std::make_shared<std::string>();
        auto counters = std::make_shared<std::map<std::string, double>>();
        try {
            const api::Certified c = api::certify(text, o);
            *cert = c.certificate.dump(2) + "\n";
            (*counters)["bytes"] = static_cast<double>(cert->size());
            if (c.segment)
                for (const Rational_curve& rc : c.segment->curves) (*counters)[std::string("k_") + rc.label] = rc.rho.k.get_d();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "growth: %s: %s\n", name.c_str(), e.what());
            continue;
        }
        benchmark::RegisterBenchmark(("BM_growth_certify/" + name).c_str(), [text, o, counters](benchmark::State& st) {
            for (auto _ : st) benchmark::DoNotOptimize(api::certify(text, o).verdict.size());
            for (const auto& c : *counters) st.counters[c.first] = c.second;
        })->Unit(benchmark::kMicrosecond);
        benchmark::RegisterBenchmark(("BM_growth_verify/" + name).c_str(), [cert](benchmark::State& st) {
            for (auto _ : st) {
                const Verification v = api::verify(*cert);
                if (!v.ok()) st.SkipWithError("the certificate does not verify");
                benchmark::DoNotOptimize(v.checked.size());
            }
        })->Unit(benchmark::kMicrosecond);
    }
}

}  // namespace

BENCHMARK(BM_certify_stages)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_verify_stages)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);
// 1-3: the paper's examples; 0: rational data outside Proposition 1's hypotheses
BENCHMARK(BM_certify)->Arg(1)->Arg(2)->Arg(3)->Arg(0)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_exact_data)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_interval_construction)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_exact_curve_checks)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_verify)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    // (--growth-dir=DIR is ours: taken out before Google Benchmark reads the rest)
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strncmp(argv[i], "--growth-dir=", 13) == 0) register_growth(argv[i] + 13);
        else args.push_back(argv[i]);
    }
    int n = static_cast<int>(args.size());
    benchmark::Initialize(&n, args.data());
    if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
