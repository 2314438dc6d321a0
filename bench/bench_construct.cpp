// Benchmarks: one full construction (both branches of the Appendix, all admissible
// solutions) in double and in MPFR, from data already in the standard frame, and
// the whole segment path (validation + step 1 + construction).
#include <benchmark/benchmark.h>

#include <random>

#include "peer/straight_line.hpp"
#include "rmdf/input/input.hpp"
#include "rmdf/numeric/segment.hpp"

using namespace rmdf;

namespace {

template <class T> Segment<T> example(int n);
template <> Segment<double> example<double>(int n) {
    return evaluate_double(read_segment(
        parse_json_keeping_numbers(read_file_limited(std::string(RMDF_SOURCE_DIR) + "/examples/example" + std::to_string(n) + ".json"))));
}
template <> Segment<Mpfr> example<Mpfr>(int n) {
    return evaluate_mpfr(read_segment(
        parse_json_keeping_numbers(read_file_limited(std::string(RMDF_SOURCE_DIR) + "/examples/example" + std::to_string(n) + ".json"))));
}

template <class T> void BM_construct(benchmark::State& st) {
    Mpfr::default_precision(static_cast<unsigned>(st.range(1)));
    const Prepared<T> p = prepare(example<T>(static_cast<int>(st.range(0))), 1e-5);
    Construction<T> c;
    for (auto _ : st) {
        Context<T> ctx;
        construct(p.data, ctx, c);
        benchmark::DoNotOptimize(c.solution[0].rho.rho1);
    }
}

/// The straight-line peer on the same standard-frame data (bench/peer/straight_line.hpp).
void BM_construct_peer(benchmark::State& st) {
    const Prepared<double> p = prepare(example<double>(static_cast<int>(st.range(0))), 1e-5);
    const Standard_data<double>& d = p.data;
    auto v3 = [](const Vec3<double>& v) { return rmdf_peer::V3<double>{v.x, v.y, v.z}; };
    const Vec3<double> t = d.t_i / norm(d.t_i);
    const rmdf_peer::Input<double> in{v3(t), v3(d.o_f), v3(d.u_f), v3(d.v_f), d.d_i, d.d_f};
    rmdf_peer::Result<double> r;
    for (auto _ : st) {
        benchmark::DoNotOptimize(in);
        rmdf_peer::construct_fast(in, r);
        benchmark::DoNotOptimize(r);
    }
}

template <class T> void BM_segment(benchmark::State& st) {
    Mpfr::default_precision(static_cast<unsigned>(st.range(1)));
    const Segment<T> s = example<T>(static_cast<int>(st.range(0)));
    Construction<T> c;
    for (auto _ : st) {
        const Prepared<T> p = prepare(s, 1e-5);
        Context<T> ctx;
        construct(p.data, ctx, c);
        benchmark::DoNotOptimize(c.solution[0].rho.rho1);
    }
}

template <class T> void BM_frame(benchmark::State& st) {
    Mpfr::default_precision(static_cast<unsigned>(st.range(1)));
    const Prepared<T> p = prepare(example<T>(1), 1e-5);
    Construction<T> c;
    Context<T> ctx;
    construct(p.data, ctx, c);
    T t(0.37);
    for (auto _ : st) {
        const Frame_jet<T> j = evaluate(c.solution[0], t);
        benchmark::DoNotOptimize(j.u.x);
    }
}

}  // namespace

// args: example number, MPFR digits (ignored for double)
BENCHMARK_TEMPLATE(BM_construct, double)->Args({1, 50})->Args({2, 50})->Args({3, 50});
BENCHMARK(BM_construct_peer)->Arg(1)->Arg(2)->Arg(3);
BENCHMARK_TEMPLATE(BM_construct, Mpfr)->Args({1, 50})->Args({3, 50})->Args({3, 100});
BENCHMARK_TEMPLATE(BM_segment, double)->Args({1, 50});
BENCHMARK_TEMPLATE(BM_segment, Mpfr)->Args({1, 50});
BENCHMARK_TEMPLATE(BM_frame, double)->Args({1, 50});
BENCHMARK_TEMPLATE(BM_frame, Mpfr)->Args({1, 50});
BENCHMARK_MAIN();
