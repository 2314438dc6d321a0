// The checker's typed reading of certificate fields (private to verify/).  Every read names its
// field; a value of the wrong kind, a key that is missing, unknown or repeated, a rational that
// is not in lowest terms or too large, an integer that is not an integer: each is a failure
// with the field's path, and the read throws Rejected (the caller stops reading that part).
// Nothing is read with a default.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include <gmpxx.h>

#include "rmdf/numeric/quaternion.hpp"
#include "rmdf/verify/json.hpp"

namespace rmdf::verify_detail {

using Rational = mpq_class;
using QR = Quat<Rational>;
using VR = Vec3<Rational>;

/// A failure already recorded: stop reading this part of the certificate.
struct Rejected {};

/// The largest rational a witness may hold (bits of numerator plus denominator): beyond it the
/// certificate is refused before any arithmetic (a memory guard; emitted curves stay below it:
/// rho_1 of (46) carries the digits of k, and k < 10^100000, format::max_degree_digits).
inline constexpr std::size_t max_witness_bits = std::size_t(1) << 19;

class Reader {
public:
    explicit Reader(std::vector<std::string>& failures, std::vector<std::pair<std::string, Jv>>* derived = nullptr)
        : failures_(failures), derived_(derived) {}

    /// Records what the checker derives for the field at `path` (Verification::derived), when asked to.
    void derived(const std::string& path, const Jv& value) {
        if (derived_) derived_->emplace_back(path, value);
    }
    /// The same, the value made only when recorded.
    template <class F> void derived_by(const std::string& path, F&& make) {
        if (derived_) derived_->emplace_back(path, make());
    }

    /// (a failure may quote the certificate: it is kept valid UTF-8, so that --json prints valid JSON)
    void fail(const std::string& field, const std::string& what) { failures_.push_back(utf8_clean(field + ": " + what)); }
    [[noreturn]] void reject(const std::string& field, const std::string& what) {
        fail(field, what);
        throw Rejected{};
    }
    bool failed() const { return !failures_.empty(); }

    /// An object whose keys are exactly `keys` (each present; none other).
    const Jv& object(const Jv& v, const std::string& field, std::initializer_list<const char*> keys);
    /// The same, where `optional` keys may be absent.
    const Jv& object(const Jv& v, const std::string& field, std::initializer_list<const char*> keys, std::initializer_list<const char*> optional);
    const Jv& member(const Jv& obj, const std::string& field, const char* key);
    const Jv& array(const Jv& v, const std::string& field, std::size_t min_size, std::size_t max_size);
    const Jv& array_of(const Jv& v, const std::string& field, std::size_t size) { return array(v, field, size, size); }
    std::string string(const Jv& v, const std::string& field, std::size_t max_size = 4096);
    /// One of `values`.
    std::string word(const Jv& v, const std::string& field, std::initializer_list<const char*> values);
    bool boolean(const Jv& v, const std::string& field);
    /// A JSON integer (no fraction, no exponent) in [lo, hi].
    long long integer(const Jv& v, const std::string& field, long long lo, long long hi);
    /// A whole number >= `min` as decimal text ("3", "90071992547409930"), at most
    /// format::max_degree_digits digits.
    mpz_class big_integer(const Jv& v, const std::string& field, long min);
    /// A rational "p/q" or "p" in lowest terms (as GMP writes it), at most max_witness_bits.
    Rational rational(const Jv& v, const std::string& field);
    QR quat(const Jv& v, const std::string& field);
    /// A finite JSON number: the double it denotes (nearest), as an exact rational.
    Rational double_number(const Jv& v, const std::string& field);
    /// An outward enclosure "[lo, hi]" with finite decimal ends, lo <= hi.
    void enclosure(const Jv& v, const std::string& field, Rational& lo, Rational& hi);

private:
    std::vector<std::string>& failures_;
    std::vector<std::pair<std::string, Jv>>* derived_;
};

/// The text of a rational as the certificate writes it ("p/q", or "p" when q = 1).
std::string text(const Rational& q);

}  // namespace rmdf::verify_detail
