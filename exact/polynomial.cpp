#include "rmdf/exact/polynomial.hpp"

#include <algorithm>
#include <stdexcept>

namespace rmdf {

Poly& Poly::operator+=(const Poly& b) {
    if (c_.size() < b.c_.size()) c_.resize(b.c_.size());
    for (std::size_t j = 0; j < b.c_.size(); ++j) c_[j] += b.c_[j];
    trim();
    return *this;
}

Poly operator*(const Poly& a, const Poly& b) {
    if (a.is_zero() || b.is_zero()) return Poly();
    std::vector<Rational> c(a.c_.size() + b.c_.size() - 1);
    for (std::size_t i = 0; i < a.c_.size(); ++i)
        for (std::size_t j = 0; j < b.c_.size(); ++j) c[i + j] += a.c_[i] * b.c_[j];
    return Poly(std::move(c));
}

Poly operator/(const Poly& a, const Poly& b) {
    if (b.degree() != 0) throw std::logic_error("Poly division by a non-constant");
    Poly r = a;
    for (auto& x : r.c_) x /= b.c_[0];
    return r;
}

Poly Poly::derivative() const {
    if (c_.size() <= 1) return Poly();
    std::vector<Rational> d(c_.size() - 1);
    for (std::size_t j = 1; j < c_.size(); ++j) d[j - 1] = c_[j] * static_cast<unsigned long>(j);
    return Poly(std::move(d));
}

Rational Poly::operator()(const Rational& t) const {
    Rational r = 0;
    for (std::size_t j = c_.size(); j-- > 0;) r = r * t + c_[j];
    return r;
}

Interval Poly::operator()(const Interval& t) const {
    Interval r(0);
    for (std::size_t j = c_.size(); j-- > 0;) r = r * t + enclose(c_[j]);
    return r;
}

std::vector<Rational> Poly::bernstein(int n) const {
    // b_k = sum_{j <= k} C(k, j)/C(n, j) a_j
    const int deg = std::max(degree(), 0);
    if (n < deg) n = deg;
    std::vector<Rational> b(static_cast<std::size_t>(n) + 1);
    for (int k = 0; k <= n; ++k) {
        Rational s = 0;
        mpz_class ckj = 1, cnj = 1;  // C(k, j), C(n, j)
        for (int j = 0; j <= std::min(k, degree()); ++j) {
            if (j > 0) {
                ckj = ckj * (k - j + 1) / j;
                cnj = cnj * (n - j + 1) / j;
            }
            s += Rational(ckj, cnj) * c_[static_cast<std::size_t>(j)];
        }
        s.canonicalize();
        b[static_cast<std::size_t>(k)] = s;
    }
    return b;
}

std::size_t Poly::max_bits() const {
    std::size_t m = 0;
    for (const auto& x : c_) m = std::max({m, mpz_sizeinbase(x.get_num_mpz_t(), 2), mpz_sizeinbase(x.get_den_mpz_t(), 2)});
    return m;
}

namespace {

/// Remainder of a by b (b nonzero).
Poly remainder(Poly a, const Poly& b) {
    const int db = b.degree();
    const Rational lead = b.coefficient(db);
    while (!a.is_zero() && a.degree() >= db) {
        const int da = a.degree();
        std::vector<Rational> m(static_cast<std::size_t>(da - db) + 1);
        m.back() = a.coefficient(da) / lead;
        a -= Poly(std::move(m)) * b;
    }
    return a;
}

int sign_changes(const std::vector<Poly>& seq, const Rational& t) {
    int changes = 0, last = 0;
    for (const Poly& p : seq) {
        const int s = sgn(p(t));
        if (s == 0) continue;
        if (last != 0 && s != last) ++changes;
        last = s;
    }
    return changes;
}

}  // namespace

int sturm_roots_in_open_unit_interval(const Poly& p) {
    std::vector<Poly> seq{p, p.derivative()};
    while (!seq.back().is_zero()) {
        Poly r = remainder(seq[seq.size() - 2], seq.back());
        if (r.is_zero()) break;
        // normalise to a monic-like form to keep sizes down (positive factor keeps the signs)
        const Rational lead = abs(r.coefficient(r.degree()));
        seq.push_back(-(r / Poly(lead)));
        if (seq.back().max_bits() > max_exact_bits)
            throw Exact_limit("the Sturm sequence of a degree-" + std::to_string(p.degree()) + " polynomial exceeded " +
                              std::to_string(max_exact_bits) + " bits per coefficient");
    }
    return sign_changes(seq, 0) - sign_changes(seq, 1);
}

Positivity positive_on_unit_interval(const Poly& p) {
    Positivity r;
    if (p.is_zero()) {
        r.method = "exact";
        r.evidence = "the polynomial is identically zero";
        return r;
    }
    const std::vector<Rational> b = p.bernstein();
    if (std::all_of(b.begin(), b.end(), [](const Rational& x) { return x > 0; })) {
        r.positive = true;
        r.method = "bernstein";
        r.evidence = "all " + std::to_string(b.size()) + " Bernstein coefficients on [0, 1] are positive (degree " + std::to_string(p.degree()) + ")";
        return r;
    }
    r.method = "sturm";
    const Rational p0 = p(Rational(0)), p1 = p(Rational(1));
    if (p0 <= 0 || p1 <= 0) {
        r.evidence = p0 <= 0 ? "p(0) = " + to_string(p0) + " is not positive" : "p(1) = " + to_string(p1) + " is not positive";
        return r;
    }
    int n = 0;
    try {
        n = sturm_roots_in_open_unit_interval(p);
    } catch (const Exact_limit& e) {
        r.decided = false;
        r.evidence = std::string("undecided: p(0) > 0, p(1) > 0, some Bernstein coefficient is not positive, and ") + e.what();
        return r;
    }
    r.positive = n == 0;
    r.evidence = "p(0) > 0, p(1) > 0 and the Sturm sequence has " + std::to_string(n) + " distinct roots in (0, 1)";
    return r;
}

QPoly bernstein_quadratic(const Quat<Rational> (&A)[3]) {
    const Poly t = Poly::t();
    const Poly s = Poly(1) - t;
    const Poly b0 = s * s, b1 = Poly(2) * s * t, b2 = t * t;
    QPoly r;
    for (int c = 0; c < 4; ++c) r[c] = b0 * Poly(A[0][c]) + b1 * Poly(A[1][c]) + b2 * Poly(A[2][c]);
    return r;
}

std::string to_string(const Rational& q) {
    if (q.get_den() == 1) return q.get_num().get_str();
    return q.get_num().get_str() + "/" + q.get_den().get_str();
}

}  // namespace rmdf
