// Forged certificates (issue 15): each forgery recomputes the digests, as anyone can, and
// `verify` must still reject it, naming the field -- the checker re-derives every claim.
#include "support.hpp"

#include "rmdf/campaign/campaign.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/certify.hpp"
#include "rmdf/verify/signature.hpp"

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;

namespace {

json certificate_of(const std::string& text, const Certify_options& opt = {}) {
    const Segment_input in = read_segment(parse_json_keeping_numbers(text));
    return certificate_file(certify(in, opt), text, in, opt);
}

std::string example_text(int n) { return read_file_limited(source_dir() + "/examples/example" + std::to_string(n) + ".json"); }

/// The forged certificate with its digests recomputed, as a forger would.
std::string redigest(json c) {
    c.erase("digests");
    c["digests"] = section_digests(c);
    return c.dump(2);
}

json& claim(json& cert, const std::string& id) {
    for (json& c : cert["claims"])
        if (c["id"] == id) return c;
    FAIL("no claim " << id);
    throw 0;
}

/// verify rejects `forged`, and some failure names `field`.
void rejected(const std::string& forged, const std::string& field) {
    const Verification v = verify_certificate(forged);
    std::string all;
    for (const std::string& f : v.failures) all += f + "\n";
    INFO("failures:\n" << all);
    CHECK_FALSE(v.ok());
    CHECK(all.find(field) != std::string::npos);
}

/// A near-+i campaign case with two interpolants (its text).
std::string two_interpolants() {
    Campaign_options o;
    o.near = "+i";
    o.seed = 5;
    o.eps_min = 1e-6;
    o.eps_max = 1e-3;
    for (long i = 0; i < 100; ++i) {
        double eps;
        std::string near;
        const std::string t = campaign_case_data(o, i, eps, near).dump();
        if (certificate_of(t)["curves"].size() == 2) return t;
    }
    FAIL("no case with two interpolants");
    return "";
}

}  // namespace

TEST_CASE("the untouched certificates verify, and their digests alone are no protection", "[forgery]") {
    for (int n = 1; n <= 3; ++n) CHECK(verify_certificate(certificate_of(example_text(n)).dump(2)).ok());
    CHECK(verify_certificate(certificate_of(two_interpolants()).dump(2)).ok());
}

TEST_CASE("forgery: the curves removed, every curve claim still proved", "[forgery]") {
    json c = certificate_of(example_text(1));
    c["curves"] = json::array();
    c["enclosures"] = json::array();
    rejected(redigest(c), "curves");
}

TEST_CASE("forgery: one of two interpolants removed", "[forgery]") {
    json c = certificate_of(two_interpolants());
    REQUIRE(c["curves"].size() == 2);
    c["curves"].erase(1);
    c["enclosures"].erase(1);
    rejected(redigest(c), "curves");
}

TEST_CASE("forgery: Proposition 3's case claimed where Proposition 1's holds", "[forgery]") {
    json c = certificate_of(example_text(1));
    json& p3 = claim(c, "proposition-3");
    p3["evidence"]["signs"]["o_f . g_i"] = 0;
    p3["evidence"]["applies"] = true;
    p3["evidence"]["hypotheses"] = true;
    p3["statement"] = "Proposition 3 applies and its hypotheses hold: exactly one of beta_A, beta_B satisfies (35)";
    json& p1 = claim(c, "proposition-1");
    p1["evidence"]["applies"] = false;
    p1["statement"] = "Proposition 1 does not apply: o_f . g_i = 0";
    rejected(redigest(c), "proposition-3");
}

TEST_CASE("forgery: the data claim's c_i_positive set to false, still proved", "[forgery]") {
    json c = certificate_of(example_text(1));
    claim(c, "data")["evidence"]["c_i_positive"] = false;
    rejected(redigest(c), "claims.data.evidence.c_i_positive");
}

TEST_CASE("forgery: the enclosure of mu moved to [1000, 1001]", "[forgery]") {
    json c = certificate_of(example_text(1));
    c["enclosures"][0]["mu"] = "[1.0000000000000000e+03, 1.0010000000000000e+03]";
    rejected(redigest(c), "enclosures[0].mu");
}

TEST_CASE("forgery: a verdict flipped, and the overall verdict with it", "[forgery]") {
    json c = certificate_of(example_text(2));  // all proved
    claim(c, "interpolation")["verdict"] = "refuted";
    c["verdict"] = "refuted";
    rejected(redigest(c), "claims.interpolation.verdict");
    json d = certificate_of(example_text(1));  // double-agreement: refuted -> proved
    const std::string was = claim(d, "double-agreement")["verdict"];
    claim(d, "double-agreement")["verdict"] = was == "proved" ? "refuted" : "proved";
    bool other_refuted = false;
    for (const json& x : d["claims"]) other_refuted = other_refuted || x["verdict"] == "refuted";
    d["verdict"] = other_refuted ? "refuted" : "proved";
    rejected(redigest(d), "claims.double-agreement.verdict");
}

TEST_CASE("forgery: a degree k that is not the least", "[forgery]") {
    json c = certificate_of(example_text(1));  // k = 3
    json& rho = c["curves"][0]["rho"];
    rho["k"] = "4";  // rho_1 > 0 still, and positivity still holds: only the least degree is false
    c["enclosures"][0]["k"] = 4;
    rejected(redigest(c), "rho.k");
}

TEST_CASE("forgery: a spline joint moved", "[forgery]") {
    const Spline_input in = read_spline(parse_json_keeping_numbers(read_file_limited(source_dir() + "/examples/helix4_quarter.json")));
    json c = certify_spline(in, Certify_options{});
    REQUIRE(verify_spline_certificate(c).ok());
    json& seg = c["segments"][1];
    json& q = seg["curves"][static_cast<std::size_t>(c["chosen"][1].get<int>())]["rotation_quaternion"];
    q[1] = to_string(Rational(q[1].get<std::string>()) + Rational(1, 1000000));  // the second segment starts elsewhere
    seg.erase("digests");
    seg["digests"] = section_digests(seg);
    const Verification v = verify_spline_certificate(c);
    std::string all;
    for (const std::string& f : v.failures) all += f + "\n";
    INFO(all);
    CHECK_FALSE(v.ok());
    CHECK(all.find("joints[0]") != std::string::npos);
}

TEST_CASE("forgery: an audit certificate's W edited", "[forgery]") {
    const Certificate own = certify(load_example(1), Certify_options{});
    const json cj = certificate_json(own)["curves"][0];
    const json curve = {{"A", cj["A"]}, {"W", cj["W"]}, {"rho", cj["rho"]}, {"frame", "standard"}, {"rotation_quaternion", cj["rotation_quaternion"]}};
    json a = audit_curve(example_text(1), curve, Certify_options{});
    REQUIRE(verify_certificate(a.dump()).ok());
    a["curves"][0]["W"][2][1] = to_string(Rational(a["curves"][0]["W"][2][1].get<std::string>()) + Rational(1, 1000));
    rejected(redigest(a), "omega-dot-o");
}

TEST_CASE("signatures: only the right key is trusted, and an edit after signing is caught", "[forgery][signature]") {
    const std::string dir = std::string(RMDF_TEST_TMP);
    const std::string k1 = dir + "/key1.pem", p1 = dir + "/pub1.pem", k2 = dir + "/key2.pem", p2 = dir + "/pub2.pem";
    REQUIRE(std::system(("openssl genpkey -algorithm ed25519 -out " + k1 + " 2>/dev/null && openssl pkey -in " + k1 + " -pubout -out " + p1 +
                         " && openssl genpkey -algorithm ed25519 -out " + k2 + " 2>/dev/null && openssl pkey -in " + k2 + " -pubout -out " + p2)
                            .c_str()) == 0);
    json c = certificate_of(example_text(1));
    const std::string unsigned_text = c.dump(2);
    sign_certificate(c, k1);
    CHECK(verify_certificate(c.dump(2), p1).ok());
    CHECK_FALSE(verify_certificate(c.dump(2), p2).ok());
    CHECK_FALSE(verify_certificate(unsigned_text, p1).ok());
    // a forgery re-digested after signing: the digests match, the signature does not
    json f = c;
    claim(f, "data")["statement"] = "anything";
    const std::string forged = redigest(f);
    CHECK_FALSE(verify_certificate(forged).ok());
    CHECK_FALSE(verify_certificate(forged, p1).ok());
    CHECK_THROWS_AS(sign_certificate(c, p1), Signature_error);  // a public key cannot sign
}

TEST_CASE("malformed certificates are rejected with the field named, never read out of bounds", "[forgery]") {
    // found by fuzz/fuzz_verify.cpp: a claim without evidence (nlohmann's const operator[] on a
    // missing key is undefined behaviour), a curve with two A's, too few interpolation branches
    const json good = certificate_of(example_text(1));
    json c = good;
    claim(c, "proposition-1").erase("evidence");
    rejected(redigest(c), "claims[");
    c = good;
    c["curves"][0]["A"].erase(2);
    rejected(redigest(c), "curves[0].A");
    c = good;
    claim(c, "interpolation")["evidence"]["branches"] = json::array();
    rejected(redigest(c), "claims.interpolation.evidence.branches");
    c = good;
    c["enclosures"][0]["A"] = json::array({json::array()});
    rejected(redigest(c), "enclosures[0].A");
}
