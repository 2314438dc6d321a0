// The shared body of the claims proposition-1, -3, -4 (see proofs/propositions.hpp).
#include "propositions.hpp"

#include "rmdf/verify/format.hpp"

namespace rmdf::detail {

Claim prove_proposition(int prop, const Exact_data& ex, const Certified_construction& cc) {
    const Proposition_case& pc = ex.signs;
    int admissible = -1;
    if (cc.decided) admissible = (cc.c.log.get(Branch::admissible_A) > 0) + (cc.c.log.get(Branch::admissible_B) > 0);
    const nlohmann::json signs = {{"o_f . f_i", pc.of_dot_f},
                                  {"o_f . g_i", pc.of_dot_g},
                                  {"j2 . v_f", pc.j2_dot_vf},
                                  {"k2 . v_f - cos 2eta^", pc.k2vf_minus_cos},
                                  {"v_f != k2", pc.vf_minus_k2 != 0}};
    const bool applies = pc.which() == prop, hyp = pc.hypotheses();
    Claim c;
    c.id = "proposition-" + std::to_string(prop);
    c.method = format::exact_algebraic;
    c.statement = format::proposition_statement(prop, applies, hyp, format::proposition_not_applying(prop, pc.of_dot_f, pc.of_dot_g));
    c.evidence = {{"signs", signs}, {"applies", applies}, {"admissible_betas", admissible}};
    if (applies) c.evidence["hypotheses"] = hyp;
    if (applies && admissible < 0) {
        c.verdict = Verdict::undecided;
        c.evidence["reason"] = "admissibility undecided at " + cc.undecided_at;
    } else {
        c.verdict = !applies || !hyp || admissible == 1 ? Verdict::proved : Verdict::refuted;
    }
    return c;
}

}  // namespace rmdf::detail
