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

#include "rmdf/numeric/branch_points.hpp"
#include "rmdf/numeric/scalar_traits.hpp"

namespace rmdf {

/// One decided sign per branch point (a branch point is met at most once per run), and the
/// two choices a run makes that are not signs: the degree k of rho (an integer of any size,
/// as decimal text) and the exponent e of the Moebius factor a = 2^e (balanced parametrization).
class Decision_log {
public:
    static constexpr int none = 2;
    static constexpr int no_exponent = -(1 << 30);
    Decision_log() {
        sign_.fill(none);
        e_.fill(no_exponent);
    }
    Decision_log(const Decision_log&) = default;
    Decision_log(Decision_log&&) = default;
    Decision_log& operator=(Decision_log&&) = default;
    /// The copy every construction makes of its context's log (construct()): a run over double or
    /// MPFR records no k and no candidate, so the texts are copied only when one of them is set
    /// (an out-of-line string assignment per text would cost more than the signs).
    Decision_log& operator=(const Decision_log& o) {
        sign_ = o.sign_;
        within_rounding_ = o.within_rounding_;
        e_ = o.e_;
        for (std::size_t b = 0; b < 2; ++b) {
            if (!k_[b].empty() || !o.k_[b].empty()) k_[b] = o.k_[b];
            if (!candidate_[b].empty() || !o.candidate_[b].empty()) candidate_[b] = o.candidate_[b];
        }
        return *this;
    }
    void set(Branch b, int s) { sign_[static_cast<int>(b)] = s; }
    bool has(Branch b) const { return sign_[static_cast<int>(b)] != none; }
    int get(Branch b) const { return sign_[static_cast<int>(b)]; }
    /// Whether a rounded run (double, MPFR) decided the sign of a value within its rounding margin
    /// of zero (Scalar_traits<T>::rounding_margin): the decision may be rounding's, not the data's.
    void set_within_rounding(Branch b) { within_rounding_[static_cast<int>(b)] = true; }
    bool within_rounding(Branch b) const { return within_rounding_[static_cast<int>(b)]; }
    /// The degree k of rho chosen for branch 0 (A) or 1 (B), as decimal text; empty when none.
    /// (Recorded by exact and enclosure runs, which hand it to one another.)
    void set_k(int branch, std::string k) { k_[static_cast<std::size_t>(branch)] = std::move(k); }
    const std::string& get_k(int branch) const { return k_[static_cast<std::size_t>(branch)]; }
    /// An enclosure that could not place floor(q) of (46) records the integer n it straddles, so that
    /// an exact decision of the sign of n - q can settle k (decimal text; empty when none).
    void set_degree_candidate(int branch, std::string n) { candidate_[static_cast<std::size_t>(branch)] = std::move(n); }
    const std::string& get_degree_candidate(int branch) const { return candidate_[static_cast<std::size_t>(branch)]; }
    /// The exponent e of a = 2^e chosen for branch 0 or 1 (no_exponent when none).
    void set_exponent(int branch, int e) { e_[static_cast<std::size_t>(branch)] = e; }
    int get_exponent(int branch) const { return e_[static_cast<std::size_t>(branch)]; }

    /// One line of text (signs, k, e), and back: how a child process hands its decisions over.
    std::string serialize() const {
        std::string out;
        for (int x : sign_) out += std::to_string(x) + " ";
        for (int b = 0; b < 2; ++b) out += (k_[b].empty() ? "-" : k_[b]) + " " + std::to_string(e_[b]) + " ";
        return out;
    }
    /// 	hrows std::invalid_argument on malformed text.
    static Decision_log parse(const std::string& text) {
        Decision_log d;
        std::size_t pos = 0;
        auto next = [&]() {
            while (pos < text.size() && text[pos] == ' ') ++pos;
            const std::size_t end = text.find(' ', pos);
            if (pos >= text.size() || end == std::string::npos) throw std::invalid_argument("decision log: truncated");
            std::string w = text.substr(pos, end - pos);
            pos = end;
            return w;
        };
        for (int& x : d.sign_) x = std::stoi(next());
        for (int b = 0; b < 2; ++b) {
            const std::string k = next();
            d.k_[static_cast<std::size_t>(b)] = k == "-" ? std::string() : k;
            d.e_[static_cast<std::size_t>(b)] = std::stoi(next());
        }
        return d;
    }

private:
    std::array<int, static_cast<int>(Branch::count)> sign_{};
    std::array<bool, static_cast<int>(Branch::count)> within_rounding_{};
    std::array<std::string, 2> k_{};
    std::array<std::string, 2> candidate_{};
    std::array<int, 2> e_{};
};

/// How a run decides signs.  `known`, when set, holds decisions taken elsewhere
/// on the same data (typically exactly, from shallow data-level predicates or an
/// exact run).  An exact or floating-point T takes them as they are (skipping a
/// costly zero test, or a sign that rounding made noise); an enclosure computes
/// its own sign, must agree with a known one when it is certain, and takes the
/// known one when it is not.  Without a known decision an
/// undecided sign throws Undecided.
template <class T> struct Context {
    const Decision_log* known = nullptr;
    Decision_log log;

    int sign(Branch b, const T& x) {
        int v;
        if (!Scalar_traits<T>::is_enclosure && known && known->has(b)) {
            v = known->get(b);
        } else {
            const Uncertain_sign s = Scalar_traits<T>::sign(x);
            if constexpr (!Scalar_traits<T>::is_exact && !Scalar_traits<T>::is_enclosure)
                if (Scalar_traits<T>::to_double(Scalar_traits<T>::abs(x)) < Scalar_traits<T>::rounding_margin()) log.set_within_rounding(b);
            if (s.is_certain()) {
                v = s.value();
                if (Scalar_traits<T>::is_enclosure && known && known->has(b) && known->get(b) != v)
                    throw std::logic_error(std::string("an enclosure contradicts the exact decision at ") + branch_name(b) + " (" +
                                           std::to_string(v) + " vs " + std::to_string(known->get(b)) + ")");
            } else if (known && known->has(b) && s.lo() <= known->get(b) && known->get(b) <= s.hi()) {
                v = known->get(b);
            } else {
                throw Undecided(branch_name(b));
            }
        }
        log.set(b, v);
        return v;
    }
};

}  // namespace rmdf
