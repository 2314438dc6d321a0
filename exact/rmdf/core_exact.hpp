// The exact stage over CGAL's CORE::Expr (exact real algebraic numbers), kept
// behind this small interface so that CORE is compiled in one translation unit.
//
// Two services, both used only for signs (MATH-NOTES 4: zero tests of deep
// radicals are far too slow, so no value of the construction is taken from CORE):
//  - exact_data(): the data-level predicates of Propositions 1, 3, 4 and the
//    data-level branch points of the construction, from the shallow forms of
//    predicates.hpp (at most one square root over the data);
//  - exact_construction_decisions(): every branch point of the construction run
//    over CORE::Expr, for the rare data where intervals stay undecided.
#pragma once

#include "rmdf/decisions.hpp"
#include "rmdf/input.hpp"
#include "rmdf/predicates.hpp"

namespace rmdf {

struct Exact_data {
    Proposition_case signs;      ///< o_f . f_i, o_f . g_i, j2 . v_f, k2 . v_f - cos 2eta^, v_f != k2
    bool o_f_equals_o_i = false;
    bool o_f_equals_minus_o_i = false;
    int c_i_sign = 1;
    Decision_log known;          ///< the data-level branch points of construct(), decided exactly
    bool rational_data = false;  ///< every input coordinate is rational
    std::string method;          ///< "interval" when enclosures decided every sign, else "exact-algebraic"
    double seconds = 0;
};

/// Filter, then escalate: the shallow predicates are evaluated on intervals
/// (40 digits); only when one of their signs stays undecided are they all
/// decided over CORE::Expr.  \throws Input_error for bad expressions.
Exact_data exact_data(const Segment_input& in);

/// Every branch point of construct() over CORE::Expr, taking `known` as given.
Decision_log exact_construction_decisions(const Segment_input& in, const Decision_log& known, double tolerance,
                                          int max_degree);

}  // namespace rmdf
