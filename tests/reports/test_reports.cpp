// Certificates: byte-identical output, independent verification, tampering, reports.
#include <fstream>
#include <sstream>

#include "../support.hpp"

#include "rmdf/reports/html_report.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/certify.hpp"

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;

namespace {

std::string certificate_text(const std::string& path) {
    const Segment_input in = read_segment(parse_json_keeping_numbers(read_file_limited(path)));
    const Certify_options opt;
    return certificate_file(certify(in, opt), read_file_limited(path), in, opt).dump(2) + "\n";
}
std::string example_path(int n) { return source_dir() + "/examples/example" + std::to_string(n) + ".json"; }

bool names(const Verification& v, const std::string& field) {
    for (const std::string& f : v.failures)
        if (f.find(field) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST_CASE("the certificate of Example 1 equals the golden file byte for byte", "[reports]") {
    const std::string golden = read_file_limited(source_dir() + "/tests/golden/example1.cert.json", 1 << 24);
    CHECK(certificate_text(example_path(1)) == golden);
    CHECK(certificate_text(example_path(1)) == certificate_text(example_path(1)));
}

TEST_CASE("every example's certificate verifies", "[reports]") {
    for (int n = 1; n <= 3; ++n) {
        const Verification v = verify_certificate(certificate_text(example_path(n)));
        INFO("Example " << n << ": " << (v.failures.empty() ? "" : v.failures[0]));
        CHECK(v.ok());
        CHECK(v.checked.size() >= 3);
        CHECK(v.kind == "segment");
        CHECK(v.verdict == "proved");
    }
    // also data outside Proposition 1, data whose double run disagrees, and data with no interpolant
    CHECK(verify_certificate(certificate_text(source_dir() + "/tests/data/prop1_violated.json")).ok());
    CHECK(verify_certificate(certificate_text(source_dir() + "/tests/data/no_interpolant.json")).ok());
    CHECK(verify_certificate(certificate_text(source_dir() + "/tests/data/rho1_zero_at_k.json")).ok());
}

TEST_CASE("any edit of a certificate is rejected, naming the field", "[reports][tamper]") {
    const json cert = json::parse(certificate_text(example_path(3)));
    // each edit with the digests recomputed, as anyone can: the checker's derivation must catch it
    auto check = [&](json edited, const std::string& field) {
        seal(edited);
        const Verification v = verify_certificate(edited.dump(2));
        INFO("expected a failure naming " << field);
        for (const std::string& f : v.failures) INFO(f);
        CHECK_FALSE(v.ok());
        CHECK(names(v, field));
    };
    SECTION("one coefficient of A") {
        json e = cert;
        std::string a = e["witness"]["curves"][0]["A"][1][2];
        a[1] = a[1] == '1' ? '2' : '1';  // change one digit of the numerator
        e["witness"]["curves"][0]["A"][1][2] = a;
        check(e, "witness.curves[0]");
    }
    SECTION("one verdict, with the overall verdict changed to match") {
        json e = cert;
        for (json& c : e["claims"])
            if (c["id"] == "lemma-1") c["verdict"] = "refuted";
        e["verdict"] = "refuted";
        check(e, "claims.lemma-1.verdict");
    }
    SECTION("a verdict that the checker recomputes") {
        json e = cert;
        for (json& c : e["claims"])
            if (c["id"] == "omega-dot-o") c["verdict"] = "refuted";
        e["verdict"] = "refuted";
        check(e, "claims.omega-dot-o.verdict");
    }
    SECTION("one bound made smaller than the true miss") {
        json e = cert;
        for (json& c : e["claims"])
            if (c["id"] == "interpolation") c["evidence"]["branches"][0]["upper_bounds"]["o_1"] = "1.000000e-40";
        check(e, "upper_bounds.o_1");
    }
    SECTION("one input number") {
        json e = cert;
        std::string t = e["statement"]["input"];
        t.replace(t.find("1.5"), 3, "1.6");
        e["statement"]["input"] = t;
        check(e, "parsed.p_i[0]");
    }
    SECTION("one input number, with the parsed value changed to match") {
        json e = cert;
        std::string t = e["statement"]["input"];
        t.replace(t.find("1.5"), 3, "1.6");
        e["statement"]["input"] = t;
        e["parsed"]["p_i"][0] = "8/5";
        check(e, "position_0");
    }
    SECTION("a double-run coefficient") {
        json e = cert;
        e["annotations"]["double_run"]["solutions"][0]["A"][1][1] = 8.0;
        check(e, "double_run");
    }
    SECTION("not a certificate") {
        CHECK_FALSE(verify_certificate("{]").ok());
        CHECK_FALSE(verify_certificate("{}").ok());
    }
}

TEST_CASE("the HTML report is self-contained and holds its three figures", "[reports]") {
    const json cert = json::parse(certificate_text(example_path(1)));
    const std::string h = html_report(cert);
    auto count = [&](const std::string& s) {
        std::size_t n = 0;
        for (std::size_t p = h.find(s); p != std::string::npos; p = h.find(s, p + 1)) ++n;
        return n;
    };
    CHECK(h.rfind("<!DOCTYPE html>", 0) == 0);
    CHECK(count("<svg ") == 3);
    CHECK(count("</svg>") == 3);
    CHECK(count("id=\"indicatrix-0\"") == 1);
    CHECK(count("id=\"path-0\"") == 1);
    CHECK(count("id=\"motion-0\"") == 1);
    CHECK(count("<polyline") >= 4);
    // no external assets: the only URL is the SVG namespace
    CHECK(count("http") == count("http://www.w3.org/2000/svg"));
    CHECK(count("<script") == 0);
    const std::string md = markdown_report(cert);
    CHECK(md.find("| constraint-12 | proved |") != std::string::npos);
}
