#include "rmdf/exact/recover.hpp"

#include <utility>
#include <vector>

namespace rmdf {

bool monic_sqrt(const Poly& p, Poly& m) {
    const int d = p.degree();
    if (d < 0 || d % 2 || p.coefficient(d) != 1) return false;
    const int h = d / 2;
    std::vector<Rational> c(static_cast<std::size_t>(h) + 1);
    c[static_cast<std::size_t>(h)] = 1;
    // match the coefficients of t^(d-1) .. t^h of m^2 to those of p
    for (int k = h - 1; k >= 0; --k) {
        Rational s = 0;
        for (int i = k + 1; i <= h; ++i) {
            const int j = h + k - i;  // c_i c_j contributes to t^(h + k)
            if (j >= k + 1 && j <= h) s += c[static_cast<std::size_t>(i)] * c[static_cast<std::size_t>(j)];
        }
        c[static_cast<std::size_t>(k)] = (p.coefficient(h + k) - s) / 2;
    }
    m = Poly(c);
    return (m * m - p).is_zero();
}

bool rational_sqrt(const Rational& x, Rational& s) {
    if (x < 0) return false;
    const mpz_class& n = x.get_num();
    const mpz_class& d = x.get_den();
    if (!mpz_perfect_square_p(n.get_mpz_t()) || !mpz_perfect_square_p(d.get_mpz_t())) return false;
    mpz_class rn, rd;
    mpz_sqrt(rn.get_mpz_t(), n.get_mpz_t());
    mpz_sqrt(rd.get_mpz_t(), d.get_mpz_t());
    s = Rational(rn, rd);
    s.canonicalize();
    return true;
}

Vec3<Poly> quartic_from_control_points(const VR (&p)[5]) {
    Vec3<Poly> r;
    const Poly t = Poly::t(), s = Poly(1) - t;
    const int binom[5] = {1, 4, 6, 4, 1};
    for (int k = 0; k < 5; ++k) {
        Poly b = Poly(binom[k]);
        for (int a = 0; a < 4 - k; ++a) b = b * s;
        for (int a = 0; a < k; ++a) b = b * t;
        r.x += b * Poly(p[k].x);
        r.y += b * Poly(p[k].y);
        r.z += b * Poly(p[k].z);
    }
    return r;
}

void control_points_of(const QR (&A)[3], VR (&p)[5]) {
    const VR i(1, 0, 0);
    p[0] = sandwich(A[0], i);
    p[1] = sandwich2(A[0], i, A[1]) / Rational(2);
    p[2] = (sandwich2(A[0], i, A[2]) + Rational(4) * sandwich(A[1], i)) / Rational(6);
    p[3] = sandwich2(A[1], i, A[2]) / Rational(2);
    p[4] = sandwich(A[2], i);
}

namespace {

// ---- Q(i) and Q(i)[t], only what the recovery needs

struct Gauss {
    Rational re, im;
    bool zero() const { return re == 0 && im == 0; }
};
Gauss operator*(const Gauss& a, const Gauss& b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }
Gauss operator-(const Gauss& a, const Gauss& b) { return {a.re - b.re, a.im - b.im}; }
Gauss inverse(const Gauss& a) {
    const Rational n = a.re * a.re + a.im * a.im;
    return {a.re / n, -a.im / n};
}

/// sum c[j] t^j over Q(i); no trailing zero coefficient.
using GPoly = std::vector<Gauss>;

void trim(GPoly& p) {
    while (!p.empty() && p.back().zero()) p.pop_back();
}
int degree(const GPoly& p) { return static_cast<int>(p.size()) - 1; }

GPoly gauss(const Poly& re, const Poly& im) {
    GPoly p(static_cast<std::size_t>(std::max(re.degree(), im.degree()) + 1));
    for (std::size_t j = 0; j < p.size(); ++j) p[j] = {re.coefficient(static_cast<int>(j)), im.coefficient(static_cast<int>(j))};
    trim(p);
    return p;
}
Poly real_part(const GPoly& p) {
    std::vector<Rational> c;
    for (const Gauss& g : p) c.push_back(g.re);
    return Poly(c);
}
Poly imag_part(const GPoly& p) {
    std::vector<Rational> c;
    for (const Gauss& g : p) c.push_back(g.im);
    return Poly(c);
}
GPoly scaled(GPoly p, const Gauss& s) {
    for (Gauss& g : p) g = g * s;
    trim(p);
    return p;
}

/// a = q b + rem with deg rem < deg b.  \pre b nonzero.
void divide(GPoly a, const GPoly& b, GPoly& q, GPoly& rem) {
    const Gauss inv = inverse(b.back());
    q.assign(a.size() >= b.size() ? a.size() - b.size() + 1 : 0, Gauss{});
    while (!a.empty() && a.size() >= b.size()) {
        const std::size_t shift = a.size() - b.size();
        const Gauss f = a.back() * inv;
        q[shift] = f;
        for (std::size_t j = 0; j < b.size(); ++j) a[shift + j] = a[shift + j] - f * b[j];
        a.pop_back();  // its coefficient is now exactly zero
        trim(a);
    }
    trim(q);
    rem = std::move(a);
}

GPoly monic(const GPoly& p) { return scaled(p, inverse(p.back())); }

/// Monic gcd by Euclid's algorithm (degrees <= 4 here).
GPoly gcd(GPoly a, GPoly b) {
    while (!b.empty()) {
        GPoly q, r;
        divide(a, b, q, r);
        a = std::move(b);
        b = std::move(r);
    }
    return a.empty() ? a : monic(a);
}

/// Bernstein coefficients on [0, 1] of a polynomial of degree <= 2.
void bernstein2(const Poly& p, Rational (&b)[3]) {
    const Rational c0 = p.coefficient(0), c1 = p.coefficient(1), c2 = p.coefficient(2);
    b[0] = c0;
    b[1] = c0 + c1 / 2;
    b[2] = c0 + c1 + c2;
}

}  // namespace

Preimage recover_preimage(const Vec3<Poly>& r) {
    Preimage out;
    const Poly N = norm2(r);
    const Rational L = N.coefficient(N.degree());
    Poly m;
    if (!monic_sqrt(N / Poly(L), m)) {
        out.status = Preimage::Status::not_p_curve;
        out.reason = "|r(t)|^2 (degree " + std::to_string(N.degree()) +
                     ") is not the square of a polynomial, so r is not a P curve and no quaternion polynomial A gives r = A i A*";
        return out;
    }
    if (m.degree() % 2) {
        out.status = Preimage::Status::not_p_curve;
        out.reason = "|r(t)| has odd degree " + std::to_string(m.degree()) + ", but |A(t)|^2 has even degree for every A";
        return out;
    }
    Rational s;
    if (!rational_sqrt(L, s)) {
        out.reason = "|r(t)| = sqrt(" + to_string(L) +
                     ") m(t) with a leading factor that is not a rational square, so every A "
                     "with A i A* = r has irrational coefficients (an algebraic extension this version does not build)";
        return out;
    }
    out.sigma = Poly(s) * m;  // |r| = |A|^2 has a positive leading coefficient
    const Poly alpha = (out.sigma + r.x) / Poly(2), beta = (out.sigma - r.x) / Poly(2);
    const GPoly ab = gauss(-r.z / Poly(2), r.y / Poly(2));
    if (alpha.is_zero() || beta.is_zero() || ab.empty()) {
        out.reason =
            "r(t) is a multiple of a constant vector (|a|^2, |b|^2 or a b vanishes identically), and then A is not "
            "determined by r up to the factor e^(i theta); the audit needs the coefficients A";
        return out;
    }
    const GPoly ga = gauss(alpha, Poly());
    const GPoly g = gcd(ab, ga);
    if (2 * degree(g) != alpha.degree()) {
        out.reason = "gcd(a b, |a|^2) has degree " + std::to_string(degree(g)) + ", not deg|a|^2 / 2 = " + std::to_string(alpha.degree() / 2) +
                     ": r(t) has more than one quaternion preimage up to e^(i theta) "
                     "(a root of a coincides with a conjugate root of b); the audit needs the coefficients A";
        return out;
    }
    const Rational La = alpha.coefficient(alpha.degree());
    GPoly h, rem;
    divide(ab, g, h, rem);
    if (!rem.empty()) {
        out.reason = "gcd(a b, |a|^2) does not divide a b";
        return out;
    }
    // a = La g, b = h: then a b = La (a b)_r, |a|^2 = La^2 |g|^2 and the check below confirms A i A* = La r
    const GPoly a = scaled(g, {La, 0});
    Rational ar[3], ai[3], br[3], bi[3];
    bernstein2(real_part(a), ar);
    bernstein2(imag_part(a), ai);
    bernstein2(real_part(h), br);
    bernstein2(imag_part(h), bi);
    if (degree(a) > 2 || degree(h) > 2) {
        out.reason = "the recovered factors have degree above 2";
        return out;
    }
    for (int k = 0; k < 3; ++k) out.A[k] = QR(ar[k], ai[k], br[k], bi[k]);  // A = a + b j, b j = Re b j + Im b k
    out.scale = La;
    // the proof of the recovery: A i A* == La r, exactly in Q[t]
    const QPoly Ap = bernstein_quadratic(out.A);
    const Vec3<Poly> back = (Ap * QPoly::pure(Vec3<Poly>(Poly(1), Poly(), Poly())) * Ap.conj()).vect();
    const Vec3<Poly> diff = back - Vec3<Poly>(Poly(La) * r.x, Poly(La) * r.y, Poly(La) * r.z);
    if (!diff.x.is_zero() || !diff.y.is_zero() || !diff.z.is_zero()) {
        out.reason = "a b and |a|^2 share an extra factor: the candidate A does not reproduce r";
        return out;
    }
    if (norm2(out.A[0]) == 0 || norm2(out.A[2]) == 0) {
        // (not reached: A(0) = 0 makes t a common factor of a and b, so the gcd above has an extra root)
        out.reason = "r(0) = 0 or r(1) = 0: the frame (13) is undefined at an end";
        return out;
    }
    out.status = Preimage::Status::found;
    return out;
}

}  // namespace rmdf
