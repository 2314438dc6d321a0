// Claim `proposition-3` (section 4 and the Appendix): which case the data are in, whether
// the proposition's hypotheses hold (decided exactly: Proposition_case, rmdf/numeric/predicates.hpp),
// and its conclusion -- exactly one of beta_A, beta_B satisfies (35) -- on the certified construction.
#include "propositions.hpp"

namespace rmdf {

Claim prove_proposition_3(const Exact_data& ex, const Certified_construction& cc) { return detail::prove_proposition(3, ex, cc); }

}  // namespace rmdf
