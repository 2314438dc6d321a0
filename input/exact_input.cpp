#include "rmdf/input/exact_input.hpp"

#include <stdexcept>

#include "rmdf/input/evaluate.hpp"

namespace rmdf {

Rational number_value(const Expr_node& n) {
    mpz_class m(n.digits, 10);
    mpz_class p;
    mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(n.exp10 < 0 ? -n.exp10 : n.exp10));
    Rational q = n.exp10 < 0 ? Rational(m, p) : Rational(m * p);
    q.canonicalize();
    return q;
}

namespace {

Rational leaf(const Expr_node& n) { return number_value(n); }

std::size_t bits(const Rational& q) { return mpz_sizeinbase(q.get_num_mpz_t(), 2) + mpz_sizeinbase(q.get_den_mpz_t(), 2); }

}  // namespace

Rational evaluate_rational(const Expr& e, const std::string& field) {
    // arithmetic on a wrapper so that every intermediate result is size-checked
    struct Q {
        Rational v;
        const std::string* field;
        Q checked(Rational q) const {
            if (bits(q) > max_rational_bits) throw Input_error(*field, "exact value needs more than " + std::to_string(max_rational_bits) + " bits");
            return {std::move(q), field};
        }
        Q operator+(const Q& o) const { return checked(v + o.v); }
        Q operator-(const Q& o) const { return checked(v - o.v); }
        Q operator*(const Q& o) const { return checked(v * o.v); }
        Q operator/(const Q& o) const { return checked(v / o.v); }
        Q operator-() const { return {-v, field}; }
    };
    struct Ops {
        const std::string* field;
        Q number(const Expr_node& n) const { return Q{Rational(), field}.checked(leaf(n)); }
        bool negative(const Q&) const { return false; }
        Q sqrt(const Q&) const { throw std::logic_error("evaluate_rational of an expression with sqrt"); }
        bool zero(const Q& x) const { return x.v == 0; }
    };
    return evaluate_expr<Q>(e, field, Ops{&field}).v;
}

bool is_rational(const Segment_input& s) {
    for (int n = 0; n < 7; ++n)
        for (const Expr& e : s.field(n))
            if (!e.is_rational()) return false;
    return true;
}

Segment<Rational> evaluate_rational(const Segment_input& s) {
    return evaluate_fields<Rational>(s, [](const Expr& e, const std::string& f) { return evaluate_rational(e, f); });
}

namespace {
struct Interval_ops {
    Interval number(const Expr_node& n) const { return enclose(leaf(n)); }
    bool negative(const Interval& x) const { return Scalar_traits<Interval>::sign(x).certainly_negative(); }
    Interval sqrt(const Interval& x) const { return Scalar_traits<Interval>::sqrt_nonneg(x); }
    bool zero(const Interval& x) const { return Scalar_traits<Interval>::sign(x).certainly_zero(); }
};
}  // namespace

Segment<Interval> evaluate_interval(const Segment_input& s) { return evaluate_segment<Interval>(s, Interval_ops{}); }

Interval evaluate_interval(const Expr& e, const std::string& field) { return evaluate_expr<Interval>(e, field, Interval_ops{}); }

}  // namespace rmdf
