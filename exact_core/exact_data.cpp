// exact_data(): the data-level predicates, filter then escalate -- intervals, then the exact
// tower of quadratic extensions, then (for towers too tall) CORE::Expr in a child process.
#include <algorithm>
#include <chrono>
#include <sstream>

#include "rmdf/exact/precision.hpp"
#include "rmdf/platform/child_process.hpp"
#include "rmdf/numeric/degree_bound.hpp"
#include "rmdf/exact/quadratic_tower.hpp"
#include "rmdf/exact/lazy.hpp"
#include "rmdf/exact_core/shallow_signs.hpp"

namespace rmdf {

std::string Exact_data::serialize() const {
    std::ostringstream o;
    o << signs.of_dot_f << ' ' << signs.of_dot_g << ' ' << signs.j2_dot_vf << ' ' << signs.k2vf_minus_cos << ' ' << signs.vf_minus_k2 << ' '
      << o_f_equals_o_i << ' ' << o_f_equals_minus_o_i << ' ' << c_i_sign << ' ' << rational_data << ' ' << method << ' ' << decided_by << ' '
      << known.serialize();
    return o.str();
}

Exact_data Exact_data::parse(const std::string& text) {
    std::istringstream in(text);
    Exact_data r;
    in >> r.signs.of_dot_f >> r.signs.of_dot_g >> r.signs.j2_dot_vf >> r.signs.k2vf_minus_cos >> r.signs.vf_minus_k2 >> r.o_f_equals_o_i >>
        r.o_f_equals_minus_o_i >> r.c_i_sign >> r.rational_data >> r.method >> r.decided_by;
    if (!in) throw std::invalid_argument("exact data: malformed");
    std::string rest;
    std::getline(in, rest);
    r.known = Decision_log::parse(rest);
    return r;
}

bool exact_degree_side(const Segment_input& in, int br, const mpz_class& n, double exact_seconds, int& sign, std::string& why) {
    try {
        Tower tower;
        const Tower::Scope scope(tower);
        const Tower::Cap cap(tower, Tower::max_certifier_run_work - Tower::max_run_work);  // (a first try: quadratic_tower.hpp)
        sign = (Tnum(Rational(n)) - degree_bound(evaluate_tower(in), br)).sign();
        return true;
    } catch (const Tower_limit&) {
    } catch (const std::domain_error&) {
        // the closed form divides by 1 + o_i . o_f: it has no value at o_f = -o_i (the construction
        // over Lazy numbers, the next stage, decides there)
        why = "the closed form of q has no value at o_f = -o_i";
        return false;
    }
    const Child_result c = run_in_child(exact_seconds, [&] { return std::to_string(degree_side_over_core(in, br, n)); });
    if (!c.ok) {
        why = c.why;
        return false;
    }
    sign = std::stoi(c.output);
    return true;
}

Exact_data exact_data(const Segment_input& in, double exact_seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    Exact_data r;
    r.rational_data = is_rational(in);
    bool done;
    {
        const Interval_precision prec(precision::data_predicates);
        done = detail::shallow_signs(evaluate_interval(in), r);
    }
    r.method = "interval";
    r.decided_by = "interval";
    if (!done) {
        r = Exact_data();
        r.rational_data = is_rational(in);
        try {
            Tower tower;
            const Tower::Scope scope(tower);
            const Tower::Cap cap(tower, Tower::max_certifier_run_work - Tower::max_run_work);  // (a first try: quadratic_tower.hpp)
            detail::shallow_signs(evaluate_tower(in), r);                                      // exact: every sign is certain
            r.method = "exact-algebraic";
            r.decided_by = "quadratic-tower";
        } catch (const Tower_limit&) {
            // the tower of the whole expressions is too tall: the Lazy DAG (one node per subexpression,
            // so S - S is 0 with no arithmetic; signs by enclosures, then the tower of the smaller
            // subexpression a sign needs) decides what the checker decides; CORE in a child after it
            r = Exact_data();
            r.rational_data = is_rational(in);
            try {
                Lazy_arena arena;
                const Lazy_arena::Scope scope(arena);
                if (detail::shallow_signs(evaluate_lazy(in), r)) {
                    r.method = "exact-algebraic";
                    r.decided_by = "lazy";
                    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    return r;
                }
            } catch (const Lazy_undecidable&) {}
            r = Exact_data();
            r.rational_data = is_rational(in);
            // the CORE stage gets what is left of the budget after the tower and the Lazy DAG
            const double left = exact_seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const Child_result c = run_in_child(std::max(0.1, left), [&] { return exact_data_over_core(in).serialize(); });
            const bool rational = r.rational_data;
            if (c.ok) {
                r = Exact_data::parse(c.output);
            } else {
                r.decided = false;
                r.undecided_why = c.why;
                r.method = "exact-algebraic";
                r.decided_by = "core";
            }
            r.rational_data = rational;
            r.diagnostics = c.diagnostics;
        }
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace rmdf
