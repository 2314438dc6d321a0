// The mutation red team (tests/redteam.hpp) over every kind of certificate: segments decided by
// intervals and exactly, one with a refuted claim, two interpolants in the balanced
// parametrization, a spline, audits of each form, a signed certificate, and campaign
// certificates near both poles.  RMDF_REDTEAM_STRIDE = n keeps every n-th mutation (the sanitizer
// builds set it); RMDF_REDTEAM_CAMPAIGN = n sets the campaign certificates per pole (default 20).
#include <chrono>
#include <cstdlib>
#include <map>

#include "redteam.hpp"
#include "../support.hpp"
#include "certificates.hpp"

#include "rmdf/api/api.hpp"

#include "rmdf/campaign/campaign.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/verify/signature.hpp"
#include "rmdf/verify/verify.hpp"

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;

namespace {

std::size_t env(const char* name, std::size_t fallback) {
    const char* v = std::getenv(name);
    return v && *v ? static_cast<std::size_t>(std::strtoul(v, nullptr, 10)) : fallback;
}

struct Tally {
    std::size_t total = 0, rejected = 0, allowed = 0, cannot = 0, completed = 0, completed_accepted = 0, bytes = 0;
    std::map<std::string, std::size_t> allowed_kinds;
};

/// What the certifier itself says of the certificate's statement (its verdicts), for a statement the
/// red team changed: an independent derivation of what an accepted certificate must say.
std::vector<std::string> certified_verdicts(const json& c) {
    const json& st = c["statement"];
    const std::string input = st["input"].get<std::string>();
    Certify_options o;
    o.tolerance = std::strtod(st["options"]["tolerance"].get<std::string>().c_str(), nullptr);
    o.max_degree = st["options"]["max_degree"].get<long>();
    o.parametrization = st["options"]["parametrization"] == "balanced" ? Parametrization::balanced : Parametrization::paper;
    const std::string kind = c["kind"];
    if (kind == "audit") return verdicts(audit_curve(input, st["curve"].get<std::string>(), o));
    if (kind == "spline") {
        api::Options a;
        a.tolerance = o.tolerance;
        a.max_degree = o.max_degree;
        a.parametrization = st["options"]["parametrization"];
        return verdicts(api::certify(input, a).certificate);
    }
    return verdicts(segment_certificate(input, o));
}

/// An accepted certificate says nothing false: its verdicts are the honest certificate's when the
/// statement is the same, and the certifier's own for a statement that was changed.
void truthful(const std::string& text, const json& honest, const std::string& what) {
    INFO("accepted: " << what);
    const json c = json::parse(text);
    if (c["statement"].dump() == honest["statement"].dump()) {
        CHECK(verdicts(c) == verdicts(honest));
        return;
    }
    std::vector<std::string> theirs;
    try {
        theirs = certified_verdicts(c);
    } catch (const std::exception& e) {
        FAIL_CHECK("a changed statement the certifier refuses was accepted: " << e.what());
        return;
    }
    CHECK(verdicts(c) == theirs);
}

/// --json: whatever the checker found, its report is one JSON object.
void json_report_parses(const Verification& v) {
    std::string out;
    try {
        out = verification_json(v).dump();
    } catch (const std::exception& e) {
        FAIL_CHECK("--json cannot print this verification: " << e.what());
        return;
    }
    CHECK(json::parse(out)["status"] == to_string(v.status));
}

/// Raw bytes changed (a NUL, a byte-order mark, ill-formed UTF-8, a cut, text appended, the file
/// twice, CR LF): accepted only when the text reads as the same certificate.
void attack_bytes(const std::string& text, Tally& t) {
    Jv original;
    std::string error;
    REQUIRE(parse_json_strict(text, original, error));
    const std::string same = canonical(original);
    std::vector<std::pair<std::string, std::string>> forged;
    forged.emplace_back("a byte-order mark", "\xEF\xBB\xBF" + text);
    forged.emplace_back("the file twice", text + text);
    forged.emplace_back("the file, a NUL, the file", text + std::string(1, '\0') + text);
    std::string crlf;
    for (const char ch : text) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
    forged.emplace_back("CR LF line ends", crlf);
    for (std::size_t k = 1; k <= 24; ++k) {
        const std::size_t p = text.size() * k / 25;
        forged.emplace_back("NUL at byte " + std::to_string(p), text.substr(0, p) + std::string(1, '\0') + text.substr(p));
        forged.emplace_back("0xff at byte " + std::to_string(p), text.substr(0, p) + "\xff" + text.substr(p + 1));
        forged.emplace_back("a cut UTF-8 character at byte " + std::to_string(p), text.substr(0, p) + "\xe2\x88" + text.substr(p));
        forged.emplace_back("cut at byte " + std::to_string(p), text.substr(0, p));
        forged.emplace_back("text appended after byte " + std::to_string(p), text.substr(0, p) + "\"forged\": true}" + text.substr(p));
    }
    for (const auto& f : forged) {
        ++t.bytes;
        const Verification v = verify_certificate(f.second);
        json_report_parses(v);
        if (!v.ok()) continue;
        INFO("accepted raw bytes: " << f.first);
        Jv read;
        REQUIRE(parse_json_strict(f.second, read, error));
        CHECK(canonical(read) == same);
    }
}

/// Runs the red team on one certificate: the untouched one must verify; each mutation must be
/// rejected naming a field, unless allowed() -- and then every verdict stays true; every n-th
/// mutation outside the annotations is also completed as a forger would (tests/redteam.hpp:
/// completed()), so that only the semantics can reject it; --json always prints JSON; raw bytes too.
Tally attack(const std::string& name, const json& cert, const std::function<std::string(Jv)>& reseal = reseal_plain) {
    INFO(name);
    const std::string text = cert.dump(2) + "\n";
    const Verification good = verify_certificate(text);
    INFO((good.failures.empty() ? good.undecidable : good.failures.front()));
    REQUIRE(good.ok());
    Jv root;
    std::string error;
    REQUIRE(parse_json_strict(text, root, error));
    Tally t;
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t complete_every = env("RMDF_REDTEAM_COMPLETE", 10);
    std::size_t n = 0;
    for (const Mutation& m : mutations(root, reseal, env("RMDF_REDTEAM_STRIDE", 1))) {
        ++t.total;
        const Verification v = verify_certificate(m.text);
        json_report_parses(v);
        if (complete_every > 0 && m.path.rfind("annotations", 0) != 0 && m.path.rfind("digests", 0) != 0 && n++ % complete_every == 0) {
            ++t.completed;
            Jv forged;
            if (parse_json_strict(m.text, forged, error)) {
                const std::string c = completed(forged, reseal);
                const Verification vc = verify_certificate(c);
                json_report_parses(vc);
                if (vc.ok()) {
                    ++t.completed_accepted;
                    truthful(c, cert, m.path + ": " + m.what + ", completed");
                }
            }
        }
        if (v.ok()) {
            INFO("accepted: " << m.path << ": " << m.what);
            CHECK(allowed(m));
            truthful(m.text, cert, m.path + ": " + m.what);
            ++t.allowed;
            ++t.allowed_kinds[m.path.substr(0, m.path.find_first_of(".["))];
            continue;
        }
        if (v.status == Verification::Status::cannot_verify) {
            ++t.cannot;
            continue;
        }
        ++t.rejected;
        INFO(m.path << ": " << m.what);
        REQUIRE_FALSE(v.failures.empty());
        for (const std::string& f : v.failures) {
            INFO(f);
            CHECK(names_a_field(f));
        }
    }
    attack_bytes(text, t);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("red team, %s: %zu mutations in %.1f s: %zu rejected, %zu cannot verify, %zu accepted (allowed:", name.c_str(), t.total, s,
                t.rejected, t.cannot, t.allowed);
    for (const auto& k : t.allowed_kinds) std::printf(" %s %zu", k.first.c_str(), k.second);
    std::printf("); %zu completed forgeries (%zu accepted, each truthful); %zu raw-byte forgeries\n", t.completed, t.completed_accepted, t.bytes);
    CHECK(t.rejected > 0);
    return t;
}

}  // namespace

TEST_CASE("red team: a segment decided by intervals (Example 1)", "[redteam]") {
    attack("Example 1", segment_certificate(text_of("examples/example1.json")));
}

TEST_CASE("red team: segments decided exactly (Example 2 with j2 . v_f = 0 and v_f = k2, Example 3 with o_f . g_i = 0)", "[redteam]") {
    attack("Example 2", segment_certificate(text_of("examples/example2.json")));
    attack("Example 3", segment_certificate(text_of("examples/example3.json")));
}

TEST_CASE("red team: a certificate with a refuted claim (no interpolant), and one whose double run disagrees (k at rho_1 = 0)", "[redteam]") {
    const json c = segment_certificate(text_of("tests/data/no_interpolant.json"));
    REQUIRE(c["verdict"] == "refuted");
    attack("no interpolant", c);
    const json d = segment_certificate(text_of("tests/data/rho1_zero_at_k.json"));
    REQUIRE(d["annotations"]["double_agreement"]["agrees"] == false);
    attack("rho_1 = 0 at k", d);
}

TEST_CASE("red team: two interpolants in the balanced parametrization, and a branch refused by max_degree", "[redteam]") {
    const auto two = balanced_case_with_two_interpolants();
    REQUIRE(two);
    attack("two interpolants, balanced", two->certificate);
    Certify_options refusing;
    refusing.max_degree = 2;
    const json r = segment_certificate(two->text, refusing);
    if (!r["witness"]["refused"].empty()) attack("a branch refused", r);
}

TEST_CASE("red team: a spline (Example 4, a quarter turn of the helix)", "[redteam]") {
    const std::string text = text_of("examples/helix4_quarter.json");
    attack("spline", certify_spline(text, read_spline(parse_json_keeping_numbers(text)), Certify_options{}));
}

TEST_CASE("red team: a spline with free rolls and t_i chosen by rmdf (its choice a witness)", "[redteam]") {
    attack("free rolls", api::certify(text_of("examples/orbit_free.json"), api::Options{}).certificate);
}

TEST_CASE("red team: audits by quaternions, by matrix, by control points", "[redteam]") {
    for (const char* form : {"quaternion", "matrix", "control_points"})
        attack(std::string("audit by ") + form,
               audit_curve(text_of("examples/example1.json"), text_of(std::string("examples/audit/example1_") + form + ".json"), Certify_options{}));
}

TEST_CASE("red team: a signed certificate, re-signed by the forger's own key", "[redteam]") {
    const std::string dir = RMDF_TEST_TMP;
    const std::string k1 = dir + "/redteam-key1.pem", k2 = dir + "/redteam-key2.pem", p1 = dir + "/redteam-pub1.pem";
    REQUIRE(std::system(("openssl genpkey -algorithm ed25519 -out " + k1 + " 2>/dev/null && openssl genpkey -algorithm ed25519 -out " + k2 +
                         " 2>/dev/null && openssl pkey -in " + k1 + " -pubout -out " + p1 + " 2>/dev/null")
                            .c_str()) == 0);
    json c = segment_certificate(text_of("examples/example1.json"));
    sign_certificate(c, k1);
    REQUIRE(verify_certificate(c.dump(), p1).ok());
    const Tally t = attack("signed, re-signed by a forger", c, [&](Jv m) {
        std::vector<std::pair<std::string, Jv>> kept;
        for (auto& x : m.members)
            if (x.first != "signature") kept.push_back(std::move(x));
        m.members = std::move(kept);
        m.set("digests", section_digests(m));
        json j = json::parse(canonical(m));
        sign_certificate(j, k2);
        return j.dump();
    });
    // with the trusted key, not one of them passes
    Jv root;
    std::string error;
    REQUIRE(parse_json_strict(c.dump(), root, error));
    std::size_t n = 0;
    for (const Mutation& m : mutations(root, reseal_plain, 23)) {
        ++n;
        CHECK_FALSE(verify_certificate(m.text, p1).ok());
    }
    CHECK(n > 10);
    CHECK(t.total > 100);
}

TEST_CASE("red team: campaign certificates near o_f = +i and o_f = -i", "[redteam][campaign]") {
    const std::size_t per_pole = env("RMDF_REDTEAM_CAMPAIGN", 20), stride = std::max<std::size_t>(env("RMDF_REDTEAM_STRIDE", 1), 9);
    for (const char* pole : {"+i", "-i"}) {
        Campaign_options o;
        o.near = pole;
        o.seed = 11;
        for (std::size_t i = 0; i < per_pole; ++i) {
            double eps;
            std::string near;
            const std::string t = campaign_case_data(o, static_cast<long>(i), eps, near).dump();
            const json c = segment_certificate(t);
            const std::string text = c.dump(2) + "\n";
            const Verification good = verify_certificate(text);
            INFO(pole << " case " << i << ": " << (good.failures.empty() ? good.undecidable : good.failures.front()));
            REQUIRE(good.ok());
            Jv root;
            std::string error;
            REQUIRE(parse_json_strict(text, root, error));
            // a sample of the mutations of each (every field of one certificate is attacked above)
            const std::vector<Mutation> ms = mutations(root, reseal_plain, stride + i % 5);
            for (const Mutation& m : ms) {
                const Verification v = verify_certificate(m.text);
                INFO(pole << " case " << i << ", " << m.path << ": " << m.what);
                if (v.ok()) CHECK(allowed(m));
            }
        }
    }
}
