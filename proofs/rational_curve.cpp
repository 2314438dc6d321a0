#include "rmdf/proofs/rational_curve.hpp"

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

// ---- Exact_rho

Rational Exact_rho::coefficient(const mpz_class& j) const {
    if (!compact()) return general[j.get_ui()];
    return j == 0 ? rho0 : (j == 1 ? rho1 : rhof);
}

Rational Exact_rho::derivative0() const { return Rational(degree()) * (coefficient(1) - coefficient(0)); }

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
    return compact_rho_positive(k, rho0, rho1, rhof);
}

std::vector<Rational> Exact_rho::bernstein() const {
    if (!compact()) return general;
    if (!k.fits_ulong_p() || k.get_ui() > max_listed_degree) throw std::length_error("rho has too high a degree to list its coefficients");
    std::vector<Rational> b(k.get_ui() + 1, rhof);
    b[0] = rho0;
    b[1] = rho1;
    return b;
}

namespace {
/// A quadratic in Bernstein form at t, and its derivative (the ends without arithmetic).
QR bernstein_at(const QR (&C)[3], const Rational& t) {
    if (t == 0) return C[0];
    if (t == 1) return C[2];
    const Rational u = 1 - t, uu = u * u, ut2 = 2 * u * t, tt = t * t;
    QR x;
    for (int k = 0; k < 4; ++k) x[k] = uu * C[0][k] + ut2 * C[1][k] + tt * C[2][k];
    return x;
}
QR bernstein_derivative_at(const QR (&C)[3], const Rational& t) {
    if (t == 0) return Rational(2) * (C[1] - C[0]);
    if (t == 1) return Rational(2) * (C[2] - C[1]);
    return Rational(2 * (1 - t)) * (C[1] - C[0]) + Rational(2 * t) * (C[2] - C[1]);
}

/// The standard-frame polar vector and its derivative at t: o = r/|A|^2 with r = A i A*
/// (evaluated at the point: no polynomial is formed).
void polar_std(const Rational_curve& c, const Rational& t, VR& o, VR& d_o) {
    polar_and_derivative(bernstein_at(c.A, t), bernstein_derivative_at(c.A, t), o, d_o);  // o' = r'/|A|^2 - r (|A|^2)'/|A|^4, in integers
}

Vec3<Interval> enc(const VR& v) { return {enclose(v.x), enclose(v.y), enclose(v.z)}; }
}  // namespace

namespace {
/// The frame (13) in the user's coordinates, R(q) R(B) = R(q B): the columns of R(q B), formed once in integers;
/// A = A(t), A'(t) for the caller's position and velocity.
Rational_jet frame_at(const Rational_curve& c, const Rational& t, QR& A, QR& dA) {
    A = bernstein_at(c.A, t);
    dA = bernstein_derivative_at(c.A, t);
    VR F[3];
    rotation_columns({c.q, A, bernstein_at(c.W, t).conj()}, F);  // (R(q B), B = A W*, the product formed over Z)
    Rational_jet r;
    r.o = F[0];
    r.u = F[1];
    r.v = F[2];
    return r;
}
}  // namespace

Rational_jet evaluate(const Rational_curve& c, const Rational& t) {
    QR A, dA;
    Rational_jet r = frame_at(c, t, A, dA);
    Rational rho, drho;
    r.has_position = c.rho.exact_at(t, rho, drho);
    // R(q) (rho o) and R(q) (rho' o + rho o'), o = A i A* / |A|^2, over Z
    if (r.has_position) position_and_velocity(c.q, A, dA, rho, drho, r.position, r.velocity);
    return r;
}

Rational_jet evaluate_frame(const Rational_curve& c, const Rational& t) {
    QR A, dA;
    Rational_jet r = frame_at(c, t, A, dA);
    r.has_position = false;
    return r;
}

void enclose_position(const Rational_curve& c, const Rational& t, Vec3<Interval>& position, Vec3<Interval>& velocity) {
    VR o_std, do_std;
    polar_std(c, t, o_std, do_std);
    Interval rho, drho;
    c.rho.enclose_at(enclose(t), rho, drho);
    // rotate the standard-frame vectors exactly, then scale by the enclosures of rho, rho'
    const VR o = rotate(c.q, o_std), d_o = rotate(c.q, do_std);
    position = rho * enc(o);
    velocity = drho * enc(o) + rho * enc(d_o);
}

}  // namespace rmdf
