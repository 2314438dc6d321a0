// What the claims proposition-1, -3 and -4 share: the case of the data (o_f . f_i, o_f . g_i),
// the hypotheses of the proposition of that case, and its conclusion on the certified
// construction (exactly one of beta_A, beta_B satisfies (35)).
#pragma once

#include "rmdf/proofs/claims.hpp"

namespace rmdf::detail {

/// The claim proposition-`prop` (its statement: rmdf/verify/format.hpp).
Claim prove_proposition(int prop, const Exact_data& ex, const Certified_construction& cc);

}  // namespace rmdf::detail
