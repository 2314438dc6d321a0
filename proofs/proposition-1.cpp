// Claim `proposition-1` (section 4 and the Appendix): when o_f . f_i != 0 and o_f . g_i != 0,
// the inequalities (41), (o_f . f_i)(o_f . g_i)(j2 . v_f) <= 0 and k2 . v_f >= cos 2eta^,
// imply that exactly one of beta_A, beta_B satisfies (35).  The hypotheses are decided
// exactly (Proposition_case::hypotheses, numeric/include/rmdf/numeric/predicates.hpp), the conclusion on the
// certified construction.
#include "propositions.hpp"

namespace rmdf {

Claim prove_proposition_1(const Exact_data& ex, const Certified_construction& cc) {
    return detail::prove_proposition(1, ex.signs.of_dot_g == 0 ? "o_f . g_i = 0" : "o_f . f_i = 0", ex, cc);
}

}  // namespace rmdf
