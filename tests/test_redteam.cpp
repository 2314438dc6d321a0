// The mutation red team (tests/redteam.hpp) over every kind of certificate: segments decided by
// intervals and exactly, one with a refuted claim, two interpolants in the balanced
// parametrization, a spline, audits of each form, a signed certificate, and campaign
// certificates near both poles.  RMDF_REDTEAM_STRIDE = n keeps every n-th mutation (the sanitizer
// builds set it); RMDF_REDTEAM_CAMPAIGN = n sets the campaign certificates per pole (default 20).
#include <chrono>
#include <cstdlib>
#include <map>

#include "redteam.hpp"
#include "support.hpp"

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

std::string text_of(const std::string& file) { return read_file_limited(source_dir() + "/" + file); }

json segment_certificate(const std::string& text, const Certify_options& opt = {}) {
    const Segment_input in = read_segment(parse_json_keeping_numbers(text));
    return certificate_file(certify(in, opt), text, in, opt);
}

std::string reseal_plain(Jv c) {
    c.set("digests", section_digests(c));
    return canonical(c);
}

struct Tally {
    std::size_t total = 0, rejected = 0, allowed = 0, cannot = 0;
    std::map<std::string, std::size_t> allowed_kinds;
};

/// Runs the red team on one certificate: the untouched one must verify; each mutation must be
/// rejected naming a field, unless allowed().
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
    for (const Mutation& m : mutations(root, reseal, env("RMDF_REDTEAM_STRIDE", 1))) {
        ++t.total;
        const Verification v = verify_certificate(m.text);
        if (v.ok()) {
            INFO("accepted: " << m.path << ": " << m.what);
            CHECK(allowed(m));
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
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("red team, %s: %zu mutations in %.1f s: %zu rejected, %zu cannot verify, %zu accepted (allowed:", name.c_str(), t.total, s, t.rejected,
                t.cannot, t.allowed);
    for (const auto& k : t.allowed_kinds) std::printf(" %s %zu", k.first.c_str(), k.second);
    std::printf(")\n");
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
    Campaign_options o;
    o.near = "+i";
    o.seed = 5;
    o.eps_min = 1e-6;
    o.eps_max = 1e-3;
    Certify_options balanced;
    balanced.parametrization = Parametrization::balanced;
    for (long i = 0; i < 100; ++i) {
        double eps;
        std::string near;
        const std::string t = campaign_case_data(o, i, eps, near).dump();
        const json c = segment_certificate(t, balanced);
        if (c["witness"]["curves"].size() != 2) continue;
        attack("two interpolants, balanced", c);
        Certify_options refusing;
        refusing.max_degree = 2;
        const json r = segment_certificate(t, refusing);
        if (!r["witness"]["refused"].empty()) attack("a branch refused", r);
        return;
    }
    FAIL("no case with two interpolants");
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
                         " 2>/dev/null && openssl pkey -in " + k1 + " -pubout -out " + p1 + " 2>/dev/null").c_str()) == 0);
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
