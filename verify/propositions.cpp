// Claims `proposition-1`, `-3`, `-4` (the checker's side of proofs/proposition-1.cpp, -3, -4 and
// propositions.cpp): which proposition applies, its hypotheses, the number of admissible beta.
// Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

Jv proposition_claim(const Seg& s, int prop) {
    const Data_facts& f = s.facts;
    const bool applies = f.proposition() == prop, hyp = f.hypotheses();
    const int n = f.admissible_count();
    Jv ev = jo({{"signs", jo({{"j2 . v_f", ji(f.j2_dot_vf)},
                              {"k2 . v_f - cos 2eta^", ji(f.k2vf_minus_cos)},
                              {"o_f . f_i", ji(f.of_dot_f)},
                              {"o_f . g_i", ji(f.of_dot_g)},
                              {"v_f != k2", jb(!f.v_f_equals_k2)}})},
                {"applies", jb(applies)},
                {"admissible_betas", ji(n)}});
    if (applies) ev.set("hypotheses", jb(hyp));
    const std::string verdict = !applies || !hyp || n == 1 ? "proved" : "refuted";
    return make_claim("proposition-" + std::to_string(prop),
                      proposition_statement(prop, applies, hyp, proposition_not_applying(prop, f.of_dot_f, f.of_dot_g)), verdict, exact_algebraic,
                      ev);
}

}  // namespace rmdf::verify_detail
