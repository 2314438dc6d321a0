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
    constexpr bool possibly_zero() const { return lo_ <= 0 && hi_ >= 0; }

private:
    int lo_, hi_;
};

/// Thrown when a branch of the construction needs a sign that the current
/// arithmetic cannot decide.  `what_id` names the branch point.
struct Undecided : std::runtime_error {
    explicit Undecided(const std::string& id)
        : std::runtime_error("undecided sign at " + id), what_id(id) {}
    std::string what_id;
};

}  // namespace rmdf
