// The shape of a JSON text (how many values and objects, how deep), counted as nlohmann's SAX parser
// reads it, so that a text past a limit is refused before any document of it is built.
//
// Why: a document costs about 100 bytes a value and a few kilobytes an object, and nlohmann and
// tinygltf recurse into nested values.  The outside red teams: 21 million empty arrays in 63 MB took
// 2 GB; a million empty glTF materials 3.4 GB; 100,000 levels of nesting crashed tinygltf, fuzz-report
// and fuzz-merge (stack).  Every reader of rmdf's but the checker's (verify/json.cpp, its own) counts
// with this one class, each with its own limits: the input reader (input.cpp), the glTF pre-pass
// (io/gltf.cpp) and a campaign line (campaign/merge.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace rmdf {

/// What a JSON text may hold: values (every scalar, array and object), objects, levels of nesting.
struct Json_limits {
    std::size_t values;
    std::size_t objects = SIZE_MAX;
    std::size_t depth = 64;
};

/// The counts of a text read so far; each step is false at the first limit passed, and why() says which
/// ("holds more than 4194304 values", "holds more than 131072 objects", "is nested deeper than 64").
class Json_shape {
public:
    explicit Json_shape(Json_limits limits) : limits_(limits) {}
    /// A scalar read.
    bool value() { return ++values_ <= limits_.values || stop("holds more than " + std::to_string(limits_.values) + " values"); }
    /// An array or object opened (a value too).
    bool open(bool object) {
        if (object && ++objects_ > limits_.objects) return stop("holds more than " + std::to_string(limits_.objects) + " objects");
        if (++depth_ > limits_.depth) return stop("is nested deeper than " + std::to_string(limits_.depth));
        return value();
    }
    void close() { --depth_; }
    std::size_t depth() const { return depth_; }
    const Json_limits& limits() const { return limits_; }
    /// Empty while every limit holds.
    const std::string& why() const { return why_; }

private:
    bool stop(std::string why) {
        if (why_.empty()) why_ = std::move(why);
        return false;
    }
    Json_limits limits_;
    std::size_t values_ = 0, objects_ = 0, depth_ = 0;
    std::string why_;
};

/// A SAX handler that only counts (a pre-pass before the document is built); parse_error stops it
/// without a why() (the parse that follows says where the text is not JSON).
class Json_shape_sax : public nlohmann::json_sax<nlohmann::json> {
public:
    explicit Json_shape_sax(Json_limits limits) : shape(limits) {}
    Json_shape shape;

    bool null() override { return shape.value(); }
    bool boolean(bool) override { return shape.value(); }
    bool number_integer(number_integer_t) override { return shape.value(); }
    bool number_unsigned(number_unsigned_t) override { return shape.value(); }
    bool number_float(number_float_t, const string_t&) override { return shape.value(); }
    bool string(string_t&) override { return shape.value(); }
    bool binary(binary_t&) override { return shape.value(); }
    bool start_object(std::size_t) override { return shape.open(true); }
    bool key(string_t&) override { return true; }
    bool end_object() override { return shape.close(), true; }
    bool start_array(std::size_t) override { return shape.open(false); }
    bool end_array() override { return shape.close(), true; }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
};

}  // namespace rmdf
