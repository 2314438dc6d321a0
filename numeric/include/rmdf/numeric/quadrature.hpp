// The quadrature and the search for extremes that a motion's shape is measured with, on both sides
// (the checker's verify/shape.cpp on the witness curves, the tool's measure_shape on the double run):
// one rule, so that `rmdf spline` prints what the certificate records and the checker measures again.
//   - rho (44) holds (1 - t)^k: near t = 0 it falls within about 1/k, a boundary layer that a rule
//     with nodes from t = 0.0099 never sees (k = 129135: a length of 18.25 for a curve of 45.05);
//     [0, 1/2] is cut at t = 2^-m inside it, and every piece halved until its halves agree with it;
//   - an extreme between two samples (a dip of 1e-4 between t = 32/64 and 33/64 whose samples both
//     lie above the key) is found by a golden-section search about each local extreme of the samples.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace rmdf::quadrature {

inline constexpr double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                 0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
inline constexpr double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                 0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

/// The breakpoints 2^-m (m = M, ..., 2) of rho's boundary layer at t = 0 for a degree k; empty for
/// k <= 16, where the layer is wider than the nodes' spacing.
inline std::vector<double> boundary_layer(double k) {
    std::vector<double> t;
    if (!(k > 16)) return t;
    const int M = std::min(1000, static_cast<int>(std::ceil(std::log2(k))) + 4);
    for (int m = M; m >= 2; --m) t.push_back(std::ldexp(1.0, -m));
    return t;
}

template <std::size_t N> using Values = std::array<double, N>;

/// The 8-point Gauss-Legendre rule on [a, b] for N integrands at once (f(t) returns them).
template <std::size_t N, class F> Values<N> gauss8(F& f, double a, double b) {
    Values<N> m{};
    const double h = 0.5 * (b - a);
    for (int q = 0; q < 8; ++q) {
        const Values<N> v = f(a + h * (gx[q] + 1));
        for (std::size_t i = 0; i < N; ++i) m[i] += h * gw[q] * v[i];
    }
    return m;
}

/// The rule on [a, b] where its two halves agree with it to 1e-12 of the whole (scale), else the
/// halves, each in turn (at most 48 levels deep, and at most `budget` refinements in all: an integrand
/// that is rounding noise throughout -- the view sweep of keys whose directions agree to the last bits
/// -- never meets the test, and 48 levels of a full tree never end; past the budget a piece keeps its
/// rule).
template <std::size_t N, class F>
Values<N> adaptive(F& f, double a, double b, const Values<N>& coarse, const Values<N>& scale, int depth, int& budget) {
    const double mid = 0.5 * (a + b);
    if (budget <= 0 || depth >= 48 || !(mid > a && b > mid)) return coarse;
    --budget;
    const Values<N> l = gauss8<N>(f, a, mid), r = gauss8<N>(f, mid, b);
    bool close = true;
    for (std::size_t i = 0; i < N; ++i) close = close && std::abs(l[i] + r[i] - coarse[i]) <= 1e-12 * scale[i];
    if (close) return coarse;
    const Values<N> x = adaptive<N>(f, a, mid, l, scale, depth + 1, budget), y = adaptive<N>(f, mid, b, r, scale, depth + 1, budget);
    Values<N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + y[i];
    return out;
}

/// The refinements integrate() makes at most, over all its pieces (a smooth curve of the natural scenes
/// takes a few dozen; each is 16 evaluations).
inline constexpr int max_refinements = 4096;

/// The integrals over [0, 1] of f's N values for a curve whose rho has degree k: the rule on [0, 1/2]
/// (cut at boundary_layer(k)) and [1/2, 1], each piece refined where its halves disagree with it
/// (max_refinements in all).
template <std::size_t N, class F> Values<N> integrate(F&& f, double k) {
    std::vector<double> cuts{0};
    for (const double t : boundary_layer(k)) cuts.push_back(t);
    cuts.push_back(0.5);
    cuts.push_back(1);
    std::vector<Values<N>> rough;
    Values<N> scale{};
    for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
        rough.push_back(gauss8<N>(f, cuts[p], cuts[p + 1]));
        for (std::size_t i = 0; i < N; ++i) scale[i] += std::abs(rough.back()[i]);
    }
    Values<N> out{};
    int budget = max_refinements;
    for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
        const Values<N> m = adaptive<N>(f, cuts[p], cuts[p + 1], rough[p], scale, 0, budget);
        for (std::size_t i = 0; i < N; ++i) out[i] += m[i];
    }
    return out;
}

/// The samples of a curve's extremes: t = q/n (q = 0..n; the shape's measure n = 64) and, for a degree k, rho's boundary layer.
inline std::vector<double> samples(double k, int n = 64) {
    std::vector<double> ts = boundary_layer(k);
    for (int q = 0; q <= n; ++q) ts.push_back(q / static_cast<double>(n));
    std::sort(ts.begin(), ts.end());
    return ts;
}

/// The largest value of f on [ts.front(), ts.back()]: the samples at ts (sorted) and, between the
/// neighbours of each sample that is a local maximum of them (at most 32, the largest first), a
/// golden-section search (f smooth there).  An extreme narrower than the samples' spacing with no
/// local maximum of the samples beside it can still be missed.
/// `width`: the searches stop at brackets that narrow (the shape's measure: 1e-15, to the last bits;
/// the choice of a motion's free parameters, which evaluates thousands of motions, a coarser one).
template <class F> double refined_max(F&& f, const std::vector<double>& ts, double width = 1e-15) {
    std::vector<double> v(ts.size());
    for (std::size_t q = 0; q < ts.size(); ++q) v[q] = f(ts[q]);
    std::vector<std::size_t> peaks;
    for (std::size_t q = 0; q < ts.size(); ++q)
        if ((q == 0 || v[q] >= v[q - 1]) && (q + 1 == ts.size() || v[q] >= v[q + 1])) peaks.push_back(q);
    std::stable_sort(peaks.begin(), peaks.end(), [&](std::size_t a, std::size_t b) { return v[a] > v[b]; });
    if (peaks.size() > 32) peaks.resize(32);
    double best = *std::max_element(v.begin(), v.end());
    const double g = 0.6180339887498949;
    for (const std::size_t q : peaks) {
        double a = ts[q > 0 ? q - 1 : 0], b = ts[std::min(q + 1, ts.size() - 1)];
        double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = f(x1), f2 = f(x2);
        for (int it = 0; it < 80 && b - a > width; ++it) {
            if (f1 > f2) {
                b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = f(x1);
            } else {
                a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = f(x2);
            }
        }
        best = std::max({best, f1, f2});
    }
    return best;
}

}  // namespace rmdf::quadrature
