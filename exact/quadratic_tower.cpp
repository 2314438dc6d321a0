#include "rmdf/exact/quadratic_tower.hpp"

#include "rmdf/exact/recover.hpp"

#include <cmath>

namespace rmdf {

namespace {

thread_local Tower* g_current = nullptr;

using Coords = std::vector<Rational>;

Coords lift(const Coords& a, std::size_t n) {
    Coords r = a;
    r.resize(n);
    return r;
}

Coords add(const Coords& a, const Coords& b, bool subtract) {
    Coords r = lift(a, std::max(a.size(), b.size()));
    for (std::size_t j = 0; j < b.size(); ++j) r[j] = subtract ? Rational(r[j] - b[j]) : Rational(r[j] + b[j]);
    return r;
}

int level_of(std::size_t n) {
    int l = 0;
    while ((std::size_t(1) << l) < n) ++l;
    return l;
}

Coords mul(const Coords& a, const Coords& b, const Tower& tw);

/// (a + b r)(c + d r) = (ac + bd g) + (ad + bc) r at level L (sizes 2^L).
Coords mul_level(const Coords& x, const Coords& y, int L, const Tower& tw) {
    if (L == 0) return Coords{x[0] * y[0]};
    const std::size_t h = std::size_t(1) << (L - 1);
    const Coords a(x.begin(), x.begin() + static_cast<long>(h)), b(x.begin() + static_cast<long>(h), x.end());
    const Coords c(y.begin(), y.begin() + static_cast<long>(h)), d(y.begin() + static_cast<long>(h), y.end());
    const Coords g = lift(tw.radicand(L - 1).coordinates(), h);
    const Coords ac = mul_level(a, c, L - 1, tw), bd = mul_level(b, d, L - 1, tw);
    const Coords ad = mul_level(a, d, L - 1, tw), bc = mul_level(b, c, L - 1, tw);
    const Coords lo = add(ac, mul_level(bd, g, L - 1, tw), false), hi = add(ad, bc, false);
    Coords r = lo;
    r.insert(r.end(), hi.begin(), hi.end());
    return r;
}

Coords mul(const Coords& a, const Coords& b, const Tower& tw) {
    const int L = level_of(std::max(a.size(), b.size()));
    const std::size_t n = std::size_t(1) << L;
    return mul_level(lift(a, n), lift(b, n), L, tw);
}

bool all_zero(const Coords& a) {
    for (const Rational& x : a)
        if (x != 0) return false;
    return true;
}

int sign_level(const Coords& x, int L, const Tower& tw) {
    if (L == 0) return sgn(x[0]);
    const std::size_t h = std::size_t(1) << (L - 1);
    const Coords a(x.begin(), x.begin() + static_cast<long>(h)), b(x.begin() + static_cast<long>(h), x.end());
    const int sa = sign_level(a, L - 1, tw), sb = sign_level(b, L - 1, tw);
    if (sb == 0) return sa;
    if (sa == 0) return sb;
    if (sa == sb) return sa;
    // sign(a + b r) = sign(a) sign(a^2 - b^2 g) when a and b differ in sign
    const Coords g = lift(tw.radicand(L - 1).coordinates(), h);
    const Coords n = add(mul_level(a, a, L - 1, tw), mul_level(mul_level(b, b, L - 1, tw), g, L - 1, tw), true);
    return sa * sign_level(n, L - 1, tw);
}

/// 1 / x at level L.  \pre x != 0.
Coords inverse_level(const Coords& x, int L, const Tower& tw) {
    if (L == 0) return Coords{1 / x[0]};
    const std::size_t h = std::size_t(1) << (L - 1);
    const Coords a(x.begin(), x.begin() + static_cast<long>(h)), b(x.begin() + static_cast<long>(h), x.end());
    if (all_zero(b)) return lift(inverse_level(a, L - 1, tw), 2 * h);
    const Coords g = lift(tw.radicand(L - 1).coordinates(), h);
    const Coords n = add(mul_level(a, a, L - 1, tw), mul_level(mul_level(b, b, L - 1, tw), g, L - 1, tw), true);
    if (sign_level(n, L - 1, tw) == 0) {
        // a - b r = 0 (r lies in the field below): x = a + b r = 2a
        return lift(inverse_level(add(a, a, false), L - 1, tw), 2 * h);
    }
    // 1 / (a + b r) = (a - b r) / (a^2 - b^2 g)
    const Coords ni = inverse_level(n, L - 1, tw);
    Coords r = mul_level(a, ni, L - 1, tw);
    Coords nb = mul_level(b, ni, L - 1, tw);
    for (Rational& q : nb) q = -q;
    r.insert(r.end(), nb.begin(), nb.end());
    return r;
}

}  // namespace

Tower::Scope::Scope(Tower& t) : saved(g_current) { g_current = &t; }
Tower::Scope::~Scope() { g_current = saved; }

Tower& Tower::current() {
    if (!g_current) throw std::logic_error("Tnum arithmetic outside a Tower::Scope");
    return *g_current;
}

int Tnum::level() const { return level_of(c_.size()); }

bool Tnum::is_rational() const {
    for (std::size_t j = 1; j < c_.size(); ++j)
        if (c_[j] != 0) return false;
    return true;
}

Tnum operator+(const Tnum& a, const Tnum& b) { return Tnum(add(a.c_, b.c_, false)); }
Tnum operator-(const Tnum& a, const Tnum& b) { return Tnum(add(a.c_, b.c_, true)); }
Tnum operator*(const Tnum& a, const Tnum& b) { return Tnum(mul(a.c_, b.c_, Tower::current())); }
Tnum Tnum::operator-() const {
    Coords r = c_;
    for (Rational& q : r) q = -q;
    return Tnum(std::move(r));
}
Tnum operator/(const Tnum& a, const Tnum& b) {
    if (b.sign() == 0) throw std::domain_error("Tnum division by zero");
    const Tower& tw = Tower::current();
    const int L = b.level();
    return a * Tnum(inverse_level(lift(b.c_, std::size_t(1) << L), L, tw));
}

int Tnum::sign() const {
    const int L = level();
    return sign_level(lift(c_, std::size_t(1) << L), L, Tower::current());
}

double Tnum::to_double() const {
    const Tower& tw = Tower::current();
    double s = 0;
    for (std::size_t j = 0; j < c_.size(); ++j) {
        double m = c_[j].get_d();
        for (int b = 0; (std::size_t(1) << b) <= j; ++b)
            if (j & (std::size_t(1) << b)) m *= tw.approx_[static_cast<std::size_t>(b)];
        s += m;
    }
    return s;
}

namespace {
/// The enclosure of coordinates c given enclosures of the generators they use.
Interval enclose_with(const Coords& c, const std::vector<Interval>& gen) {
    Interval s(0);
    for (std::size_t j = 0; j < c.size(); ++j) {
        if (c[j] == 0) continue;
        Interval m = enclose(c[j]);
        for (int b = 0; (std::size_t(1) << b) <= j; ++b)
            if (j & (std::size_t(1) << b)) m = m * gen[static_cast<std::size_t>(b)];
        s = s + m;
    }
    return s;
}
}  // namespace

Interval Tnum::enclosure() const {
    const Tower& tw = Tower::current();
    std::vector<Interval> gen;  // r_j = sqrt(g_j), g_j in terms of r_0 .. r_(j-1)
    for (int j = 0; j < level(); ++j) gen.push_back(Scalar_traits<Interval>::sqrt_nonneg(enclose_with(tw.radicand(j).c_, gen)));
    return enclose_with(c_, gen);
}

Tnum Tnum::sqrt() const {
    Tower& tw = Tower::current();
    const int s = sign();
    if (s < 0) throw std::domain_error("Tnum sqrt of a negative number");
    if (s == 0) return Tnum(0);
    Rational r;
    if (is_rational()) {
        if (rational_sqrt(c_[0], r)) return Tnum(r);
        // a rational square times an existing rational radicand: sqrt(q) = sqrt(q / g) r_j
        for (int j = 0; j < tw.size(); ++j)
            if (tw.radicand(j).is_rational() && rational_sqrt(Rational(c_[0] / tw.radicand(j).c_[0]), r)) {
                Coords e(std::size_t(1) << (j + 1));
                e[std::size_t(1) << j] = r;
                return Tnum(std::move(e));
            }
    }
    for (int j = 0; j < tw.size(); ++j)
        if ((*this - tw.radicand(j)).sign() == 0) {
            Coords e(std::size_t(1) << (j + 1));
            e[std::size_t(1) << j] = 1;
            return Tnum(std::move(e));
        }
    if (tw.size() >= Tower::max_generators)
        throw Tower_limit("more than " + std::to_string(Tower::max_generators) + " distinct square roots");
    const double a = to_double();
    tw.radicands_.push_back(*this);
    tw.approx_.push_back(std::sqrt(a > 0 ? a : 0.0));
    Coords e(std::size_t(1) << tw.size());
    e[std::size_t(1) << (tw.size() - 1)] = 1;
    return Tnum(std::move(e));
}

Segment<Tnum> evaluate_tower(const Segment_input& s) {
    Segment<Tnum> out;
    Vec3<Tnum>* dst[] = {&out.p_i, &out.u_i, &out.v_i, &out.p_f, &out.u_f, &out.v_f, &out.t_i};
    for (int n = 0; n < 7; ++n)
        for (int c = 0; c < 3; ++c) {
            const std::string f = std::string(Segment_input::field_names[n]) + "[" + std::to_string(c) + "]";
            const Expr& e = s.field(n)[static_cast<std::size_t>(c)];
            (*dst[n])[c] = e.evaluate<Tnum>(
                [&](const Expr_node& node) { return Tnum(number_value(node)); },
                [&](const Tnum& x) {
                    if (x.sign() < 0) throw Input_error(f, "square root of a negative number in \"" + e.text() + "\"");
                    return x.sqrt();
                },
                [](const Tnum& x) { return x.sign() == 0; }, f);
        }
    return out;
}

}  // namespace rmdf
