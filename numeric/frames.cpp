// evaluate_frames (rmdf/frames.hpp): blocks of parameters as structure-of-arrays, so that
// every loop below is a straight line over a block the compiler vectorizes.
#include "rmdf/numeric/frames.hpp"

#include <algorithm>

namespace rmdf {

namespace {

constexpr std::size_t block = 16;

/// (1-t)^e for e = k - 2: by multiplications for the small degrees that are the rule, else
/// exp(e log1p(-t)) (accurate for the huge k near o_f = +i).
template <int E> inline void small_power(const double (&s)[block], double (&p)[block]) {
    for (std::size_t i = 0; i < block; ++i) {
        double r = 1;
        for (int q = 0; q < E; ++q) r *= s[i];
        p[i] = r;
    }
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define RMDF_FRAMES_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define RMDF_FRAMES_CLONES
#endif

RMDF_FRAMES_CLONES
void frames(const Frame_kernel& K, const double* __restrict t, std::size_t n, double* __restrict pos, double* __restrict o, double* __restrict u,
            double* __restrict v) {
    double b[4][5];
    for (int q = 0; q < 4; ++q)
        for (int j = 0; j < 5; ++j) b[q][j] = K.b[q][j];
    const double k = K.k, r0 = K.rho0, r1 = K.rho1, rf = K.rhof, e = K.k - 2;
    const int small = e == 0 ? 0 : e == 1 ? 1 : e == 2 ? 2 : e == 3 ? 3 : -1;
    for (std::size_t base = 0; base < n; base += block) {
        const std::size_t m = std::min(block, n - base);
        double x[block], c[4][block], s[block], p2[block];
        for (std::size_t i = 0; i < block; ++i) x[i] = t[base + std::min(i, m - 1)];
        for (int q = 0; q < 4; ++q)
            for (std::size_t i = 0; i < block; ++i) c[q][i] = (((b[q][4] * x[i] + b[q][3]) * x[i] + b[q][2]) * x[i] + b[q][1]) * x[i] + b[q][0];
        for (std::size_t i = 0; i < block; ++i) s[i] = 1 - x[i];
        switch (small) {
            case 0: small_power<0>(s, p2); break;
            case 1: small_power<1>(s, p2); break;
            case 2: small_power<2>(s, p2); break;
            case 3: small_power<3>(s, p2); break;
            default:
                for (std::size_t i = 0; i < block; ++i) p2[i] = Scalar_traits<double>::power_one_minus(x[i], e);
        }
        double out[12][block];
        for (std::size_t i = 0; i < block; ++i) {
            const double W = c[0][i], X = c[1][i], Y = c[2][i], Z = c[3][i];
            const double ww = W * W, xx = X * X, yy = Y * Y, zz = Z * Z;
            const double inv = 1.0 / (ww + xx + yy + zz);
            const double xy = 2 * X * Y, xz = 2 * X * Z, yz = 2 * Y * Z, wx = 2 * W * X, wy = 2 * W * Y, wz = 2 * W * Z;
            const double ox = (ww + xx - yy - zz) * inv, oy = (xy + wz) * inv, oz = (xz - wy) * inv;
            out[3][i] = ox, out[4][i] = oy, out[5][i] = oz;
            out[6][i] = (xy - wz) * inv, out[7][i] = (ww - xx + yy - zz) * inv, out[8][i] = (yz + wx) * inv;
            out[9][i] = (xz + wy) * inv, out[10][i] = (yz - wx) * inv, out[11][i] = (ww - xx - yy + zz) * inv;
            // (44) in closed form: rho = rho_f + (rho_0 - rho_f)(1-t)^k + k (rho_1 - rho_f) t (1-t)^(k-1)
            const double p1 = p2[i] * s[i], p0 = p1 * s[i];
            const double rho = rf + (r0 - rf) * p0 + k * (r1 - rf) * x[i] * p1;
            out[0][i] = rho * ox, out[1][i] = rho * oy, out[2][i] = rho * oz;
        }
        double* dst[4] = {pos + 3 * base, o + 3 * base, u + 3 * base, v + 3 * base};
        for (int a = 0; a < 4; ++a)
            for (std::size_t i = 0; i < m; ++i) {
                dst[a][3 * i] = out[3 * a][i];
                dst[a][3 * i + 1] = out[3 * a + 1][i];
                dst[a][3 * i + 2] = out[3 * a + 2][i];
            }
    }
}

}  // namespace

void evaluate_frames(const Frame_kernel& K, const double* t, std::size_t n, double* pos, double* o, double* u, double* v) {
    if (n > 0) frames(K, t, n, pos, o, u, v);
}

}  // namespace rmdf
