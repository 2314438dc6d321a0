#include "reader.hpp"

#include <cmath>
#include <cstdlib>

#include "rmdf/exact/decimal.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf::verify_detail {

std::string text(const Rational& q) { return q.get_str(); }

namespace {
std::string kind_of(const Jv& v) { return Jv::kind_name(v.kind); }
std::string list(std::initializer_list<const char*> keys) {
    std::string s;
    for (const char* k : keys) s += (s.empty() ? "" : ", ") + std::string(k);
    return s;
}
}  // namespace

const Jv& Reader::object(const Jv& v, const std::string& field, std::initializer_list<const char*> keys) { return object(v, field, keys, {}); }

const Jv& Reader::object(const Jv& v, const std::string& field, std::initializer_list<const char*> keys,
                         std::initializer_list<const char*> optional) {
    if (!v.is(Jv::Kind::object)) reject(field, "expected an object, found " + kind_of(v));
    bool ok = true;
    for (const auto& m : v.members) {
        bool known = false;
        for (const char* k : keys) known = known || m.first == k;
        for (const char* k : optional) known = known || m.first == k;
        if (!known) {
            fail(field + "." + utf8_prefix(m.first, 60), "unknown key (expected " + list(keys) + ")");
            ok = false;
        }
    }
    for (const char* k : keys)
        if (!v.find(k)) {
            fail(field + "." + k, "missing");
            ok = false;
        }
    if (!ok) throw Rejected{};
    return v;
}

const Jv& Reader::member(const Jv& obj, const std::string& field, const char* key) {
    const Jv* m = obj.find(key);
    if (!m) reject(field + "." + key, "missing");
    return *m;
}

const Jv& Reader::array(const Jv& v, const std::string& field, std::size_t min_size, std::size_t max_size) {
    if (!v.is(Jv::Kind::array)) reject(field, "expected an array, found " + kind_of(v));
    if (v.items.size() < min_size || v.items.size() > max_size)
        reject(field, "expected " + (min_size == max_size ? std::to_string(min_size) : std::to_string(min_size) + " to " + std::to_string(max_size)) +
                          " elements, found " + std::to_string(v.items.size()));
    return v;
}

std::string Reader::string(const Jv& v, const std::string& field, std::size_t max_size) {
    if (!v.is(Jv::Kind::string)) reject(field, "expected a string, found " + kind_of(v));
    if (v.text.size() > max_size) reject(field, "longer than " + std::to_string(max_size) + " bytes");
    return v.text;
}

std::string Reader::word(const Jv& v, const std::string& field, std::initializer_list<const char*> values) {
    const std::string s = string(v, field, 64);
    for (const char* w : values)
        if (s == w) return s;
    reject(field, "\"" + s + "\" is not one of " + list(values));
}

bool Reader::boolean(const Jv& v, const std::string& field) {
    if (!v.is(Jv::Kind::boolean)) reject(field, "expected true or false, found " + kind_of(v));
    return v.boolean;
}

long long Reader::integer(const Jv& v, const std::string& field, long long lo, long long hi) {
    if (!v.is(Jv::Kind::number)) reject(field, "expected an integer, found " + kind_of(v));
    const std::string& t = v.text;
    const std::size_t start = !t.empty() && t[0] == '-' ? 1 : 0;
    if (t.size() == start || t.size() > 19 || t.find_first_not_of("0123456789", start) != std::string::npos)
        reject(field, "expected an integer, found " + utf8_prefix(t, 40));
    const long long x = std::strtoll(t.c_str(), nullptr, 10);
    if (x < lo || x > hi) reject(field, t + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
}

mpz_class Reader::big_integer(const Jv& v, const std::string& field, long min) {
    const std::string t = string(v, field, format::max_degree_digits);
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || (t.size() > 1 && t[0] == '0'))
        reject(field, "expected a whole number as decimal text, found \"" + utf8_prefix(t, 40) + "\"");
    mpz_class n(t, 10);
    if (n < min) reject(field, utf8_prefix(t, 40) + " is below " + std::to_string(min));
    return n;
}

Rational Reader::rational(const Jv& v, const std::string& field) {
    const std::string t = string(v, field, 160000);  // (max_witness_bits in decimal digits, and more)
    const std::size_t slash = t.find('/');
    auto digits = [](const std::string& s, bool sign) {
        const std::size_t b = sign && !s.empty() && s[0] == '-' ? 1 : 0;
        return s.size() > b && s.find_first_not_of("0123456789", b) == std::string::npos && !(s.size() > b + 1 && s[b] == '0');
    };
    const bool shape = slash == std::string::npos ? digits(t, true) : digits(t.substr(0, slash), true) && digits(t.substr(slash + 1), false);
    if (!shape) reject(field, "expected a rational \"p/q\" in lowest terms, found \"" + utf8_prefix(t, 40) + "\"");
    Rational q;
    q.set_str(t, 10);
    if (q.get_den() == 0) reject(field, "a zero denominator");
    q.canonicalize();
    if (q.get_str() != t) reject(field, "\"" + utf8_prefix(t, 40) + "\" is not in lowest terms (" + utf8_prefix(q.get_str(), 40) + ")");
    if (mpz_sizeinbase(q.get_num_mpz_t(), 2) + mpz_sizeinbase(q.get_den_mpz_t(), 2) > max_witness_bits)
        reject(field, "a rational of more than " + std::to_string(max_witness_bits) + " bits");
    return q;
}

QR Reader::quat(const Jv& v, const std::string& field) {
    const Jv& a = array_of(v, field, 4);
    return {rational(a.items[0], field + "[0]"), rational(a.items[1], field + "[1]"), rational(a.items[2], field + "[2]"),
            rational(a.items[3], field + "[3]")};
}

Rational Reader::double_number(const Jv& v, const std::string& field) {
    if (!v.is(Jv::Kind::number)) reject(field, "expected a number, found " + kind_of(v));
    if (v.text.size() > 40) reject(field, "a number of more than 40 characters");
    char* end = nullptr;
    const double d = std::strtod(v.text.c_str(), &end);
    if (*end != '\0' || !std::isfinite(d)) reject(field, "not a finite double: " + v.text);
    return Rational(d);
}

void Reader::enclosure(const Jv& v, const std::string& field, Rational& lo, Rational& hi) {
    const std::string t = string(v, field, 200);
    const std::size_t comma = t.find(", ");
    if (t.size() < 6 || t.front() != '[' || t.back() != ']' || comma == std::string::npos || !decimal_value(t.substr(1, comma - 1), lo) ||
        !decimal_value(t.substr(comma + 2, t.size() - comma - 3), hi))
        reject(field, "expected an enclosure \"[lo, hi]\" with finite decimal ends, found \"" + utf8_prefix(t, 60) + "\"");
    if (lo > hi) reject(field, "lo > hi");
}

}  // namespace rmdf::verify_detail
