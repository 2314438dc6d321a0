// Claim `double-agreement`: the double run returns the certified interpolants -- the same number,
// the same degrees k, coefficients within 1e-6 of the emitted curves' (relative to the largest),
// compared exactly (each double is an exact rational).  Evidence: every data-level decision,
// data predicate, proposition, A/B label, degree k and Moebius exponent where the double run
// differed.
#include <cmath>

#include "rmdf/exact/decimal.hpp"
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

/// The data-level branch points where the double run decided differently from the exact decisions.
void decision_disagreements(const Decision_log& certified, const Double_run& d, json& diffs) {
    for (int b = 0; b < static_cast<int>(Branch::count); ++b) {
        const Branch br = static_cast<Branch>(b);
        bool compared = false;
        for (const char* name : format::compared_decisions) compared = compared || branch_name(br) == std::string(name);
        if (compared && certified.has(br) && d.c.log.has(br) && certified.get(br) != d.c.log.get(br))
            diffs.push_back({{"decision", branch_name(br)}, {"double", d.c.log.get(br)}, {"certified", certified.get(br)}});
    }
}

/// The data predicates and the proposition where the double run's signs differ from the exact ones.
void predicate_disagreements(const Exact_data& ex, const Double_run& d, json& diffs) {
    const auto sgn = [](double x) { return (x > 0) - (x < 0); };
    const Proposition_case& pc = ex.signs;
    const Data_predicates<double>& dpd = d.predicates;
    const std::pair<const char*, std::pair<int, double>> preds[] = {{"o_f . f_i", {pc.of_dot_f, dpd.of_dot_f}},
                                                                    {"o_f . g_i", {pc.of_dot_g, dpd.of_dot_g}},
                                                                    {"j2 . v_f", {pc.j2_dot_vf, dpd.j2_dot_vf}},
                                                                    {"k2 . v_f - cos 2eta^", {pc.k2vf_minus_cos, dpd.k2vf_minus_cos}}};
    for (const auto& pr : preds)
        if (sgn(pr.second.second) != pr.second.first)
            diffs.push_back({{"predicate", pr.first}, {"double_sign", sgn(pr.second.second)}, {"certified_sign", pr.second.first}});
    Proposition_case dcase;
    dcase.of_dot_f = sgn(dpd.of_dot_f);
    dcase.of_dot_g = sgn(dpd.of_dot_g);
    if (dcase.which() != pc.which()) diffs.push_back({{"proposition", "which applies"}, {"double", dcase.which()}, {"certified", pc.which()}});
}

int exponent_of(const Rational& a) {
    int e = 0;
    for (Rational x = a; x > 1; x /= 2) ++e;
    for (Rational x = a; x < 1; x *= 2) --e;
    return e;
}

/// Matches each emitted curve with the nearest double solution (by the A coefficients, exactly,
/// not by the label) and records the error, the labels and the degrees; the matched solution's W
/// must agree too.
json match_solutions(const std::vector<Rational_curve>& curves, const Double_run& d, json& diffs, bool& same) {
    const Construction<double>& cd = d.c;
    json sols = json::array();
    same = cd.count == static_cast<int>(curves.size());
    for (const Rational_curve& c : curves) {
        Rational scale = 1;  // relative to max(1, the largest |coefficient|)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k) scale = std::max(scale, Rational(abs(c.A[j][k])));
        const std::string cl(1, c.label);
        json e = {{"certified_branch", cl}, {"certified_k", c.k().get_str()}};
        int match = -1;
        Rational best;
        for (int m = 0; m < cd.count; ++m) {
            Rational err = 0;
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 4; ++k) err = std::max(err, Rational(abs(exact(cd.solution[m].A[j][k]) - c.A[j][k])));
            err /= scale;
            if (match < 0 || err < best) match = m, best = err;
        }
        if (match < 0) {
            same = false;
            sols.push_back(e);
            continue;
        }
        const Solution<double>& ds = cd.solution[match];
        const mpz_class dk(ds.rho.k);
        e["double_branch"] = std::string(1, ds.label);
        e["double_k"] = dk.get_str();
        e["max_coefficient_error"] = decimal_text(best, format::digits, Rounding::up);
        if (ds.label != c.label) diffs.push_back({{"label", "A/B"}, {"double", std::string(1, ds.label)}, {"certified", cl}});
        if (dk != c.k()) diffs.push_back({{"degree k of rho", cl}, {"double", dk.get_str()}, {"certified", c.k().get_str()}});
        const int ce = exponent_of(c.a);
        if (ds.a_exponent != ce) diffs.push_back({{"parametrization a = 2^e", cl}, {"double", ds.a_exponent}, {"certified", ce}});
        // W (14) too, relative to max(1, its largest |coefficient|): named where A agrees (where A
        // does not, W, a function of A, follows it)
        Rational wscale = 1, werr = 0;
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k) {
                wscale = std::max(wscale, Rational(abs(c.W[j][k])));
                werr = std::max(werr, Rational(abs(exact(ds.W[j][k]) - c.W[j][k])));
            }
        werr /= wscale;
        if (best <= format::agreement_threshold() && werr > format::agreement_threshold())
            diffs.push_back({{"W of (14)", cl}, {"relative_error", decimal_text(werr, format::digits, Rounding::up)}});
        same = same && dk == c.k() && best <= format::agreement_threshold() && werr <= format::agreement_threshold();
        sols.push_back(e);
    }
    return sols;
}

}  // namespace

Claim prove_double_agreement(const Exact_data& ex, const Decision_log& certified, const std::vector<Rational_curve>& curves, const Double_run& d) {
    Claim c;
    c.id = "double-agreement";
    c.statement = format::double_agreement_statement();
    c.method = format::exact_rational;
    json diffs = json::array(), sols = json::array();
    c.evidence = {{"certified_count", curves.size()}, {"double_count", d.failure.empty() ? d.c.count : 0}};
    if (!d.failure.empty()) {
        // valid data on which the double run fails: it returns no interpolant
        c.verdict = curves.empty() ? Verdict::proved : Verdict::refuted;
        c.evidence["double_failure"] = d.failure;
    } else {
        decision_disagreements(certified, d, diffs);
        predicate_disagreements(ex, d, diffs);
        bool same = true;
        sols = match_solutions(curves, d, diffs, same);
        c.verdict = same ? Verdict::proved : Verdict::refuted;
    }
    c.evidence["solutions"] = sols;
    c.evidence["disagreements"] = diffs;
    return c;
}

}  // namespace rmdf
