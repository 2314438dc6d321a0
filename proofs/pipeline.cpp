// The certification of one segment, as the README's five steps: filter, then escalate.
#include "rmdf/claims.hpp"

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

Double_run run_double(const Segment_input& in, const Certify_options& opt) {
    Double_run d;
    d.p = prepare(evaluate_double(in), opt.tolerance);
    Context<double> ctx;
    construct(d.p.data, ctx, d.c, opt.max_degree);
    d.predicates = data_predicates(d.p.data, d.c);
    return d;
}

Certificate certify(const Segment_input& in, const Certify_options& opt) {
    Certificate cert;
    cert.stages = nlohmann::json::object();
    // 1. the double run, as an ordinary implementation would do it
    const Double_run& dbl = cert.double_run.emplace(run_double(in, opt));

    // 2. the data-level predicates in shallow form: intervals first, CORE::Expr when one holds 0
    const Exact_data ex = exact_data(in);
    cert.stages["data_predicates"] = ex.method;
    cert.claims.push_back(prove_data(ex, dbl));
    if (cert.claims.back().verdict != Verdict::proved) return cert;

    // 3. the construction over intervals at 64 ... 1064 bits taking the exact data-level
    //    decisions, then the CORE stage for a branch point still undecided
    const Certified_construction& cc = cert.construction.emplace(certified_construction(in, opt, ex.known));
    cert.stages["construction"] = cc.stages;
    const Interval_precision prec(cc.decided ? cc.digits10 : 40);

    // 4. the emitted exact curve of each certified interpolant
    if (cc.decided) cert.curves = emit_curves(cc, opt.pin_start);

    // 5. the claims
    cert.claims.push_back(cc.decided ? prove_lemma_1(cc)
                                     : undecided_for_construction("lemma-1", "w, w x i, w1, w2, g_i x (w1 x w2) nonzero", cc));
    cert.claims.push_back(prove_proposition_1(ex, cc));
    cert.claims.push_back(prove_proposition_3(ex, cc));
    cert.claims.push_back(prove_proposition_4(ex, cc));
    if (cc.decided && cc.c.count == 0) cert.claims.push_back(prove_interpolants(cc, opt));
    if (cc.decided && cc.c.count > 0) {
        const Curve_sources src{&cc, &dbl};
        cert.claims.push_back(prove_constraint_12(cert.curves, src));
        cert.claims.push_back(prove_omega_dot_o(cert.curves, src));
        cert.claims.push_back(prove_r_nonvanishing(cert.curves));
        cert.claims.push_back(prove_rho_positive(cert.curves, src));
        cert.claims.push_back(prove_interpolation(cert.curves, cc, opt));
    } else if (!cc.decided) {
        for (const char* id : {"constraint-12", "omega-dot-o", "r-nonvanishing", "rho-positive", "interpolation"})
            cert.claims.push_back(undecided_for_construction(id, "needs the certified construction", cc));
    }
    cert.claims.push_back(prove_double_agreement(ex, cc, dbl));
    return cert;
}

Claim undecided_for_construction(const std::string& id, const std::string& statement, const Certified_construction& cc) {
    Claim c;
    c.id = id;
    c.statement = statement;
    c.verdict = Verdict::undecided;
    c.method = "interval";
    c.evidence = {{"reason", "the construction stayed undecided at " + cc.undecided_at}};
    return c;
}

}  // namespace rmdf
