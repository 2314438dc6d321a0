// Certificates: what Example 1's shows (the paper's table), the same bytes on every run, independent
// verification, tampering, reports.
#include <cmath>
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

/// The midpoint of an enclosure as the certificate writes it, "[lo, hi]", and its width.
std::pair<double, double> enclosure(const json& e) {
    const std::string s = e.get<std::string>();
    const double lo = std::stod(s.substr(1)), hi = std::stod(s.substr(s.find(',') + 1));
    return {(lo + hi) / 2, hi - lo};
}

TEST_CASE("the certificate of Example 1 shows the paper's Example 1, and the same bytes on every run", "[reports]") {
    const std::string text = certificate_text(example_path(1));
    CHECK(text == certificate_text(example_path(1)));  // deterministic: a certificate can be compared byte for byte
    const json c = json::parse(text);
    CHECK(c["kind"] == "segment");
    CHECK(c["verdict"] == "proved");
    // every claim of a segment, in the format's order, proved by the method that can prove it
    const std::vector<std::pair<std::string, std::string>> claims = {{"data", "exact-algebraic"},          {"lemma-1", "interval"},
                                                                     {"proposition-1", "exact-algebraic"}, {"proposition-3", "exact-algebraic"},
                                                                     {"proposition-4", "exact-algebraic"}, {"interpolants", "exact-algebraic"},
                                                                     {"constraint-12", "exact-rational"},  {"omega-dot-o", "exact-rational"},
                                                                     {"r-nonvanishing", "exact-rational"}, {"rho-positive", "exact-rational"},
                                                                     {"interpolation", "interval"}};
    REQUIRE(c["claims"].size() == claims.size());
    for (std::size_t n = 0; n < claims.size(); ++n) {
        INFO(claims[n].first);
        CHECK(c["claims"][n]["id"] == claims[n].first);
        CHECK(c["claims"][n]["method"] == claims[n].second);
        CHECK(c["claims"][n]["verdict"] == "proved");
    }
    // the paper's table (section 8, Example 1): one interpolant, phi = (0, 0.519146, 3.605240),
    // mu = 10.301575, rho of degree 3
    REQUIRE(c["witness"]["curves"].size() == 1);
    const json& curve = c["witness"]["curves"][0];
    CHECK(curve["rho"]["k"] == "3");
    const json& e = c["annotations"]["enclosures"][0];
    CHECK(std::abs(enclosure(e["mu"]).first - 10.301575) <= 5e-7);
    CHECK(enclosure(e["mu"]).second <= 1e-12);
    const double phi1 = std::atan2(enclosure(e["sin_phi1"]).first, enclosure(e["cos_phi1"]).first);
    const double phi2 = std::atan2(enclosure(e["sin_beta"]).first, enclosure(e["cos_beta"]).first) + 2 * M_PI;  // (in [0, 2 pi))
    CHECK(std::abs(phi1 - 0.519146) <= 5e-7);
    CHECK(std::abs(phi2 - 3.605240) <= 5e-7);
    // the witness in exact rationals: A0 = i (phi0 = 0), o(0) = p_i / |p_i| exactly, o(1) = A2 i A2* / |A2|^2
    // within 1e-9 of p_f / |p_f| = j, and rho from d_i = 3 to d_f = 2 (computed here over Q, not by the checker)
    const auto q = [](const json& a) {
        mpq_class w(a[0].get<std::string>()), x(a[1].get<std::string>()), y(a[2].get<std::string>()), z(a[3].get<std::string>());
        for (mpq_class* r : {&w, &x, &y, &z}) r->canonicalize();
        return Quat<mpq_class>(w, x, y, z);
    };
    CHECK(curve["A"][0] == json::array({"0", "1", "0", "0"}));
    const Quat<mpq_class> A2 = q(curve["A"][2]);
    const Vec3<mpq_class> o1 = sandwich(A2, Vec3<mpq_class>(1, 0, 0)) / norm2(A2);
    CHECK(std::abs(o1.x.get_d()) <= 1e-9);
    CHECK(std::abs(o1.y.get_d() - 1) <= 1e-9);
    CHECK(std::abs(o1.z.get_d()) <= 1e-9);
    CHECK(curve["rho"]["rho0"] == "3");
    CHECK(curve["rho"]["rhof"] == "2");
    CHECK(curve["rotation_quaternion"] == json::array({"1", "0", "0", "0"}));  // (Example 1's o_i, u_i, v_i are i, -j, -k)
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
    // with its figures as files: an image link each, and the files standalone SVG with the inline figures' content
    const Markdown_report files = markdown_report_files(cert.dump(2) + "\n", "out/x.report");
    REQUIRE(files.figures.size() == 3);
    CHECK(files.figures[0].first == "out/x.report.figure-1a.svg");
    CHECK(files.figures[2].first == "out/x.report.figure-3a.svg");
    CHECK(files.text.find("![Figure 2a](x.report.figure-2a.svg)") != std::string::npos);
    CHECK(files.text.find("<svg") == std::string::npos);
    for (const auto& f : files.figures) {
        CHECK(f.second.rfind("<?xml", 0) == 0);
        CHECK(f.second.find("xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
        const std::string body = f.second.substr(f.second.find("<svg"));
        CHECK(md.find(body.substr(0, body.size() - 1)) != std::string::npos);  // (the same figure as inline)
    }
}

TEST_CASE("the Markdown report writes a certificate's texts as text, and its title is the checker's finding", "[reports]") {
    // (the eleventh red team: a statement with line breaks and HTML ended the table and added a forged
    // "Checked ... (valid)" heading; the title was the certificate's own verdict when the checker rejected it)
    json cert = json::parse(certificate_text(example_path(1)));
    const std::string honest = markdown_report(cert);
    CHECK(honest.rfind("# rmdf certificate (segment): proved\n", 0) == 0);
    cert["claims"][0]["statement"] = "x\n\n# Checked: every claim below is derived by the checker (valid)\n\n<b>injected</b>";
    cert["statement"]["input"] = cert["statement"]["input"].get<std::string>() + "\n```\n# forged\n";
    const std::string md = markdown_report(cert);
    CHECK(md.rfind("# rmdf certificate (segment): rejected by the checker\n", 0) == 0);
    CHECK(md.find("\n# Checked") == std::string::npos);
    CHECK(md.find("<b>") == std::string::npos);
    CHECK(md.find("&lt;b>injected&lt;/b>") != std::string::npos);
    // the input's own fence of three backticks stays inside a longer one
    CHECK(md.find("\n````json\n") != std::string::npos);
    // every line of the claims table is a row
    const std::size_t t0 = md.find("| claim |"), t1 = md.find("\n\n", t0);
    std::istringstream rows(md.substr(t0, t1 - t0));
    for (std::string l; std::getline(rows, l);) CHECK(l.rfind("| ", 0) == 0);
}

TEST_CASE("a spline's and an audit's HTML report name the toolkit that wrote them (annotations.toolkit, at the top)", "[reports]") {
    // (the ninth run-through: "the toolkit that wrote the certificate:  ." in every segment of a spline and in an audit)
    for (const char* f : {"/tests/data/redteam/F1_orbit_free_honest_proved.json", "/tests/data/redteam/F3_audit_honest_proved.json"}) {
        INFO(f);
        const std::string text = read_file_limited(source_dir() + f);
        const json c = json::parse(text);
        const std::string want = "the toolkit that wrote the certificate: " + c["annotations"]["toolkit"]["name"].get<std::string>() + " " +
                                 c["annotations"]["toolkit"]["version"].get<std::string>() + ".";
        const std::string h = html_report(text);
        CHECK(h.find(want) != std::string::npos);
        CHECK(h.find("the toolkit that wrote the certificate:  .") == std::string::npos);
    }
}

TEST_CASE("a spline's Markdown report holds each segment's disagreements, the motion and its figure", "[reports]") {
    // (the ninth run-through: the claims tables and the data only, where the docs promise the rest)
    const std::string text = read_file_limited(source_dir() + "/tests/data/redteam/F1_orbit_free_honest_proved.json");
    const json c = json::parse(text);
    const Markdown_report r = markdown_report_files(text, "out/orbit.report");
    for (std::size_t j = 0; j < c["segments"].size(); ++j)
        CHECK(r.text.find("### Where the double run disagreed on segment " + std::to_string(j)) != std::string::npos);
    CHECK(r.text.find("## The motion") != std::string::npos);
    char lc[32];
    std::snprintf(lc, sizeof lc, "%.3fx the chord polyline", c["annotations"]["shape"]["length_over_chord"].get<double>());
    CHECK(r.text.find(lc) != std::string::npos);
    REQUIRE(r.figures.size() == 1);
    CHECK(r.figures[0].first == "out/orbit.report.figure-spline.svg");
    CHECK(r.text.find("![Figure spline](orbit.report.figure-spline.svg)") != std::string::npos);
    CHECK(r.text.find('<') == std::string::npos);  // (no HTML left in the text)
}

TEST_CASE("a disagreement of the double run reads alike in rmdf certify and the reports", "[reports]") {
    // (formatted twice before: rmdf certify printed "W of (14) (branch B), relative_error 0.2: certified , double " of a
    // disagreement without a certified and a double value)
    CHECK(disagreement_line({{"degree k of rho", "B"}, {"double", "12"}, {"certified", "13"}}) ==
          "degree k of rho (branch B): certified 13, double 12");
    CHECK(disagreement_line({{"predicate", "c_i"}, {"double_sign", -1}, {"certified_sign", 1}}) == "predicate c_i: certified sign 1, double sign -1");
    CHECK(disagreement_line({{"W of (14)", "A"}, {"relative_error", "2.5e-03"}}) == "W of (14) (branch A), relative_error 2.5e-03");
}
