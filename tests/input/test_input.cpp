// Input expressions and the JSON reader.
#include "../support.hpp"

using namespace rmdf;
using namespace rmdf::test;

namespace {

/// Evaluates an expression as an exact fraction num/den of long doubles-free
/// integers: only for small test expressions without sqrt (independent of MPFR).
struct Fraction {
    long long num, den;
};
Fraction exact(const Expr& e) {
    auto make = [](const Expr_node& n) {
        long long v = std::stoll(n.digits);
        long long d = 1;
        for (long k = 0; k < -n.exp10; ++k) d *= 10;
        for (long k = 0; k < n.exp10; ++k) v *= 10;
        return Fraction{v, d};
    };
    struct F {
        Fraction f;
        F operator+(const F& o) const { return {{f.num * o.f.den + o.f.num * f.den, f.den * o.f.den}}; }
        F operator-(const F& o) const { return {{f.num * o.f.den - o.f.num * f.den, f.den * o.f.den}}; }
        F operator*(const F& o) const { return {{f.num * o.f.num, f.den * o.f.den}}; }
        F operator/(const F& o) const { return {{f.num * o.f.den * (o.f.num < 0 ? -1 : 1), f.den * std::llabs(o.f.num)}}; }
        F operator-() const { return {{-f.num, f.den}}; }
    };
    F r = e.evaluate<F>([&](const Expr_node& n) { return F{make(n)}; }, [](const F& x) { return x; }, [](const F& x) { return x.f.num == 0; }, "x");
    return r.f;
}

bool same(Fraction a, long long num, long long den) { return a.num * den == num * a.den; }

Mpfr value(const std::string& s) {
    Mpfr_precision p;
    Segment_input in;
    const Expr e = Expr::parse(s, "x");
    return e.evaluate<Mpfr>([](const Expr_node& n) { return Mpfr(n.digits + "e" + std::to_string(n.exp10)); },
                            [](const Mpfr& x) { return Mpfr(boost::multiprecision::sqrt(x)); }, [](const Mpfr& x) { return x.sign() == 0; }, "x");
}

}  // namespace

TEST_CASE("decimals are exact as written", "[input]") {
    CHECK(same(exact(Expr::parse("-0.963624", "x")), -963624, 1000000));
    CHECK(same(exact(Expr::parse("1.5", "x")), 3, 2));
    CHECK(same(exact(Expr::parse("2*(-0.148250)", "x")), -29650, 100000));
    CHECK(same(exact(Expr::parse("1e-3", "x")), 1, 1000));
    CHECK(same(exact(Expr::parse(".5 + 5.", "x")), 11, 2));
    CHECK(same(exact(Expr::parse("1 - 2 - 3", "x")), -4, 1));  // left associative
    CHECK(same(exact(Expr::parse("2/3/4", "x")), 1, 6));
    CHECK(same(exact(Expr::parse("-(1+2)*3", "x")), -9, 1));
    CHECK(same(exact(Expr::parse("--2", "x")), 2, 1));
    CHECK(Expr::parse("1/3", "x").is_rational());
    CHECK_FALSE(Expr::parse("sqrt(4)", "x").is_rational());
}

TEST_CASE("sqrt expressions evaluate in MPFR", "[input]") {
    const Mpfr x = value("-2*sqrt(21)/21");
    Mpfr_precision p;
    const Mpfr ref = Mpfr(-2) * boost::multiprecision::sqrt(Mpfr(21)) / Mpfr(21);
    CHECK(std::abs(dbl(Mpfr(x - ref))) < 1e-55);
    CHECK(dbl(value("sqrt(2)*sqrt(2)")) == Approx(2.0));
}

TEST_CASE("malformed expressions name the field and the position", "[input]") {
    const char* bad[] = {"", "1/+", "(1", "sqrt 2", "1 2", "abc", "1e", "nan", "inf", "1..2", "2**3", "sqrt(", "0x10"};
    for (const char* s : bad) {
        INFO(s);
        try {
            Expr::parse(s, "p_i[0]");
            FAIL("accepted");
        } catch (const Input_error& e) {
            CHECK(e.field == "p_i[0]");
            CHECK(std::string(e.what()).find("p_i[0]") == 0);
        }
    }
}

TEST_CASE("a control character in an expression is named, not shown as the space a terminal prints", "[input]") {
    // (the fourteenth red team's C2: "3\n" said "unexpected ' '", where spaces are accepted)
    for (const auto& [text, name] : std::vector<std::pair<std::string, std::string>>{
             {"3\n", "unexpected line break (\\n)"}, {"3\r", "unexpected carriage return (\\r)"}, {"3\x01", "unexpected control character U+0001"}}) {
        try {
            Expr::parse(text, "p_i[0]");
            FAIL("accepted");
        } catch (const Input_error& e) {
            CHECK(std::string(e.what()).find(name) != std::string::npos);
        }
    }
    CHECK_NOTHROW(Expr::parse(" 3\t", "p_i[0]"));
}

TEST_CASE("limits refuse inputs that would exhaust memory", "[input]") {
    CHECK_THROWS_AS(Expr::parse("1e100000", "x"), Input_error);
    CHECK_THROWS_AS(Expr::parse(std::string(2000, '9'), "x"), Input_error);
    CHECK_THROWS_AS(Expr::parse(std::string(100, '(') + "1" + std::string(100, ')'), "x"), Input_error);
    CHECK_THROWS_AS(Expr::parse(std::string(5000, '1'), "x"), Input_error);
    CHECK_THROWS_AS(parse_json_keeping_numbers(std::string(100, '[') + std::string(100, ']')), Input_error);
}

TEST_CASE("JSON numbers keep their literal text", "[input]") {
    const auto j = parse_json_keeping_numbers(R"({"a": [0.1, 12, -3e2, 18446744073709551616]})");
    CHECK(j["a"][0] == "0.1");
    CHECK(j["a"][1] == "12");
    CHECK(j["a"][2] == "-3e2");
    CHECK(j["a"][3] == "18446744073709551616");
    CHECK_THROWS_AS(parse_json_keeping_numbers(R"({"a": 1, "a": 2})"), Input_error);
    CHECK_THROWS_AS(parse_json_keeping_numbers(R"({"a": )"), Input_error);
}

TEST_CASE("a JSON text of more than 2^22 values is refused before it is held (a document of about 100 bytes a value)", "[input]") {
    // (the fourteenth red team's T4: 21 million empty arrays took 2 GB as a document)
    std::string t = "{\"pad\": [";
    for (int k = 0; k < (1 << 22) + 8; ++k) t += k ? ",[]" : "[]";
    t += "]}";
    try {
        parse_json_keeping_numbers(t);
        FAIL("4 million values were read");
    } catch (const Input_error& e) {
        CHECK(e.field == "json");
        CHECK(std::string(e.what()).find("the JSON text holds more than 4194304 values") != std::string::npos);
    }
    // a text of a thousand values reads
    std::string small = "{\"pad\": [";
    for (int k = 0; k < 1000; ++k) small += k ? ",[]" : "[]";
    CHECK(parse_json_keeping_numbers(small + "]}")["pad"].size() == 1000);
}
