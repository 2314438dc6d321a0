#include "rmdf/rational_curve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rmdf {

nlohmann::json integer_json(const mpz_class& k) {
    if (abs(k) < (mpz_class(1) << 53)) return k.get_si();
    return k.get_str();
}

nlohmann::json integer_json(double k) {
    if (std::fabs(k) < 9007199254740992.0) return static_cast<long long>(k);
    char buf[400];
    std::snprintf(buf, sizeof buf, "%.0f", k);
    return std::string(buf);
}

Rational exact(double x) {
    if (!std::isfinite(x)) throw std::domain_error("exact() of a non-finite double");
    Rational q(x);  // mpq_set_d is exact
    return q;
}

namespace {

/// Shepperd's method: the row of the table with the largest of 4w^2, 4x^2, 4y^2, 4z^2 (for
/// stability); each row is proportional to q, so it is exact for an exact rotation matrix.
template <class T>
void shepperd(const T (&m)[3][3], T (&q)[4]) {
    const T tr = m[0][0] + m[1][1] + m[2][2];
    if (tr >= m[0][0] && tr >= m[1][1] && tr >= m[2][2]) {
        q[0] = 1 + tr, q[1] = m[2][1] - m[1][2], q[2] = m[0][2] - m[2][0], q[3] = m[1][0] - m[0][1];
    } else if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
        q[0] = m[2][1] - m[1][2], q[1] = 1 + m[0][0] - m[1][1] - m[2][2], q[2] = m[0][1] + m[1][0], q[3] = m[0][2] + m[2][0];
    } else if (m[1][1] >= m[2][2]) {
        q[0] = m[0][2] - m[2][0], q[1] = m[0][1] + m[1][0], q[2] = 1 + m[1][1] - m[0][0] - m[2][2], q[3] = m[1][2] + m[2][1];
    } else {
        q[0] = m[1][0] - m[0][1], q[1] = m[0][2] + m[2][0], q[2] = m[1][2] + m[2][1], q[3] = 1 + m[2][2] - m[0][0] - m[1][1];
    }
}

}  // namespace

QR rotation_quaternion(const double (&m)[3][3]) {
    double q[4];
    shepperd(m, q);
    // any positive multiple represents the same rotation; normalise for readability
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    return {exact(q[0] / n), exact(q[1] / n), exact(q[2] / n), exact(q[3] / n)};
}

QR rotation_quaternion(const Rational (&m)[3][3]) {
    Rational q[4];
    shepperd(m, q);
    return {q[0], q[1], q[2], q[3]};
}

VR rotate(const QR& q, const VR& x) { return sandwich(q, x) / norm2(q); }

void rmdf_W(const QR (&A)[3], QR (&W)[3]) {
    const QR a01 = part_1i(A[0].conj() * A[1]);
    const QR a12 = part_1i(A[1].conj() * A[2]);
    W[0] = QR(1, 0, 0, 0);
    W[1] = a01 / norm2(A[0]);
    W[2] = (a01 * a12) / norm2(a01);
}

VR constraint12_residual(const QR (&A)[3]) {
    const VR i(1, 0, 0);
    return sandwich(A[1], i) - (A[2] * QR::pure(i) * A[0].conj()).vect();
}

namespace {
QPoly poly_of(const QR (&A)[3]) { return bernstein_quadratic(A); }
QPoly derivative(const QPoly& p) { return {p.w.derivative(), p.x.derivative(), p.y.derivative(), p.z.derivative()}; }
}  // namespace

// ---- Exact_rho

Rational Exact_rho::coefficient(const mpz_class& j) const {
    if (!compact()) return general[j.get_ui()];
    return j == 0 ? rho0 : (j == 1 ? rho1 : rhof);
}

Rational Exact_rho::derivative0() const {
    return Rational(degree()) * (coefficient(1) - coefficient(0));
}

Rational Exact_rho::derivative1() const {
    const mpz_class K = degree();
    return Rational(K) * (coefficient(K) - coefficient(K - 1));
}

bool Exact_rho::exact_at(const Rational& t, Rational& value, Rational& derivative) const {
    if (t == 0 || t == 1) {
        value = t == 0 ? value0() : value1();
        derivative = t == 0 ? derivative0() : derivative1();
        return true;
    }
    if (!compact()) {
        rho_at(general, t, value, derivative);
        return true;
    }
    const Rational s = 1 - t;
    const std::size_t bits = mpz_sizeinbase(s.get_num_mpz_t(), 2) + mpz_sizeinbase(s.get_den_mpz_t(), 2);
    if (!k.fits_ulong_p() || static_cast<double>(bits) * k.get_d() > 65536.0) return false;
    // (1 - t)^(k-2) exactly, then the closed form (bernstein.hpp)
    const unsigned long e = k.get_ui() - 2;
    mpz_class n, d;
    mpz_pow_ui(n.get_mpz_t(), s.get_num_mpz_t(), e);
    mpz_pow_ui(d.get_mpz_t(), s.get_den_mpz_t(), e);
    const Rational p2(n, d), p1 = p2 * s, p0 = p1 * s, K(k);
    value = rhof + (rho0 - rhof) * p0 + K * (rho1 - rhof) * t * p1;
    derivative = K * ((rho1 - rho0) * p1 + (K - 1) * (rhof - rho1) * t * p2);
    return true;
}

void Exact_rho::enclose_at(const Interval& t, Interval& value, Interval& derivative) const {
    if (compact()) {
        Rho<Interval> r;
        r.k = k;
        r.rho0 = enclose(rho0);
        r.rho1 = enclose(rho1);
        r.rhof = enclose(rhof);
        value = r.value(t);
        derivative = r.derivative(t);
        return;
    }
    // de Casteljau in intervals
    const std::size_t n = general.size() - 1;
    std::vector<Interval> w;
    for (const Rational& x : general) w.push_back(enclose(x));
    const Interval s = Interval(1) - t;
    for (std::size_t r = 1; r < n; ++r)
        for (std::size_t j = 0; j + r <= n; ++j) w[j] = s * w[j] + t * w[j + 1];
    value = s * w[0] + t * w[1];
    derivative = Interval(static_cast<long>(n)) * (w[1] - w[0]);
}

Positivity Exact_rho::positive() const {
    if (!compact()) return positive_bernstein(general);
    if (rho0 > 0 && rho1 > 0 && rhof > 0) {
        Positivity p;
        p.positive = true;
        p.method = "bernstein";
        p.evidence = "the three distinct Bernstein coefficients rho_0, rho_1, rho_f = rho_2 = ... = rho_k of (44)-(47) are positive (degree " +
                     k.get_str() + ")";
        return p;
    }
    if (k <= 2000) return positive_bernstein(bernstein());
    Positivity p;
    p.decided = false;
    p.method = "bernstein";
    p.evidence = "undecided: a Bernstein coefficient is not positive and the degree " + k.get_str() + " is too large for the exact (Sturm) test";
    return p;
}

std::vector<Rational> Exact_rho::bernstein() const {
    if (!compact()) return general;
    if (!k.fits_ulong_p() || k.get_ui() > max_listed_degree) throw std::length_error("rho has too high a degree to list its coefficients");
    std::vector<Rational> b(k.get_ui() + 1, rhof);
    b[0] = rho0;
    b[1] = rho1;
    return b;
}

Poly rm_polynomial(const QR (&A)[3], const QR (&W)[3]) {
    const QPoly B = poly_of(A) * poly_of(W).conj();
    return (B.conj() * derivative(B)).x;
}

Poly B_norm2(const QR (&A)[3], const QR (&W)[3]) {
    const QPoly B = poly_of(A) * poly_of(W).conj();
    return norm2(B);
}

Poly A_norm2(const QR (&A)[3]) { return norm2(poly_of(A)); }

Poly rho_polynomial(const std::vector<Rational>& b) {
    const int k = static_cast<int>(b.size()) - 1;
    const Poly t = Poly::t(), s = Poly(1) - t;
    Poly r;
    mpz_class binom = 1;
    for (int j = 0; j <= k; ++j) {
        if (j > 0) binom = binom * (k - j + 1) / j;
        Poly term = Poly(Rational(binom) * b[static_cast<std::size_t>(j)]);
        for (int a = 0; a < k - j; ++a) term = term * s;
        for (int a = 0; a < j; ++a) term = term * t;
        r += term;
    }
    return r;
}

Positivity positive_bernstein(const std::vector<Rational>& b) {
    if (std::all_of(b.begin(), b.end(), [](const Rational& x) { return x > 0; })) {
        Positivity p;
        p.positive = true;
        p.method = "bernstein";
        p.evidence = "all " + std::to_string(b.size()) + " Bernstein coefficients on [0, 1] are positive (degree " +
                     std::to_string(b.size() - 1) + ")";
        return p;
    }
    return positive_on_unit_interval(rho_polynomial(b));
}

void rho_at(const std::vector<Rational>& b, const Rational& t, Rational& value, Rational& derivative) {
    const std::size_t k = b.size() - 1;
    if (t == 0) {
        value = b[0];
        derivative = Rational(static_cast<long>(k)) * (b[1] - b[0]);
        return;
    }
    if (t == 1) {
        value = b[k];
        derivative = Rational(static_cast<long>(k)) * (b[k] - b[k - 1]);
        return;
    }
    std::vector<Rational> w = b;
    const Rational s = 1 - t;
    for (std::size_t r = 1; r < k; ++r)  // stop one level early: the last two points give rho'
        for (std::size_t j = 0; j + r <= k; ++j) w[j] = s * w[j] + t * w[j + 1];
    value = s * w[0] + t * w[1];
    derivative = Rational(static_cast<long>(k)) * (w[1] - w[0]);
}

namespace {
/// The standard-frame polar vector and its derivative at t: o = r/|A|^2 with r = A i A*.
void polar_std(const Rational_curve& c, const Rational& t, VR& o, VR& d_o, QR& B) {
    auto at = [&](const QPoly& p) { return QR(p.w(t), p.x(t), p.y(t), p.z(t)); };
    const QPoly Ap = bernstein_quadratic(c.A), Wp = bernstein_quadratic(c.W);
    const QR A = at(Ap), dA = at(derivative(Ap));
    B = at(Ap * Wp.conj());
    const VR i(1, 0, 0);
    // o' = r'/|A|^2 - r (|A|^2)'/|A|^4
    const Rational a2 = norm2(A), da2 = Rational(2) * dot(A, dA);
    const VR rr = sandwich(A, i), dr = sandwich2(dA, i, A);
    o = rr / a2;
    d_o = dr / a2 - rr * Rational(da2 / (a2 * a2));
}
Vec3<Interval> enc(const VR& v) { return {enclose(v.x), enclose(v.y), enclose(v.z)}; }
}  // namespace

Rational_jet evaluate(const Rational_curve& c, const Rational& t) {
    VR o_std, do_std;
    QR B;
    polar_std(c, t, o_std, do_std, B);
    const VR i(1, 0, 0), j(0, 1, 0), k(0, 0, 1);
    const Rational N = norm2(B);
    Rational_jet r;
    r.o = rotate(c.q, sandwich(B, i) / N);
    r.u = rotate(c.q, sandwich(B, j) / N);
    r.v = rotate(c.q, sandwich(B, k) / N);
    Rational rho, drho;
    r.has_position = c.rho.exact_at(t, rho, drho);
    if (r.has_position) {
        r.position = rotate(c.q, rho * o_std);
        r.velocity = rotate(c.q, drho * o_std + rho * do_std);
    }
    return r;
}

void enclose_position(const Rational_curve& c, const Rational& t, Vec3<Interval>& position, Vec3<Interval>& velocity) {
    VR o_std, do_std;
    QR B;
    polar_std(c, t, o_std, do_std, B);
    Interval rho, drho;
    c.rho.enclose_at(enclose(t), rho, drho);
    // rotate the standard-frame vectors exactly, then scale by the enclosures of rho, rho'
    const VR o = rotate(c.q, o_std), d_o = rotate(c.q, do_std);
    position = rho * enc(o);
    velocity = drho * enc(o) + rho * enc(d_o);
}

namespace {

/// Bernstein coefficients of p on [0, 1] at degree n.
std::vector<Rational> bernstein_of(const Poly& p, int n) {
    if (p.is_zero()) return std::vector<Rational>(static_cast<std::size_t>(n) + 1, Rational(0));
    return p.bernstein(n);
}

/// The arithmetics of sup_ratio's subdivision.  Each gives the coefficients' type, the half sum
/// of de Casteljau at 1/2, an upper bound max |b(P)| / min b(N) of a piece (false when none
/// follows: min b(N) <= 0), and a lower bound of a value the ratio attains at a piece's end.
struct Exact_arith {
    using Coef = Rational;
    using Bound = Rational;
    static Coef from(const Rational& q) { return q; }
    static Coef half_sum(const Coef& a, const Coef& b) { return (a + b) / 2; }
    static bool upper(const std::vector<Coef>& p, const std::vector<Coef>& n, Bound& u) {
        const Rational nmin = *std::min_element(n.begin(), n.end());
        if (nmin <= 0) return false;
        Rational pmax = 0;
        for (const Rational& x : p) pmax = std::max(pmax, Rational(abs(x)));
        u = pmax / nmin;
        return true;
    }
    static bool attained(const Coef& p, const Coef& n, Bound& v) {
        if (n <= 0) return false;
        v = abs(p) / n;
        return true;
    }
};

/// Double enclosures [lo, hi]: each operation rounded to nearest, then widened by one ulp each
/// side (the error of one operation is at most half an ulp), so the bounds stay rigorous.
struct Double_arith {
    struct Coef {
        double lo, hi;
    };
    using Bound = double;
    static Coef widen(double lo, double hi) { return {std::nextafter(lo, -HUGE_VAL), std::nextafter(hi, HUGE_VAL)}; }
    static Coef from(const Rational& q) {
        const double d = q.get_d();  // truncated toward zero: within one ulp
        return widen(d, d);
    }
    static Coef half_sum(const Coef& a, const Coef& b) { return widen((a.lo + b.lo) / 2, (a.hi + b.hi) / 2); }
    static bool upper(const std::vector<Coef>& p, const std::vector<Coef>& n, Bound& u) {
        double nmin = HUGE_VAL, pmax = 0;
        for (const Coef& x : n) nmin = std::min(nmin, x.lo);
        for (const Coef& x : p) pmax = std::max({pmax, std::abs(x.lo), std::abs(x.hi)});
        u = std::nextafter(pmax / nmin, HUGE_VAL);
        return nmin > 0 && std::isfinite(u);
    }
    static bool attained(const Coef& p, const Coef& n, Bound& v) {
        if (!(n.lo > 0) || !std::isfinite(n.hi)) return false;
        v = p.lo <= 0 && p.hi >= 0 ? 0.0 : std::nextafter(std::min(std::abs(p.lo), std::abs(p.hi)) / n.hi, 0.0);
        return true;
    }
};

/// sup |P| / N on [0, 1] by Bernstein subdivision in the arithmetic Ar: the piece with the
/// largest (or no) upper bound is halved until that bound is within `ratio` of a value attained.
/// False when N is not proved positive on some piece (no finite bound follows).
template <class Ar>
bool subdivide(const Poly& P, const Poly& N, typename Ar::Bound ratio, int max_pieces, Sup_bound& out) {
    using C = typename Ar::Coef;
    using B = typename Ar::Bound;
    struct Piece {
        std::vector<C> p, n;
        B upper{};
        bool bounded = false;
        int depth = 0;
    };
    auto make = [](std::vector<C> p, std::vector<C> n, int depth) {
        Piece pc{std::move(p), std::move(n), B{}, false, depth};
        pc.bounded = Ar::upper(pc.p, pc.n, pc.upper);
        return pc;
    };
    auto split = [](const std::vector<C>& b, std::vector<C>& left, std::vector<C>& right) {  // de Casteljau at 1/2
        const std::size_t n = b.size() - 1;
        std::vector<C> w = b;
        left = right = b;
        for (std::size_t r = 1; r <= n; ++r) {
            for (std::size_t j = 0; j + r <= n; ++j) w[j] = Ar::half_sum(w[j], w[j + 1]);
            left[r] = w[0];
            right[n - r] = w[n - r];
        }
        left[0] = b[0];
        right[n] = b[n];
    };
    const int deg = std::max({P.degree(), N.degree(), 0});
    std::vector<C> p0, n0;
    for (const Rational& x : bernstein_of(P, deg)) p0.push_back(Ar::from(x));
    for (const Rational& x : bernstein_of(N, deg)) n0.push_back(Ar::from(x));
    std::vector<Piece> pieces{make(std::move(p0), std::move(n0), 0)};
    B lower{};
    auto sample = [&](const Piece& pc) {  // the ratio at the piece's ends is attained: a lower bound of the sup
        for (std::size_t e : {std::size_t(0), pc.p.size() - 1}) {
            B v{};
            if (!Ar::attained(pc.p[e], pc.n[e], v)) return false;
            lower = std::max(lower, v);
        }
        return true;
    };
    if (!sample(pieces[0])) return false;
    for (;;) {
        std::size_t worst = 0;
        for (std::size_t j = 1; j < pieces.size(); ++j)
            if (!pieces[j].bounded || (pieces[worst].bounded && pieces[j].upper > pieces[worst].upper)) worst = j;
        const Piece& w = pieces[worst];
        if (w.bounded && w.upper <= ratio * lower) break;
        if (static_cast<int>(pieces.size()) >= max_pieces || w.depth >= 60) break;
        std::vector<C> pl, pr, nl, nr;
        split(w.p, pl, pr);
        split(w.n, nl, nr);
        const int depth = w.depth + 1;
        pieces[worst] = make(std::move(pl), std::move(nl), depth);
        pieces.push_back(make(std::move(pr), std::move(nr), depth));
        if (!sample(pieces[worst]) || !sample(pieces.back())) return false;
    }
    B upper{};
    for (const Piece& pc : pieces) {
        if (!pc.bounded) return false;
        upper = std::max(upper, pc.upper);
    }
    out.pieces = static_cast<int>(pieces.size());
    out.upper = Rational(upper);  // a double is an exact rational
    out.lower = Rational(lower);
    out.unbounded = false;
    return true;
}

}  // namespace

Sup_bound sup_ratio(const Poly& P, const Poly& N, const Rational& ratio, int max_pieces) {
    Sup_bound r;
    if (P.is_zero()) return r;  // 0 <= sup <= 0
    // filter: double enclosures; escalate to exact rationals only where they cannot bound the ratio
    if (subdivide<Double_arith>(P, N, ratio.get_d(), max_pieces, r)) return r;
    if (!subdivide<Exact_arith>(P, N, ratio, max_pieces, r)) r.unbounded = true;
    return r;
}

Rational bernstein_ratio_bound(const Poly& P, const Poly& N) {
    const std::vector<Rational> bn = N.bernstein();
    const Rational nmin = *std::min_element(bn.begin(), bn.end());
    if (nmin <= 0) return -1;
    Rational pmax = 0;
    for (const Rational& x : P.bernstein()) pmax = std::max(pmax, Rational(abs(x)));
    return pmax / nmin;
}

}  // namespace rmdf
