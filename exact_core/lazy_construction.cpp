// The construction over Lazy exact numbers (rmdf/exact/lazy.hpp): every branch point decided by
// enclosures at rising precision and, where they all hold 0, exactly in the tower of quadratic
// extensions of the data -- the stage between the interval ladder and CORE::Expr.
#include "rmdf/exact_core/core_exact.hpp"
#include "rmdf/exact/lazy.hpp"
#include "rmdf/numeric/construction_decisions.hpp"

namespace rmdf {

Decision_log lazy_construction_decisions(const Segment_input& in, const Decision_log& known, double tolerance, const Construct_options& opt) {
    Lazy_arena arena;
    const Lazy_arena::Scope scope(arena);
    return construction_decisions(evaluate_lazy(in), known, tolerance, opt);
}

}  // namespace rmdf
