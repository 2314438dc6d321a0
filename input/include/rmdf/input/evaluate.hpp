// One evaluator of the input's expressions for every scalar type (double through MPFR, MPFR,
// intervals, rationals, the Lazy DAG, the tower of quadratic extensions, CORE::Expr): the rules of
// the input written once -- the field names ("p_i[0]"), a square root of a number the scalar's sign
// says is negative and a division by a number it says is zero refused as Input_error naming the
// field and the text -- and what differs by scalar given by `Ops`, its operations on leaves:
//
//     T    number(const Expr_node&)    the value of a decimal leaf (digits, exp10)
//     bool negative(const T&)           certainly < 0 (then sqrt is refused)
//     T    sqrt(const T&)               the square root of a number not certainly negative
//     bool zero(const T&)               certainly 0 (then a division by it is refused)
#pragma once

#include <string>

#include "rmdf/input/input.hpp"

namespace rmdf {

template <class T, class Ops> T evaluate_expr(const Expr& e, const std::string& field, const Ops& ops) {
    return e.evaluate<T>([&](const Expr_node& n) { return ops.number(n); },
                         [&](const T& x) {
                             if (ops.negative(x)) throw Input_error(field, "square root of a negative number in \"" + e.text() + "\"");
                             return ops.sqrt(x);
                         },
                         [&](const T& x) { return ops.zero(x); }, field);
}

/// The three components of a vector `name` ("p_i" -> fields "p_i[0]", "p_i[1]", "p_i[2]"), each by f(expr, field).
template <class T, class F> Vec3<T> evaluate_components(const Expr3& v, const std::string& name, F&& f) {
    Vec3<T> out;
    for (int c = 0; c < 3; ++c) out[c] = f(v[static_cast<std::size_t>(c)], name + "[" + std::to_string(c) + "]");
    return out;
}

/// A segment's 21 numbers, each by f(expr, field).
template <class T, class F> Segment<T> evaluate_fields(const Segment_input& s, F&& f) {
    Segment<T> out;
    Vec3<T>* dst[] = {&out.p_i, &out.u_i, &out.v_i, &out.p_f, &out.u_f, &out.v_f, &out.t_i};
    for (int n = 0; n < 7; ++n) *dst[n] = evaluate_components<T>(s.field(n), Segment_input::field_names[n], f);
    return out;
}

template <class T, class Ops> Vec3<T> evaluate_vector(const Expr3& v, const std::string& name, const Ops& ops) {
    return evaluate_components<T>(v, name, [&](const Expr& e, const std::string& f) { return evaluate_expr<T>(e, f, ops); });
}

template <class T, class Ops> Segment<T> evaluate_segment(const Segment_input& s, const Ops& ops) {
    return evaluate_fields<T>(s, [&](const Expr& e, const std::string& f) { return evaluate_expr<T>(e, f, ops); });
}

}  // namespace rmdf
