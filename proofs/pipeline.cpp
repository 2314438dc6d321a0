// The certification of one segment, as docs/certificates.md's five steps: filter, then escalate.
#include <chrono>
#include <optional>

#include "rmdf/exact/precision.hpp"
#include "rmdf/exact/quadratic_tower.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/claims.hpp"
#include "rmdf/numeric/stage_clock.hpp"
#include "rmdf/verify/data_facts.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

const char* to_string(Verdict v) {
    switch (v) {
        case Verdict::proved: return "proved";
        case Verdict::refuted: return "refuted";
        default: return "undecided";
    }
}

Verdict Certificate::overall() const {
    bool undecided = false;
    for (const Claim& c : claims) {
        if (c.verdict == Verdict::refuted) return Verdict::refuted;
        undecided = undecided || c.verdict == Verdict::undecided;
    }
    return undecided ? Verdict::undecided : Verdict::proved;
}

namespace {

/// A claim whose exact numbers go beyond the exact stage (Lazy_undecidable) is undecided, with why.
template <class F> Claim beyond_exact(const std::string& id, const std::string& statement, F&& prove) {
    try {
        return prove();
    } catch (const Lazy_undecidable& e) {
        return {id, statement, Verdict::undecided, "", {{"reason", e.what()}}};
    }
}

Frame_defect<double> to_double(const Frame_defect<Interval>& d) {
    using Tr = Scalar_traits<Interval>;
    Frame_defect<double> r;
    r.unit_u = Tr::to_double(d.unit_u);
    r.unit_v = Tr::to_double(d.unit_v);
    r.u_dot_v = Tr::to_double(d.u_dot_v);
    r.u_dot_o = Tr::to_double(d.u_dot_o);
    r.v_dot_o = Tr::to_double(d.v_dot_o);
    r.handedness = Tr::to_double(d.handedness);
    r.completion_u = Tr::to_double(d.completion_u);
    r.completion_v = Tr::to_double(d.completion_v);
    return r;
}
}  // namespace

Double_run run_double(const Segment_input& in, const Certify_options& opt) {
    Double_run d;
    d.p = prepare(evaluate_double(in), opt.tolerance);
    Context<double> ctx;
    construct(d.p.data, ctx, d.c, construct_options(opt));
    d.predicates = data_predicates(d.p.data, d.c);
    return d;
}

namespace {
double now_seconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

double core_budget(const Certify_options& opt) {
    if (opt.core_deadline <= 0) return opt.exact_seconds;
    return std::max(0.1, opt.core_deadline - now_seconds());
}

Certificate certify(const Segment_input& in, const Certify_options& opt0) {
    Certify_options opt = opt0;
    if (opt.core_deadline <= 0) opt.core_deadline = now_seconds() + opt.exact_seconds;
    Tower_budget budget(Tower::max_certifier_run_work);  // the tower work of this segment's certification, every stage
    const Tower_budget::Scope budget_scope(budget);
    Lazy_arena arena;  // the exact numbers of this certification (the data compared with the curves)
    const Lazy_arena::Scope scope(arena);
    Certificate cert;
    cert.stages = nlohmann::json::object();
    // 1. the double run, as an ordinary implementation would do it
    Double_run& dbl = cert.double_run.emplace();
    std::string double_error;
    bool double_overflow = false;  // (the double run ran and overflowed, as against an error it raised)
    try {
        const Stage_scope t("certify: 1 double run");
        dbl = run_double(in, opt);
        double_error = double_run_overflow(dbl);
        double_overflow = !double_error.empty();
    } catch (const No_interpolant& e) {
        double_error = e.what();
    } catch (const std::runtime_error& e) {
        if (!dynamic_cast<const Input_error*>(&e) && !dynamic_cast<const Double_limit*>(&e)) throw;
        // bad input, unless the exact data are valid and only their doubles are not (checked below)
        {
            const Interval_precision prec(precision::data_predicates);
            const Prepared<Interval> pi = prepare(evaluate_interval(in), opt.tolerance);  // throws for bad input
            dbl.p.initial.defect = to_double(pi.initial.defect);
            dbl.p.final_.defect = to_double(pi.final_.defect);
        }
        double_error = e.what();
    }

    // 2. the data-level predicates in shallow form: intervals first, CORE::Expr when one holds 0
    const Exact_data ex = timed("certify: 2 data predicates", [&] { return exact_data(in, core_budget(opt)); });
    if (!double_error.empty()) {
        if (ex.decided && (ex.o_f_equals_o_i || ex.c_i_sign <= 0) && !double_overflow) throw Input_error("p_f", double_error);
        dbl.failure = double_error;
    }
    cert.stages["data_predicates"] = ex.method;
    cert.data_decisions = ex.known;
    if (!ex.diagnostics.empty()) cert.stages["core_diagnostics"] = ex.diagnostics.substr(0, 2000);
    // the data as the checker reads them: exactly, the frame checks against the tolerance too (with
    // tolerance 0 an irrational frame's defect is an exact zero, or a tiny nonzero, for the tower)
    std::optional<Lazy_data> lazy;
    try {
        lazy = timed("certify: 2 exact data (Lazy)", [&] { return lazy_data(in, opt.tolerance); });
    } catch (const Lazy_undecidable& e) {
        cert.claims.push_back({"data",
                               format::data_statement(),
                               Verdict::undecided,
                               "",
                               {{"reason", std::string("whether the frames meet the tolerance is beyond the exact stage: ") + e.what()}}});
        return cert;
    }
    const Lazy_data& data = *lazy;
    cert.claims.push_back(
        timed("certify: claim data", [&] { return beyond_exact("data", format::data_statement(), [&] { return prove_data(ex, data); }); }));
    if (cert.claims.back().verdict != Verdict::proved) return cert;

    // 3. the construction over intervals at 64 ... 1064 bits taking the exact data-level
    //    decisions, then the CORE stage for a branch point still undecided
    const Certified_construction& cc = timed("certify: 3 interval construction", [&]() -> const Certified_construction& {
        cert.construction.emplace(certified_construction(in, opt, ex.known));
        // balanced and refused by max_degree: the refusal must hold for every factor a that balances the
        // end speeds (k grows with a; verify/data_facts.hpp, emitted_at_half); where a/2 balances and emits
        // the branch, the construction runs again with a/2 for it
        const Certified_construction& first = *cert.construction;
        if (first.decided && opt.parametrization == Parametrization::balanced && opt.max_degree > 0 &&
            (first.c.branch[0].refused || first.c.branch[1].refused)) {
            Decision_log known = ex.known;
            bool again = false;
            try {
                const Data_facts facts = derive_data_facts(in, tolerance_rational(opt.tolerance));
                for (int b = 0; b < 2; ++b) {
                    const int e = first.c.log.get_exponent(b);
                    if (!first.c.branch[b].refused || e == Decision_log::no_exponent) continue;
                    const Rational a = e >= 0 ? Rational(mpz_class(1) << e) : Rational(mpz_class(1), mpz_class(1) << -e);
                    if (emitted_at_half(facts.branch[b], a, opt.max_degree) != 0) {
                        for (int o = 0; o < 2; ++o)
                            if (o != b && first.c.log.get_exponent(o) != Decision_log::no_exponent)
                                known.set_exponent(o, first.c.log.get_exponent(o));
                        known.set_exponent(b, e - 1);
                        again = true;
                    }
                }
            } catch (const Lazy_undecidable&) {
                // (the facts beyond the exact stage: the checker cannot decide them either, and says so)
            }
            if (again) cert.construction.emplace(certified_construction(in, opt, known));
        }
        return *cert.construction;
    });
    cert.stages["construction"] = cc.stages;
    const Interval_precision prec(cc.decided ? cc.digits10 : 40);

    // 4. the emitted exact curve of each certified interpolant, rounded so that it interpolates
    std::vector<End_jets> ends;  // (the jets at t = 0, 1 of each emitted curve, for the interpolation claim)
    if (cc.decided) cert.curves = timed("certify: 4 emission", [&] { return emit_curves(cc, in, opt, &cert.stages["construction"], &ends); });

    // 5. the claims
    cert.claims.push_back(timed("certify: claim lemma-1", [&] {
        return cc.decided ? prove_lemma_1(cc) : undecided_for_construction("lemma-1", "w, w x i, w1, w2, g_i x (w1 x w2) nonzero", cc);
    }));
    {
        const Stage_scope t("certify: claims proposition-1, -3, -4");
        cert.claims.push_back(prove_proposition_1(ex, cc));
        cert.claims.push_back(prove_proposition_3(ex, cc));
        cert.claims.push_back(prove_proposition_4(ex, cc));
    }
    cert.claims.push_back(timed("certify: claim interpolants", [&] { return prove_interpolants(cc, cert.curves, opt); }));
    if (cc.decided && !cert.curves.empty()) {
        cert.claims.push_back(timed("certify: claim constraint-12", [&] { return prove_constraint_12(cert.curves); }));
        cert.claims.push_back(timed("certify: claim omega-dot-o", [&] { return prove_omega_dot_o(cert.curves); }));
        cert.claims.push_back(timed("certify: claim r-nonvanishing", [&] { return prove_r_nonvanishing(cert.curves); }));
        cert.claims.push_back(timed("certify: claim rho-positive", [&] { return prove_rho_positive(cert.curves); }));
        cert.claims.push_back(timed("certify: claim interpolation", [&] {
            return beyond_exact("interpolation", format::interpolation_statement(),
                                [&] { return prove_interpolation(cert.curves, data, "", {}, &ends); });
        }));
    } else if (!cc.decided) {
        for (const char* id : {"constraint-12", "omega-dot-o", "r-nonvanishing", "rho-positive", "interpolation"})
            cert.claims.push_back(undecided_for_construction(id, "needs the certified construction", cc));
    }
    cert.double_agreement =
        timed("certify: annotation double-agreement", [&] { return prove_double_agreement(ex, cc.decided ? cc.c.log : ex.known, cert.curves, dbl); });
    return cert;
}

Claim undecided_for_construction(const std::string& id, const std::string& statement, const Certified_construction& cc) {
    Claim c;
    c.id = id;
    c.statement = statement;
    c.verdict = Verdict::undecided;
    c.method = "";
    c.evidence = {{"reason", "the construction stayed undecided at " + cc.undecided_at}};
    return c;
}

}  // namespace rmdf
