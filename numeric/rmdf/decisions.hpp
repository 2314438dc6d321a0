// The branch points of the construction and the record of how each was decided.
//
// Every sign the construction branches on goes through Context::sign(), which
// names the branch point.  The record lets a certifier compare the decisions of
// a double run with the certified ones, and lets an enclosure run that cannot
// decide a sign take the decision from an exact run ("filter, then escalate").
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include "rmdf/scalar_traits.hpp"

namespace rmdf {

enum class Branch : int {
    of_is_plus_i,       // |o_f x i|^2 = 0 with o_f . i > 0: o_f = o_i, no construction
    of_is_minus_i,      // |o_f + i|^2 = 0: n2 = j by (19)
    of_dot_i,           // sign of o_f . i, with of_is_plus_i
    eta_S,              // sign of S = sin 2 eta = -j2 . v_f: the labels of eta_A (49)
    double_root,        // sign of D^2 = delta^2 |k2 - v_f|^2: the two roots of (2) coincide
    half_angle_plus,    // sign of sin 2beta for the root with +D
    half_angle_minus,   // sign of sin 2beta for the root with -D
    root_A_G0,          // sign of Re(z e^{-i eta_A}) of (51) at the + root
    root_A_G1,          // same at the - root
    root_A,             // which root satisfies the unsquared (51) for eta_A (when both G > 0)
    root_B_G0,
    root_B_G1,
    root_B,
    admissible_A,       // sign of w . f_i for beta_A: condition (35)
    admissible_B,       // sign of w . f_i for beta_B: condition (35)
    rho_k_A,            // sign of k c_i + mu s_i for the chosen k, branch A (46)
    rho_km1_A,          // same for k - 1 (only when k > 2), branch A
    rho_k_B,
    rho_km1_B,
    count
};

inline const char* branch_name(Branch b) {
    static const char* const names[] = {
        "o_f = i", "o_f = -i", "o_f . i", "sign of -j2 . v_f (eta_A)", "double root of (51)",
        "sign of sin 2beta (+ root)", "sign of sin 2beta (- root)", "Re of (51) at + root (A)",
        "Re of (51) at - root (A)", "root of (51) for eta_A", "Re of (51) at + root (B)",
        "Re of (51) at - root (B)", "root of (51) for eta_B", "(35) for beta_A", "(35) for beta_B", "rho_1 > 0 at k (A)",
        "rho_1 > 0 at k-1 (A)", "rho_1 > 0 at k (B)", "rho_1 > 0 at k-1 (B)"};
    return names[static_cast<int>(b)];
}

/// One decided sign per branch point (a branch point is met at most once per run).
class Decision_log {
public:
    static constexpr int none = 2;
    Decision_log() { sign_.fill(none); }
    void set(Branch b, int s) { sign_[static_cast<int>(b)] = s; }
    bool has(Branch b) const { return sign_[static_cast<int>(b)] != none; }
    int get(Branch b) const { return sign_[static_cast<int>(b)]; }
    /// Whether the decision was taken from the known log (not decided by the arithmetic of T).
    void set_from_known(Branch b) { from_known_[static_cast<int>(b)] = true; }
    bool from_known(Branch b) const { return from_known_[static_cast<int>(b)]; }
    /// The degree k of rho chosen for branch 0 (A) or 1 (B); 0 when none.
    void set_k(int branch, int k) { k_[static_cast<std::size_t>(branch)] = k; }
    int get_k(int branch) const { return k_[static_cast<std::size_t>(branch)]; }

private:
    std::array<int, static_cast<int>(Branch::count)> sign_{};
    std::array<bool, static_cast<int>(Branch::count)> from_known_{};
    std::array<int, 2> k_{};
};

/// How a run decides signs.  `known`, when set, holds decisions taken elsewhere
/// on the same data (typically exactly, from shallow data-level predicates or an
/// exact run).  An exact or floating-point T takes them as they are (skipping a
/// costly zero test, or a sign that rounding made noise); an enclosure computes
/// its own sign, must agree with a known one when it is certain, and takes the
/// known one when it is not.  Without a known decision an
/// undecided sign throws Undecided.
template <class T>
struct Context {
    const Decision_log* known = nullptr;
    Decision_log log;

    int sign(Branch b, const T& x) {
        int v;
        if (!Scalar_traits<T>::is_enclosure && known && known->has(b)) {
            v = known->get(b);
            log.set_from_known(b);
        } else {
            const Uncertain_sign s = Scalar_traits<T>::sign(x);
            if (s.is_certain()) {
                v = s.value();
                if (Scalar_traits<T>::is_enclosure && known && known->has(b) && known->get(b) != v)
                    throw std::logic_error(std::string("an enclosure contradicts the exact decision at ") + branch_name(b) + " (" + std::to_string(v) + " vs " + std::to_string(known->get(b)) + ")");
            } else if (known && known->has(b) && s.lo() <= known->get(b) && known->get(b) <= s.hi()) {
                v = known->get(b);
                log.set_from_known(b);
            } else {
                throw Undecided(branch_name(b));
            }
        }
        log.set(b, v);
        return v;
    }
};

}  // namespace rmdf
