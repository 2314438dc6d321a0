// The data-level decisions of a construction over an exact scalar (Lazy, CORE::Expr): steps 1-6
// run with the signs already decided in `known` taken as given, the rest decided in T.
#pragma once

#include "rmdf/numeric/construction.hpp"
#include "rmdf/numeric/segment.hpp"

namespace rmdf {

template <class T>
Decision_log construction_decisions(const Segment<T>& seg, const Decision_log& known, double tolerance, const Construct_options& opt) {
    const Prepared<T> p = prepare(seg, tolerance);
    Context<T> ctx;
    ctx.known = &known;
    Construction<T> c;
    construct(p.data, ctx, c, opt);
    return c.log;
}

}  // namespace rmdf
