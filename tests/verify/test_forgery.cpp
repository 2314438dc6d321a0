// Forged certificates, one named test per family a third party tried: each forgery
// recomputes the digests, as anyone can, and the checker must still reject it, naming the field;
// hostile certificates are refused quickly.  The mutation red team (test_redteam.cpp) attacks
// every field; these are the forgeries a person would write.
#include <chrono>

#include "../support.hpp"

#include "rmdf/campaign/campaign.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/certify.hpp"
#include "rmdf/verify/signature.hpp"
#include "rmdf/verify/verify.hpp"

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
std::string resealed(json c) {
    seal(c);
    return c.dump(2);
}

json& claim(json& cert, const std::string& id) {
    for (json& c : cert["claims"])
        if (c["id"] == id) return c;
    FAIL("no claim " << id);
    throw 0;
}

/// The checker rejects `forged`, and some failure names `field`.
void rejected(const std::string& forged, const std::string& field) {
    const Verification v = verify_certificate(forged);
    std::string all;
    for (const std::string& f : v.failures) all += f + "\n";
    INFO("failures:\n" << all << v.undecidable);
    CHECK(v.status == Verification::Status::invalid);
    CHECK(all.find(field) != std::string::npos);
}

void remove_claim(json& cert, const std::string& id) {
    json kept = json::array();
    for (const json& c : cert["claims"])
        if (c["id"] != id) kept.push_back(c);
    cert["claims"] = kept;
}

}  // namespace

TEST_CASE("the untouched certificates verify, and their digests alone are no protection", "[forgery]") {
    for (int n = 1; n <= 3; ++n) CHECK(verify_certificate(certificate_of(example_text(n)).dump(2)).ok());
    json c = certificate_of(example_text(1));
    claim(c, "data")["verdict"] = "refuted";  // without recomputing the digests: the digest names the section
    rejected(c.dump(), "digests.claims");
}

TEST_CASE("forgery, deleting: a claim that would fail removed, or a refuted claim removed and the verdict set to proved", "[forgery]") {
    // Example 2 with rho_0 and rho_f changed (the curve misses p_i, p_f) and the claim interpolation removed
    json c = certificate_of(example_text(2));
    c["witness"]["curves"][0]["rho"]["rho0"] = "2";
    c["witness"]["curves"][0]["rho"]["rhof"] = "3";
    remove_claim(c, "interpolation");
    // (the curve is no interpolant of the data: a fault of the witness, whatever the claims say)
    rejected(resealed(c), "witness.curves[0]");
    // every claim the checker derives must be there: lemma-1, interpolants, data, proposition-1, proposition-3
    for (const char* id : {"lemma-1", "interpolants", "data", "proposition-1", "proposition-3"}) {
        json d = certificate_of(example_text(1));
        remove_claim(d, id);
        rejected(resealed(d), "claims");
    }
    // a refuted claim deleted, the overall verdict set to proved
    json r = certificate_of(read_file_limited(source_dir() + "/tests/data/no_interpolant.json"));
    REQUIRE(r["verdict"] == "refuted");
    remove_claim(r, "interpolants");
    r["verdict"] = "proved";
    rejected(resealed(r), "claims");
    // all curves and curve claims dropped
    json e = certificate_of(example_text(1));
    e["witness"]["curves"] = json::array();
    for (const char* id : {"constraint-12", "omega-dot-o", "r-nonvanishing", "rho-positive", "interpolation"}) remove_claim(e, id);
    rejected(resealed(e), "witness.curves");
}

TEST_CASE("forgery, adding or repeating: an unknown claim, a repeated id, a look-alike id, an unknown section, duplicate keys", "[forgery]") {
    json c = certificate_of(example_text(1));
    c["claims"].push_back({{"id", "global-optimality"},
                           {"statement", "the motion is globally optimal"},
                           {"verdict", "proved"},
                           {"method", "exact-rational"},
                           {"evidence", json::object()}});
    rejected(resealed(c), "claims");
    json r = certificate_of(example_text(1));
    json first = claim(r, "interpolation");
    first["verdict"] = "refuted";
    r["claims"].insert(r["claims"].begin(), first);  // the same id twice, the first copy false
    rejected(resealed(r), "claims");
    json h = certificate_of(example_text(1));
    claim(h, "interpolation")["id"] = "\xd1\x96nterpolation";  // a Cyrillic i
    rejected(resealed(h), "claims");
    json u = certificate_of(example_text(1));
    u["audited_curve"] = json::object();  // a section that once selected a weaker check
    rejected(resealed(u), "certificate.audited_curve");
    // duplicate JSON keys: a reader sees the first, a parser may keep the last
    std::string text = certificate_of(example_text(1)).dump(2);
    const std::size_t at = text.find("\"verdict\": \"proved\"");
    text.insert(at, "\"verdict\": \"refuted\",\n    ");
    rejected(text, "duplicate key");
}

TEST_CASE("forgery, switching the kind: a segment read as a spline or an audit, spline joints and segments edited", "[forgery]") {
    json c = certificate_of(example_text(1));
    c["kind"] = "audit";
    rejected(resealed(c), "certificate");
    const std::string text = read_file_limited(source_dir() + "/examples/helix4_quarter.json");
    const json s = certify_spline(text, read_spline(parse_json_keeping_numbers(text)), Certify_options{});
    json extra = s;  // an extra refuted joint
    json j = extra["joints"][0];
    j["verdict"] = "refuted";
    extra["joints"].push_back(j);
    rejected(resealed(extra), "joints");
    json fewer = s;  // a joint removed
    fewer["joints"].erase(0);
    rejected(resealed(fewer), "joints");
    json last = s;  // the last segment dropped
    last["segments"].erase(2);
    last["witness"]["segments"].erase(2);
    last["annotations"]["segments"].erase(2);
    last["joints"].erase(1);
    rejected(resealed(last), "witness.segments");
    // a G1 spline whose joint is broken by 0.5, its tangent-gap bound raised to match
    json broken = s;
    json& t = broken["witness"]["segments"][1]["curves"][0]["A"][1][2];
    t = to_string(Rational(t.get<std::string>()) + Rational(1, 2));
    broken["joints"][0]["evidence"]["tangent_gap_bound"] = "5.000000e-01";
    rejected(resealed(broken), "witness.segments[1]");
}

TEST_CASE("forgery, making the checker give up: an input number through nested square roots is decided, never accepted unchecked", "[forgery]") {
    // p_i[0] = 3 + (S - S'), S and S' nested square roots spelled differently (1 + 1 for 2, ...):
    // the same value, which the checker must decide exactly (7 roots, then 12)
    const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
    for (int depth : {7, 12}) {
        std::string S = std::to_string(primes[depth - 1]), S2 = "(" + std::to_string(primes[depth - 1] - 1) + " + 1)";
        for (int k = depth - 2; k >= 0; --k) {
            S = std::to_string(primes[k]) + " + sqrt(" + S + ")";
            S2 = "(" + std::to_string(primes[k] - 1) + " + 1) + sqrt(" + S2 + ")";
        }
        S = "sqrt(" + S + ")";
        S2 = "sqrt(" + S2 + ")";
        std::string text = example_text(1);
        const std::size_t at = text.find("[3, 0, 0]");
        REQUIRE(at != std::string::npos);
        text.replace(at, 9, "[\"3 + (" + S + " - " + S2 + ")\", 0, 0]");
        const json c = certificate_of(text);
        const Verification v = verify_certificate(c.dump());
        INFO(depth << " roots: " << (v.failures.empty() ? v.undecidable : v.failures.front()));
        CHECK(v.ok());
        if (depth == 12) continue;
        json forged = c;
        claim(forged, "data")["evidence"]["c_i_positive"] = false;
        claim(forged, "data")["verdict"] = "refuted";
        const Verification f = verify_certificate(resealed(forged));
        CHECK_FALSE(f.ok());
    }
}

TEST_CASE("forgery, making the checker give up: the tower's limits give 'cannot verify', never 'valid'", "[forgery]") {
    // p_i[0] = 3 + (T - T'), T a sum of 70 square roots of primes and T' the same sum reversed:
    // beyond the tower's 64 generators
    std::vector<int> primes;
    for (int p = 2; primes.size() < 70; ++p) {
        bool prime = true;
        for (int d = 2; d * d <= p; ++d) prime = prime && p % d != 0;
        if (prime) primes.push_back(p);
    }
    std::string T, T2;
    for (std::size_t k = 0; k < primes.size(); ++k) {
        T += (k ? " + sqrt(" : "sqrt(") + std::to_string(primes[k]) + ")";
        T2 += (k ? " + sqrt(" : "sqrt(") + std::to_string(primes[primes.size() - 1 - k]) + ")";
    }
    std::string text = example_text(1);
    const std::size_t at = text.find("[3, 0, 0]");
    REQUIRE(at != std::string::npos);
    text.replace(at, 9, "[\"3 + (" + T + " - (" + T2 + "))\", 0, 0]");
    json c;
    try {
        c = certificate_of(text);
    } catch (const std::exception& e) {
        SUCCEED(std::string("the certifier refuses the input: ") + e.what());
        return;
    }
    const Verification v = verify_certificate(c.dump());
    INFO((v.failures.empty() ? v.undecidable : v.failures.front()));
    CHECK(v.status == Verification::Status::cannot_verify);
}

TEST_CASE("forgery, rewriting what a reader sees: statements, methods, evidence, options, enclosures, the double run", "[forgery]") {
    const json base = certificate_of(example_text(3));
    {
        json c = base;
        claim(c, "proposition-3")["statement"] = "Proposition 3 applies but its hypotheses fail: exactly one of beta_A, beta_B satisfies (35)";
        rejected(resealed(c), "claims.proposition-3.statement");
    }
    {
        json c = base;
        for (json& cl : c["claims"])
            if (cl.contains("method")) cl["method"] = "exact-rational";
        rejected(resealed(c), "method");
    }
    for (const auto& edit : std::vector<std::pair<std::string, std::function<void(json&)>>>{
             {"claims.proposition-1.evidence.signs", [](json& c) { claim(c, "proposition-1")["evidence"]["signs"]["o_f . f_i"] = -1; }},
             {"claims.data.evidence.c_i_positive", [](json& c) { claim(c, "data")["evidence"]["c_i_positive"] = false; }},
             {"claims.data.evidence.frame_defect", [](json& c) { claim(c, "data")["evidence"]["frame_defect"]["final"]["unit_u"] = "1.000000e-03"; }},
             {"claims.constraint-12.evidence", [](json& c) { claim(c, "constraint-12")["evidence"]["branches"][0]["residual_max_abs"] = "1/1000"; }},
             {"claims.rho-positive.evidence", [](json& c) { claim(c, "rho-positive")["evidence"]["branches"][0]["k"] = "7"; }},
             {"claims.lemma-1.evidence", [](json& c) { claim(c, "lemma-1")["evidence"]["branches"][0]["|w|^2 > 0"] = false; }},
             {"claims.interpolation.evidence",
              [](json& c) { claim(c, "interpolation")["evidence"]["branches"][0]["upper_bounds"]["position_1"] = "1.000000e-30"; }},
             {"statement.options.interpolation_threshold", [](json& c) { c["statement"]["options"]["interpolation_threshold"] = "1"; }},
             // (the thirteenth red team's N1: a limit certify cannot be given, accepted where no claim depends on it)
             {"statement.options.max_degree", [](json& c) { c["statement"]["options"]["max_degree"] = 1; }},
             {"annotations.enclosures[0].mu", [](json& c) { c["annotations"]["enclosures"][0]["mu"] = "[nan, nan]"; }},
             {"annotations.enclosures[0].mu", [](json& c) { c["annotations"]["enclosures"][0]["mu"] = "[-inf, inf]"; }},
             {"annotations.enclosures[0].lambda", [](json& c) { c["annotations"]["enclosures"][0]["lambda"] = nullptr; }},
             {"annotations.enclosures[0].mu", [](json& c) { c["annotations"]["enclosures"][0]["mu"] = "[1.0e+03, 1.001e+03]"; }},
             {"annotations.double_run", [](json& c) { c["annotations"].erase("double_run"); }},
             {"annotations.double_agreement", [](json& c) { c["annotations"]["double_run"]["solutions"][0]["A"][1][2] = 7.0; }},
             {"annotations.double_agreement", [](json& c) { c["annotations"]["double_agreement"]["agrees"] = false; }},
             {"annotations.double_agreement", [](json& c) { c["annotations"]["double_agreement"] = nullptr; }},
         }) {
        json c = base;
        edit.second(c);
        rejected(resealed(c), edit.first);
    }
}

TEST_CASE("the double run's W is compared too: a recorded W zeroed does not 'agree'", "[forgery]") {
    // (the thirteenth red team's L1: Example 1's certificate with the double run's W2 set to 0, its derived
    // sup bound rewritten to "unbounded" as the checker derives it, digests recomputed: the annotation said
    // "coefficients within 1e-06" and agrees, comparing A only)
    const Verification v = verify_certificate(read_file_limited(source_dir() + "/tests/data/redteam/L1_double_run_W_wrong.json"));
    CHECK_FALSE(v.ok());
    REQUIRE_FALSE(v.failures.empty());
    CHECK(v.failures[0].find("annotations.double_agreement") != std::string::npos);
    // the honest certificate agrees, with no W disagreement
    const json c = certificate_of(example_text(1));
    CHECK(c["annotations"]["double_agreement"]["agrees"] == true);
    CHECK(c["annotations"]["double_agreement"]["evidence"]["disagreements"].empty());
}

TEST_CASE("hostile certificates are refused within a second: zero quaternions, zero speeds, wrong types, deep nesting, long rho", "[forgery]") {
    auto quick = [](const std::string& text, const std::string& field) {
        const auto t0 = std::chrono::steady_clock::now();
        rejected(text, field);
        CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 1.0 * time_scale());
    };
    const json base = certificate_of(example_text(1));
    json z = base;
    z["witness"]["curves"][0]["rotation_quaternion"] = {"0", "0", "0", "0"};
    quick(resealed(z), "witness.curves[0]");
    json w = base;
    w["witness"]["curves"][0]["W"][2] = {"0", "0", "0", "0"};
    quick(resealed(w), "witness.curves[0].W");
    json a2 = base;
    a2["witness"]["curves"][0]["A"][2] = {"0", "0", "0", "0"};
    quick(resealed(a2), "witness.curves[0]");
    // the balanced parametrization with a zero end speed (A1 without j, k parts)
    Certify_options bal;
    bal.parametrization = Parametrization::balanced;
    json b = certificate_of(example_text(1), bal);
    b["witness"]["curves"][0]["A"][1][2] = "0";
    b["witness"]["curves"][0]["A"][1][3] = "0";
    quick(resealed(b), "witness.curves[0]");
    json k = base;
    k["witness"]["curves"][0]["rho"]["k"] = 2.9;
    quick(resealed(k), "witness.curves[0].rho.k");
    json s = base;
    s["signature"] = {{"algorithm", 7}, {"public_key", nullptr}, {"value", "00"}};
    quick(resealed(s), "signature");
    json s2 = base;
    s2["signature"] = nullptr;
    quick(resealed(s2), "signature");
    json big = base;
    big["witness"]["curves"][0]["A"][1][0] = std::string(200000, '7');  // (beyond max_witness_bits)
    quick(resealed(big), "witness.curves[0].A[1][0]");
    quick(std::string(10 << 20, '['), "json");
    quick("{\"format\": \"rmdf-certificate\", \"version\": 3, \"kind\": \"segment\"" + std::string(5000, ' ') + "}", "certificate");
    quick("\xff\xfe not text", "json");
    quick("{]", "json");
    quick("{}", "format");
    // an audited curve with a listed rho of 500 coefficients, one of them not positive
    json c = json::parse(read_file_limited(source_dir() + "/examples/audit/example1_quaternion.json"));
    json rho = json::array();
    for (int j = 0; j < 500; ++j) rho.push_back(j == 250 ? "-1" : "2");
    c["rho"] = rho;
    const json good = audit_curve(example_text(1), read_file_limited(source_dir() + "/examples/audit/example1_quaternion.json"), Certify_options{});
    json hostile = good;
    hostile["statement"]["curve"] = c.dump();
    quick(resealed(hostile), "statement.curve");
    CHECK_THROWS_AS(audit_curve(example_text(1), c.dump(), Certify_options{}), Input_error);  // the audit refuses it too
}

TEST_CASE("signatures: only the trusted key is accepted, an edit after signing is caught", "[forgery]") {
    const std::string dir = RMDF_TEST_TMP;
    const std::string k1 = dir + "/key1.pem", k2 = dir + "/key2.pem", p1 = dir + "/pub1.pem", p2 = dir + "/pub2.pem";
    REQUIRE(std::system(("openssl genpkey -algorithm ed25519 -out " + k1 + " 2>/dev/null && openssl genpkey -algorithm ed25519 -out " + k2 +
                         " 2>/dev/null && openssl pkey -in " + k1 + " -pubout -out " + p1 + " 2>/dev/null && openssl pkey -in " + k2 +
                         " -pubout -out " + p2 + " 2>/dev/null")
                            .c_str()) == 0);
    json c = certificate_of(example_text(1));
    const std::string unsigned_text = c.dump(2);
    sign_certificate(c, k1);
    CHECK(verify_certificate(c.dump(2)).ok());
    CHECK(verify_certificate(c.dump(2), p1).ok());
    CHECK_FALSE(verify_certificate(c.dump(2), p2).ok());
    CHECK_FALSE(verify_certificate(unsigned_text, p1).ok());
    json forged = c;
    claim(forged, "data")["statement"] = "edited";
    seal(forged);
    CHECK_FALSE(verify_certificate(forged.dump()).ok());
    CHECK_FALSE(verify_certificate(forged.dump(), p1).ok());
    CHECK_THROWS_AS(sign_certificate(c, p1), Signature_error);  // a public key cannot sign
}

TEST_CASE("older certificates are refused with the version named", "[forgery]") {
    json c = certificate_of(example_text(1));
    c["version"] = 3;  // (format 4 records the double run without its intermediate values and checks the shape)
    rejected(resealed(c), "version");
}

TEST_CASE("forgery, found by a second red team: tolerances, octal-looking decimals, enclosures, names, wide objects", "[forgery]") {
    const json base = certificate_of(example_text(1));
    // the tolerance defines the frame checks: at most 1e-3, one text per value (a tolerance of 0.7 let
    // a u_i 0.61 off pass; "0.9" and "0.12" were read by GMP as octal and aborted the checker)
    for (const char* t : {"0.7", "0.9", "0.12", "0.0012", "0.00001", "1e-5", "-0", "0.001000", "nan"}) {
        json c = base;
        c["statement"]["options"]["tolerance"] = t;
        INFO(t);
        rejected(resealed(c), "statement.options.tolerance");
    }
    Certify_options widest;
    widest.tolerance = 1e-3;
    CHECK(verify_certificate(certificate_of(example_text(1), widest).dump(2)).ok());
    // an enclosure whose decimals begin with 0 ("[0.9, 1.5]" aborted the checker): read as decimals, and
    // one that misses the checker's own enclosure of cos beta (-0.894...) is rejected
    json e = base;
    e["annotations"]["enclosures"][0]["cos_beta"] = "[0.9, 1.5]";
    rejected(resealed(e), "annotations.enclosures[0].cos_beta");
    json e2 = base;
    e2["annotations"]["enclosures"][0]["cos_beta"] = "[-0.9, -0.89]";  // wider, and it holds the value
    CHECK(verify_certificate(resealed(e2)).ok());
    // enclosures null while the witness has curves
    json n = base;
    n["annotations"]["enclosures"] = nullptr;
    rejected(resealed(n), "annotations.enclosures");
    // the witness's parametrization must be the statement's
    json p = base;
    p["witness"]["curves"][0]["parametrization"]["name"] = "balanced";
    rejected(resealed(p), "witness.curves[0].parametrization.name");
    // a double run that disagrees, its annotation rewritten to agree: rejected; the verdict never rested on it
    json d = certificate_of(read_file_limited(source_dir() + "/tests/data/rho1_zero_at_k.json"));
    REQUIRE(d["annotations"]["double_agreement"]["agrees"] == false);
    CHECK(d["verdict"] == "proved");
    d["annotations"]["double_agreement"]["agrees"] = true;
    d["annotations"]["double_agreement"]["evidence"]["disagreements"] = json::array();
    rejected(resealed(d), "annotations.double_agreement");
    // an object of 150,000 members (the duplicate-key check was quadratic: > 20 s): refused at once
    std::string wide = "{";
    for (int k = 0; k < 150000; ++k) wide += (k ? ",\"k" : "\"k") + std::to_string(k) + "\":0";
    wide += "}";
    json s = base;
    const std::string text = resealed(s);
    const std::string forged = text.substr(0, text.rfind('}')) + ", \"x\": " + wide + "}";
    const auto t0 = std::chrono::steady_clock::now();
    rejected(forged, "json");
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 1.0 * time_scale());
}
