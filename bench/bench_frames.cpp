// Frames: rmdf's batched evaluation of position, o, u, v (frames.hpp)
// against evaluate() per parameter, and the double-reflection method (Wang, Juttler, Zheng,
// Liu, ACM TOG 2008) and the rotation method as peers on the same curve and the same N.
//
// The peers propagate u along the anti-hodograph X(t) = integral of r(t) dt (a quintic whose
// unit tangent is o(t); docs/derivations.md, 6: chords of X keep double reflection at 4th order for a
// directed frame), given X(t_i) and o(t_i) precomputed (their cost is not timed: the peers
// are favoured).  Counters: ns per frame; max_dev, the largest |u - u_RM| over the samples
// against rmdf's frame, which is exactly rotation-minimizing (certified: omega-dot-o); end_miss,
// |u(1) - u_f| against the end frame the interpolant meets.
#include <benchmark/benchmark.h>

#include <vector>

#include "rmdf/numeric/frames.hpp"
#include "rmdf/input/input.hpp"
#include "rmdf/numeric/segment.hpp"

using namespace rmdf;
using V = Vec3<double>;

namespace {

struct Curve {
    Prepared<double> p;
    Construction<double> c;
    Frame_kernel K;
    V Xq[6];  // Bezier control points of X(t) = integral_0^t r (standard frame)
    Curve() {
        p = prepare(
            evaluate_double(read_segment(parse_json_keeping_numbers(read_file_limited(std::string(RMDF_SOURCE_DIR) + "/examples/example1.json")))),
            1e-5);
        Context<double> ctx;
        construct(p.data, ctx, c);
        K = frame_kernel(c.solution[0], p.R);
        Xq[0] = V(0, 0, 0);
        for (int j = 0; j < 5; ++j) Xq[j + 1] = Xq[j] + c.solution[0].P[j] / 5.0;
    }
    V X(double t) const {  // de Casteljau, user's frame
        V b[6];
        for (int j = 0; j < 6; ++j) b[j] = Xq[j];
        for (int r = 1; r < 6; ++r)
            for (int j = 0; j < 6 - r; ++j) b[j] = (1 - t) * b[j] + t * b[j + 1];
        return p.R * b[0];
    }
};

const Curve& curve() {
    static const Curve c;
    return c;
}

struct Samples {
    std::vector<double> t, pos, o, u, v;
    std::vector<V> x, tan;
    explicit Samples(std::size_t n) : t(n), pos(3 * n), o(3 * n), u(3 * n), v(3 * n), x(n), tan(n) {
        for (std::size_t j = 0; j < n; ++j) t[j] = static_cast<double>(j) / static_cast<double>(n - 1);
        evaluate_frames(curve().K, t.data(), n, pos.data(), o.data(), u.data(), v.data());
        for (std::size_t j = 0; j < n; ++j) {
            x[j] = curve().X(t[j]);
            tan[j] = V(o[3 * j], o[3 * j + 1], o[3 * j + 2]);
        }
    }
    V u_at(std::size_t j) const { return V(u[3 * j], u[3 * j + 1], u[3 * j + 2]); }
};

void accuracy(benchmark::State& st, const Samples& s, const std::vector<V>& u) {
    double dev = 0;
    for (std::size_t j = 0; j < u.size(); ++j) dev = std::max(dev, norm(u[j] - s.u_at(j)));
    st.counters["max_dev"] = dev;
    st.counters["end_miss"] = norm(u.back() - curve().p.final_.u);
}

void per_frame(benchmark::State& st, std::size_t n) {
    st.counters["ns_per_frame"] =
        benchmark::Counter(static_cast<double>(st.iterations()) * static_cast<double>(n), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_frames_rmdf(benchmark::State& st) {
    const std::size_t n = static_cast<std::size_t>(st.range(0));
    Samples s(n);
    for (auto _ : st) {
        evaluate_frames(curve().K, s.t.data(), n, s.pos.data(), s.o.data(), s.u.data(), s.v.data());
        benchmark::DoNotOptimize(s.u.data());
        benchmark::ClobberMemory();
    }
    std::vector<V> u(n);
    for (std::size_t j = 0; j < n; ++j) u[j] = s.u_at(j);
    accuracy(st, s, u);
    per_frame(st, n);
}

void BM_frames_evaluate(benchmark::State& st) {
    const std::size_t n = static_cast<std::size_t>(st.range(0));
    Samples s(n);
    std::vector<V> u(n);
    for (auto _ : st) {
        for (std::size_t j = 0; j < n; ++j) {
            const Frame_jet<double> f = evaluate(curve().c.solution[0], s.t[j]);
            u[j] = curve().p.R * f.u;
        }
        benchmark::DoNotOptimize(u.data());
    }
    accuracy(st, s, u);
    per_frame(st, n);
}

/// A frame propagated from sample to sample by `step(s, u_j, j)` (the frame u_{j+1}), timed per frame.
template <class Step> void propagated_frames(benchmark::State& st, Step step) {
    const std::size_t n = static_cast<std::size_t>(st.range(0));
    Samples s(n);
    std::vector<V> u(n);
    for (auto _ : st) {
        u[0] = s.u_at(0);
        for (std::size_t j = 0; j + 1 < n; ++j) u[j + 1] = step(s, u[j], j);
        benchmark::DoNotOptimize(u.data());
    }
    accuracy(st, s, u);
    per_frame(st, n);
}

void BM_frames_double_reflection(benchmark::State& st) {
    propagated_frames(st, [](const Samples& s, const V& uj, std::size_t j) {
        const V v1 = s.x[j + 1] - s.x[j];
        const double c1 = dot(v1, v1);
        const V rL = uj - (2 / c1) * dot(v1, uj) * v1;
        const V tL = s.tan[j] - (2 / c1) * dot(v1, s.tan[j]) * v1;
        const V v2 = s.tan[j + 1] - tL;
        const double c2 = dot(v2, v2);
        return c2 > 0 ? rL - (2 / c2) * dot(v2, rL) * v2 : rL;
    });
}

void BM_frames_rotation_method(benchmark::State& st) {
    propagated_frames(st, [](const Samples& s, const V& uj, std::size_t j) {  // the minimal rotation taking o_j to o_{j+1}
        const V a = s.tan[j], b = s.tan[j + 1], w = cross(a, b);
        const double c = dot(a, b);
        const V wu = cross(w, uj);
        return V(uj + wu + cross(w, wu) / (1 + c));
    });
}

}  // namespace

BENCHMARK(BM_frames_rmdf)->Arg(100)->Arg(1000)->Arg(10000);
BENCHMARK(BM_frames_evaluate)->Arg(1000);
BENCHMARK(BM_frames_double_reflection)->Arg(100)->Arg(1000)->Arg(10000);
BENCHMARK(BM_frames_rotation_method)->Arg(100)->Arg(1000)->Arg(10000);
BENCHMARK_MAIN();
