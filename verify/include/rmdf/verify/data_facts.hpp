// What the checker derives from a segment's statement alone, with its own code and nothing of
// the construction (numeric/construction.hpp) or the certifier (proofs/): every data-level fact
// of the scheme, exactly.
//
// The data are read as Lazy numbers (rmdf/exact/lazy.hpp: enclosures at rising precision, the
// tower of quadratic extensions only for a sign they cannot decide), validated as the tool
// validates its input, completed to orthonormal frames (o = p/|p|, u' the unit part of u
// orthogonal to o, v' = o x u') and rotated to the standard frame x -> (x . o_i, -x . u_i,
// -x . v_i); then, as the paper defines them: f_i, g_i (3), (15), n2 (19) (j at o_f = -i), j2,
// k2 (38), delta (39), cos 2eta^ (40), eta (49), and for each branch beta = arg(e^{i eta} -
// delta) (the closed form of (51), docs/derivations.md), w (22), the sign of (35), Lemma 1's
// five vectors, the true interpolant (24)-(34), and the least degree k of rho (46) from
// mu = 4 (|w| - w . i)/(w . f_i).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rmdf/exact/lazy.hpp"
#include "rmdf/numeric/proposition_case.hpp"
#include "rmdf/numeric/quaternion.hpp"

namespace rmdf {

using LV = Vec3<Lazy>;
using LQ = Quat<Lazy>;

/// One value of beta (0: beta_A, 1: beta_B).
struct Branch_facts {
    int admissible = 0;            ///< the sign of w . f_i: (35) holds iff > 0
    Lazy cos_beta, sin_beta;       ///< the solution of (51)
    LV w;                          ///< (22)
    std::array<int, 5> lemma_1{};  ///< signs of |w|^2, |w x i|^2, |w1|^2, |w2|^2, |g_i x (w1 x w2)|^2
    // the true interpolant in the paper's parametrization (admissible branches)
    Lazy lambda, cos_phi1, sin_phi1, mu;  ///< (33), (32), (34)
    LQ A[3];                              ///< (18), (23)
    Lazy q;                               ///< -mu s_i / c_i of (46): rho_1 > 0 iff k > q a (a: the Moebius factor)
};

struct Data_facts {
    std::string invalid;  ///< non-empty: the statement is not valid input ("u_i: not a unit vector ..."), as the tool refuses it
    bool rational_input = true;
    bool o_f_equals_o_i = false, o_f_equals_minus_o_i = false;
    int c_i_sign = 0;
    /// The given frames' defects (initial, final): |u|^2 - 1, |v|^2 - 1, u . v, u . o, v . o,
    /// (u x v) . o - 1, |u' - u|, |v' - v|.
    std::array<std::array<Lazy, 8>, 2> defect;
    static constexpr const char* defect_names[8] = {"unit_u",  "unit_v",     "u_dot_v",      "u_dot_o",
                                                    "v_dot_o", "handedness", "completion_u", "completion_v"};

    // the user's data, completed (valid only when the data claim holds)
    LV p_i, p_f, o_i, u_i, v_i, o_f, u_f, v_f, t_unit;
    Lazy d_i, d_f;
    // in the standard frame
    LV f, g, n2;
    Lazy s_over_c;  ///< s_i / c_i of (3)
    int of_dot_f = 0, of_dot_g = 0, j2_dot_vf = 0, k2vf_minus_cos = 0;
    bool v_f_equals_k2 = false;
    int S_sign = 0;  ///< sign of S = sin 2eta = -j2 . v_f (49): the label of eta_A
    Branch_facts branch[2];

    /// 1, 3 or 4: the proposition whose case the data are in.
    int proposition() const { return cases().which(); }
    /// The signs as the rule of rmdf/numeric/proposition_case.hpp takes them.
    Proposition_case cases() const { return {of_dot_f, of_dot_g, j2_dot_vf, k2vf_minus_cos, v_f_equals_k2 ? 0 : 1}; }
    /// Its hypotheses: (41), (52), or v_f != k2.
    bool hypotheses() const;
    int admissible_count() const { return (branch[0].admissible > 0) + (branch[1].admissible > 0); }
    /// The standard frame's coordinates of a user vector.
    LV to_standard(const LV& x) const;
    /// A standard-frame vector in the user's coordinates.
    LV to_user(const LV& x) const;
};

/// \pre an Lazy_arena is current (the facts live in it).  \param tolerance the frame checks'.
/// \throws Input_error for an expression that cannot be evaluated (as the reader does),
///         Lazy_undecidable when a sign is beyond the exact stage.
Data_facts derive_data_facts(const Segment_input& in, const Rational& tolerance);

/// a = 2^e for an integer e (|e| <= 4096): the balanced parametrization's factors.
bool power_of_two(const Rational& a);
/// Whether the factor a balances the true interpolant's end speeds within the format's limit
/// (format::balance_limit2: the squared speed ratio within [1/4.41, 4.41]), decided exactly.
bool balances(const Branch_facts& b, const Rational& a);
/// A refusal by max_degree in the balanced parametrization is a fact of the data only when no other
/// balancing factor emits the branch: k grows with a (k = max(2, floor(q a) + 1)), so the one to try is
/// a/2.  Returns its degree k when a/2 is a power of two that balances and needs k <= max_degree (then the
/// branch must be emitted with a/2, by the certifier and in the checker's eyes), else 0.
mpz_class emitted_at_half(const Branch_facts& b, const Rational& a, long max_degree);

/// An audited curve g against the true interpolant of branch b (its facts), up to the Moebius
/// reparametrization s = a t / ((1 - t) + a t) with a^2 = g's end speed at 0 over the true one's
/// (end_speed2): g's frames (13) at t = j/64, j = 0..64 (the user's coordinates, as the audit turns
/// them; none where g's frame is undefined: no match) within `threshold` of the true frames at s, and
/// g's rho the true one: of the degree k = max(2, floor(a q) + 1) of (46) with the Bernstein coefficients
/// rho_0 = d_i, rho_1 = d_i (1 - a q / k), rho_f = d_f (every later one), each within threshold times
/// its own size (|c_j|, and at least min(d_i, d_f): a coefficient near 0 is held to the nearer key's
/// distance; relative to the larger distance alone a curve could end 50% off a key 1e9 times nearer
/// than the other, the thirteenth red team's S1) -- or, of another degree m, the same when both are
/// elevated to the degree max(k, m)
/// (a polynomial, not a list: written in a higher degree it is the same rho), not compared (`beyond`)
/// past max_rho_elevation_degree or, when g's must be elevated, max_rho_elevation_work.  Decided exactly
/// against the interpolant the statement determines, never against a witness's rounding of it; the
/// certifier and the checker both call it.  \pre b admissible, a Lazy_arena current.
struct True_match {
    Lazy a2;  ///< the Moebius factor squared (0 when g's end speed at 0 is 0: no match)
    bool frames = false, rho = false, matches = false;
    bool beyond =
        false;  ///< a^2 outside [2^-max_moebius_log2, 2^max_moebius_log2], or rho past its elevation budgets: not compared (the claim is undecided)
};
/// The largest |log2 a^2| of a Moebius factor the comparison takes on (a budget, docs/trusted-base.md:
/// past it the samples s = a t / ((1 - t) + a t) are numbers of thousands of digits at every t).
inline constexpr int max_moebius_log2 = 512;
/// The largest degree to which an audited rho of another degree than the interpolant's, and the
/// interpolant's, are elevated to be compared, and the largest (n + 1)(m + 1) of an elevation of g's
/// rho from degree m to n (budgets, docs/trusted-base.md).
inline constexpr unsigned long max_rho_elevation_degree = 4096;
inline constexpr unsigned long max_rho_elevation_work = 1 << 16;
True_match match_true_interpolant(const Data_facts& facts, int b, const Rational& g_speed2_0, const std::vector<std::array<LV, 3>>& g_frames,
                                  const mpz_class& g_k, const std::vector<Rational>& g_rho, const Rational& threshold);

/// A constant turn of a curve's frame about o, u' = c u + s v, v' = -s u + c v (c^2 + s^2 = 1): an
/// audited curve given by control points has its A only up to A e^(i theta), and its claims on the
/// frame are made on the turn that puts u(0) along the data's u_i in the image plane, whatever theta
/// its witness holds (the certifier and the checker both take it from here).
struct Frame_turn {
    bool on = false;
    Lazy c, s;
};
/// That turn of the frame (u0, v0) at t = 0 toward u_i: c + i s = (u_i . u0 + i u_i . v0) / |...|
/// (none when u_i lies along o(0)).  \pre a Lazy_arena is current.
Frame_turn turn_toward(const LV& u_i, const LV& u0, const LV& v0);

/// 16 |o'(t)|^2 at t = 0 (end 0) or 1 (end 1) of o = A i A* / |A|^2 for a quadratic A (9).
template <class T> T end_speed2(const Quat<T> (&A)[3], int end) {
    const Quat<T> q = end == 0 ? A[0].conj() * A[1] : A[2].conj() * A[1];
    const T n = norm2(end == 0 ? A[0] : A[2]);
    return (q.y * q.y + q.z * q.z) / (n * n);
}

}  // namespace rmdf
