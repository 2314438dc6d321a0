#include "rmdf/exact/quadratic_tower.hpp"

#include "rmdf/exact/recover.hpp"
#include "rmdf/input/evaluate.hpp"

#include <algorithm>
#include <cmath>

namespace rmdf {

namespace {

thread_local Tower* g_current = nullptr;
thread_local Tower_budget* g_budget = nullptr;

using Mask = Tnum::Mask;
using Terms = std::vector<std::pair<Mask, Rational>>;  // sorted by mask, no zero coefficient

Mask bit(int j) { return Mask(1) << j; }

/// The highest generator a number uses (-1: rational).
int top_of(const Terms& x) {
    Mask m = 0;
    for (const auto& t : x) m |= t.first;
    int j = -1;
    while (m) {
        m >>= 1;
        ++j;
    }
    return j;
}

std::size_t limbs(const Rational& q);

void check_size(const Terms& x) {
    if (x.size() > Tower::max_terms) throw Tower_limit("a number of more than " + std::to_string(Tower::max_terms) + " terms in the tower");
    std::size_t total = 0;
    for (const auto& t : x) total += limbs(t.second);
    if (total > Tower::max_number_limbs)
        throw Tower_limit("a number of more than " + std::to_string(Tower::max_number_limbs * 8 / 1048576) + " MiB in the tower");
}

std::size_t product_work(std::size_t la, std::size_t lb);

Terms add(const Terms& a, const Terms& b, bool subtract) {
    Terms r;
    r.reserve(a.size() + b.size());
    std::size_t i = 0, j = 0, work = 0;
    while (i < a.size() || j < b.size()) {
        if (j == b.size() || (i < a.size() && a[i].first < b[j].first)) {
            work += limbs(a[i].second) / 4 + 8;  // a copy (two allocations)
            r.push_back(a[i++]);
        } else if (i == a.size() || b[j].first < a[i].first) {
            work += limbs(b[j].second) / 4 + 8;
            r.emplace_back(b[j].first, subtract ? Rational(-b[j].second) : b[j].second);
            ++j;
        } else {
            // a rational sum: linear in the sizes over one denominator (integers, the common case),
            // otherwise cross products and the gcd of the normalisation, about what a product costs
            const Rational &x = a[i].second, &y = b[j].second;
            work += mpz_cmp(x.get_den_mpz_t(), y.get_den_mpz_t()) == 0 ? limbs(x) + limbs(y) + 16 : product_work(limbs(x) + 1, limbs(y) + 1);
            Rational c = subtract ? Rational(a[i].second - b[j].second) : Rational(a[i].second + b[j].second);
            if (c != 0) r.emplace_back(a[i].first, std::move(c));
            ++i;
            ++j;
        }
    }
    if (g_current) g_current->spend(work);
    check_size(r);
    return r;
}

/// x = a + b r_L with a, b free of r_L.
void split(const Terms& x, int L, Terms& a, Terms& b) {
    std::size_t work = 0;
    for (const auto& t : x) work += limbs(t.second) / 4 + 8;  // a copy of each term
    if (g_current) g_current->spend(work);
    for (const auto& t : x) {
        if (t.first & bit(L)) b.emplace_back(t.first & ~bit(L), t.second);
        else a.push_back(t);
    }
}

/// b r_L (b uses only generators below L): every mask gains bit L, above all of its bits, so the
/// order is kept.
Terms times_generator(Terms b, int L) {
    for (auto& t : b) t.first |= bit(L);
    return b;
}

/// The size of a rational in limbs (numerator and denominator).
std::size_t limbs(const Rational& q) { return mpz_size(q.get_num_mpz_t()) + mpz_size(q.get_den_mpz_t()); }

/// The work of a rational product of operands of la and lb limbs: it grows with their sizes, la lb
/// limb products while one is small (schoolbook), about (la + lb) log^2 (la + lb) beyond (GMP's
/// subquadratic products and the gcds of the normalisation), plus the product's own overhead
/// (allocation, normalisation): a few terms of huge coefficients cost what many small ones do.
std::size_t product_work(std::size_t la, std::size_t lb) {
    if (std::min(la, lb) <= 64) return la * lb + 16;
    const std::size_t n = la + lb;
    std::size_t lg = 1;
    while ((std::size_t(1) << lg) < n) ++lg;
    return n * lg * lg;
}

Terms scaled(const Terms& x, const Rational& c, const Tower& tw) {
    if (c == 0) return {};
    const std::size_t lc = limbs(c) + 1;
    std::size_t work = 0, largest = 0;
    for (const auto& t : x) {
        const std::size_t l = limbs(t.second) + 1;
        work += product_work(l, lc);
        largest = std::max(largest, l + lc);
    }
    tw.spend(work);
    if (largest > Tower::max_coefficient_limbs)
        throw Tower_limit("a coefficient of more than " + std::to_string(Tower::max_coefficient_limbs * 64) + " bits in the tower");
    Terms r = x;
    for (auto& t : r) t.second *= c;
    return r;
}

Terms mul(const Terms& x, const Terms& y, const Tower& tw);

/// (a + b r)(c + d r) = (ac + bd g) + (ad + bc) r for the highest generator r = sqrt(g) either
/// uses; levels neither uses are skipped (the tower is sparse).
Terms mul(const Terms& x, const Terms& y, const Tower& tw) {
    if (x.empty() || y.empty()) return {};
    if (x.size() == 1 && x[0].first == 0) return scaled(y, x[0].second, tw);
    if (y.size() == 1 && y[0].first == 0) return scaled(x, y[0].second, tw);
    const int L = std::max(top_of(x), top_of(y));
    Terms a, b, c, d;
    split(x, L, a, b);
    split(y, L, c, d);
    Terms lo = mul(a, c, tw);
    if (!b.empty() && !d.empty()) lo = add(lo, mul(mul(b, d, tw), tw.radicand(L).term_list(), tw), false);
    Terms hi;
    if (!d.empty()) hi = mul(a, d, tw);
    if (!b.empty()) hi = add(hi, mul(b, c, tw), false);
    return add(lo, times_generator(std::move(hi), L), false);
}

int sign_of(const Terms& x, const Tower& tw) {
    if (x.empty()) return 0;
    const int L = top_of(x);
    if (L < 0) return sgn(x[0].second);
    Terms a, b;
    split(x, L, a, b);
    const int sa = sign_of(a, tw), sb = sign_of(b, tw);
    if (sb == 0) return sa;
    if (sa == 0) return sb;
    if (sa == sb) return sa;
    // sign(a + b r) = sign(a) sign(a^2 - b^2 g) when a and b differ in sign
    const Terms n = add(mul(a, a, tw), mul(mul(b, b, tw), tw.radicand(L).term_list(), tw), true);
    return sa * sign_of(n, tw);
}

/// 1 / x.  \pre x != 0.
Terms inverse(const Terms& x, const Tower& tw) {
    const int L = top_of(x);
    if (L < 0) return {{0, Rational(1 / x[0].second)}};
    Terms a, b;
    split(x, L, a, b);
    const Terms n = add(mul(a, a, tw), mul(mul(b, b, tw), tw.radicand(L).term_list(), tw), true);
    if (sign_of(n, tw) == 0) {
        // a - b r = 0 (r lies in the field below): x = a + b r = 2a
        return inverse(add(a, a, false), tw);
    }
    // 1 / (a + b r) = (a - b r) / (a^2 - b^2 g)
    const Terms ni = inverse(n, tw);
    return add(mul(a, ni, tw), times_generator(mul(b, ni, tw), L), true);
}

}  // namespace

Tower::Scope::Scope(Tower& t) : saved(g_current) { g_current = &t; }
Tower::Scope::~Scope() { g_current = saved; }

void Tower::spend(std::size_t n) const {
    work_ += n;
    if (g_budget) g_budget->spent_ += n;
    if (work_ > max_work) throw Tower_limit("more than " + std::to_string(max_work) + " limb products of exact arithmetic in the tower");
    if (g_budget && g_budget->spent_ > g_budget->max_)
        throw Tower_limit("more than " + std::to_string(g_budget->max_) + " limb products of exact arithmetic in the towers of this run");
    if (work_ > cap_) throw Tower_limit("more than the slice of the tower's work a first attempt may spend");
}

Tower::Cap::Cap(const Tower& t, unsigned long long slice) : tower(t), saved(t.cap_) {
    t.cap_ = std::min(t.cap_, slice > ~0ull - t.work_ ? ~0ull : t.work_ + slice);
}
Tower::Cap::~Cap() { tower.cap_ = saved; }

Tower_budget::Tower_budget(unsigned long long max_work) : max_(max_work) {}
Tower_budget::Scope::Scope(Tower_budget& b) : saved(g_budget) { g_budget = &b; }
Tower_budget::Scope::~Scope() { g_budget = saved; }
Tower_budget* Tower_budget::current() { return g_budget; }

Tower& Tower::current() {
    if (!g_current) throw std::logic_error("Tnum arithmetic outside a Tower::Scope");
    return *g_current;
}

Tnum::Tnum(int v) {
    if (v != 0) terms_.emplace_back(0, Rational(v));
}
Tnum::Tnum(const Rational& q) {
    if (q != 0) terms_.emplace_back(0, q);
}

int Tnum::level() const { return top_of(terms_) + 1; }

bool Tnum::is_rational() const { return terms_.empty() || (terms_.size() == 1 && terms_[0].first == 0); }

Rational Tnum::rational_value() const {
    if (!is_rational()) throw std::logic_error("Tnum::rational_value of an irrational number");
    return terms_.empty() ? Rational(0) : terms_[0].second;
}

Tnum operator+(const Tnum& a, const Tnum& b) { return Tnum(add(a.terms_, b.terms_, false), 0); }
Tnum operator-(const Tnum& a, const Tnum& b) { return Tnum(add(a.terms_, b.terms_, true), 0); }
Tnum operator*(const Tnum& a, const Tnum& b) { return Tnum(mul(a.terms_, b.terms_, Tower::current()), 0); }
Tnum Tnum::operator-() const {
    Terms r = terms_;
    for (auto& t : r) t.second = -t.second;
    return Tnum(std::move(r), 0);
}
Tnum operator/(const Tnum& a, const Tnum& b) {
    if (b.sign() == 0) throw std::domain_error("Tnum division by zero");
    const Tower& tw = Tower::current();
    return Tnum(mul(a.terms_, inverse(b.terms_, tw), tw), 0);
}

int Tnum::sign() const { return sign_of(terms_, Tower::current()); }

double Tnum::to_double() const {
    const Tower& tw = Tower::current();
    double s = 0;
    for (const auto& t : terms_) {
        double m = t.second.get_d();
        for (int j = 0; j < tw.size(); ++j)
            if (t.first & bit(j)) m *= tw.approx_[static_cast<std::size_t>(j)];
        s += m;
    }
    return s;
}

namespace {
/// The enclosure of terms given enclosures of the generators (gen[j] set where used).
Interval enclose_with(const Terms& c, const std::vector<Interval>& gen) {
    Interval s(0);
    for (const auto& t : c) {
        Interval m = enclose(t.second);
        for (std::size_t j = 0; j < gen.size(); ++j)
            if (t.first & bit(static_cast<int>(j))) m = m * gen[j];
        s = s + m;
    }
    return s;
}
}  // namespace

Interval Tnum::enclosure() const {
    const Tower& tw = Tower::current();
    std::vector<Interval> gen;  // r_j = sqrt(g_j), g_j in terms of r_0 .. r_(j-1)
    for (int j = 0; j < level(); ++j) gen.push_back(Scalar_traits<Interval>::sqrt_nonneg(enclose_with(tw.radicand(j).term_list(), gen)));
    return enclose_with(terms_, gen);
}

Tnum Tnum::sqrt() const {
    Tower& tw = Tower::current();
    const int s = sign();
    if (s < 0) throw std::domain_error("Tnum sqrt of a negative number");
    if (s == 0) return Tnum(0);
    Rational r;
    if (is_rational()) {
        const Rational q = rational_value();
        if (rational_sqrt(q, r)) return Tnum(r);
        // a rational square times an existing rational radicand: sqrt(q) = sqrt(q / g) r_j
        for (int j = 0; j < tw.size(); ++j)
            if (tw.radicand(j).is_rational() && rational_sqrt(Rational(q / tw.radicand(j).rational_value()), r)) return Tnum(Terms{{bit(j), r}}, 0);
    }
    for (int j = 0; j < tw.size(); ++j)
        if ((*this - tw.radicand(j)).sign() == 0) return Tnum(Terms{{bit(j), Rational(1)}}, 0);
    if (tw.size() >= Tower::max_generators) throw Tower_limit("more than " + std::to_string(Tower::max_generators) + " distinct square roots");
    const double a = to_double();
    tw.radicands_.push_back(*this);
    tw.approx_.push_back(std::sqrt(a > 0 ? a : 0.0));
    return Tnum(Terms{{bit(tw.size() - 1), Rational(1)}}, 0);
}

Segment<Tnum> evaluate_tower(const Segment_input& s) {
    struct Ops {
        Tnum number(const Expr_node& n) const { return Tnum(number_value(n)); }
        bool negative(const Tnum& x) const { return x.sign() < 0; }
        Tnum sqrt(const Tnum& x) const { return x.sqrt(); }
        bool zero(const Tnum& x) const { return x.sign() == 0; }
    };
    return evaluate_segment<Tnum>(s, Ops{});
}

}  // namespace rmdf
