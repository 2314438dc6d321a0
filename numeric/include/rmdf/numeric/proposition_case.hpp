// Which of Propositions 1, 3 and 4 the data are in and whether its hypotheses hold, from the
// signs of the data predicates (section 4 and the Appendix): the rule written once, for the
// certifier (numeric/predicates.hpp, proofs/) and the checker (verify/data_facts.hpp) alike.
#pragma once

namespace rmdf {

/// Signs of the data predicates, and what they imply (Propositions 1, 3, 4).
struct Proposition_case {
    int of_dot_f = 0, of_dot_g = 0, j2_dot_vf = 0, k2vf_minus_cos = 0, vf_minus_k2 = 1;

    /// 1, 3 or 4: the proposition whose case (o_f . f_i != 0 != o_f . g_i, o_f . g_i = 0,
    /// o_f . f_i = 0) the data are in.
    int which() const { return of_dot_g == 0 ? 3 : (of_dot_f == 0 ? 4 : 1); }
    /// Whether the hypotheses of that proposition hold.
    bool hypotheses() const {
        switch (which()) {
            case 1: return of_dot_f * of_dot_g * j2_dot_vf <= 0 && k2vf_minus_cos >= 0;  // (41)
            case 3: return k2vf_minus_cos > 0;                                           // (52)
            default: return vf_minus_k2 != 0;                                            // v_f != k2
        }
    }
};

}  // namespace rmdf
