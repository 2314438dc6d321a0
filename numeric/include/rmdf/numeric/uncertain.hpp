// Three-valued signs, in the manner of CGAL's Uncertain<T>.
//
// A sign computed on an enclosure may be undecided: the enclosure contains
// both signs.  Undecided is a result, not an error; code that needs a
// decided sign asks for it with `decide()`, which throws `Undecided`, and the
// caller escalates (more bits, then exact arithmetic).
#pragma once

#include <stdexcept>
#include <string>

namespace rmdf {

/// A sign in {-1, 0, +1} known to lie in [lo, hi].
class Uncertain_sign {
public:
    constexpr Uncertain_sign(int s) : lo_(s), hi_(s) {}  // NOLINT: a decided sign converts
    constexpr Uncertain_sign(int lo, int hi) : lo_(lo), hi_(hi) {}
    static constexpr Uncertain_sign indeterminate() { return {-1, 1}; }

    constexpr bool is_certain() const { return lo_ == hi_; }
    constexpr int lo() const { return lo_; }
    constexpr int hi() const { return hi_; }
    /// The sign; precondition is_certain().
    constexpr int value() const { return lo_; }

    constexpr bool certainly_positive() const { return lo_ > 0; }
    constexpr bool certainly_negative() const { return hi_ < 0; }
    constexpr bool certainly_zero() const { return lo_ == 0 && hi_ == 0; }

private:
    int lo_, hi_;
};

/// Why an enclosure run stopped: the kind of branch point it could not decide (the escalation
/// chooses its next stage by this, never by the words of the message).
enum class Undecided_reason {
    data_sign,       ///< a data-level sign of the construction (decisions.hpp's branch points)
    moebius_factor,  ///< the exponent of the balanced parametrization's factor
    degree_bound,    ///< the bound q of (46) is not finite in the enclosure
    least_degree,    ///< the least degree k of rho (46): floor(q) straddles an integer
    not_finite,      ///< an enclosure of the solution is not finite
};

/// Thrown when a branch of the construction needs a sign that the current
/// arithmetic cannot decide.  `what_id` names the branch point (for messages and the stages),
/// `reason` says what kind it is (for the escalation).
struct Undecided : std::runtime_error {
    explicit Undecided(const std::string& id, Undecided_reason r = Undecided_reason::data_sign)
        : std::runtime_error("undecided sign at " + id), what_id(id), reason(r) {}
    std::string what_id;
    Undecided_reason reason;
};

}  // namespace rmdf
