// The checker's JSON: a strict reader and the canonical text of a value.
//
// A certificate is read once into Jv values: an integer keeps its literal text, a number with a
// fraction or an exponent is the double it denotes, written as nlohmann writes it (double_text: a
// reader that writes doubles its own way, as Python does, changes no digest); "2" and "2.0" and "2"
// as a string are three different things; object members keep their order, and a
// duplicate key, a nesting deeper than max_depth, a text larger than max_bytes, a string longer
// than max_string, an object of more than max_members members, more than max_values values,
// invalid UTF-8, a byte-order mark or a NUL (raw, or as the escape \u0000 in a string: other
// readers stop at it or refuse it, so what this reader checks would not be what they read) is
// refused while reading (time and memory stay bounded whatever the input).  canonical() is the compact text with keys sorted, as nlohmann::json::dump() writes it:
// the bytes that digests and signatures cover.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "rmdf/numeric/utf8.hpp"

namespace rmdf {

class Jv {
public:
    enum class Kind { null, boolean, number, string, array, object };
    static constexpr std::size_t max_bytes = std::size_t(32) << 20;
    static constexpr std::size_t max_depth = 64;
    static constexpr std::size_t max_string = std::size_t(4) << 20;
    static constexpr std::size_t max_members = 256;                  ///< per object
    static constexpr std::size_t max_values = std::size_t(1) << 20;  ///< per text (about 100 MB read)

    Kind kind = Kind::null;
    bool boolean = false;
    std::string text;                                 ///< a number's literal, or a string's value
    std::vector<Jv> items;                            ///< an array's elements
    std::vector<std::pair<std::string, Jv>> members;  ///< an object's members, in the order read

    static Jv of(bool b);
    static Jv string_value(std::string s);
    static Jv number(std::string literal);
    static Jv integer(long long v);
    static Jv array(std::vector<Jv> v = {});
    static Jv object(std::vector<std::pair<std::string, Jv>> m = {});

    bool is(Kind k) const { return kind == k; }
    /// The member `key` of an object, or nullptr.
    const Jv* find(const std::string& key) const;
    Jv& set(const std::string& key, Jv v);  ///< adds or replaces a member
    Jv& push(Jv v);                         ///< appends to an array

    /// The kind as a word, for messages ("a number", "an object", ...).
    static const char* kind_name(Kind k);
};

bool operator==(const Jv& a, const Jv& b);
inline bool operator!=(const Jv& a, const Jv& b) { return !(a == b); }

/// Reads `text`; false (with `error` set to a one-line reason) when it is not such JSON.
bool parse_json_strict(const std::string& text, Jv& out, std::string& error);

/// A finite double as nlohmann::json::dump() writes it (its shortest-form serializer).
std::string double_text(double x);

/// The compact text with keys sorted (nlohmann::json::dump()'s bytes for the same value).
std::string canonical(const Jv& v);

/// A one-line rendering for messages, cut to at most `max` bytes (on a character boundary).
std::string brief(const Jv& v, std::size_t max = 60);

}  // namespace rmdf
