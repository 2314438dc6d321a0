// Test support: scalar-generic tolerances, random data, running examples.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "rmdf/input/input.hpp"
#include "rmdf/numeric/segment.hpp"

namespace rmdf::test {

/// Working precision for the MPFR instantiation of the tests (decimal digits).
constexpr unsigned mpfr_digits = 60;

/// Tolerance that matches the precision of T: 1e-12 for double, 1e-40 for MPFR.
template <class T> double tolerance();
template <> inline double tolerance<double>() { return 1e-12; }
template <> inline double tolerance<Mpfr>() { return 1e-40; }

/// Sets the MPFR precision for the duration of a test.
struct Mpfr_precision {
    unsigned saved = Mpfr::default_precision();
    Mpfr_precision() { Mpfr::default_precision(mpfr_digits); }
    ~Mpfr_precision() { Mpfr::default_precision(saved); }
};

template <class T> double dbl(const T& x) { return Scalar_traits<T>::to_double(x); }
template <class T> double dist(const Vec3<T>& a, const Vec3<T>& b) { return dbl(norm(a - b)); }

/// A uniformly random rotation, from a normalised Gaussian quaternion (computed in T).
template <class T> Mat3<T> random_rotation(std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    Quat<T> q(T(g(rng)), T(g(rng)), T(g(rng)), T(g(rng)));
    q = q / Scalar_traits<T>::sqrt(norm2(q));
    const Vec3<T> c0 = sandwich(q, Vec3<T>::i()), c1 = sandwich(q, Vec3<T>::j()), c2 = sandwich(q, Vec3<T>::k());
    return Mat3<T>::from_columns(c0, c1, c2);
}

/// Random segment data: frames exactly orthonormal in T (columns of rotations),
/// distances in [0.5, 3], a tangent at least 0.3 rad away from o_i.
/// Well-conditioned: |o_i . o_f| <= 0.8.
template <class T> Segment<T> random_segment(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (;;) {
        const Mat3<T> Ri = random_rotation<T>(rng), Rf = random_rotation<T>(rng);
        const auto col = [](const Mat3<T>& R, int c) { return Vec3<T>(R.row[0][c], R.row[1][c], R.row[2][c]); };
        Segment<T> s;
        const T di(0.5 + 2.5 * u01(rng)), df(0.5 + 2.5 * u01(rng));
        s.p_i = di * col(Ri, 0);
        s.u_i = col(Ri, 1);
        s.v_i = col(Ri, 2);
        s.p_f = df * col(Rf, 0);
        s.u_f = col(Rf, 1);
        s.v_f = col(Rf, 2);
        std::normal_distribution<double> g;
        s.t_i = Vec3<T>(T(g(rng)), T(g(rng)), T(g(rng)));
        const double cosf = dbl(dot(col(Ri, 0), col(Rf, 0)));
        const double ct = dbl(dot(s.t_i, col(Ri, 0)) / norm(s.t_i));
        if (std::abs(cosf) <= 0.8 && std::abs(ct) <= 0.95) return s;
    }
}

inline std::string source_dir() { return RMDF_SOURCE_DIR; }

/// Whether this build is instrumented by AddressSanitizer (ASan reserves terabytes of address space
/// for its shadow memory, so an address-space limit cannot be applied to its processes).
constexpr bool sanitized =
#ifdef RMDF_TEST_SANITIZED
    true;
#else
    false;
#endif

/// Factor on the wall-clock bounds of the hang guards: the bounds are stated for the ordinary build on
/// this 2-core machine; an instrumented build runs about ten times slower.  RMDF_TEST_TIME_SCALE
/// overrides it (a slower machine).  The budgets under test are counted in work, not time: these
/// bounds only tell a hang from an end.
inline double time_scale() {
    if (const char* s = std::getenv("RMDF_TEST_TIME_SCALE")) return std::max(1.0, std::atof(s));
    return sanitized ? 12.0 : 1.0;
}

inline Segment_input load_example(int n) {
    return read_segment(parse_json_keeping_numbers(read_file_limited(source_dir() + "/examples/example" + std::to_string(n) + ".json")));
}

template <class T> Segment<T> evaluate_as(const Segment_input& s);
template <> inline Segment<double> evaluate_as<double>(const Segment_input& s) { return evaluate_double(s); }
template <> inline Segment<Mpfr> evaluate_as<Mpfr>(const Segment_input& s) { return evaluate_mpfr(s); }

/// prepare + construct with the default options.
template <class T> struct Built {
    Prepared<T> p;
    Construction<T> c;
    explicit Built(const Segment<T>& s, double tol = 1e-5) {
        p = prepare(s, tol);
        Context<T> ctx;
        construct(p.data, ctx, c);
    }
};

}  // namespace rmdf::test
