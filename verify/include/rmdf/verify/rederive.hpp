// What `rmdf verify` re-derives from a certificate's input alone, with its own code and
// nothing of numeric/construction.hpp or proofs/: the data-level facts of the scheme.
//
// The data are completed to orthonormal frames and rotated to the standard frame
// (i, -j, -k) exactly, in the tower of quadratic extensions of the data
// (exact/rmdf/quadratic_tower.hpp); then, as the paper defines them: n2 (19), j2, k2 (38),
// delta (39), cos 2eta^ (40), f_i, g_i (3), (15), eta (49), and for each branch
// beta = arg(e^{i eta} - delta) (the closed form of (51); README, "Beyond the paper") with w of
// (22), the sign of (35), and the least degree k of rho from mu = 4 (|w| - w . i)/(w . f_i).
// Every sign is exact.  Lemma 1's five vectors are enclosed in intervals.  When the tower would
// be too tall (more than Tower::max_generators distinct square roots), `decided` is false and
// the facts are not re-derived (the caller lists them as recorded, not re-derived).
#pragma once

#include <string>

#include <gmpxx.h>

#include "rmdf/input/input.hpp"

namespace rmdf {

struct Rederived {
    bool decided = false;
    std::string why;  ///< when not decided
    // the data claim
    bool o_f_equals_o_i = false, o_f_equals_minus_o_i = false;
    int c_i_sign = 0;
    // the data predicates of Propositions 1, 3, 4 (signs) and v_f = k2
    int of_dot_f = 0, of_dot_g = 0, j2_dot_vf = 0, k2vf_minus_cos = 0;
    bool v_f_equals_k2 = false;
    // per branch (0: beta_A, 1: beta_B): the sign of (35), and for an admissible one its least k,
    // and whether Lemma 1's five vectors are certainly nonzero
    int admissible[2] = {0, 0};
    mpz_class k[2];
    bool lemma_1[2] = {false, false};

    /// 1, 3 or 4: the proposition whose case the data are in.
    int proposition() const { return of_dot_g == 0 ? 3 : (of_dot_f == 0 ? 4 : 1); }
    /// Whether its hypotheses hold: (41), (52), or v_f != k2.
    bool hypotheses() const;
    int admissible_count() const { return (admissible[0] > 0) + (admissible[1] > 0); }
};

/// \pre the input reads as a segment (it may be degenerate: o_f = o_i is reported, not thrown).
/// \param a  the Moebius factor of each branch's parametrization (1: the paper's): the least k is
///           that of (46) for mu a (README, "Beyond the paper").
Rederived rederive(const Segment_input& in, const mpq_class (&a)[2]);

}  // namespace rmdf
