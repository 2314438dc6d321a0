#include "rmdf/input/exact_input.hpp"

#include <functional>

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

template <class T, class F> Segment<T> each(const Segment_input& s, F&& f) {
    Segment<T> out;
    Vec3<T>* dst[] = {&out.p_i, &out.u_i, &out.v_i, &out.p_f, &out.u_f, &out.v_f, &out.t_i};
    for (int n = 0; n < 7; ++n)
        for (int c = 0; c < 3; ++c)
            (*dst[n])[c] = f(s.field(n)[static_cast<std::size_t>(c)], std::string(Segment_input::field_names[n]) + "[" + std::to_string(c) + "]");
    return out;
}

}  // namespace

Rational evaluate_rational(const Expr& e, const std::string& field) {
    auto guard = [&](Rational q) {
        if (bits(q) > max_rational_bits) throw Input_error(field, "exact value needs more than " + std::to_string(max_rational_bits) + " bits");
        return q;
    };
    struct R {
        Rational q;
    };
    // Arithmetic on a wrapper so that every intermediate result is size-checked.
    struct Q {
        Rational v;
        const std::function<Rational(Rational)>* g;
        Q operator+(const Q& o) const { return {(*g)(v + o.v), g}; }
        Q operator-(const Q& o) const { return {(*g)(v - o.v), g}; }
        Q operator*(const Q& o) const { return {(*g)(v * o.v), g}; }
        Q operator/(const Q& o) const { return {(*g)(v / o.v), g}; }
        Q operator-() const { return {-v, g}; }
    };
    const std::function<Rational(Rational)> gf = guard;
    const Q r = e.evaluate<Q>(
        [&](const Expr_node& n) {
            return Q{guard(leaf(n)), &gf};
        },
        [&](const Q&) -> Q { throw std::logic_error("evaluate_rational of an expression with sqrt"); }, [](const Q& x) { return x.v == 0; }, field);
    return r.v;
}

bool is_rational(const Segment_input& s) {
    for (int n = 0; n < 7; ++n)
        for (const Expr& e : s.field(n))
            if (!e.is_rational()) return false;
    return true;
}

Segment<Rational> evaluate_rational(const Segment_input& s) {
    return each<Rational>(s, [](const Expr& e, const std::string& f) { return evaluate_rational(e, f); });
}

Segment<Interval> evaluate_interval(const Segment_input& s) {
    return each<Interval>(s, [](const Expr& e, const std::string& f) {
        return e.evaluate<Interval>([](const Expr_node& n) { return enclose(leaf(n)); },
                                    [&](const Interval& x) {
                                        if (Scalar_traits<Interval>::sign(x).certainly_negative())
                                            throw Input_error(f, "square root of a negative number in \"" + e.text() + "\"");
                                        return Scalar_traits<Interval>::sqrt_nonneg(x);
                                    },
                                    [](const Interval& x) { return Scalar_traits<Interval>::sign(x).certainly_zero(); }, f);
    });
}

}  // namespace rmdf
