// Step 3 of the pipeline: the construction over MPFI intervals at growing precision,
// taking the exact data-level decisions where an enclosure cannot decide, then the
// construction over CORE::Expr (signs only) in a child process with a time budget.
#include "rmdf/proofs/certify.hpp"
#include "rmdf/platform/child_process.hpp"
#include "rmdf/exact_core/core_exact.hpp"
#include "rmdf/exact/lazy.hpp"
#include "rmdf/exact/precision.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

/// Every value of every solution is a finite enclosure (near o_f = i, low precision may overflow).
bool finite(const Construction<Interval>& c) {
    using Tr = Scalar_traits<Interval>;
    for (int n = 0; n < c.count; ++n) {
        const Solution<Interval>& s = c.solution[n];
        bool ok = Tr::is_finite(s.lambda) && Tr::is_finite(s.mu) && Tr::is_finite(s.rho.rho1);
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k) ok = ok && Tr::is_finite(s.A[j][k]) && Tr::is_finite(s.W[j][k]);
        if (!ok) return false;
    }
    return true;
}

}  // namespace

Construct_options construct_options(const Certify_options& opt) {
    Construct_options co;
    co.parametrization = opt.parametrization;
    co.max_degree = opt.max_degree;
    return co;
}

namespace {

/// One interval run at `digits` (the current precision), deciding through ctx.  \throws Undecided.
void interval_run(const Segment_input& in, const Certify_options& opt, unsigned digits, Context<Interval>& ctx, Certified_construction& cc) {
    cc.p = prepare(evaluate_interval(in), opt.tolerance);
    construct(cc.p.data, ctx, cc.c, construct_options(opt));
    if (!finite(cc.c)) throw Undecided("an enclosure of the solution is not finite", Undecided_reason::not_finite);
    cc.digits10 = digits;
    cc.decided = true;
}

}  // namespace

Certified_construction certified_construction_at(const Segment_input& in, const Certify_options& opt, const Decision_log& decisions,
                                                 unsigned digits) {
    Certified_construction cc;
    const Interval_precision prec(digits);
    Context<Interval> ctx;
    ctx.known = &decisions;
    try {
        interval_run(in, opt, digits, ctx, cc);
    } catch (const Undecided& u) {
        cc.decided = false;
        cc.undecided_at = u.what_id;
        cc.undecided_reason = u.reason;
    }
    return cc;
}

Certified_construction certified_construction(const Segment_input& in, const Certify_options& opt, const Decision_log& known) {
    Certified_construction cc;
    json attempts = json::array();
    // the exact data-level decisions, and the choices made so far (the Moebius exponents)
    Decision_log carry = known;
    // One interval run at `digits`, taking `decisions` where an enclosure cannot decide.
    auto attempt = [&](unsigned digits, const Decision_log& decisions, json record) {
        const Interval_precision prec(digits);
        Context<Interval> ctx;
        ctx.known = &decisions;
        try {
            interval_run(in, opt, digits, ctx, cc);
            record["result"] = "decided";
        } catch (const Undecided& u) {
            record["result"] = "undecided";
            record["at"] = u.what_id;
            cc.undecided_at = u.what_id;
            cc.undecided_reason = u.reason;
        }
        for (int b = 0; b < 2; ++b) {
            if (ctx.log.get_exponent(b) != Decision_log::no_exponent) carry.set_exponent(b, ctx.log.get_exponent(b));
            carry.set_degree_candidate(b, ctx.log.get_degree_candidate(b));
        }
        attempts.push_back(record);
        return cc.decided;
    };
    for (unsigned digits : precision::filter) {  // (the schedule of rmdf/exact/precision.hpp: about 64 ... 1064 bits)
        if (attempt(digits, carry, {{"stage", "interval"}, {"digits", digits}})) break;
        // q of (46) within 1e-40 of an integer: the exact decision below is cheaper than more digits
        if (digits >= 40 && cc.undecided_reason == Undecided_reason::least_degree &&
            (!carry.get_degree_candidate(0).empty() || !carry.get_degree_candidate(1).empty()))
            break;
    }
    if (!cc.decided && cc.undecided_reason == Undecided_reason::least_degree) {
        // floor(q) of (46) straddles an integer n at every precision: decide the sign of n - q exactly from the
        // closed form of numeric/include/rmdf/numeric/degree_bound.hpp (the tower of quadratic extensions, else CORE on that form)
        bool settled = false;
        json record = {{"stage", "exact-degree"}};
        for (int b = 0; b < 2; ++b) {
            const std::string& cand = carry.get_degree_candidate(b);
            if (cand.empty() || !carry.get_k(b).empty()) continue;
            int side = 0;
            std::string why;
            const mpz_class n(cand, 10);
            if (exact_degree_side(in, b, n, core_budget(opt), side, why)) {
                carry.set_k(b, side > 0 ? n.get_str() : mpz_class(n + 1).get_str());
                record[std::string("k_") + char('A' + b)] = carry.get_k(b);
                settled = true;
            } else {
                record["why"] = why;
            }
        }
        if (settled) attempt(40, carry, record);
        else {
            record["result"] = "undecided";
            attempts.push_back(record);
        }
    }
    if (!cc.decided) {
        // the construction over Lazy numbers, in process: enclosures to 320 digits, then the
        // tower of quadratic extensions of the data (what the checker can decide, this decides)
        json record = {{"stage", "lazy"}};
        try {
            const Decision_log decided = lazy_construction_decisions(in, carry, opt.tolerance, construct_options(opt));
            for (unsigned digits : precision::after_exact) {
                record["digits"] = digits;
                if (attempt(digits, decided, record)) break;
            }
        } catch (const std::exception& e) {  // Lazy_undecidable: a taller tower (CORE below may decide)
            record["result"] = "undecided";
            record["why"] = e.what();
            attempts.push_back(record);
        }
    }
    if (!cc.decided) {
        // the construction over CORE::Expr, signs only, in a child process with a time budget
        const Decision_log given = carry;
        const Child_result r = run_in_child(
            core_budget(opt), [&] { return exact_construction_decisions(in, given, opt.tolerance, construct_options(opt)).serialize(); });
        json record = {{"stage", "exact"}};  // (no time: the same input gives the same certificate)
        if (!r.diagnostics.empty()) record["core_diagnostics"] = r.diagnostics.substr(0, 2000);
        if (r.ok) {
            // the interval run taking CORE's decisions; data near a pole need more digits for
            // finite enclosures of the solution (q of (46) divides by a nearly vanishing c_i)
            const Decision_log decided = Decision_log::parse(r.output);
            for (unsigned digits : precision::after_exact) {
                record["digits"] = digits;
                if (attempt(digits, decided, record)) break;
            }
        } else {
            record["result"] = "undecided";
            record["why"] = r.why;
            attempts.push_back(record);
            cc.undecided_at += " (" + r.why + ")";
        }
    }
    cc.stages = attempts;
    return cc;
}

}  // namespace rmdf
