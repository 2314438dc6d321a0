#include "rmdf/exact/quaternion_poly.hpp"

#include <initializer_list>

#include "rmdf/exact/precision.hpp"
#include "rmdf/input/exact_input.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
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
template <class T> void shepperd(const T (&m)[3][3], T (&q)[4]) {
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

namespace {
/// o = r / n and o' = (2 rd n - r dn) / n^2 over Z: E and E' scaled to integers by one common denominator,
/// r = E i E* (times the scale squared), rd = B(E, E') (half of r'), n = |E|^2, dn = (|E|^2)'.
struct Integer_polar {
    mpz_class r[3], rd[3], n, dn;
    Integer_polar(const QR& E, const QR& dE);
};
Integer_polar::Integer_polar(const QR& E, const QR& dE) {
    mpz_class l = 1;
    for (int k = 0; k < 4; ++k) {
        mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), E[k].get_den_mpz_t());
        mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), dE[k].get_den_mpz_t());
    }
    mpz_class e[4], d[4];
    for (int k = 0; k < 4; ++k) {
        mpz_divexact(e[k].get_mpz_t(), l.get_mpz_t(), E[k].get_den_mpz_t());
        e[k] *= E[k].get_num();
        mpz_divexact(d[k].get_mpz_t(), l.get_mpz_t(), dE[k].get_den_mpz_t());
        d[k] *= dE[k].get_num();
    }
    // r = E i E*: the first column of the rotation matrix of E times |E|^2; r' its derivative (bilinear)
    auto col_i = [](const mpz_class(&a)[4], const mpz_class(&b)[4], mpz_class(&r)[3]) {
        // the symmetric bilinear form of w^2 + x^2 - y^2 - z^2, 2 (xy + wz), 2 (xz - wy)
        r[0] = a[0] * b[0] + a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
        r[1] = a[1] * b[2] + a[2] * b[1] + a[0] * b[3] + a[3] * b[0];
        r[2] = a[1] * b[3] + a[3] * b[1] - a[0] * b[2] - a[2] * b[0];
    };
    col_i(e, e, r);   // (r[1], r[2] carry the factor 2 of the quadratic form as a sum of two products)
    col_i(e, d, rd);  // half of r': r' = 2 B(E, E')
    n = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3];
    dn = 2 * (e[0] * d[0] + e[1] * d[1] + e[2] * d[2] + e[3] * d[3]);
}
}  // namespace

void polar_and_derivative(const QR& E, const QR& dE, VR& o, VR& d_o) {
    const Integer_polar P(E, dE);
    const mpz_class(&r)[3] = P.r;
    const mpz_class(&rd)[3] = P.rd;
    const mpz_class &n = P.n, &dn = P.dn;
    Rational oc[3], dc[3];
    for (int c = 0; c < 3; ++c) {
        oc[c] = Rational(r[c], n);
        oc[c].canonicalize();
        dc[c] = Rational(2 * rd[c] * n - r[c] * dn, n * n);
        dc[c].canonicalize();
    }
    o = VR(oc[0], oc[1], oc[2]);
    d_o = VR(dc[0], dc[1], dc[2]);
}

namespace {
/// q scaled by the lcm of its denominators: the same rotation, integer components.
void integer_quaternion(const QR& q, mpz_class (&z)[4]) {
    mpz_class l = 1;
    for (int k = 0; k < 4; ++k) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q[k].get_den_mpz_t());
    for (int k = 0; k < 4; ++k) {
        mpz_divexact(z[k].get_mpz_t(), l.get_mpz_t(), q[k].get_den_mpz_t());
        z[k] *= q[k].get_num();
    }
}
/// a b over Z (the Hamilton product of quaternion.hpp).
void integer_product(const mpz_class (&a)[4], const mpz_class (&b)[4], mpz_class (&z)[4]) {
    z[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    z[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    z[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    z[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}
/// The integer quaternion of the product of the factors, each scaled to integers first: a nonzero
/// multiple of the product, so the same rotation -- no rational operation, no gcd.
void integer_quaternion(std::initializer_list<QR> factors, mpz_class (&z)[4]) {
    bool first = true;
    for (const QR& f : factors) {
        mpz_class x[4];
        integer_quaternion(f, x);
        if (first) {
            for (int k = 0; k < 4; ++k) z[k] = x[k];
            first = false;
        } else {
            mpz_class y[4];
            integer_product(z, x, y);
            for (int k = 0; k < 4; ++k) z[k] = y[k];
        }
    }
}
/// The integer matrix of z x z* (entries of R(z) times |z|^2) and |z|^2, z an integer quaternion.
void integer_rotation(const mpz_class (&z)[4], mpz_class (&m)[3][3], mpz_class& n) {
    const mpz_class &w = z[0], &x = z[1], &y = z[2], &v = z[3];
    const mpz_class ww = w * w, xx = x * x, yy = y * y, vv = v * v;
    n = ww + xx + yy + vv;
    m[0][0] = ww + xx - yy - vv, m[0][1] = 2 * (x * y - w * v), m[0][2] = 2 * (x * v + w * y);
    m[1][0] = 2 * (x * y + w * v), m[1][1] = ww - xx + yy - vv, m[1][2] = 2 * (y * v - w * x);
    m[2][0] = 2 * (x * v - w * y), m[2][1] = 2 * (y * v + w * x), m[2][2] = ww - xx - yy + vv;
}
void integer_rotation(const QR& q, mpz_class (&m)[3][3], mpz_class& n) {
    mpz_class z[4];
    integer_quaternion(q, z);
    integer_rotation(z, m, n);
}
/// The columns of R from its integer matrix over n, one normalisation an entry.
void columns_of(const mpz_class (&m)[3][3], const mpz_class& n, VR (&col)[3]) {
    for (int c = 0; c < 3; ++c) {
        Rational e[3];
        for (int r = 0; r < 3; ++r) {
            e[r] = Rational(m[r][c], n);
            e[r].canonicalize();
        }
        col[c] = VR(e[0], e[1], e[2]);
    }
}
}  // namespace

void rotation_columns(const QR& q, VR (&col)[3]) {
    mpz_class m[3][3], n;
    integer_rotation(q, m, n);
    columns_of(m, n, col);
}

void rotation_columns(std::initializer_list<QR> factors, VR (&col)[3]) {
    mpz_class z[4], m[3][3], n;
    integer_quaternion(factors, z);
    integer_rotation(z, m, n);
    columns_of(m, n, col);
}

Integer_rotation::Integer_rotation(const QR& q) { integer_rotation(q, m, n); }

void position_and_velocity(const QR& q, const QR& E, const QR& dE, const Rational& rho, const Rational& drho, VR& position, VR& velocity) {
    // rho = a/b, rho' = c/f, R(q) = M/N, o = r/n, o' = (2 rd n - r dn)/n^2:
    //   position = M (a r) / (b N n),  velocity = M w / (f b N n^2),  w = c b n r + a f (2 n rd - dn r)
    const Integer_polar P(E, dE);
    mpz_class M[3][3], N;
    integer_rotation(q, M, N);
    const mpz_class &a = rho.get_num(), &b = rho.get_den(), &c = drho.get_num(), &f = drho.get_den();
    const mpz_class cbn = c * b * P.n, af = a * f, two_n = 2 * P.n;
    mpz_class w[3];
    for (int k = 0; k < 3; ++k) w[k] = cbn * P.r[k] + af * (two_n * P.rd[k] - P.dn * P.r[k]);
    const mpz_class dp = b * N * P.n, dv = f * b * N * P.n * P.n;
    Rational pe[3], ve[3];
    for (int k = 0; k < 3; ++k) {
        pe[k] = Rational(a * (M[k][0] * P.r[0] + M[k][1] * P.r[1] + M[k][2] * P.r[2]), dp);
        pe[k].canonicalize();
        ve[k] = Rational(M[k][0] * w[0] + M[k][1] * w[1] + M[k][2] * w[2], dv);
        ve[k].canonicalize();
    }
    position = VR(pe[0], pe[1], pe[2]);
    velocity = VR(ve[0], ve[1], ve[2]);
}

Integer_rotation::Integer_rotation(std::initializer_list<QR> factors) {
    mpz_class z[4];
    integer_quaternion(factors, z);
    integer_rotation(z, m, n);
}

VR Integer_rotation::operator()(const VR& x) const {
    mpz_class l = 1;
    for (int k = 0; k < 3; ++k) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x[k].get_den_mpz_t());
    mpz_class X[3];
    for (int k = 0; k < 3; ++k) {
        mpz_divexact(X[k].get_mpz_t(), l.get_mpz_t(), x[k].get_den_mpz_t());
        X[k] *= x[k].get_num();
    }
    const mpz_class d = n * l;
    Rational e[3];
    for (int r = 0; r < 3; ++r) {
        e[r] = Rational(m[r][0] * X[0] + m[r][1] * X[1] + m[r][2] * X[2], d);
        e[r].canonicalize();
    }
    return VR(e[0], e[1], e[2]);
}

void rmdf_W(const QR (&A)[3], QR (&W)[3]) {
    // W1 = a01 / |A0|^2, W2 = a01 a12 / |a01|^2 with a01 = part_1i(A0* A1), a12 = part_1i(A1* A2): homogeneous of
    // degree 0 in A, so formed from A scaled to integers (one common denominator) with one division an entry
    mpz_class l = 1;
    for (const QR& a : A)
        for (int k = 0; k < 4; ++k) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), a[k].get_den_mpz_t());
    mpz_class z[3][4];
    for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 4; ++k) {
            mpz_divexact(z[j][k].get_mpz_t(), l.get_mpz_t(), A[j][k].get_den_mpz_t());
            z[j][k] *= A[j][k].get_num();
        }
    // part_1i(a* b) = (a . b, a_w b_x - a_x b_w + a_y b_z - a_z b_y) of the Hamilton product a* b
    const auto part = [](const mpz_class(&a)[4], const mpz_class(&b)[4], mpz_class(&p)[2]) {
        p[0] = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
        p[1] = a[0] * b[1] - a[1] * b[0] - a[2] * b[3] + a[3] * b[2];
    };
    mpz_class p01[2], p12[2];
    part(z[0], z[1], p01);
    part(z[1], z[2], p12);
    const mpz_class n0 = z[0][0] * z[0][0] + z[0][1] * z[0][1] + z[0][2] * z[0][2] + z[0][3] * z[0][3];
    const mpz_class n01 = p01[0] * p01[0] + p01[1] * p01[1];
    const mpz_class w2[2] = {p01[0] * p12[0] - p01[1] * p12[1], p01[0] * p12[1] + p01[1] * p12[0]};  // (complex product)
    const auto q = [](const mpz_class& num, const mpz_class& den) {
        Rational r(num, den);
        r.canonicalize();
        return r;
    };
    W[0] = QR(1, 0, 0, 0);
    W[1] = QR(q(p01[0], n0), q(p01[1], n0), 0, 0);
    W[2] = QR(q(w2[0], n01), q(w2[1], n01), 0, 0);
}

VR sandwich_i(const QR& a) {
    mpz_class z[4];
    integer_quaternion(a, z);
    mpz_class l = 1;  // (the scale of z: a = z / l componentwise over the lcm l of a's denominators)
    for (int k = 0; k < 4; ++k) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), a[k].get_den_mpz_t());
    const mpz_class ww = z[0] * z[0], xx = z[1] * z[1], yy = z[2] * z[2], vv = z[3] * z[3], l2 = l * l;
    Rational e[3] = {Rational(ww + xx - yy - vv, l2), Rational(2 * (z[1] * z[2] + z[0] * z[3]), l2), Rational(2 * (z[1] * z[3] - z[0] * z[2]), l2)};
    for (Rational& x : e) x.canonicalize();
    return VR(e[0], e[1], e[2]);
}

namespace {
QPoly poly_of(const QR (&A)[3]) { return bernstein_quadratic(A); }
QPoly derivative(const QPoly& p) { return {p.w.derivative(), p.x.derivative(), p.y.derivative(), p.z.derivative()}; }
}  // namespace

Poly rm_polynomial(const QR (&A)[3], const QR (&W)[3]) {
    const QPoly B = poly_of(A) * poly_of(W).conj();
    return (B.conj() * derivative(B)).x;
}

namespace {

using ZQ = std::array<mpz_class, 4>;  // an integer quaternion (w, x, y, z)

/// The three Bernstein coefficients times the lcm of their 12 denominators, then in the monomial
/// basis: C0 + 2 (C1 - C0) t + (C0 - 2 C1 + C2) t^2.
std::array<ZQ, 3> integer_monomial(const QR (&C)[3], mpz_class* scale = nullptr) {
    mpz_class l = 1;
    for (const QR& q : C)
        for (int k = 0; k < 4; ++k) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q[k].get_den_mpz_t());
    std::array<ZQ, 3> b, m;
    for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 4; ++k) {
            mpz_divexact(b[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)].get_mpz_t(), l.get_mpz_t(), C[j][k].get_den_mpz_t());
            b[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)] *= C[j][k].get_num();
        }
    for (std::size_t k = 0; k < 4; ++k) {
        m[0][k] = b[0][k];
        m[1][k] = 2 * (b[1][k] - b[0][k]);
        m[2][k] = b[0][k] - 2 * b[1][k] + b[2][k];
    }
    if (scale) *scale = std::move(l);
    return m;
}

/// r += a * conj(b) (Hamilton product with b conjugated).
void add_mul_conj(ZQ& r, const ZQ& a, const ZQ& b) {
    // a * (b.w - b.x i - b.y j - b.z k)
    r[0] += a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    r[1] += -a[0] * b[1] + a[1] * b[0] - a[2] * b[3] + a[3] * b[2];
    r[2] += -a[0] * b[2] + a[1] * b[3] + a[2] * b[0] - a[3] * b[1];
    r[3] += -a[0] * b[3] - a[1] * b[2] + a[2] * b[1] + a[3] * b[0];
}

/// C scaled by the lcm l of its 12 denominators (Bernstein coefficients, integers).
std::array<ZQ, 3> integer_bernstein(const QR (&C)[3], mpz_class& l) {
    l = 1;
    for (const QR& q : C)
        for (int k = 0; k < 4; ++k) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q[k].get_den_mpz_t());
    std::array<ZQ, 3> b;
    for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 4; ++k) {
            mpz_divexact(b[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)].get_mpz_t(), l.get_mpz_t(), C[j][k].get_den_mpz_t());
            b[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)] *= C[j][k].get_num();
        }
    return b;
}

/// B = A W* in Z[t] (degree 4), A and W scaled by their common denominators.
std::array<ZQ, 5> integer_B(const QR (&A)[3], const QR (&W)[3]) {
    const std::array<ZQ, 3> a = integer_monomial(A), w = integer_monomial(W);
    std::array<ZQ, 5> B;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) add_mul_conj(B[static_cast<std::size_t>(i + j)], a[static_cast<std::size_t>(i)], w[static_cast<std::size_t>(j)]);
    return B;
}

}  // namespace

VR constraint12_residual(const QR (&A)[3]) {
    // A1 i A1* - vect(A2 i A0*) of (12), formed in integers over the square of the common denominator l of A's
    // twelve numbers (both terms are quadratic in A): the same vector as over Q, without a gcd an operation
    mpz_class l;
    const std::array<ZQ, 3> a = integer_bernstein(A, l);
    const ZQ& a0 = a[0];
    const ZQ& a1 = a[1];
    const ZQ& a2 = a[2];
    // a1 i a1* = (w^2 + x^2 - y^2 - z^2, 2 (x y + w z), 2 (x z - w y)) for a1 = (w, x, y, z)
    const mpz_class s0 = a1[0] * a1[0] + a1[1] * a1[1] - a1[2] * a1[2] - a1[3] * a1[3];
    const mpz_class s1 = 2 * (a1[1] * a1[2] + a1[0] * a1[3]), s2 = 2 * (a1[1] * a1[3] - a1[0] * a1[2]);
    // a2 i = (-x, w, z, -y), then times a0*
    const ZQ a2i{-a2[1], a2[0], a2[3], -a2[2]};
    ZQ v{0, 0, 0, 0};
    add_mul_conj(v, a2i, a0);
    const mpz_class l2 = l * l;
    VR r(Rational(s0 - v[1], l2), Rational(s1 - v[2], l2), Rational(s2 - v[3], l2));
    r.x.canonicalize();
    r.y.canonicalize();
    r.z.canonicalize();
    return r;
}

Sup_bound sup_rm_ratio(const QR (&A)[3], const QR (&W)[3]) {
    const std::array<ZQ, 5> B = integer_B(A, W);
    std::vector<Rational> P(8), N(9);
    for (int n = 0; n <= 8; ++n) {
        mpz_class p = 0, q = 0;
        for (int i = std::max(0, n - 4); i <= std::min(4, n); ++i) {
            const ZQ& x = B[static_cast<std::size_t>(i)];
            const ZQ& y = B[static_cast<std::size_t>(n - i)];
            q += x[0] * y[0] + x[1] * y[1] + x[2] * y[2] + x[3] * y[3];  // |B|^2
            if (n <= 7 && n - i <= 3) {
                // (B* B')_i, B' = sum (j + 1) B_(j+1) t^j
                const ZQ& z = B[static_cast<std::size_t>(n - i + 1)];
                const long m = n - i + 1;
                p += m * (x[0] * z[1] - x[1] * z[0] - x[2] * z[3] + x[3] * z[2]);
            }
        }
        if (n <= 7) P[static_cast<std::size_t>(n)] = Rational(p);
        N[static_cast<std::size_t>(n)] = Rational(q);
    }
    // both divided by one power of two that brings N's largest coefficient near 1 (exactly: the ratio is
    // the same), so that the subdivision's double filter sees numbers in range
    std::size_t bits = 0;
    for (const Rational& x : N) bits = std::max(bits, mpz_sizeinbase(x.get_num_mpz_t(), 2));
    if (bits > 8) {
        mpz_class two;
        mpz_ui_pow_ui(two.get_mpz_t(), 2, bits - 8);
        const Rational s(1, two);
        for (Rational& x : P) x *= s;
        for (Rational& x : N) x *= s;
    }
    return sup_ratio(Poly(P), Poly(N));
}

bool rm_identity_holds(const QR (&A)[3], const QR (&W)[3]) {
    const std::array<ZQ, 5> B = integer_B(A, W);
    std::array<ZQ, 4> dB;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t k = 0; k < 4; ++k) dB[i][k] = static_cast<long>(i + 1) * B[i + 1][k];
    // (B* B')_i = sum over i + j = n of the i-component of conj(B_i) dB_j:
    // (p* q)_x = p.w q.x - p.x q.w - p.y q.z + p.z q.y
    for (int n = 0; n <= 7; ++n) {
        mpz_class c = 0;
        for (int i = std::max(0, n - 3); i <= std::min(4, n); ++i) {
            const ZQ& p = B[static_cast<std::size_t>(i)];
            const ZQ& q = dB[static_cast<std::size_t>(n - i)];
            c += p[0] * q[1] - p[1] * q[0] - p[2] * q[3] + p[3] * q[2];
        }
        if (c != 0) return false;
    }
    return true;
}

Poly B_norm2(const QR (&A)[3], const QR (&W)[3]) {
    const QPoly B = poly_of(A) * poly_of(W).conj();
    return norm2(B);
}

Poly A_norm2(const QR (&A)[3]) {
    // |A(t)|^2 = sum over i + j = n of a_i . a_j t^n in Z[t], over the square of the common denominator l of A's
    // twelve numbers (integer_monomial): one division a coefficient, where the product of QPolys over Q took a gcd
    // an operation (the same polynomial: the value is exact either way)
    mpz_class l;
    const std::array<ZQ, 3> a = integer_monomial(A, &l);
    const mpz_class l2 = l * l;
    std::vector<Rational> c(5);
    for (int n = 0; n <= 4; ++n) {
        mpz_class v = 0;
        for (int i = std::max(0, n - 2); i <= std::min(2, n); ++i) {
            const ZQ& x = a[static_cast<std::size_t>(i)];
            const ZQ& y = a[static_cast<std::size_t>(n - i)];
            for (std::size_t k = 0; k < 4; ++k) mpz_addmul(v.get_mpz_t(), x[k].get_mpz_t(), y[k].get_mpz_t());
        }
        c[static_cast<std::size_t>(n)] = Rational(v, l2);
        c[static_cast<std::size_t>(n)].canonicalize();
    }
    return Poly(std::move(c));
}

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
        p.evidence =
            "all " + std::to_string(b.size()) + " Bernstein coefficients on [0, 1] are positive (degree " + std::to_string(b.size() - 1) + ")";
        return p;
    }
    return positive_on_unit_interval(rho_polynomial(b));
}

Positivity compact_rho_positive(const mpz_class& k, const Rational& rho0, const Rational& rho1, const Rational& rhof) {
    Positivity p;
    p.method = "bernstein";
    if (rho0 > 0 && rho1 > 0 && rhof > 0) {
        p.positive = true;
        p.evidence = "the three distinct Bernstein coefficients rho_0, rho_1, rho_f = rho_2 = ... = rho_k of (44)-(47) are positive (degree " +
                     k.get_str() + ")";
        return p;
    }
    if (rho0 <= 0 || rhof <= 0) {
        p.evidence =
            rho0 <= 0 ? "rho(0) = rho_0 = " + to_string(rho0) + " is not positive" : "rho(1) = rho_f = " + to_string(rhof) + " is not positive";
        return p;
    }
    p.method = "convex-minimum";
    // rho_1 <= 0 < rho_0, rho_f: g'(u*) = 0 at (1 + u*)^(k-1) = c, c = 1 - rho_1 / rho_f >= 1
    const Rational c = 1 - rho1 / rhof;
    for (unsigned digits = precision::data_predicates; digits <= precision::minimum_last; digits = precision::next(digits)) {
        Interval g;
        {
            const Interval_precision prec(digits);
            Interval K, K1, lc;
            mpfi_set_z(K.backend().data(), k.get_mpz_t());
            K1 = K - Interval(1);
            mpfi_set_q(lc.backend().data(), c.get_mpq_t());
            mpfi_log(lc.backend().data(), lc.backend().data());
            const Interval e1 = lc / K1;  // log(1 + u*)
            Interval one_u, one_u_k;
            mpfi_exp(one_u.backend().data(), e1.backend().data());  // 1 + u*
            const Interval ek = e1 * K;
            mpfi_exp(one_u_k.backend().data(), ek.backend().data());  // (1 + u*)^k
            const Interval u = one_u - Interval(1);
            g = enclose(rho0) + K * enclose(rho1) * u + enclose(rhof) * (one_u_k - Interval(1) - K * u);
        }
        const Uncertain_sign s = Scalar_traits<Interval>::sign(g);
        if (s.certainly_positive() || s.certainly_negative()) {
            p.positive = s.certainly_positive();
            p.evidence = std::string("rho_1 <= 0: the minimum of rho on [0, 1] is ") + (p.positive ? "positive" : "negative") +
                         " (rho / (1 - t)^k is convex in u = t / (1 - t), least where (1 + u)^(k-1) = 1 - rho_1 / rho_f; enclosed)";
            return p;
        }
    }
    p.decided = false;
    p.evidence =
        "undecided: rho_1 <= 0, and the minimum of rho on [0, 1] is not separated from 0 at " + std::to_string(precision::minimum_last) + " digits";
    return p;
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
    // de Casteljau over Z (no gcd per step): with t = p/q and D the common denominator of b, W_j = D b_j,
    // and each level W_j <- (q - p) W_j + p W_j+1 carries one factor q, divided out once at the end
    mpz_class D = 1;
    for (const Rational& x : b) mpz_lcm(D.get_mpz_t(), D.get_mpz_t(), x.get_den_mpz_t());
    std::vector<mpz_class> W(k + 1);
    for (std::size_t j = 0; j <= k; ++j) W[j] = b[j].get_num() * (D / b[j].get_den());
    const mpz_class& p = t.get_num();
    const mpz_class& q = t.get_den();
    const mpz_class qp = q - p;
    for (std::size_t r = 1; r < k; ++r)  // stop one level early: the last two points give rho'
        for (std::size_t j = 0; j + r <= k; ++j) W[j] = qp * W[j] + p * W[j + 1];
    mpz_class Q;  // D q^(k-1): the denominator of the level's points
    mpz_pow_ui(Q.get_mpz_t(), q.get_mpz_t(), static_cast<unsigned long>(k - 1));
    Q *= D;
    value = Rational(qp * W[0] + p * W[1], Q * q);
    value.canonicalize();
    derivative = Rational(mpz_class(static_cast<unsigned long>(k)) * (W[1] - W[0]), Q);
    derivative.canonicalize();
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
template <class Ar> bool subdivide(const Poly& P, const Poly& N, typename Ar::Bound ratio, int max_pieces, Sup_bound& out) {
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
