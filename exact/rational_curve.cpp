#include "rmdf/rational_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rmdf {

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

Rational_curve make_rational_curve(char label, const double (&A1)[4], double A2w, const std::vector<double>& rho,
                                   const QR& q) {
    Rational_curve c;
    c.label = label;
    c.q = q;
    c.A[0] = QR(0, 1, 0, 0);
    c.A[1] = QR(exact(A1[0]), exact(A1[1]), exact(A1[2]), exact(A1[3]));
    // (12) with A0 = i: A1 i A1* = vect(A2 i A0*) = vect(A2)  (MATH-NOTES 1)
    const VR v = sandwich(c.A[1], VR(1, 0, 0));
    c.A[2] = QR(exact(A2w), v.x, v.y, v.z);
    rmdf_W(c.A, c.W);
    for (double r : rho) c.rho.push_back(exact(r));
    return c;
}

VR constraint12_residual(const QR (&A)[3]) {
    const VR i(1, 0, 0);
    return sandwich(A[1], i) - (A[2] * QR::pure(i) * A[0].conj()).vect();
}

namespace {
QPoly poly_of(const QR (&A)[3]) { return bernstein_quadratic(A); }
QPoly derivative(const QPoly& p) { return {p.w.derivative(), p.x.derivative(), p.y.derivative(), p.z.derivative()}; }
}  // namespace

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

Rational_jet evaluate(const Rational_curve& c, const Rational& t) {
    auto at = [&](const QPoly& p) { return QR(p.w(t), p.x(t), p.y(t), p.z(t)); };
    const QPoly Ap = bernstein_quadratic(c.A), Wp = bernstein_quadratic(c.W);
    const QPoly Bp = Ap * Wp.conj();
    const QR A = at(Ap), dA = at(derivative(Ap)), B = at(Bp);
    const VR i(1, 0, 0), j(0, 1, 0), k(0, 0, 1);
    const Rational N = norm2(B);
    Rational_jet r;
    r.o = rotate(c.q, sandwich(B, i) / N);
    r.u = rotate(c.q, sandwich(B, j) / N);
    r.v = rotate(c.q, sandwich(B, k) / N);
    // o = r/|A|^2 with r = A i A*: o' = r'/|A|^2 - r (|A|^2)'/|A|^4
    const Rational a2 = norm2(A), da2 = Rational(2) * dot(A, dA);
    const VR rr = sandwich(A, i), dr = sandwich2(dA, i, A);
    const VR o_std = rr / a2, do_std = dr / a2 - rr * Rational(da2 / (a2 * a2));
    Rational rho, drho;
    rho_at(c.rho, t, rho, drho);
    r.position = rotate(c.q, rho * o_std);
    r.velocity = rotate(c.q, drho * o_std + rho * do_std);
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
