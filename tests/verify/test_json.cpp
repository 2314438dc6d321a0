// verify/json.cpp: the checker's strict JSON reader and the canonical text its digests cover.
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "rmdf/verify/json.hpp"

using namespace rmdf;

namespace {
bool reads(const std::string& text) {
    Jv v;
    std::string error;
    return parse_json_strict(text, v, error);
}
std::string why(const std::string& text) {
    Jv v;
    std::string error;
    parse_json_strict(text, v, error);
    return error;
}
}  // namespace

TEST_CASE("checker's JSON: an integer keeps its literal text, a double is the one it denotes, members keep their order", "[verify][json]") {
    Jv v;
    std::string error;
    REQUIRE(parse_json_strict(R"({"b": 2, "a": 2.0, "c": "2", "d": [1e0, -0]})", v, error));
    REQUIRE(v.members.size() == 4);
    CHECK(v.members[0].first == "b");
    CHECK(v.find("b")->is(Jv::Kind::number));
    CHECK(v.find("b")->text == "2");
    CHECK(v.find("a")->text == "2.0");
    CHECK(v.find("c")->is(Jv::Kind::string));
    CHECK(v.find("d")->items[0].text == "1.0");  // (the double 1, as nlohmann writes it)
    CHECK(v.find("d")->items[1].text == "0");    // (the integer -0 is 0, as nlohmann reads and writes it)
    // Python's shortest text and nlohmann's of one double read alike; a neighbouring double does not
    Jv a, b, c;
    REQUIRE(parse_json_strict("[-0.002489552872116868]", a, error));
    REQUIRE(parse_json_strict("[-0.0024895528721168682]", b, error));
    REQUIRE(parse_json_strict("[-0.0024895528721168686]", c, error));
    CHECK(a == b);
    CHECK(canonical(a) == canonical(b));
    CHECK(a.items[0].text == nlohmann::json(-0.002489552872116868).dump());
    CHECK_FALSE(c == b);
}

TEST_CASE("checker's JSON: what another reader would read differently is refused, with a reason", "[verify][json]") {
    CHECK_FALSE(reads(R"({"a": 1, "a": 2})"));                      // a duplicate key: which one counts?
    CHECK_FALSE(reads(std::string("{\"a\": 1}\0{\"a\": 2}", 17)));  // bytes after a NUL
    CHECK_FALSE(reads(R"({"a": "x\u0000y"})"));                     // a NUL inside a string
    CHECK_FALSE(reads("\xEF\xBB\xBF{}"));                           // a byte-order mark
    CHECK_FALSE(reads("{\"a\": \"\xC3\"}"));                        // a UTF-8 sequence cut short
    CHECK_FALSE(reads("{\"a\": \"\xC0\xAF\"}"));                    // an overlong encoding
    CHECK_FALSE(reads(R"({"a": 1} {"b": 2})"));                     // two values
    CHECK_FALSE(reads(R"({"a": 1,})"));                             // a trailing comma
    CHECK_FALSE(reads(R"({"a": 01})"));                             // a leading zero
    CHECK_FALSE(reads(R"({"a": NaN})"));
    CHECK_FALSE(reads(""));
    for (const std::string& t : {std::string(R"({"a": 1, "a": 2})"), std::string(R"({"a": 1,})")}) {
        const std::string e = why(t);
        CHECK(!e.empty());
        CHECK(e.find('\n') == std::string::npos);  // (one line)
    }
    CHECK(reads(R"({"a": [true, false, null, "é", 1.5e-300]})"));
}

TEST_CASE("checker's JSON: its limits hold while reading (depth, members, size)", "[verify][json]") {
    std::string deep;
    for (std::size_t k = 0; k < Jv::max_depth + 1; ++k) deep += "[";
    for (std::size_t k = 0; k < Jv::max_depth + 1; ++k) deep += "]";
    CHECK_FALSE(reads(deep));
    std::string shallow;
    for (std::size_t k = 0; k < Jv::max_depth - 1; ++k) shallow += "[";
    for (std::size_t k = 0; k < Jv::max_depth - 1; ++k) shallow += "]";
    CHECK(reads(shallow));
    std::string wide = "{";
    for (std::size_t k = 0; k <= Jv::max_members; ++k) wide += (k ? ",\"k" : "\"k") + std::to_string(k) + "\": 0";
    CHECK_FALSE(reads(wide + "}"));
    CHECK_FALSE(reads("\"" + std::string(Jv::max_string + 1, 'x') + "\""));
}

TEST_CASE("checker's JSON: canonical() is nlohmann's compact dump with sorted keys (what digests cover)", "[verify][json]") {
    const std::string text = R"({"z": {"b": [1, 2.5, "x"], "a": null}, "y": true, "x": "caf\u00e9 \"q\""})";
    Jv v;
    std::string error;
    REQUIRE(parse_json_strict(text, v, error));
    CHECK(canonical(v) == nlohmann::json::parse(text).dump());
}
