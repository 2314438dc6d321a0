// The construction against the paper's table (the paper's printed values), and the laws every
// interpolant must satisfy, run for every scalar.
#include "../support.hpp"

#include "rmdf/api/output.hpp"

using namespace rmdf;
using namespace rmdf::test;

namespace {

/// Distance of two angles on the circle.
double angle_gap(double a, double b) {
    const double two_pi = 2 * 3.14159265358979323846;
    double d = std::fmod(std::abs(a - b), two_pi);
    return std::min(d, two_pi - d);
}

struct Paper_row {
    int example;
    double phi1, phi2, mu;
    int k;
    double tol;  // the printed digits; Example 3's decimal data: the paper's printed values
};
const Paper_row paper_table[] = {
    {1, 0.519146, 3.605240, 10.301575, 3, 5e-7},
    {2, 0.124355, 0.000000, 1.935815, 2, 5e-7},
    {3, 5.188873, 1.094313, 8.193661, 2, 2.5e-6},
};

}  // namespace

TEMPLATE_TEST_CASE("Examples 1-3 reproduce the paper's table", "[paper]", double, Mpfr) {
    Mpfr_precision prec;
    for (const Paper_row& row : paper_table) {
        INFO("Example " << row.example << " in " << Scalar_traits<TestType>::name());
        const Built<TestType> b(evaluate_as<TestType>(load_example(row.example)));
        // Each example has exactly one interpolant (Propositions 1 and 3).
        REQUIRE(b.c.count == 1);
        const Solution<TestType>& s = b.c.solution[0];
        const double phi1 = dbl(api::angle(s.cos_phi1, s.sin_phi1));
        const double phi2 = dbl(api::angle(s.cos_beta, s.sin_beta));
        CHECK(angle_gap(phi1, row.phi1) <= row.tol);
        CHECK(angle_gap(phi2, row.phi2) <= row.tol);
        CHECK(std::abs(dbl(s.mu) - row.mu) <= row.tol * std::max(1.0, row.mu));
        CHECK(s.rho.k == row.k);
    }
}

TEST_CASE("Example 1 takes branch B, Example 3 branch A", "[paper]") {
    CHECK(Built<double>(evaluate_double(load_example(1))).c.solution[0].label == 'B');
    CHECK(Built<double>(evaluate_double(load_example(3))).c.solution[0].label == 'A');
}

TEST_CASE("Example 3 with o_f = p_f/|p_f| exactly gives mu = 8.1936602 (the paper's printed values)", "[paper]") {
    Mpfr_precision prec;
    const Built<Mpfr> b(evaluate_mpfr(load_example(3)));
    REQUIRE(b.c.count == 1);
    // 8.1936602 is quoted to 8 digits; our frame completion keeps o_f = p_f/|p_f| exactly
    // and moves u_f, v_f by the printed data's defect (~1e-6).
    CHECK(std::abs(dbl(b.c.solution[0].mu) - 8.1936602) < 5e-6);
}

namespace {

template <class T> void check_interpolant(const Segment<T>& seg, const Built<T>& b, const Solution<T>& s, double tol) {
    const Mat3<T>& R = b.p.R;
    const Frame_jet<T> a = evaluate(s, T(0)), e = evaluate(s, T(1));
    const double scale = 1 + dbl(norm(seg.p_i)) + dbl(norm(seg.p_f));
    // (1), (2): end points and end frames in the user's coordinates
    CHECK(dist(R * a.position, seg.p_i) <= tol * scale);
    CHECK(dist(R * e.position, seg.p_f) <= tol * scale);
    CHECK(dist(R * a.u, seg.u_i) <= tol);
    CHECK(dist(R * a.v, seg.v_i) <= tol);
    CHECK(dist(R * e.o, b.p.final_.o) <= tol);
    CHECK(dist(R * e.u, seg.u_f) <= tol);
    CHECK(dist(R * e.v, seg.v_f) <= tol);
    // (1): rho'(0)/|rho'(0)| = t_i
    const Vec3<T> t0 = R * a.velocity;
    CHECK(dist(Vec3<T>(t0 / norm(t0)), Vec3<T>(seg.t_i / norm(seg.t_i))) <= tol * (1 + dbl(s.mu)));
    // interior: orthonormal directed frame, o = position/|position|, rotation-minimizing
    for (int j = 0; j <= 16; ++j) {
        const T t = T(j) / T(16);
        const Frame_jet<T> f = evaluate(s, t);
        INFO("t = " << j << "/16");
        CHECK(std::abs(dbl(norm2(f.o)) - 1) <= tol);
        CHECK(std::abs(dbl(norm2(f.u)) - 1) <= tol);
        CHECK(std::abs(dbl(dot(f.u, f.v))) <= tol);
        CHECK(dist(cross(f.u, f.v), f.o) <= tol);
        CHECK(dist(Vec3<T>(f.position / norm(f.position)), f.o) <= tol);
        // o . omega = u' . v = 0 (derivative formula of (13), no finite differences)
        CHECK(std::abs(dbl(dot(f.du, f.v))) <= tol * (1 + dbl(norm(f.du))));
        CHECK(std::abs(dbl(dot(f.dv, f.u))) <= tol * (1 + dbl(norm(f.dv))));
        CHECK(dbl(s.rho.value(t)) > 0);
    }
}

}  // namespace

TEMPLATE_TEST_CASE("random data in random user frames are interpolated", "[laws]", double, Mpfr) {
    Mpfr_precision prec;
    std::mt19937_64 rng(20111);
    const double tol = tolerance<TestType>();
    int interpolants = 0, segments = 0;
    while (segments < 60) {
        const Segment<TestType> seg = random_segment<TestType>(rng);
        const Built<TestType> b(seg);
        ++segments;
        for (int n = 0; n < b.c.count; ++n) {
            // A well-conditioned subset: lambda, mu moderate.
            if (!(dbl(b.c.solution[n].lambda) < 1e4 && dbl(b.c.solution[n].mu) < 1e3)) continue;
            ++interpolants;
            check_interpolant(seg, b, b.c.solution[n], tol);
        }
    }
    CHECK(interpolants >= 30);
}

TEMPLATE_TEST_CASE("rotating all data rotates the curve", "[laws]", double, Mpfr) {
    Mpfr_precision prec;
    std::mt19937_64 rng(7);
    const double tol = tolerance<TestType>() * 10;
    int compared = 0;
    for (int trial = 0; trial < 20; ++trial) {
        const Segment<TestType> s = random_segment<TestType>(rng);
        const Mat3<TestType> Q = random_rotation<TestType>(rng);
        Segment<TestType> r{Q * s.p_i, Q * s.u_i, Q * s.v_i, Q * s.p_f, Q * s.u_f, Q * s.v_f, Q * s.t_i};
        const Built<TestType> b1(s), b2(r);
        REQUIRE(b1.c.count == b2.c.count);
        for (int n = 0; n < b1.c.count; ++n) {
            const Solution<TestType>&s1 = b1.c.solution[n], &s2 = b2.c.solution[n];
            if (!(dbl(s1.lambda) < 1e4)) continue;
            CHECK(s1.label == s2.label);
            CHECK(s1.rho.k == s2.rho.k);
            for (int j = 0; j <= 8; ++j) {
                const TestType t = TestType(j) / TestType(8);
                const Frame_jet<TestType> f1 = evaluate(s1, t), f2 = evaluate(s2, t);
                const double scale = 1 + dbl(norm(f1.position));
                CHECK(dist(Q * (b1.p.R * f1.position), b2.p.R * f2.position) <= tol * scale);
                CHECK(dist(Q * (b1.p.R * f1.u), b2.p.R * f2.u) <= tol);
                CHECK(dist(Q * (b1.p.R * f1.v), b2.p.R * f2.v) <= tol);
            }
            ++compared;
        }
    }
    CHECK(compared >= 10);
}

TEST_CASE("double and MPFR agree on random data", "[laws]") {
    Mpfr_precision prec;
    std::mt19937_64 rng(99);
    int compared = 0;
    for (int trial = 0; trial < 30; ++trial) {
        const Segment<Mpfr> sm = random_segment<Mpfr>(rng);
        Segment<double> sd;
        const Vec3<Mpfr>* src[] = {&sm.p_i, &sm.u_i, &sm.v_i, &sm.p_f, &sm.u_f, &sm.v_f, &sm.t_i};
        Vec3<double>* dst[] = {&sd.p_i, &sd.u_i, &sd.v_i, &sd.p_f, &sd.u_f, &sd.v_f, &sd.t_i};
        for (int n = 0; n < 7; ++n)
            for (int c = 0; c < 3; ++c) (*dst[n])[c] = dbl((*src[n])[c]);
        const Built<Mpfr> bm(sm);
        const Built<double> bd(sd);
        REQUIRE(bm.c.count == bd.c.count);
        for (int n = 0; n < bm.c.count; ++n) {
            if (!(dbl(bm.c.solution[n].lambda) < 1e4)) continue;
            CHECK(bm.c.solution[n].label == bd.c.solution[n].label);
            CHECK(std::abs(dbl(bm.c.solution[n].mu) - bd.c.solution[n].mu) <= 1e-9 * (1 + bd.c.solution[n].mu));
            ++compared;
        }
    }
    CHECK(compared >= 15);
}

TEST_CASE("o_f = -i uses n2 = j (19) and still interpolates", "[degenerate]") {
    Mpfr_precision prec;
    // p_f on the negative x axis of the standard frame, final frame (-i, j, -k)... right-handed:
    // u x v = o: j x (-k) = -i.
    Segment<Mpfr> s;
    s.p_i = {Mpfr(2), Mpfr(0), Mpfr(0)};
    s.u_i = {Mpfr(0), Mpfr(-1), Mpfr(0)};
    s.v_i = {Mpfr(0), Mpfr(0), Mpfr(-1)};
    s.p_f = {Mpfr(-3), Mpfr(0), Mpfr(0)};
    s.t_i = {Mpfr(1), Mpfr(2), Mpfr(-1)};
    int found = 0;
    // rotate the final frame about o_f through several angles; some admit an interpolant
    for (int a = 0; a < 8; ++a) {
        const Mpfr th = Mpfr(a) * Scalar_traits<Mpfr>::pi() / Mpfr(4) + Mpfr(1) / Mpfr(10);
        s.u_f = {Mpfr(0), boost::multiprecision::cos(th), boost::multiprecision::sin(th)};
        s.v_f = cross(Vec3<Mpfr>(Mpfr(-1), Mpfr(0), Mpfr(0)), s.u_f);
        const Built<Mpfr> b(s);
        CHECK(b.c.of_is_minus_i);
        for (int n = 0; n < b.c.count; ++n) {
            check_interpolant(s, b, b.c.solution[n], tolerance<Mpfr>());
            ++found;
        }
    }
    CHECK(found >= 4);
}

#include "rmdf/numeric/frames.hpp"

TEST_CASE("the batched frames equal evaluate in the user's frame, for any degree k", "[frames]") {
    std::mt19937_64 rng(1307);
    int checked = 0;
    for (int m = 0; m < 60; ++m) {
        const Segment<double> seg = random_segment<double>(rng);
        const Built<double> b(seg);
        for (int s = 0; s < 2 * b.c.count; ++s) {
            Solution<double> sol = b.c.solution[s / 2];
            if (s % 2) sol.rho.k += 40;  // a degree of rho beyond the unrolled powers (rho_1 stays what it is: only the formula is compared)
            const std::size_t n = 37;    // not a multiple of the block of 16
            std::vector<double> t(n), pos(3 * n), o(3 * n), u(3 * n), v(3 * n);
            for (std::size_t j = 0; j < n; ++j) t[j] = static_cast<double>(j) / (n - 1);
            evaluate_frames(frame_kernel(sol, b.p.R), t.data(), n, pos.data(), o.data(), u.data(), v.data());
            for (std::size_t j = 0; j < n; ++j) {
                const Frame_jet<double> f = evaluate(sol, t[j]);
                const Vec3<double> want[4] = {b.p.R * f.position, b.p.R * f.o, b.p.R * f.u, b.p.R * f.v};
                const double* got[4] = {pos.data(), o.data(), u.data(), v.data()};
                for (int a = 0; a < 4; ++a) {
                    const Vec3<double> g(got[a][3 * j], got[a][3 * j + 1], got[a][3 * j + 2]);
                    const double scale = a == 0 ? std::max(1.0, norm(want[0])) : 1.0;
                    INFO("segment " << m << " branch " << sol.label << " k " << sol.rho.k << " t " << t[j] << " output " << a);
                    CHECK(norm(g - want[a]) <= 1e-12 * scale);
                }
            }
            ++checked;
        }
    }
    CHECK(checked >= 80);
}
