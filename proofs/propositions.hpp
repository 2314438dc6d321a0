// What the claims proposition-1, -3 and -4 share: the case of the data (o_f . f_i, o_f . g_i),
// the hypotheses of the proposition of that case, and its conclusion on the certified
// construction (exactly one of beta_A, beta_B satisfies (35)).
#pragma once

#include "rmdf/proofs/claims.hpp"

namespace rmdf::detail {

/// The claim proposition-`prop`.  `not_applying` says why the proposition's case is not the data's.
Claim prove_proposition(int prop, const char* not_applying, const Exact_data& ex, const Certified_construction& cc);

}  // namespace rmdf::detail
