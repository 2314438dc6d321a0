// The exact data-level decisions, and the exact stage over CGAL's CORE::Expr (exact real
// algebraic numbers), kept behind this small interface so that CORE is compiled in one
// translation unit (core_exact.cpp).
//
//  - exact_data(): the data-level predicates of Propositions 1, 3, 4 and the data-level
//    branch points of the construction, from the shallow forms of predicates.hpp (at most
//    two square roots over the data): on intervals first, then exactly in the tower of
//    quadratic extensions of the data (quadratic_tower.hpp: a + b sqrt(g) decided by exact
//    rational comparisons), and over CORE::Expr only when the tower would be too tall
//    (more than Tower::max_generators distinct square roots), in a child process;
//  - exact_construction_decisions(): every branch point of the construction run over
//    CORE::Expr, for the rare data where intervals stay undecided.  Deep radicals make its
//    zero tests very slow (docs/derivations.md, 7), so it runs in a child process with a time budget
//    (rmdf/platform/child_process.hpp) and no value of the construction is taken from it.
#pragma once

#include "rmdf/numeric/decisions.hpp"
#include "rmdf/input/input.hpp"
#include "rmdf/numeric/predicates.hpp"

namespace rmdf {

struct Exact_data {
    Proposition_case signs;  ///< o_f . f_i, o_f . g_i, j2 . v_f, k2 . v_f - cos 2eta^, v_f != k2
    bool o_f_equals_o_i = false;
    bool o_f_equals_minus_o_i = false;
    int c_i_sign = 1;
    Decision_log known;          ///< the data-level branch points of construct(), decided exactly
    bool rational_data = false;  ///< every input coordinate is rational
    /// "interval" when enclosures decided every sign, "exact-algebraic" when the exact tower
    /// (or CORE) decided them
    std::string method;
    std::string decided_by;   ///< "interval", "quadratic-tower", "lazy" or "core" (the stage that decided)
    std::string diagnostics;  ///< what CORE reported, when it ran
    bool decided = true;      ///< false only when the CORE fallback ran out of time (the signs are then unknown)
    std::string undecided_why;
    double seconds = 0;

    std::string serialize() const;
    static Exact_data parse(const std::string& text);
};

/// Filter, then escalate (see above).  \throws Input_error for bad expressions.
/// \param exact_seconds  the time budget of the CORE fallback.
Exact_data exact_data(const Segment_input& in, double exact_seconds = 3);

/// The exact sign of n - q for q = -mu s_i / c_i of (46), branch br, from the closed form of
/// rmdf/numeric/degree_bound.hpp: in the tower of quadratic extensions when it is short enough,
/// else over CORE::Expr in a child process with `exact_seconds`.  false: undecided (why is set).
/// \pre the branch is admissible.
bool exact_degree_side(const Segment_input& in, int br, const mpz_class& n, double exact_seconds, int& sign, std::string& why);
/// The same over CORE::Expr (call it in a child process).
int degree_side_over_core(const Segment_input& in, int br, const mpz_class& n);

/// The shallow signs over CORE::Expr (the fallback of exact_data; call it in a child process).
Exact_data exact_data_over_core(const Segment_input& in);

/// Every branch point of construct() over Lazy exact numbers (enclosures, then the tower of
/// quadratic extensions), taking `known` as given: in process, before CORE.
/// \throws Lazy_undecidable when a sign needs a taller tower.
Decision_log lazy_construction_decisions(const Segment_input& in, const Decision_log& known, double tolerance, const Construct_options& opt);

/// Every branch point of construct() over CORE::Expr, taking `known` as given (call it in a
/// child process: see run_in_child).
Decision_log exact_construction_decisions(const Segment_input& in, const Decision_log& known, double tolerance, const Construct_options& opt);

}  // namespace rmdf
