#include "rmdf/exact/lazy.hpp"
#include "rmdf/exact/precision.hpp"

#include "rmdf/input/evaluate.hpp"
#include "rmdf/input/exact_input.hpp"

#include <cmath>
#include <unordered_map>

namespace rmdf {

namespace {

enum class Op : unsigned char { leaf, add, sub, mul, div, neg, sqrt };

/// An enclosure in doubles, [lo, hi], each operation rounded outward by one ulp on either side
/// (round-to-nearest is within half an ulp): the filter before any MPFI enclosure.  [-inf, inf] when
/// nothing is known (an overflow, a division by an interval holding 0).
struct Dint {
    double lo = -HUGE_VAL, hi = HUGE_VAL;
    bool known() const { return lo > -HUGE_VAL || hi < HUGE_VAL; }
    static Dint whole() { return {}; }
    static Dint outward(double l, double h) {
        if (std::isnan(l) || std::isnan(h)) return whole();
        return {std::nextafter(l, -HUGE_VAL), std::nextafter(h, HUGE_VAL)};
    }
    static Dint of(const Rational& q) {
        // mpq_get_d truncates toward zero: q lies between it and the next double away from zero
        const double d = mpq_get_d(q.get_mpq_t());
        if (!std::isfinite(d)) return whole();
        const int s = sgn(q);
        if (s == 0) return {0, 0};
        return s > 0 ? Dint{d, std::nextafter(d, HUGE_VAL)} : Dint{std::nextafter(d, -HUGE_VAL), d};
    }
    friend Dint operator+(const Dint& a, const Dint& b) { return outward(a.lo + b.lo, a.hi + b.hi); }
    friend Dint operator-(const Dint& a, const Dint& b) { return outward(a.lo - b.hi, a.hi - b.lo); }
    friend Dint operator*(const Dint& a, const Dint& b) {
        const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
        for (double x : p)
            if (std::isnan(x)) return whole();  // (0 * inf)
        return outward(std::min(std::min(p[0], p[1]), std::min(p[2], p[3])), std::max(std::max(p[0], p[1]), std::max(p[2], p[3])));
    }
    friend Dint operator/(const Dint& a, const Dint& b) {
        if (!(b.lo > 0 || b.hi < 0)) return whole();
        const double p[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
        for (double x : p)
            if (std::isnan(x)) return whole();
        return outward(std::min(std::min(p[0], p[1]), std::min(p[2], p[3])), std::max(std::max(p[0], p[1]), std::max(p[2], p[3])));
    }
    Dint operator-() const { return {-hi, -lo}; }
    Dint sqrt() const {
        if (hi < 0) return whole();  // (the exact stage finds the negative radicand)
        return outward(lo > 0 ? std::sqrt(lo) : 0.0, std::sqrt(hi));
    }
    /// -1, +1, or 0 when the enclosure holds 0 (undecided here).
    int certain_sign() const { return lo > 0 ? 1 : hi < 0 ? -1 : 0; }
};

struct Lazy_node {
    Op op = Op::leaf;
    bool has_d = false;
    signed char nonneg = 0;    ///< >= 0 by structure: 1 yes, -1 no, 0 not known yet
    signed char rational = 0;  ///< free of square roots, its value in q: 1 yes, -1 no, 0 not known yet
    signed char sign = 2;      ///< the exact sign once decided (2: not yet)
    int a = -1, b = -1;
    Dint d;                                          ///< the double enclosure, once formed
    Rational q;                                      ///< the value of a leaf
    std::vector<std::pair<unsigned, Interval>> enc;  ///< enclosures by decimal digits
    std::unique_ptr<Tnum> exact;                     ///< the exact value, once formed
};

thread_local Lazy_arena* g_arena = nullptr;

}  // namespace

struct Lazy_arena::Impl {
    std::vector<Lazy_node> nodes;
    Tower tower;
    long exact_signs = 0;
    bool digits_first = false;  ///< (decide_sign: the deep digits before the tower)
    // hash-consing: one node per leaf value and per (operation, operands), so that a subexpression
    // written twice is one node and x - x is 0 without any arithmetic
    std::unordered_multimap<std::size_t, int> leaves;
    std::unordered_map<unsigned long long, int> ops;

    int add(Op op, int a, int b) {
        const unsigned long long key = (static_cast<unsigned long long>(op) << 56) ^
                                       (static_cast<unsigned long long>(static_cast<unsigned>(a)) << 28) ^
                                       static_cast<unsigned long long>(static_cast<unsigned>(b + 1));
        const auto found = ops.find(key);
        if (found != ops.end() && nodes[static_cast<std::size_t>(found->second)].op == op && nodes[static_cast<std::size_t>(found->second)].a == a &&
            nodes[static_cast<std::size_t>(found->second)].b == b)
            return found->second;
        Lazy_node n;
        n.op = op;
        n.a = a;
        n.b = b;
        nodes.push_back(std::move(n));
        ops[key] = static_cast<int>(nodes.size()) - 1;
        return static_cast<int>(nodes.size()) - 1;
    }
    int leaf(const Rational& q) {
        // keyed by a hash of the limbs (no decimal text: a leaf of a 20,000-digit k costs a hash, not a
        // base conversion), equal values found by comparison
        const std::size_t h = hash(q);
        auto range = leaves.equal_range(h);
        for (auto it = range.first; it != range.second; ++it)
            if (nodes[static_cast<std::size_t>(it->second)].op == Op::leaf && nodes[static_cast<std::size_t>(it->second)].q == q) return it->second;
        Lazy_node n;
        n.q = q;
        nodes.push_back(std::move(n));
        leaves.emplace(h, static_cast<int>(nodes.size()) - 1);
        return static_cast<int>(nodes.size()) - 1;
    }
    static std::size_t hash(const Rational& q) {
        std::size_t h = static_cast<std::size_t>(mpz_sgn(q.get_num_mpz_t()) + 2);
        for (const mpz_srcptr z : {q.get_num_mpz_t(), q.get_den_mpz_t()}) {
            const std::size_t n = mpz_size(z);
            h = h * 1000003u ^ n;
            for (std::size_t k = 0; k < n; ++k) h = (h ^ static_cast<std::size_t>(mpz_getlimbn(z, static_cast<mp_size_t>(k)))) * 0x100000001b3ull;
        }
        return h;
    }

    /// The exact value of node id when it is free of square roots (memoized in q): false when it is
    /// not, or when a value would exceed the witness-size bound of exact work (then it is left to the
    /// enclosures and the tower).
    bool rational_of(int id) {
        Lazy_node& n0 = nodes[static_cast<std::size_t>(id)];
        if (n0.rational != 0) return n0.rational > 0;
        if (n0.op == Op::leaf) {
            n0.rational = 1;
            return true;
        }
        bool ok = false;
        Rational v;
        const Op op = n0.op;
        const int x = n0.a, y = n0.b;
        if (op != Op::sqrt && rational_of(x) && (op == Op::neg || rational_of(y))) {
            const Rational& a = nodes[static_cast<std::size_t>(x)].q;
            const Rational& b = op == Op::neg ? a : nodes[static_cast<std::size_t>(y)].q;
            if (mpz_sizeinbase(a.get_num_mpz_t(), 2) + mpz_sizeinbase(a.get_den_mpz_t(), 2) + mpz_sizeinbase(b.get_num_mpz_t(), 2) +
                    mpz_sizeinbase(b.get_den_mpz_t(), 2) <=
                (std::size_t(1) << 16)) {
                ok = true;
                switch (op) {
                    case Op::neg: v = -a; break;
                    case Op::add: v = a + b; break;
                    case Op::sub: v = a - b; break;
                    case Op::mul: v = a * b; break;
                    default:
                        if (b == 0) ok = false;
                        else v = a / b;
                }
            }
        }
        Lazy_node& n = nodes[static_cast<std::size_t>(id)];
        n.rational = ok ? 1 : -1;
        if (ok) n.q = std::move(v);
        return ok;
    }

    /// The double enclosure of node id (memoized).
    Dint dint(int id) {
        {
            const Lazy_node& n = nodes[static_cast<std::size_t>(id)];
            if (n.has_d) return n.d;
        }
        const Op op = nodes[static_cast<std::size_t>(id)].op;
        const int x = nodes[static_cast<std::size_t>(id)].a, y = nodes[static_cast<std::size_t>(id)].b;
        Dint v;
        switch (op) {
            case Op::leaf: v = Dint::of(nodes[static_cast<std::size_t>(id)].q); break;
            case Op::neg: v = -dint(x); break;
            case Op::sqrt: v = dint(x).sqrt(); break;
            case Op::add: v = dint(x) + dint(y); break;
            case Op::sub: v = dint(x) - dint(y); break;
            case Op::mul: v = dint(x) * dint(y); break;
            default: v = dint(x) / dint(y); break;
        }
        Lazy_node& n = nodes[static_cast<std::size_t>(id)];
        n.d = v;
        n.has_d = true;
        return v;
    }

    /// The enclosure of node id at `digits` (the caller holds an Interval_precision of `digits`).
    /// Each enclosure is formed in place by MPFI (one allocation a node and precision: the operands
    /// are read where they are kept; the node vector does not grow here, so they stay put).
    const Interval& enclose_at(int id, unsigned digits) {
        {
            Lazy_node& n = nodes[static_cast<std::size_t>(id)];
            for (const auto& e : n.enc)
                if (e.first == digits) return e.second;
        }
        const Op op = nodes[static_cast<std::size_t>(id)].op;
        if (op == Op::leaf) {
            Lazy_node& n = nodes[static_cast<std::size_t>(id)];
            n.enc.emplace_back(digits, enclose(n.q));
            return n.enc.back().second;
        }
        const int a = nodes[static_cast<std::size_t>(id)].a, b = nodes[static_cast<std::size_t>(id)].b;
        const Interval& x = enclose_at(a, digits);
        if (op == Op::sqrt) {
            if (Scalar_traits<Interval>::sign(x).certainly_negative()) throw std::domain_error("Lazy: sqrt of a negative number");
            Interval v = Scalar_traits<Interval>::sqrt_nonneg(x);
            Lazy_node& n = nodes[static_cast<std::size_t>(id)];
            n.enc.emplace_back(digits, std::move(v));
            return n.enc.back().second;
        }
        const Interval* y = op == Op::neg ? nullptr : &enclose_at(b, digits);
        Lazy_node& n = nodes[static_cast<std::size_t>(id)];
        n.enc.emplace_back(digits, Interval());
        mpfi_ptr v = n.enc.back().second.backend().data();
        mpfi_srcptr xs = x.backend().data();
        switch (op) {
            case Op::neg: mpfi_neg(v, xs); break;
            case Op::add: mpfi_add(v, xs, y->backend().data()); break;
            case Op::sub: mpfi_sub(v, xs, y->backend().data()); break;
            case Op::mul: mpfi_mul(v, xs, y->backend().data()); break;
            default: mpfi_div(v, xs, y->backend().data()); break;
        }
        return n.enc.back().second;
    }

    /// Whether node id is >= 0 by its structure: a rational >= 0, a square x * x, a square root,
    /// or a sum, product or quotient of such (memoized).
    bool nonnegative(int id) {
        Lazy_node& n = nodes[static_cast<std::size_t>(id)];
        if (n.nonneg != 0) return n.nonneg > 0;
        bool r = false;
        switch (n.op) {
            case Op::leaf: r = n.q >= 0; break;
            case Op::sqrt: r = true; break;
            case Op::mul: r = n.a == n.b || (nonnegative(n.a) && nonnegative(n.b)); break;
            case Op::add:
            case Op::div: r = nonnegative(n.a) && nonnegative(n.b); break;
            default: break;
        }
        nodes[static_cast<std::size_t>(id)].nonneg = r ? 1 : -1;
        return r;
    }

    const Tnum& exact_of(int id) {
        if (nodes[static_cast<std::size_t>(id)].exact) return *nodes[static_cast<std::size_t>(id)].exact;
        const Op op = nodes[static_cast<std::size_t>(id)].op;
        Tnum v;
        {
            const Tower::Scope scope(tower);
            try {
                if (op == Op::leaf) {
                    v = Tnum(nodes[static_cast<std::size_t>(id)].q);
                } else {
                    const int a = nodes[static_cast<std::size_t>(id)].a, b = nodes[static_cast<std::size_t>(id)].b;
                    const Tnum x = exact_of(a);
                    switch (op) {
                        case Op::neg: v = -x; break;
                        case Op::sqrt: v = x.sqrt(); break;
                        default: {
                            const Tnum y = exact_of(b);
                            v = op == Op::add ? x + y : op == Op::sub ? x - y : op == Op::mul ? x * y : x / y;
                        }
                    }
                }
            } catch (const Tower_limit& e) {
                throw Lazy_undecidable(std::string("an exact sign needs ") + e.what() + " (the limit of the tower of quadratic extensions)");
            }
        }
        nodes[static_cast<std::size_t>(id)].exact = std::make_unique<Tnum>(std::move(v));
        return *nodes[static_cast<std::size_t>(id)].exact;
    }
};

Lazy_arena::Lazy_arena() : impl_(std::make_unique<Impl>()) {
    impl_->leaf(Rational(0));  // id 0: the Lazy() of every arena
}
Lazy_arena::~Lazy_arena() = default;
Lazy_arena::Scope::Scope(Lazy_arena& a) : saved(g_arena) { g_arena = &a; }
Lazy_arena::Scope::~Scope() { g_arena = saved; }
Lazy_arena& Lazy_arena::current() {
    if (!g_arena) throw std::logic_error("Lazy arithmetic outside a Lazy_arena::Scope");
    return *g_arena;
}
std::size_t Lazy_arena::size() const { return impl_->nodes.size(); }
long Lazy_arena::exact_signs() const { return impl_->exact_signs; }

namespace {
Lazy_arena::Impl& arena() { return *Lazy_arena::current().impl_; }
}  // namespace

Lazy::Lazy() : id_(0) {}
Lazy::Lazy(int v) : id_(v == 0 ? 0 : arena().leaf(Rational(v))) {}
Lazy::Lazy(const Rational& q) : id_(q == 0 ? 0 : arena().leaf(q)) {}

Lazy operator+(const Lazy& a, const Lazy& b) {
    if (a.id_ == 0) return b;
    if (b.id_ == 0) return a;
    return Lazy(arena().add(Op::add, a.id_, b.id_), true);
}
Lazy operator-(const Lazy& a, const Lazy& b) {
    if (b.id_ == 0) return a;
    if (a.id_ == b.id_) return Lazy();
    return Lazy(arena().add(Op::sub, a.id_, b.id_), true);
}
Lazy operator*(const Lazy& a, const Lazy& b) {
    if (a.id_ == 0 || b.id_ == 0) return Lazy();
    return Lazy(arena().add(Op::mul, a.id_, b.id_), true);
}
Lazy operator/(const Lazy& a, const Lazy& b) {
    if (a.id_ == 0) return Lazy();
    return Lazy(arena().add(Op::div, a.id_, b.id_), true);
}
Lazy Lazy::operator-() const { return id_ == 0 ? *this : Lazy(arena().add(Op::neg, id_, -1), true); }
Lazy Lazy::sqrt() const { return id_ == 0 ? *this : Lazy(arena().add(Op::sqrt, id_, -1), true); }

bool Lazy::double_enclosure(double& lo, double& hi) const {
    const Dint d = arena().dint(id_);
    lo = d.lo, hi = d.hi;
    return std::isfinite(lo) && std::isfinite(hi);
}

Interval Lazy::enclosure(unsigned digits10) const {
    const Interval_precision prec(digits10);
    return arena().enclose_at(id_, digits10);
}

const Tnum& Lazy::exact() const { return arena().exact_of(id_); }

bool Lazy::is_leaf(Rational& q) const {
    const Lazy_node& n = arena().nodes[static_cast<std::size_t>(id_)];  // (a leaf, not a rational operation)
    if (n.op != Op::leaf) return false;
    q = n.q;
    return true;
}

bool Lazy::rational_value(Rational& q) const {
    Lazy_arena::Impl& a = arena();
    if (!a.rational_of(id_)) return false;
    q = a.nodes[static_cast<std::size_t>(id_)].q;
    return true;
}

int Lazy::sign() const {
    if (id_ == 0) return 0;
    Lazy_arena::Impl& a = arena();
    const signed char known = a.nodes[static_cast<std::size_t>(id_)].sign;
    if (known != 2) return known;
    const int s = decide_sign();  // (may add nodes: the node is looked up again)
    a.nodes[static_cast<std::size_t>(id_)].sign = static_cast<signed char>(s);
    return s;
}

int Lazy::decide_sign() const {
    Lazy_arena::Impl& a = arena();
    // the sign in the exact tower (within its work limit: past it, Lazy_undecidable)
    // the tower past its limit: a nonzero value far below its operands (c_i of (3) near o_f = +-i at
    // eps = 1e-300 is about 1e-600) is settled by more digits in milliseconds (after the tower, which
    // settles an exact zero, the commoner case, at once)
    auto deep_sign = [&]() {
        for (unsigned d : precision::deep) {
            const Uncertain_sign s = Scalar_traits<Interval>::sign(enclosure(d));
            if (s.is_certain()) return s.value();
        }
        return 2;
    };
    // the tower first within an eighth of its work (a nonzero sign far below its operands, which the
    // deep digits settle, must not spend what later exact zeros need: Example 1 near -i at eps =
    // 1e-2000), then the deep digits, then the tower with all that is left (what the first attempt
    // formed is kept in the nodes)
    auto tower_attempt = [&](unsigned long long slice) {
        const Tower::Cap cap(a.tower, slice);
        const Tnum& x = exact();
        const Tower::Scope scope(a.tower);
        try {
            return x.sign();
        } catch (const Tower_limit& e) {
            throw Lazy_undecidable(std::string("an exact sign needs ") + e.what());
        }
    };
    auto tower_sign = [&]() {
        if (!a.digits_first) {
            try {
                return tower_attempt(Tower::max_work / 8);
            } catch (const Lazy_undecidable&) {}
        }
        if (const int s = deep_sign(); s != 2) {
            // such signs come in families (the same small factor in many expressions): the digits first
            // for the rest of the arena, which leaves the tower's work to the exact zeros
            a.digits_first = true;
            return s;
        }
        return tower_attempt(~0ull);
    };
    if (!a.nodes[static_cast<std::size_t>(id_)].exact) {
        // the filter: doubles rounded outward, then (free of square roots) the value itself, then MPFI
        // at the schedule's digits
        if (const int s = a.dint(id_).certain_sign(); s != 0) return s;
        if (a.rational_of(id_)) return sgn(a.nodes[static_cast<std::size_t>(id_)].q);
        bool narrow_zero = false;  // (a product, quotient, negation, root or sum of terms >= 0: its operands' signs settle it)
        for (unsigned d : precision::filter) {
            const Interval e = enclosure(d);
            const Uncertain_sign s = Scalar_traits<Interval>::sign(e);
            if (s.is_certain()) return s.value();
            if (d == precision::likely_zero_digits && Scalar_traits<Interval>::is_finite(e) &&
                boost::multiprecision::width(e) < precision::likely_zero_width) {
                // an enclosure of ordinary operands this narrow about 0 is nearly always an exact zero
                // (a frame given exactly, a curve that meets the data exactly), which no precision
                // settles: the tower is asked now, and the filter goes on only if it cannot answer
                const Lazy_node& n = a.nodes[static_cast<std::size_t>(id_)];
                if ((n.op != Op::add && n.op != Op::sub) || (n.op == Op::add && a.nonnegative(n.a) && a.nonnegative(n.b))) {
                    narrow_zero = true;
                    break;
                }
                try {
                    const int sx = tower_sign();
                    ++a.exact_signs;
                    return sx;
                } catch (const Lazy_undecidable&) {}
            }
        }
        // an enclosure wide in absolute terms comes of large operands that cancel: the digits their
        // magnitude needs (about 10^-320 of it is the width at the filter's last precision) settle a
        // nonzero difference of ordinary size without the tower (a least degree k of 20,000 digits)
        if (!narrow_zero) {
            const Interval e = enclosure(precision::filter_last);
            if (Scalar_traits<Interval>::is_finite(e)) {
                long ex = 0;
                const Mpfr w(boost::multiprecision::width(e));
                if (w > 0) {
                    mpfr_get_d_2exp(&ex, w.backend().data(), MPFR_RNDN);
                    const double log10_operands = static_cast<double>(ex) * 0.30103 + precision::filter_last;
                    if (log10_operands > 30) {
                        const unsigned d = precision::for_magnitude(log10_operands, 40);
                        if (d == 0)
                            throw Lazy_undecidable("a sign of a difference of numbers beyond 10^" + std::to_string(precision::max_digits) +
                                                   " (the exact stage's limit, docs/trusted-base.md)");
                        const Uncertain_sign s = Scalar_traits<Interval>::sign(enclosure(d));
                        if (s.is_certain()) return s.value();
                    }
                }
            }
        }
        // every enclosure holds 0: a product, a quotient, a negation or a square root is 0 exactly
        // when an operand is, and a sum of terms >= 0 (squares, roots) when each is -- decided
        // structurally, without the tower of the whole expression
        const Lazy_node& n = a.nodes[static_cast<std::size_t>(id_)];
        const Lazy x(n.a, true), y(n.b, true);
        switch (n.op) {
            case Op::neg: return -x.sign();
            case Op::sqrt: {
                const int s = x.sign();
                if (s < 0) throw std::domain_error("Lazy: sqrt of a negative number");
                return s;
            }
            case Op::mul: return x.sign() * y.sign();
            case Op::div: {
                const int sy = y.sign();
                if (sy == 0) throw std::domain_error("Lazy: division by zero");
                return x.sign() * sy;
            }
            case Op::add:
                if (a.nonnegative(n.a) && a.nonnegative(n.b)) return std::max(x.sign(), y.sign());
                break;
            default: break;
        }
        ++a.exact_signs;
    }
    return tower_sign();
}

double Scalar_traits<Lazy>::to_double(const Lazy& x) {
    // the midpoint of the first enclosure of the ladder that is finite and narrow: relative width
    // 1e-9, or an enclosure of 0 narrower than 1e-100 (the generic code compares approximations
    // only to choose between equal formulas, and one that divides by a value near 0 must not win)
    using Ti = Scalar_traits<Interval>;
    double last = std::nan("");
    for (unsigned d : precision::filter) {
        const Interval e = x.enclosure(d);
        if (!Ti::is_finite(e)) continue;
        last = Ti::to_double(e);
        if (Ti::sign(e).is_certain() ? Ti::relative_width(e) <= 1e-9 : boost::multiprecision::width(e).convert_to<double>() <= 1e-100) return last;
    }
    return last;
}

double Scalar_traits<Lazy>::log2_estimate(const Lazy& x) {
    // from the first enclosure that excludes 0 (the balanced parametrization's speed ratio)
    for (unsigned d : precision::filter) {
        const Interval e = x.enclosure(d);
        if (Scalar_traits<Interval>::sign(e).is_certain() && Scalar_traits<Interval>::is_finite(e)) {
            long ex = 0;
            const double m = mpfr_get_d_2exp(&ex, &e.backend().data()->left, MPFR_RNDN);
            return std::log2(std::fabs(m)) + static_cast<double>(ex);
        }
    }
    throw Lazy_undecidable("no enclosure of a speed excludes 0");
}

namespace {
struct Lazy_ops {
    Lazy number(const Expr_node& n) const { return Lazy(number_value(n)); }
    bool negative(const Lazy& x) const { return x.sign() < 0; }
    Lazy sqrt(const Lazy& x) const { return x.sqrt(); }
    bool zero(const Lazy& x) const { return x.sign() == 0; }
};
}  // namespace

Vec3<Lazy> evaluate_lazy(const Expr3& v, const std::string& name) { return evaluate_vector<Lazy>(v, name, Lazy_ops{}); }

Segment<Lazy> evaluate_lazy(const Segment_input& s) { return evaluate_segment<Lazy>(s, Lazy_ops{}); }

mpz_class lazy_floor(const Lazy& x) {
    auto above = [&](const mpz_class& n) { return (Lazy(Rational(n)) - x).sign() > 0; };  // n > x
    // The floor from one enclosure at the digits the magnitude of x needs (from the first finite
    // enclosure of the filter; a value near a pole of its expression has none at low precision):
    // floor(lo) = floor(hi) decides it, and otherwise the integer n = floor(hi) between them is one
    // exact sign away.  Only a value whose enclosures stay wider than 1 falls back to bisection.
    for (unsigned d0 : precision::filter) {
        Interval e = x.enclosure(d0);
        if (!Scalar_traits<Interval>::is_finite(e)) continue;
        long ex = 0;
        const Mpfr m = std::max(Mpfr(abs(Mpfr(lower(e)))), Mpfr(abs(Mpfr(upper(e)))));
        if (m > 0) mpfr_get_d_2exp(&ex, m.backend().data(), MPFR_RNDN);
        const unsigned d = precision::for_magnitude(static_cast<double>(ex) * 0.30103, 20);
        if (d == 0)
            throw Lazy_undecidable("the floor of a number beyond 10^" + std::to_string(precision::max_digits) +
                                   " (the exact stage's limit, docs/trusted-base.md)");
        mpz_class lo, hi;
        for (unsigned dd = std::max(d, d0);; dd = precision::next(dd)) {
            if (dd > d0) e = x.enclosure(dd);
            if (!Scalar_traits<Interval>::is_finite(e))
                throw Lazy_undecidable("a floor whose enclosure is not finite at " + std::to_string(dd) + " digits");
            mpfr_get_z(lo.get_mpz_t(), &e.backend().data()->left, MPFR_RNDD);
            mpfr_get_z(hi.get_mpz_t(), &e.backend().data()->right, MPFR_RNDD);
            // an enclosure much wider than 1 at the digits the magnitude asks for: the expression cancels
            // (a value near a pole of it, k of (46) near o_f = +-i): more digits, within the schedule's limit
            if (mpz_sizeinbase(mpz_class(hi - lo).get_mpz_t(), 2) <= 64) break;
            if (precision::next(dd) > precision::max_digits)
                throw Lazy_undecidable("a floor whose enclosure stays wider than 2^64 at " + std::to_string(dd) + " digits");
        }
        if (lo == hi) return lo;
        if (hi == lo + 1) return above(hi) ? lo : hi;
        // (an enclosure still wider than 1: bisect its bracket lo <= x < hi + 1 by exact signs)
        hi += 1;
        while (hi - lo > 1) {
            const mpz_class mid = (lo + hi) / 2;
            (above(mid) ? hi : lo) = mid;
        }
        return lo;
    }
    // no finite enclosure: a bracket by doubling, with exact signs (bounded)
    const bool negative = x.sign() < 0;
    mpz_class m = 1;  // |x| < m
    for (;; m *= 2) {
        if (mpz_sizeinbase(m.get_mpz_t(), 2) > 4096) throw Lazy_undecidable("a number beyond 2^4096 without a finite enclosure has no floor here");
        if (negative ? !above(-m) : above(m)) break;
    }
    mpz_class lo = negative ? mpz_class(-m) : mpz_class(m / 2), hi = negative ? mpz_class(-m / 2 + 1) : m;
    while (hi - lo > 1) {
        const mpz_class mid = (lo + hi) / 2;
        (above(mid) ? hi : lo) = mid;
    }
    return lo;
}

mpz_class least_degree_above(const Lazy& q) {
    if ((Lazy(2) - q).sign() > 0) return 2;  // 2 > q
    return lazy_floor(q) + 1;
}

}  // namespace rmdf
