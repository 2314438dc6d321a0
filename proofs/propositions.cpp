// The shared body of the claims proposition-1, -3, -4 (see proofs/propositions.hpp).
#include "propositions.hpp"

namespace rmdf::detail {

Claim prove_proposition(int prop, const char* not_applying, const Exact_data& ex, const Certified_construction& cc) {
    const Proposition_case& pc = ex.signs;
    int admissible = -1;
    if (cc.decided) admissible = (cc.c.log.get(Branch::admissible_A) > 0) + (cc.c.log.get(Branch::admissible_B) > 0);
    const nlohmann::json signs = {{"o_f . f_i", pc.of_dot_f}, {"o_f . g_i", pc.of_dot_g}, {"j2 . v_f", pc.j2_dot_vf},
                                  {"k2 . v_f - cos 2eta^", pc.k2vf_minus_cos}, {"v_f != k2", pc.vf_minus_k2 != 0}};
    Claim c;
    c.id = "proposition-" + std::to_string(prop);
    c.method = ex.method;
    c.evidence = {{"signs", signs}, {"applies", pc.which() == prop}, {"admissible_betas", admissible}};
    if (pc.which() != prop) {
        c.statement = "Proposition " + std::to_string(prop) + " does not apply: " + not_applying;
        c.verdict = Verdict::proved;
    } else if (pc.hypotheses()) {
        c.statement = "Proposition " + std::to_string(prop) +
                      " applies and its hypotheses hold: exactly one of beta_A, beta_B satisfies (35)";
        c.evidence["hypotheses"] = true;
        if (admissible < 0) {
            c.verdict = Verdict::undecided;
            c.evidence["reason"] = "admissibility undecided at " + cc.undecided_at;
        } else {
            c.verdict = admissible == 1 ? Verdict::proved : Verdict::refuted;
            c.evidence["conclusion_decided_by"] = "the certified construction (interval, escalating)";
        }
    } else {
        c.statement = "Proposition " + std::to_string(prop) +
                      " applies but its hypotheses fail; the number of admissible beta is certified";
        c.evidence["hypotheses"] = false;
        c.verdict = admissible < 0 ? Verdict::undecided : Verdict::proved;
    }
    return c;
}

}  // namespace rmdf::detail
