// The exact layer alone: Lazy numbers, decimal rounding, the tower of quadratic extensions, the
// least degree -- randomized against MPFR at high precision (containment of every enclosure, every
// sign, every rounding) and on constructed exact zeros.  RMDF_EXACT_CASES scales the random cases
// (default 200); a failure prints the case.
#include <cstdlib>
#include <random>

#include "../support.hpp"

#include "rmdf/exact/decimal.hpp"
#include "rmdf/exact/lazy.hpp"
#include "rmdf/exact/quadratic_tower.hpp"
#include "rmdf/exact/quaternion_poly.hpp"

using namespace rmdf;

namespace {

int cases() {
    const char* v = std::getenv("RMDF_EXACT_CASES");
    return v && *v ? std::atoi(v) : 200;
}

Rational random_rational(std::mt19937_64& rng, int bits = 40) {
    std::uniform_int_distribution<long long> d(-(1LL << bits), 1LL << bits), p(1, 1LL << bits);
    Rational q(mpz_class(std::to_string(d(rng))), mpz_class(std::to_string(p(rng))));
    q.canonicalize();
    return q;
}

Mpfr mp(const Rational& q) { return Mpfr(q.get_num().get_str()) / Mpfr(q.get_den().get_str()); }

/// A random expression over a few radicals, built as Lazy and as MPFR at `digits`.
struct Pair {
    Lazy lazy;
    Mpfr mpfr;
};

Pair random_expression(std::mt19937_64& rng, int depth) {
    std::uniform_int_distribution<int> op(0, depth > 0 ? 5 : 0);
    switch (op(rng)) {
        case 0: {
            const Rational q = random_rational(rng, 20);
            return {Lazy(q), mp(q)};
        }
        case 1: {  // sqrt of a positive radicand
            Rational q = abs(random_rational(rng, 12)) + 1;
            const Pair r{Lazy(q), mp(q)};
            return {r.lazy.sqrt(), sqrt(r.mpfr)};
        }
        default: {
            const Pair a = random_expression(rng, depth - 1), b = random_expression(rng, depth - 1);
            std::uniform_int_distribution<int> which(0, 2);
            switch (which(rng)) {
                case 0: return {a.lazy + b.lazy, a.mpfr + b.mpfr};
                case 1: return {a.lazy - b.lazy, a.mpfr - b.mpfr};
                default: return {a.lazy * b.lazy, a.mpfr * b.mpfr};
            }
        }
    }
}

Rational to_q(const Mpfr& x) {
    mpq_class q;
    mpfr_get_q(q.get_mpq_t(), x.backend().data());
    return q;
}

}  // namespace

TEST_CASE("decimal_text: the 7-digit decimal next to a rational in the stated direction, and back", "[exact]") {
    std::mt19937_64 rng(1);
    for (int n = 0; n < 20 * cases(); ++n) {
        const Rational q = random_rational(rng) * Rational(mpz_class(1), mpz_class(1) << (n % 90));
        for (Rounding r : {Rounding::up, Rounding::down, Rounding::away}) {
            const std::string s = decimal_text(q, 7, r);
            Rational d;
            INFO(q.get_str() << " -> " << s);
            REQUIRE(decimal_value(s, d));
            if (q == 0) {
                CHECK(s == "0");
                continue;
            }
            // one unit of the 7th digit, exactly
            const long e = std::strtol(s.substr(s.find('e') + 1).c_str(), nullptr, 10) - 6;
            const mpz_class ten_e(std::string("1") + std::string(static_cast<std::size_t>(e >= 0 ? e : -e), '0'));
            const Rational ulp = e >= 0 ? Rational(ten_e) : Rational(mpz_class(1), ten_e);
            const bool up = r == Rounding::up || (r == Rounding::away && q > 0);
            if (up) {
                CHECK(d >= q);
                CHECK(d - ulp < q);
            } else {
                CHECK(d <= q);
                CHECK(d + ulp > q);
            }
        }
    }
    CHECK(decimal_text(Rational(1, 1000000), 7, Rounding::up) == "1.000000e-06");  // a decimal is its own rounding
    CHECK(decimal_text(Rational(-2, 3), 7, Rounding::up) == "-6.666666e-01");
    CHECK(decimal_text(Rational(999999999), 7, Rounding::up) == "1.000000e+09");
}

TEST_CASE("Lazy: enclosures hold the value and signs are MPFR's, for random expressions over radicals", "[exact]") {
    std::mt19937_64 rng(2);
    const unsigned saved = Mpfr::default_precision();
    Mpfr::default_precision(300);
    int decided = 0;
    for (int n = 0; n < cases(); ++n) {
        Lazy_arena arena;
        const Lazy_arena::Scope scope(arena);
        const Pair p = random_expression(rng, 4);
        for (unsigned d : {20u, 40u, 80u}) {
            const Interval e = p.lazy.enclosure(d);
            INFO("case " << n << " at " << d << " digits: " << enclosure_text(e) << " against " << p.mpfr.str(30));
            CHECK(to_q(lower(e)) <= to_q(p.mpfr) + Rational(1, mpz_class(1) << 900));
            CHECK(to_q(upper(e)) >= to_q(p.mpfr) - Rational(1, mpz_class(1) << 900));
        }
        if (abs(p.mpfr) > Mpfr("1e-200")) {
            INFO("case " << n);
            CHECK(p.lazy.sign() == p.mpfr.sign());
            ++decided;
        }
    }
    Mpfr::default_precision(saved);
    CHECK(decided > cases() / 2);
}

TEST_CASE("Lazy: exact zeros are decided as zeros, in the tower", "[exact]") {
    std::mt19937_64 rng(3);
    for (int n = 0; n < cases(); ++n) {
        Lazy_arena arena;
        const Lazy_arena::Scope scope(arena);
        const Rational a = abs(random_rational(rng, 10)) + 1, b = abs(random_rational(rng, 10)) + 2;
        const Lazy ra = Lazy(a).sqrt(), rb = Lazy(b).sqrt(), rab = Lazy(Rational(a * b)).sqrt();
        INFO("a = " << a.get_str() << ", b = " << b.get_str());
        CHECK((ra * rb - rab).sign() == 0);  // sqrt(a) sqrt(b) = sqrt(ab)
        CHECK(((ra + rb) * (ra + rb) - Lazy(a) - Lazy(b) - Lazy(2) * rab).sign() == 0);
        CHECK(((ra + rb) * (ra - rb) - Lazy(a) + Lazy(b)).sign() == 0);
        const Lazy nested = (Lazy(a) + rb).sqrt();  // sqrt(a + sqrt(b))^2 = a + sqrt(b)
        CHECK((nested * nested - Lazy(a) - rb).sign() == 0);
        CHECK((ra * rb - rab + Lazy(Rational(1, 1000000))).sign() > 0);                     // and a tiny nonzero one is not
        CHECK(decimal_text(ra * ra, 7, Rounding::up) == decimal_text(a, 7, Rounding::up));  // a tie settled exactly
    }
}

TEST_CASE("Lazy: a subexpression written twice is one node, so x - x is 0 without arithmetic", "[exact]") {
    Lazy_arena arena;
    const Lazy_arena::Scope scope(arena);
    Lazy s = Lazy(17).sqrt();
    Lazy t = Lazy(17).sqrt();
    for (int k : {13, 11, 7, 5, 3, 2, 19, 23, 29}) {  // nine nested radicals: beyond the tower
        s = (Lazy(k) + s).sqrt();
        t = (Lazy(k) + t).sqrt();
    }
    CHECK((s - t).sign() == 0);
    CHECK(arena.exact_signs() == 0);
    // two spellings of one sum of 9 and of 40 independent square roots: the sparse tower holds each
    // root as one term, and decides the difference is 0 exactly
    std::vector<int> primes;
    for (int p = 2; primes.size() < 70; ++p) {
        bool prime = true;
        for (int d = 2; d * d <= p; ++d) prime = prime && p % d != 0;
        if (prime) primes.push_back(p);
    }
    for (std::size_t n : {std::size_t(9), std::size_t(40)}) {
        Lazy u(0), v(0);
        for (std::size_t k = 0; k < n; ++k) u = u + Lazy(primes[k]).sqrt();
        for (std::size_t k = n; k-- > 0;) v = v + Lazy(primes[k]).sqrt();
        CHECK((u - v).sign() == 0);
        CHECK((u - v + Lazy(Rational(1, 1000000000))).sign() > 0);
    }
    // 70 of them: beyond the tower's 64 generators -- undecidable, said so, never guessed
    Lazy u(0), v(0);
    for (std::size_t k = 0; k < 70; ++k) u = u + Lazy(primes[k]).sqrt();
    for (std::size_t k = 70; k-- > 0;) v = v + Lazy(primes[k]).sqrt();
    CHECK_THROWS_AS((u - v).sign(), Lazy_undecidable);
}

TEST_CASE("the tower: a product of many sums of roots meets its limits (terms, work), not a hang", "[exact]") {
    // (1 + sqrt 2)(1 + sqrt 3)...: 2^n terms; then products of such numbers -- the term and work
    // limits stop it (a hostile input's square roots), with Tower_limit
    for (int n : {13, 16}) {  // 2^13 terms squared: the work limit; 2^16 terms: the term limit
        Tower tower;
        const Tower::Scope scope(tower);
        std::string what;
        try {
            Tnum x(1);
            const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
            for (int k = 0; k < n; ++k) x = x * (Tnum(1) + Tnum(primes[k]).sqrt());
            const Tnum y = x * x;
            (void)y.sign();
        } catch (const Tower_limit& e) {
            what = e.what();
        }
        INFO(n << ": " << what);
        // (the limit is counted in work, not timed: a timed check failed on a loaded machine, 2.75 s; the
        // benchmarks time the tower)
        CHECK(what.find(n == 13 ? "limb products" : "terms") != std::string::npos);
        // (the work is counted before each product: the last one counted is the one refused)
        CHECK(tower.work() <= 2 * Tower::max_work);
    }
}

TEST_CASE("the tower: products, inverses and signs agree with MPFR, and a cancelled generator is trimmed", "[exact]") {
    std::mt19937_64 rng(4);
    const unsigned saved = Mpfr::default_precision();
    Mpfr::default_precision(200);
    for (int n = 0; n < cases(); ++n) {
        Tower tower;
        const Tower::Scope scope(tower);
        Tnum x(random_rational(rng, 8)), y(random_rational(rng, 8));
        Mpfr mx = mp(x.rational_value()), my = mp(y.rational_value());
        for (int g = 0; g < 3; ++g) {
            const Rational r = abs(random_rational(rng, 6)) + 1;
            const Tnum s = Tnum(r).sqrt();
            const Rational c = random_rational(rng, 6);
            x = x + Tnum(c) * s;
            y = y - s * s * Tnum(c) + s;
            mx = mx + mp(c) * sqrt(mp(r));
            my = my - mp(c) * mp(r) + sqrt(mp(r));
        }
        INFO("case " << n);
        if (abs(mx) > Mpfr("1e-150")) CHECK(x.sign() == mx.sign());
        const Tnum p = x * y;
        const Mpfr mp = mx * my;
        if (abs(mp) > Mpfr("1e-150")) CHECK(p.sign() == mp.sign());
        if (x.sign() != 0) CHECK((x * (Tnum(1) / x) - Tnum(1)).sign() == 0);
        const Tnum z = x - x;
        CHECK(z.sign() == 0);
        CHECK(z.level() == 0);  // trimmed: no generator left
    }
    Mpfr::default_precision(saved);
}

TEST_CASE("least_degree_above: max(2, floor(q) + 1), exactly, also for an integer q and a huge one", "[exact]") {
    std::mt19937_64 rng(5);
    for (int n = 0; n < cases(); ++n) {
        Lazy_arena arena;
        const Lazy_arena::Scope scope(arena);
        const Rational q = random_rational(rng, 30) * 100;
        mpz_class f;
        mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
        const mpz_class want = f + 1 < 2 ? mpz_class(2) : mpz_class(f + 1);
        INFO(q.get_str());
        CHECK(least_degree_above(Lazy(q)) == want);
    }
    Lazy_arena arena;
    const Lazy_arena::Scope scope(arena);
    CHECK(least_degree_above(Lazy(12)) == 13);  // q an integer: k is one more
    CHECK(least_degree_above(Lazy(Rational(3, 2))) == 2);
    const mpz_class big = mpz_class(10) * mpz_class("1000000000000000000000000000000000000000000000000");
    CHECK(least_degree_above(Lazy(Rational(big)) + Lazy(2).sqrt() / Lazy(1000)) == big + 1);
}

TEST_CASE("rm_identity_holds: (B* B')_i == 0 in Z[t] agrees with the identity over Q, on RM curves and perturbed ones", "[exact]") {
    // an exactly rotation-minimizing curve (docs/derivations.md, 4: A0 = i, A1 random, vect(A2) := A1 i A1*),
    // then each of its 12 coefficients of A and of W perturbed in turn
    std::mt19937_64 rng(9);
    int rm = 0, perturbed = 0;
    for (int n = 0; n < cases() / 4; ++n) {
        QR A[3], W[3];
        A[0] = QR(0, 1, 0, 0);
        A[1] = QR(random_rational(rng), random_rational(rng), random_rational(rng), random_rational(rng));
        const VR v = sandwich(A[1], VR(1, 0, 0));
        A[2] = QR(random_rational(rng), v.x, v.y, v.z);
        if (norm2(part_1i(A[0].conj() * A[1])) == 0) continue;
        rmdf_W(A, W);
        INFO("case " << n);
        REQUIRE(rm_polynomial(A, W).is_zero());
        CHECK(rm_identity_holds(A, W));
        ++rm;
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k) {
                QR B[3] = {A[0], A[1], A[2]}, V[3] = {W[0], W[1], W[2]};
                (n % 2 ? V : B)[j][k] += Rational(1, 1 << 20);
                CHECK(rm_identity_holds(B, V) == rm_polynomial(B, V).is_zero());
                perturbed += !rm_polynomial(B, V).is_zero();
            }
    }
    CHECK(rm > 20);
    CHECK(perturbed > 200);
}

TEST_CASE("A_norm2 formed in Z[t] is |A(t)|^2 at six rationals, and the residual of (12) in integers is the one over Q", "[exact]") {
    // (a degree-4 polynomial is fixed by five values; A(t) in Bernstein form evaluated directly, over Q)
    std::mt19937_64 rng(23);
    for (int n = 0; n < cases() / 4; ++n) {
        QR A[3];
        for (int j = 0; j < 3; ++j) A[j] = QR(random_rational(rng, 40), random_rational(rng, 40), random_rational(rng, 40), random_rational(rng, 40));
        const Poly p = A_norm2(A);
        INFO("case " << n);
        CHECK(p.degree() <= 4);
        for (const Rational t : {Rational(0), Rational(1), Rational(1, 2), Rational(-3, 7), Rational(5, 3), Rational(2, 9)}) {
            const Rational s = 1 - t;
            const QR a = Rational(s * s) * A[0] + Rational(2 * s * t) * A[1] + Rational(t * t) * A[2];
            CHECK(p(t) == norm2(a));
        }
        // (12)'s residual formed in integers is the one over Q
        const VR i(1, 0, 0);
        const VR z = constraint12_residual(A), q = sandwich(A[1], i) - (A[2] * QR::pure(i) * A[0].conj()).vect();
        CHECK((z.x == q.x && z.y == q.y && z.z == q.z));
    }
}

TEST_CASE("sup_rm_ratio: the bound of sup |(B* B')_i| / |B|^2 formed in Z[t] brackets the supremum the one over Q brackets", "[exact]") {
    // curves that are not rotation-minimizing (a double run's, rounded): the same upper and lower bounds
    std::mt19937_64 rng(17);
    for (int n = 0; n < cases() / 10; ++n) {
        QR A[3], W[3];
        for (int j = 0; j < 3; ++j) A[j] = QR(random_rational(rng, 30), random_rational(rng, 30), random_rational(rng, 30), random_rational(rng, 30));
        if (norm2(A[0]) == 0 || norm2(part_1i(A[0].conj() * A[1])) == 0) continue;
        rmdf_W(A, W);
        W[1].y += Rational(1, 3);  // (no longer W(A): the identity fails)
        const Sup_bound q = sup_ratio(rm_polynomial(A, W), B_norm2(A, W)), z = sup_rm_ratio(A, W);
        INFO("case " << n);
        CHECK(q.unbounded == z.unbounded);
        if (!q.unbounded) {
            // both bracket the same supremum, each within the factor 2 of its lower bound
            CHECK(z.lower <= q.upper);
            CHECK(q.lower <= z.upper);
            CHECK(z.upper <= 2 * z.lower);
        }
    }
}

TEST_CASE("rotation_columns: R(q) formed in integers is q x q* / |q|^2 exactly", "[exact]") {
    std::mt19937_64 rng(23);
    for (int n = 0; n < cases(); ++n) {
        const QR q(random_rational(rng), random_rational(rng), random_rational(rng), random_rational(rng));
        if (norm2(q) == 0) continue;
        VR col[3];
        rotation_columns(q, col);
        const VR e[3] = {VR(1, 0, 0), VR(0, 1, 0), VR(0, 0, 1)};
        for (int c = 0; c < 3; ++c) {
            const VR want = sandwich(q, e[c]) / norm2(q);
            CHECK(col[c].x == want.x);
            CHECK(col[c].y == want.y);
            CHECK(col[c].z == want.z);
        }
    }
}

TEST_CASE("polar_and_derivative: o = E i E* / |E|^2 and o' formed in integers are the rational formulas", "[exact]") {
    std::mt19937_64 rng(29);
    for (int n = 0; n < cases(); ++n) {
        const QR E(random_rational(rng), random_rational(rng), random_rational(rng), random_rational(rng));
        const QR dE(random_rational(rng), random_rational(rng), random_rational(rng), random_rational(rng));
        if (norm2(E) == 0) continue;
        VR o, d_o;
        polar_and_derivative(E, dE, o, d_o);
        const VR i(1, 0, 0), r = sandwich(E, i), dr = sandwich2(dE, i, E);
        const Rational n2 = norm2(E), dn2 = Rational(2) * dot(E, dE);
        const VR want_o = r / n2, want_d = dr / n2 - r * Rational(dn2 / (n2 * n2));
        for (int c = 0; c < 3; ++c) {
            CHECK(o[c] == want_o[c]);
            CHECK(d_o[c] == want_d[c]);
        }
    }
}

TEST_CASE("position_and_velocity, rmdf_W and sandwich_i formed in integers are the rational formulas", "[exact]") {
    std::mt19937_64 rng(31);
    const auto quat = [&] { return QR(random_rational(rng), random_rational(rng), random_rational(rng), random_rational(rng)); };
    const VR i(1, 0, 0);
    for (int n = 0; n < cases(); ++n) {
        const QR q = quat(), E = quat(), dE = quat();
        const Rational rho = random_rational(rng), drho = random_rational(rng);
        if (norm2(q) == 0 || norm2(E) == 0) continue;
        VR p, v;
        position_and_velocity(q, E, dE, rho, drho, p, v);
        const VR r = sandwich(E, i), dr = sandwich2(dE, i, E);
        const Rational n2 = norm2(E), dn2 = Rational(2) * dot(E, dE);
        const VR o = r / n2, d_o = dr / n2 - r * Rational(dn2 / (n2 * n2));
        const VR want_p = rotate(q, rho * o), want_v = rotate(q, drho * o + rho * d_o);
        const VR si = sandwich_i(E);
        for (int c = 0; c < 3; ++c) {
            CHECK(p[c] == want_p[c]);
            CHECK(v[c] == want_v[c]);
            CHECK(si[c] == r[c]);
        }
        const QR A[3] = {quat(), quat(), quat()};
        const QR a01 = part_1i(A[0].conj() * A[1]), a12 = part_1i(A[1].conj() * A[2]);
        if (norm2(A[0]) == 0 || norm2(a01) == 0) continue;
        QR W[3];
        rmdf_W(A, W);
        const QR want1 = a01 / norm2(A[0]), want2 = (a01 * a12) / norm2(a01);
        for (int k = 0; k < 4; ++k) {
            CHECK(W[0][k] == Rational(k == 0 ? 1 : 0));
            CHECK(W[1][k] == want1[k]);
            CHECK(W[2][k] == want2[k]);
        }
    }
}

namespace {
/// The dyadic point a subdivision names in "p(t = a/b) <= 0".
Rational named_point(const std::string& evidence) {
    const std::size_t at = evidence.find("p(t = ");
    if (at == std::string::npos) return Rational(-1);
    return Rational(evidence.substr(at + 6, evidence.find(')', at) - at - 6));
}
}  // namespace

TEST_CASE("positivity past the Sturm bound: subdivision of the Bernstein form decides a small minimum, a small dip, and stops at a double root",
          "[exact][limits]") {
    // ((t - c)^2 +- e) f with f = (t - c')^2 + 1/7 > 0, c a rational of 20,000-bit terms near 1/3 and e = 2^-200:
    // the Sturm sequence's coefficients outgrow max_exact_bits, the Bernstein coefficients on [0, 1]
    // are not all positive; known: the first is positive (a square plus e), the second has two roots
    // at c +- 2^-100, the third (e = 0) a double root at c, off every dyadic point
    const mpz_class big = mpz_class(1) << 20000;
    const Rational c3(3 * (big / 3 + 1) + 1, 3 * big);  // a factor 3 in its denominator: not dyadic
    const Rational e(mpz_class(1), mpz_class(1) << 200);
    const Poly t = Poly::t(), d = t - Poly(c3), d2 = t - Poly(Rational(big + 7, 5 * big));
    const Poly sq = d * d * (d2 * d2 + Poly(Rational(1, 7)));  // (degree 4: a second, positive factor)
    const Poly f2 = d2 * d2 + Poly(Rational(1, 7));
    const Positivity up = positive_on_unit_interval(sq + Poly(e) * f2);
    INFO(up.method << ": " << up.evidence);
    CHECK(up.decided);
    CHECK(up.positive);
    CHECK(up.method == "bernstein-subdivision");
    CHECK(up.evidence.find("exceeded") != std::string::npos);  // (the Sturm sequence did stop first)
    const Positivity down = positive_on_unit_interval(sq - Poly(e) * f2);
    INFO(down.method << ": " << down.evidence);
    CHECK(down.decided);
    CHECK_FALSE(down.positive);
    const Rational tq = named_point(down.evidence);  // a dyadic t with p(t) <= 0, checked here exactly
    CHECK(tq >= 0);
    CHECK((sq - Poly(e) * f2)(tq) <= 0);
    const Subdivision never = subdivide_bernstein(sq.bernstein());
    CHECK(never.outcome == Subdivision::undecided);
    CHECK(never.evidence.find("bound") != std::string::npos);
    // and what the fallback must not change: where Bernstein or Sturm decide, they do
    CHECK(positive_on_unit_interval((t - Poly(Rational(1, 3))) * (t - Poly(Rational(1, 3))) + Poly(e)).method == "sturm");
}

TEST_CASE("Bernstein coefficients: sum_k b_k C(n, k) t^k (1 - t)^(n - k) is p(t), exactly, for random rational p and degrees n", "[exact]") {
    std::mt19937_64 rng(29);
    for (int trial = 0; trial < 60; ++trial) {
        const int deg = static_cast<int>(rng() % 9), n = deg + static_cast<int>(rng() % 6) + (trial % 7 == 0 ? 60 : 0);
        std::vector<Rational> c;
        for (int j = 0; j <= deg; ++j) {
            Rational x(static_cast<long>(rng() % 2001) - 1000, static_cast<long>(rng() % 97) + 1);
            x.canonicalize();
            c.push_back(x);
        }
        const Poly p(c);
        const std::vector<Rational> b = p.bernstein(n);
        REQUIRE(b.size() == static_cast<std::size_t>(std::max(n, p.degree())) + 1);
        for (const Rational t : {Rational(1, 3), Rational(5, 7), Rational(-2, 9), Rational(3, 2)}) {
            Rational sum = 0;
            const int m = static_cast<int>(b.size()) - 1;
            for (int k = 0; k <= m; ++k) {
                mpz_class ck;
                mpz_bin_uiui(ck.get_mpz_t(), static_cast<unsigned long>(m), static_cast<unsigned long>(k));
                Rational term = Rational(ck) * b[static_cast<std::size_t>(k)];
                for (int e = 0; e < k; ++e) term *= t;
                for (int e = 0; e < m - k; ++e) term *= 1 - t;
                sum += term;
            }
            CHECK(sum == p(t));
        }
    }
}
