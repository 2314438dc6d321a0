// Claim `proposition-4` (Appendix): when o_f . f_i = 0 and v_f != k2, exactly one of beta_A,
// beta_B satisfies (35).  Hypotheses exactly, conclusion certified.
#include "propositions.hpp"

namespace rmdf {

Claim prove_proposition_4(const Exact_data& ex, const Certified_construction& cc) {
    return detail::prove_proposition(4, ex.signs.of_dot_f != 0 ? "o_f . f_i != 0" : "o_f . g_i = 0 (Proposition 3's case)", ex, cc);
}

}  // namespace rmdf
