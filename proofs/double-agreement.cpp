// Claim `double-agreement`: the double run returns the certified interpolants -- the same
// number, the same degrees k, coefficients within 1e-6 (relative to the largest).  Refuted only
// on a proved difference; undecided when an enclosure is too wide to tell.  Evidence: every
// decision, data predicate, proposition, label or k where the double run differed.
#include <cmath>

#include "rmdf/proofs/claims.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

/// The branch points of the construction where the double run decided differently.
void decision_disagreements(const Certified_construction& cc, const Double_run& d, json& diffs) {
    for (int b = 0; b < static_cast<int>(Branch::count); ++b) {
        const Branch br = static_cast<Branch>(b);
        if (cc.c.log.has(br) && d.c.log.has(br) && cc.c.log.get(br) != d.c.log.get(br))
            diffs.push_back({{"decision", branch_name(br)}, {"double", d.c.log.get(br)}, {"certified", cc.c.log.get(br)},
                             {"decided_by", cc.c.log.from_known(br) ? "exact" : "interval"}});
    }
}

/// The data predicates and the proposition where the double run's signs differ from the exact ones.
void predicate_disagreements(const Exact_data& ex, const Double_run& d, json& diffs) {
    const auto sgn = [](double x) { return (x > 0) - (x < 0); };
    const Proposition_case& pc = ex.signs;
    const Data_predicates<double>& dpd = d.predicates;
    const std::pair<const char*, std::pair<int, double>> preds[] = {
        {"o_f . f_i", {pc.of_dot_f, dpd.of_dot_f}},
        {"o_f . g_i", {pc.of_dot_g, dpd.of_dot_g}},
        {"j2 . v_f", {pc.j2_dot_vf, dpd.j2_dot_vf}},
        {"k2 . v_f - cos 2eta^", {pc.k2vf_minus_cos, dpd.k2vf_minus_cos}}};
    for (const auto& pr : preds)
        if (sgn(pr.second.second) != pr.second.first)
            diffs.push_back({{"predicate", pr.first}, {"double_value", pr.second.second}, {"certified_sign", pr.second.first},
                             {"decided_by", ex.method}});
    Proposition_case dcase;
    dcase.of_dot_f = sgn(dpd.of_dot_f);
    dcase.of_dot_g = sgn(dpd.of_dot_g);
    if (dcase.which() != pc.which())
        diffs.push_back({{"proposition", "which applies"}, {"double", dcase.which()}, {"certified", pc.which()}});
}

struct Agreement {
    bool same = true, unsure = false;
};

/// Matches each certified solution with the nearest double one (by the A coefficients, not by
/// the label) and records the error bounds, the labels and the degrees.
json match_solutions(const Certified_construction& cc, const Double_run& d, json& diffs, Agreement& ag) {
    using TrI = Scalar_traits<Interval>;
    const Construction<double>& cd = d.c;
    json sols = json::array();
    ag.same = cd.count == cc.c.count;
    for (int n = 0; n < cc.c.count; ++n) {
        const Solution<Interval>& s = cc.c.solution[n];
        // the error is relative to the largest coefficient (near o_f = i, lambda and A grow without bound)
        double scale = 1;
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k) scale = std::max(scale, std::abs(TrI::to_double(s.A[j][k])));
        int match = -1;
        double best = 1e300, best_lower = 1e300;  // least upper bound (the match) and least lower bound over all
        for (int m = 0; m < cd.count; ++m) {
            double dist = 0, low = 0;
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 4; ++k) {
                    const Interval e = TrI::abs(enclose(exact(cd.solution[m].A[j][k])) - s.A[j][k]);
                    dist = std::max(dist, upper(e).convert_to<double>() / scale);
                    // (rounded to double, then shrunk by a relative 1e-12: still a lower bound)
                    low = std::max(low, lower(e).convert_to<double>() / scale * (1 - 1e-12));
                }
            best_lower = std::min(best_lower, low);  // a difference is proved only if every double solution is far
            if (dist < best) {
                best = dist;
                match = m;
            }
        }
        json e = {{"certified_branch", std::string(1, s.label)}, {"certified_k", integer_json(s.rho.k)}};
        if (match < 0) {
            ag.same = false;
            sols.push_back(e);
            continue;
        }
        const Solution<double>& ds = cd.solution[match];
        e["double_branch"] = std::string(1, ds.label);
        e["double_k"] = integer_json(ds.rho.k);
        // (a double k beyond 2^53 is not an exact integer count: it differs unless equal as a value)
        const bool same_k = mpz_class(ds.rho.k) == s.rho.k;
        e["max_coefficient_error_bound"] = best;  // relative to max(1, the largest |coefficient|)
        if (ds.label != s.label)
            diffs.push_back({{"label", "A/B"}, {"double", std::string(1, ds.label)}, {"certified", std::string(1, s.label)}});
        if (!same_k)
            diffs.push_back({{"degree k of rho", std::string(1, s.label)}, {"double", integer_json(ds.rho.k)},
                             {"certified", integer_json(s.rho.k)}, {"certified_k_is_least", s.k_minimal}});
        if (ds.a_exponent != s.a_exponent)
            diffs.push_back({{"parametrization a = 2^e", std::string(1, s.label)}, {"double", ds.a_exponent}, {"certified", s.a_exponent}});
        e["max_coefficient_error_lower_bound"] = best_lower;
        if (!same_k || best_lower > 1e-6) ag.same = false;
        else if (!(best < 1e-6)) ag.unsure = true;
        sols.push_back(e);
    }
    return sols;
}

}  // namespace

Claim prove_double_agreement(const Exact_data& ex, const Certified_construction& cc, const Double_run& d) {
    Claim c;
    c.id = "double-agreement";
    c.statement = "the double run returns the certified interpolants (same number, same degrees k, coefficients within 1e-6 relative)";
    c.method = "interval";
    json diffs = json::array();
    if (cc.decided && d.failure.empty()) decision_disagreements(cc, d, diffs);
    if (d.failure.empty()) predicate_disagreements(ex, d, diffs);
    json sols = json::array();
    if (!d.failure.empty()) {
        // valid data on which the double run fails: it returns no interpolant
        c.verdict = cc.decided && cc.c.count == 0 ? Verdict::proved : (cc.decided ? Verdict::refuted : Verdict::undecided);
        c.evidence["double_failure"] = d.failure;
    } else if (!cc.decided) {
        c.verdict = Verdict::undecided;
        c.evidence["reason"] = "the certified construction is undecided";
    } else {
        Agreement ag;
        sols = match_solutions(cc, d, diffs, ag);
        // refuted only on a proved difference (count, k, or an error certainly above 1e-6); an
        // enclosure too wide to tell leaves the claim undecided
        c.verdict = !ag.same ? Verdict::refuted : (ag.unsure ? Verdict::undecided : Verdict::proved);
        if (ag.same && ag.unsure) {
            c.evidence["reason"] = "an enclosure of the certified coefficients is too wide to decide whether the double run's are within 1e-6";
            c.evidence["too_wide"] = true;
        }
        c.evidence["enclosure_digits"] = cc.digits10;
    }
    c.evidence["solutions"] = sols;
    c.evidence["double_count"] = d.c.count;
    c.evidence["certified_count"] = cc.decided ? cc.c.count : -1;
    c.evidence["disagreements"] = diffs;
    return c;
}

}  // namespace rmdf
