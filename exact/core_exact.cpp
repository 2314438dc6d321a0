// The only translation unit that includes CORE.
#include "rmdf/core_exact.hpp"

#include <chrono>

#include <gmpxx.h>

#include <CGAL/CORE/Expr.h>

#include "rmdf/exact_input.hpp"
#include "rmdf/segment.hpp"

namespace rmdf {

using Core = CORE::Expr;

template <>
struct Scalar_traits<Core> {
    static constexpr bool is_exact = true;
    static constexpr bool is_enclosure = false;
    static Uncertain_sign sign(const Core& x) { return x.sign(); }
    static Core sqrt(const Core& x) { return CORE::sqrt(x); }
    static Core sqrt_nonneg(const Core& x) { return CORE::sqrt(x); }  // exact: x >= 0 holds
    static Core abs(const Core& x) { return CORE::abs(x); }
    static double to_double(const Core& x) { return x.doubleValue(); }
    static bool is_finite(const Core&) { return true; }
    static const char* name() { return "exact"; }
};

namespace {

Core leaf(const Expr_node& n) {
    const Rational q = evaluate_rational(Expr::parse(n.digits + "e" + std::to_string(n.exp10), "number"), "number");
    return Core(CORE::BigRat(q.get_mpq_t()));
}

Segment<Core> evaluate_core(const Segment_input& s) {
    Segment<Core> out;
    Vec3<Core>* dst[] = {&out.p_i, &out.u_i, &out.v_i, &out.p_f, &out.u_f, &out.v_f, &out.t_i};
    for (int n = 0; n < 7; ++n)
        for (int c = 0; c < 3; ++c) {
            const std::string f = std::string(Segment_input::field_names[n]) + "[" + std::to_string(c) + "]";
            const Expr& e = s.field(n)[static_cast<std::size_t>(c)];
            (*dst[n])[c] = e.evaluate<Core>(leaf,
                                            [&](const Core& x) {
                                                if (x.sign() < 0)
                                                    throw Input_error(f, "square root of a negative number in \"" + e.text() + "\"");
                                                return CORE::sqrt(x);
                                            },
                                            [](const Core& x) { return x.sign() == 0; }, f);
        }
    return out;
}

}  // namespace

namespace {

/// Signs of the shallow predicates over T; false when one is undecided.
template <class T>
bool shallow_signs(const Segment<T>& seg, Exact_data& r) {
    const Shallow_predicates<T> p = shallow_predicates(seg);
    const Uncertain_sign u[] = {Scalar_traits<T>::sign(p.of_cross_oi), Scalar_traits<T>::sign(p.of_dot_oi),
                                Scalar_traits<T>::sign(p.ci),          Scalar_traits<T>::sign(p.of_dot_f),
                                Scalar_traits<T>::sign(p.of_dot_g),    Scalar_traits<T>::sign(p.j2_dot_vf),
                                Scalar_traits<T>::sign(p.k2vf_minus_cos), Scalar_traits<T>::sign(p.k2vf_minus_one)};
    for (const Uncertain_sign& x : u)
        if (!x.is_certain()) return false;
    const bool collinear = u[0].value() == 0;
    const int q = u[1].value();
    r.o_f_equals_o_i = collinear && q > 0;
    r.o_f_equals_minus_o_i = collinear && q < 0;
    r.c_i_sign = u[2].value();
    r.signs.of_dot_f = u[3].value();
    r.signs.of_dot_g = u[4].value();
    r.signs.j2_dot_vf = u[5].value();
    r.signs.k2vf_minus_cos = u[6].value();
    const int k2vf_minus_one = u[7].value();  // <= 0 always; 0 iff v_f = k2
    r.signs.vf_minus_k2 = k2vf_minus_one == 0 ? 0 : 1;
    // The data-level branch points of construct() (standard frame: o_f = i iff o_f = o_i).
    r.known.set(Branch::of_is_plus_i, collinear ? 0 : 1);
    if (collinear) r.known.set(Branch::of_dot_i, q);
    r.known.set(Branch::of_is_minus_i, r.o_f_equals_minus_o_i ? 0 : 1);
    r.known.set(Branch::eta_S, -r.signs.j2_dot_vf);
    // D^2 = delta^2 |k2 - v_f|^2 = 0 iff delta = 0 (o_f = -o_i) or v_f = k2
    r.known.set(Branch::double_root, (r.o_f_equals_minus_o_i || k2vf_minus_one == 0) ? 0 : 1);
    return true;
}

}  // namespace

Exact_data exact_data(const Segment_input& in) {
    const auto t0 = std::chrono::steady_clock::now();
    Exact_data r;
    r.rational_data = is_rational(in);
    bool done;
    {
        const Interval_precision prec(40);
        done = shallow_signs(evaluate_interval(in), r);
    }
    r.method = "interval";
    if (!done) {
        r = Exact_data();
        r.rational_data = is_rational(in);
        shallow_signs(evaluate_core(in), r);  // exact: every sign is certain
        r.method = "exact-algebraic";
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

Decision_log exact_construction_decisions(const Segment_input& in, const Decision_log& known, double tolerance,
                                          int max_degree) {
    const Segment<Core> seg = evaluate_core(in);
    const Prepared<Core> p = prepare(seg, tolerance);
    Context<Core> ctx;
    ctx.known = &known;
    Construction<Core> c;
    construct(p.data, ctx, c, max_degree);
    return c.log;
}

}  // namespace rmdf
