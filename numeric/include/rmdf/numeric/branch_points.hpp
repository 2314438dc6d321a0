// The branch points of the construction and their names: written once, for the construction's
// record (numeric/decisions.hpp) and for the checker, which reads a double run's record by them
// (verify/double-agreement.cpp).
#pragma once

namespace rmdf {

enum class Branch : int {
    of_is_plus_i,   // |o_f x i|^2 = 0 with o_f . i > 0: o_f = o_i, no construction
    of_is_minus_i,  // |o_f + i|^2 = 0: n2 = j by (19)
    of_dot_i,       // sign of o_f . i, with of_is_plus_i
    eta_S,          // sign of S = sin 2 eta = -j2 . v_f: the labels of eta_A (49)
    admissible_A,   // sign of w . f_i for beta_A: condition (35)
    admissible_B,   // sign of w . f_i for beta_B: condition (35)
    rho_k_A,        // sign of k c_i + mu s_i for the chosen k, branch A (46)
    rho_km1_A,      // same for k - 1 (only when k > 2), branch A
    rho_k_B,
    rho_km1_B,
    count
};

/// The names of the branch points, as a double run's record and a certificate write them.
inline constexpr const char* branch_names[static_cast<int>(Branch::count)] = {"o_f = i",
                                                                              "o_f = -i",
                                                                              "o_f . i",
                                                                              "sign of -j2 . v_f (eta_A)",
                                                                              "(35) for beta_A",
                                                                              "(35) for beta_B",
                                                                              "rho_1 > 0 at k (A)",
                                                                              "rho_1 > 0 at k-1 (A)",
                                                                              "rho_1 > 0 at k (B)",
                                                                              "rho_1 > 0 at k-1 (B)"};
inline const char* branch_name(Branch b) { return branch_names[static_cast<int>(b)]; }

}  // namespace rmdf
