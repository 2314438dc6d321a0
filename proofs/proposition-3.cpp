// Claim `proposition-3` (Appendix): when o_f . g_i = 0, k2 . v_f > cos 2eta^ (52) implies that
// exactly one of beta_A, beta_B satisfies (35).  Hypotheses exactly, conclusion certified.
#include "propositions.hpp"

namespace rmdf {

Claim prove_proposition_3(const Exact_data& ex, const Certified_construction& cc) {
    return detail::prove_proposition(3, "o_f . g_i != 0", ex, cc);
}

}  // namespace rmdf
