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
    if (n <= 64 && !c_.empty()) {
        // over Z: a_j = A_j / D (one denominator), C(k, j)/C(n, j) = W_kj / L with L = lcm_j C(n, j), so
        // b_k = (sum_j W_kj A_j) / (L D), one canonicalization a coefficient (the same rationals)
        mpz_class D = 1, L = 1;
        for (const Rational& x : c_) mpz_lcm(D.get_mpz_t(), D.get_mpz_t(), x.get_den_mpz_t());
        std::vector<mpz_class> A(c_.size()), cn(static_cast<std::size_t>(n) + 1);
        for (std::size_t j = 0; j < c_.size(); ++j) A[j] = D / c_[j].get_den() * c_[j].get_num();
        for (int j = 0; j <= n; ++j) {
            mpz_bin_uiui(cn[static_cast<std::size_t>(j)].get_mpz_t(), static_cast<unsigned long>(n), static_cast<unsigned long>(j));
            mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), cn[static_cast<std::size_t>(j)].get_mpz_t());
        }
        const mpz_class LD = L * D;
        std::vector<Rational> b(static_cast<std::size_t>(n) + 1);
        mpz_class s, ckj, w;
        for (int k = 0; k <= n; ++k) {
            s = 0;
            for (int j = 0; j <= std::min(k, deg); ++j) {
                mpz_bin_uiui(ckj.get_mpz_t(), static_cast<unsigned long>(k), static_cast<unsigned long>(j));
                w = L / cn[static_cast<std::size_t>(j)] * ckj;
                mpz_addmul(s.get_mpz_t(), w.get_mpz_t(), A[static_cast<std::size_t>(j)].get_mpz_t());
            }
            Rational& r = b[static_cast<std::size_t>(k)];
            r = Rational(s, LD);
            r.canonicalize();
        }
        return b;
    }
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

Subdivision subdivide_bernstein(const std::vector<Rational>& b) {
    // integer coefficients (one positive common denominator: the signs are those of b); de Casteljau at
    // t = 1/2 with sums instead of means, each piece's coefficients then share the factor 2^n
    const std::size_t n = b.size() - 1;
    mpz_class l = 1;
    for (const Rational& x : b) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den_mpz_t());
    struct Piece {
        std::vector<mpz_class> c;
        unsigned long depth;
        mpz_class index;  ///< the piece [index / 2^depth, (index + 1) / 2^depth] (past 2^64 at depth 64)
    };
    std::vector<Piece> stack(1);
    for (const Rational& x : b) stack[0].c.push_back(l / x.get_den() * x.get_num());
    stack[0].depth = 0;
    stack[0].index = 0;
    Subdivision out;
    unsigned long pieces = 0, deepest = 0;
    double work = 0;  // word operations so far
    auto at = [](const Piece& q, bool right) {
        Rational t(mpz_class(q.index + (right ? 1 : 0)), mpz_class(1) << q.depth);
        t.canonicalize();
        return "t = " + to_string(t);
    };
    while (!stack.empty()) {
        Piece q = std::move(stack.back());
        stack.pop_back();
        if (sgn(q.c.front()) <= 0 || sgn(q.c.back()) <= 0) {  // a value of p at an end of the piece
            out.outcome = Subdivision::not_positive;
            out.evidence = "p(" + at(q, sgn(q.c.front()) > 0) + ") <= 0 (found by a subdivision at midpoints)";
            return out;
        }
        if (std::all_of(q.c.begin(), q.c.end(), [](const mpz_class& x) { return sgn(x) > 0; })) {
            ++pieces;
            deepest = std::max(deepest, q.depth);
            continue;
        }
        std::size_t bits = 0;
        for (const mpz_class& x : q.c) bits = std::max(bits, mpz_sizeinbase(x.get_mpz_t(), 2));
        work += static_cast<double>(n * n) * static_cast<double>(bits / 64 + 1);
        if (q.depth >= max_subdivision_depth || bits > max_subdivision_bits || work > max_subdivision_work) {
            out.evidence = "a subdivision at midpoints stopped at its bound (depth " + std::to_string(q.depth) + ", " + std::to_string(bits) +
                           "-bit coefficients, docs/trusted-base.md)";
            return out;
        }
        // strip the common power of 2 (a positive factor), then split
        mp_bitcnt_t twos = ~mp_bitcnt_t(0);
        for (const mpz_class& x : q.c)
            if (sgn(x) != 0) twos = std::min(twos, mpz_scan1(x.get_mpz_t(), 0));
        if (twos != ~mp_bitcnt_t(0) && twos > 0)
            for (mpz_class& x : q.c) mpz_tdiv_q_2exp(x.get_mpz_t(), x.get_mpz_t(), twos);
        Piece left{std::vector<mpz_class>(n + 1), q.depth + 1, mpz_class(2 * q.index)};
        Piece right{std::vector<mpz_class>(n + 1), q.depth + 1, mpz_class(2 * q.index + 1)};
        std::vector<mpz_class>& w = q.c;  // row r of the triangle (scale 2^r) in place
        for (std::size_t r = 0;; ++r) {
            left.c[r] = w[0] << static_cast<mp_bitcnt_t>(n - r);  // scale 2^n
            right.c[n - r] = w[n - r] << static_cast<mp_bitcnt_t>(n - r);
            if (r == n) break;
            for (std::size_t j = 0; j + r < n; ++j) w[j] += w[j + 1];
        }
        stack.push_back(std::move(right));
        stack.push_back(std::move(left));
    }
    out.outcome = Subdivision::positive;
    out.evidence = "a subdivision at midpoints into " + std::to_string(pieces) + " pieces (depth up to " + std::to_string(deepest) +
                   ") has all Bernstein coefficients positive on every piece";
    return out;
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
        // the coefficients of the sequence outgrow the bound (long coefficients, e.g. data within 1e-300
        // of a pole): subdivide the Bernstein form instead, whose coefficients grow by a few bits a level
        const std::string known = std::string("p(0) > 0, p(1) > 0, some Bernstein coefficient is not positive, ") + e.what();
        const Subdivision sd = subdivide_bernstein(b);
        if (sd.outcome == Subdivision::undecided) {
            r.decided = false;
            r.evidence = "undecided: " + known + ", and " + sd.evidence;
            return r;
        }
        r.method = "bernstein-subdivision";
        r.positive = sd.outcome == Subdivision::positive;
        r.evidence = known + "; " + sd.evidence;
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
