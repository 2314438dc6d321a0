// Forgeries that only the semantics can reject: the witness changed as a forger would change it
// (a curve moved off the interpolant, a curve that still satisfies (12) and is rotation-minimizing
// but misses an end, rho_0 moved, the witness of a neighbouring input, a broken spline joint, a
// turned free roll, a wrong reference in an audit, a turned recovered A), then every field the
// checker derives written back (tests/redteam.hpp: completed()) and the digests recomputed.  A
// checker that derived its verdicts from the witness would accept these as "valid, refuted"; the
// scheme's interpolants are determined by the statement, so each must be rejected, naming the
// witness.  Also: the bytes (NUL, byte-order mark, U+0000 in the statement's input, ill-formed
// UTF-8) and --json output for failures that quote such text.
#include <sys/stat.h>

#include <algorithm>
#include <cstring>

#include "redteam.hpp"
#include "../support.hpp"
#include "certificates.hpp"

#include "rmdf/api/api.hpp"
#include "rmdf/campaign/campaign.hpp"
#include "rmdf/exact/decimal.hpp"
#include "rmdf/numeric/great_circle.hpp"
#include "rmdf/proofs/rational_curve.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/verify/signature.hpp"
#include "rmdf/verify/verify.hpp"
#include "rmdf/reports/html_report.hpp"

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;
using Q = mpq_class;

namespace {

Q q_of(const json& s) {
    Q q(s.get<std::string>());
    q.canonicalize();
    return q;
}
json qtext(const Q& q) { return q.get_str(); }

Quat<Q> quat_of(const json& a) { return {q_of(a[0]), q_of(a[1]), q_of(a[2]), q_of(a[3])}; }
json quat_json(const Quat<Q>& q) { return json::array({qtext(q.w), qtext(q.x), qtext(q.y), qtext(q.z)}); }

/// The forged certificate, completed with everything the checker derives, as text.
std::string forged(const json& c) { return completed(to_jv(c), reseal_plain); }

/// A verdict is a fact about the statement: the forgery (completed) is rejected, some failure
/// naming `field`, or -- when the change keeps the curve an interpolant within the format's
/// thresholds (rho_0 moved by less than the interpolation threshold) -- accepted with exactly the
/// verdicts of the honest certificate of the same statement.
void never_false(const std::string& what, const json& honest, const json& c, const std::string& field) {
    INFO(what);
    const std::string t = forged(c);
    const Verification v = verify_certificate(t);
    std::string all;
    for (const std::string& f : v.failures) all += f + "\n";
    INFO("failures:\n" << all << v.undecidable);
    CHECK(v.status != Verification::Status::cannot_verify);
    if (v.ok()) {
        CHECK(verdicts(json::parse(t)) == verdicts(honest));
        return;
    }
    CHECK(all.find(field) != std::string::npos);
}

/// Rejected (not valid, not "cannot verify"), some failure naming `field`.
void rejected_semantically(const std::string& what, const json& c, const std::string& field) {
    INFO(what);
    const std::string t = forged(c);
    const Verification v = verify_certificate(t);
    std::string all;
    for (const std::string& f : v.failures) all += f + "\n";
    INFO("failures:\n" << all << v.undecidable << "\nverdict of an accepted forgery: " << v.verdict);
    CHECK(v.status == Verification::Status::invalid);
    CHECK(all.find(field) != std::string::npos);
}

/// A1's j-component moved by d: the curve leaves the interpolant (its W, k and claims then derived).
json& curve_at(json& c, const std::string& where) {
    json* n = &c;
    std::size_t i = 0;
    while (i < where.size()) {
        const std::size_t e = where.find('/', i);
        const std::string k = where.substr(i, e == std::string::npos ? std::string::npos : e - i);
        n = std::isdigit(static_cast<unsigned char>(k[0])) ? &(*n)[std::stoul(k)] : &(*n)[k];
        if (e == std::string::npos) break;
        i = e + 1;
    }
    return *n;
}

void move_A1(json& curve, const Q& d, bool keep_12) {
    Quat<Q> A1 = quat_of(curve["A"][1]);
    A1.y += d;
    curve["A"][1] = quat_json(A1);
    if (keep_12) {
        // vect(A2) := A1 i A1*: (12) holds exactly again, the frame (13) is rotation-minimizing, and
        // the curve misses the end data (o_f, u_f, v_f, p_f)
        const Vec3<Q> v = sandwich(A1, Vec3<Q>(1, 0, 0));
        Quat<Q> A2 = quat_of(curve["A"][2]);
        A2.x = v.x, A2.y = v.y, A2.z = v.z;
        curve["A"][2] = quat_json(A2);
    }
}

/// Every witness forgery of one curve of a certificate (`where`: the curve's path).
void attack_curve(const std::string& name, const json& cert, const std::string& where, const std::string& field) {
    REQUIRE(verify_certificate(cert.dump()).ok());
    // the untouched certificate, completed, is still the same valid certificate (the completion changes nothing)
    const Verification honest = verify_certificate(forged(cert));
    INFO(name << ": " << (honest.failures.empty() ? honest.undecidable : honest.failures.front()));
    REQUIRE(honest.ok());
    {
        json c = cert;
        move_A1(curve_at(c, where), Q(1, 1000), false);
        rejected_semantically(name + ": A1 moved by 1e-3, W recomputed", c, field);
    }
    {
        json c = cert;
        move_A1(curve_at(c, where), Q(1, 1000), true);
        rejected_semantically(name + ": A1 moved by 1e-3, vect(A2) = A1 i A1* ((12) and RM hold exactly)", c, field);
    }
    {
        json c = cert;
        json& rho = curve_at(c, where)["rho"];
        rho["rho0"] = qtext(q_of(rho["rho0"]) * Q(1000000000 + 2, 1000000000));
        never_false(name + ": rho_0 moved by 2e-9 (relative)", cert, c, field);
    }
    {
        json c = cert;
        json& rho = curve_at(c, where)["rho"];
        rho["rhof"] = qtext(q_of(rho["rhof"]) * Q(1000000 + 1, 1000000));
        rejected_semantically(name + ": rho_f scaled by 1 + 1e-6", c, field);
    }
}

}  // namespace

TEST_CASE("semantics: a segment's witness curve is the interpolant the statement determines, whatever the claims say", "[semantics]") {
    for (int n = 1; n <= 3; ++n)
        attack_curve("Example " + std::to_string(n), segment_certificate(text_of("examples/example" + std::to_string(n) + ".json")),
                     "witness/curves/0", "witness.curves[0]");
    // the witness of a neighbouring input: Example 1 with p_f scaled by 1 + 1e-6, its curve in Example 1's certificate
    json near = json::parse(text_of("examples/example1.json"));
    for (auto& x : near["p_f"]) x = std::to_string(std::stod(x.is_string() ? x.get<std::string>() : x.dump()) * (1 + 1e-6));
    const json other = segment_certificate(near.dump());
    json c = segment_certificate(text_of("examples/example1.json"));
    c["witness"] = other["witness"];
    rejected_semantically("Example 1 holding the interpolant of p_f (1 + 1e-6)", c, "witness.curves[0]");
}

TEST_CASE("semantics: both interpolants of a balanced certificate are pinned", "[semantics]") {
    const auto two = balanced_case_with_two_interpolants();
    REQUIRE(two);
    attack_curve("balanced, curve A", two->certificate, "witness/curves/0", "witness.curves[0]");
    attack_curve("balanced, curve B", two->certificate, "witness/curves/1", "witness.curves[1]");
}

TEST_CASE("semantics: a spline's segments and joints are the scheme's, a free roll turned is refused", "[semantics]") {
    const std::string text = text_of("examples/helix4_quarter.json");
    const json sp = certify_spline(text, read_spline(parse_json_keeping_numbers(text)), Certify_options{});
    attack_curve("spline, segment 0", sp, "witness/segments/0/curves/0", "witness.segments[0]");
    attack_curve("spline, segment 1", sp, "witness/segments/1/curves/0", "witness.segments[1]");
    {
        // a broken joint: segment 1's rotation turned a little (its start frame no longer segment 0's end)
        json c = sp;
        json& q = c["witness"]["segments"][1]["curves"][0]["rotation_quaternion"];
        q[1] = qtext(q_of(q[1]) + q_of(q[0]) / 1000000);
        rejected_semantically("spline: segment 1 turned at the joint", c, "witness.segments[1]");
    }
    // a free roll turned by 1e-3 rad about the view direction of its node
    const json fr = api::certify(text_of("examples/orbit_free.json"), api::Options{}).certificate;
    REQUIRE(verify_certificate(fr.dump()).ok());
    REQUIRE(!fr["witness"]["choice"]["frames"].empty());
    json c = fr;
    json& f = c["witness"]["choice"]["frames"][0];
    const json nodes = json::parse(text_of("examples/orbit_free.json"))["nodes"];
    const json& p = nodes[f["node"].get<std::size_t>()]["p"];
    const Vec3<double> o =
        Vec3<double>(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()) /
        std::sqrt(p[0].get<double>() * p[0].get<double>() + p[1].get<double>() * p[1].get<double>() + p[2].get<double>() * p[2].get<double>());
    const Vec3<double> u(std::stod(f["u"][0].get<std::string>()), std::stod(f["u"][1].get<std::string>()), std::stod(f["u"][2].get<std::string>()));
    const double th = 1e-3;
    const Vec3<double> u2 = u * std::cos(th) + cross(o, u) * std::sin(th), v2 = cross(o, u2);
    char buf[64];
    for (int k = 0; k < 3; ++k) {
        std::snprintf(buf, sizeof buf, "%.17g", u2[k]);
        f["u"][k] = buf;
        std::snprintf(buf, sizeof buf, "%.17g", v2[k]);
        f["v"][k] = buf;
    }
    rejected_semantically("free rolls: the chosen roll of a node turned by 1e-3 rad", c, "witness.segments");
}

TEST_CASE("semantics: an audit rests on certified references, and its recovered A is pinned", "[semantics]") {
    const std::string data = text_of("examples/example1.json");
    const json byq = audit_curve(data, text_of("examples/audit/example1_quaternion.json"), Certify_options{});
    REQUIRE(verify_certificate(byq.dump()).ok());
    REQUIRE(byq["verdict"] == "proved");
    {
        // the same wrong curve as the reference's witness and as the audited curve: matches-interpolant
        // would be "proved" of a curve that is no interpolant
        json c = byq;
        move_A1(c["witness"]["reference"]["curves"][0], Q(1, 1000), true);
        json g = json::parse(c["statement"]["curve"].get<std::string>());
        move_A1(g, Q(1, 1000), true);
        c["statement"]["curve"] = g.dump(1);
        rejected_semantically("audit: the reference's witness moved with the audited curve", c, "witness.reference.curves[0]");
    }
    attack_curve("audit by quaternions, its reference", byq, "witness/reference/curves/0", "witness.reference.curves[0]");
    // by control points: the recovered A times the unit complex 3/5 + 4/5 i gives the same control points
    // and turns the frame about o by 2 theta
    const json bycp = audit_curve(data, text_of("examples/audit/example1_control_points.json"), Certify_options{});
    REQUIRE(verify_certificate(bycp.dump()).ok());
    REQUIRE(bycp["verdict"] == "proved");
    json c = bycp;
    const Quat<Q> z(Q(3, 5), Q(4, 5), 0, 0);
    for (auto& a : c["witness"]["recovered"]["A"]) a = quat_json(quat_of(a) * z);
    // (the claims on the frame are made on the frame turned to the data: the turn changes none of them)
    never_false("audit by control points: the recovered A turned by e^(i theta)", bycp, c, "witness.recovered.A");
    // a recorded measure of a branch the reference does not hold (Example 1's only interpolant is B: the
    // seventeenth red team's A2), or of one branch twice
    REQUIRE(bycp["annotations"]["comparisons"].size() == 1);
    REQUIRE(bycp["annotations"]["comparisons"][0]["certified_branch"] == "B");
    json other = bycp;
    other["annotations"]["comparisons"][0]["certified_branch"] = "A";
    rejected_semantically("audit: a comparison with branch A, which Example 1 does not admit", other, "annotations.comparisons[0].certified_branch");
    json twice = bycp;
    twice["annotations"]["comparisons"].push_back(twice["annotations"]["comparisons"][0]);
    rejected_semantically("audit: the comparison with B twice", twice, "annotations.comparisons[1].certified_branch");
}

TEST_CASE("semantics: one reading of the bytes (NUL, byte-order mark, U+0000, ill-formed UTF-8)", "[semantics]") {
    const std::string good = segment_certificate(text_of("examples/example1.json")).dump(2);
    REQUIRE(verify_certificate(good).ok());
    auto refused = [&](const std::string& t, const std::string& why) {
        INFO(why);
        const Verification v = verify_certificate(t);
        CHECK(v.status == Verification::Status::invalid);
        REQUIRE_FALSE(v.failures.empty());
        CHECK(v.failures.front().rfind("json: ", 0) == 0);
    };
    refused(good + std::string(1, '\0') + "{\"forged\": true}", "a NUL after the certificate, then more text");
    refused(std::string("\xEF\xBB\xBF") + good, "a byte-order mark");
    refused(good + "\n\xff", "a byte no JSON text holds");
    // a NUL inside the statement's input, as the escape \u0000: the input reader would stop there
    json c = json::parse(good);
    c["statement"]["input"] = c["statement"]["input"].get<std::string>() + std::string(1, '\0') + "{\"p_i\": [1, 2, 3]}";
    refused(c.dump(), "U+0000 inside statement.input");  // (refused on reading, before the digests)
    // a signed certificate, a NUL, then a copy re-signed by another key: refused, with or without --trust
    const std::string dir = RMDF_TEST_TMP;
    const std::string k1 = dir + "/bytes-key1.pem", k2 = dir + "/bytes-key2.pem", p1 = dir + "/bytes-pub1.pem";
    REQUIRE(std::system(("openssl genpkey -algorithm ed25519 -out " + k1 + " 2>/dev/null && openssl genpkey -algorithm ed25519 -out " + k2 +
                         " 2>/dev/null && openssl pkey -in " + k1 + " -pubout -out " + p1 + " 2>/dev/null")
                            .c_str()) == 0);
    json s1 = json::parse(good), s2 = json::parse(good);
    sign_certificate(s1, k1);
    sign_certificate(s2, k2);
    REQUIRE(verify_certificate(s1.dump(), p1).ok());
    const std::string both = s1.dump() + std::string(1, '\0') + s2.dump();
    CHECK_FALSE(verify_certificate(both, p1).ok());
    CHECK_FALSE(verify_certificate(both).ok());
}

TEST_CASE("semantics: a failure quoting text cut inside a UTF-8 character still prints as JSON", "[semantics]") {
    json c = segment_certificate(text_of("examples/example1.json"));
    // an unknown key of 59 ASCII bytes and then U+2212 (3 bytes): the message cuts keys at 60 bytes
    c["claims"][0][std::string(59, 'k') + "\xe2\x88\x92"] = 1;
    // an expression with U+2212 and a no-break space in a long claim statement
    c["claims"][1]["statement"] = std::string(70, 'x') + "\xe2\x88\x92" + "\xc2\xa0" + std::string(100, 'y');
    seal(c);
    const Verification v = verify_certificate(c.dump());
    REQUIRE(v.status == Verification::Status::invalid);
    const std::string out = verification_json(v).dump();  // (nlohmann throws on ill-formed UTF-8)
    CHECK(json::parse(out)["failures"].size() == v.failures.size());
}

// ---- the second outside red team's findings (tests/data/redteam/: its reproducers, format 4)

namespace {
std::string redteam(const std::string& name) { return text_of("tests/data/redteam/" + name); }
}  // namespace

TEST_CASE("semantics: a spline refutes only what its statement determines, not what the witness's choice makes fail", "[semantics]") {
    // the outside red team's certificates: a free roll, a free t_i, a branch picked -- each chosen so that a
    // segment has no interpolant; the same statements have valid certificates that prove the motion
    for (const char* f : {"F1_spline_free_roll_refuted.json", "F1b_spline_free_t_i_refuted.json", "F1c_spline_chosen_branch_refuted.json"}) {
        INFO(f);
        const Verification v = verify_certificate(redteam(f));
        REQUIRE(v.status == Verification::Status::invalid);
        CHECK(v.failures.front().find("admits no interpolant for the data that the witness's choice gives it") != std::string::npos);
    }
    for (const char* f : {"F1_orbit_free_honest_proved.json", "F1c_honest_proved.json"}) CHECK(verify_certificate(redteam(f)).ok());
    // made here: the branch picked on segment 0 of the red team's input flipped, segment 1 certified for the data that
    // pick gives it (pinned to the picked curve's end, its final direction as t_i), completed with what the checker derives
    const std::string input = redteam("F1c_spline_input.json");
    api::Options o;
    o.parametrization = "paper";
    const json honest = api::certify(input, o).certificate;
    REQUIRE(honest["verdict"] == "proved");
    REQUIRE(honest["witness"]["segments"][0]["curves"].size() == 2);
    const api::Resolved_spline r = api::resolve_spline(input, o);
    Segment_input s0;
    s0.p_i = r.resolved.nodes[0][0], s0.u_i = r.resolved.nodes[0][1], s0.v_i = r.resolved.nodes[0][2];
    s0.p_f = r.resolved.nodes[1][0], s0.u_f = r.resolved.nodes[1][1], s0.v_f = r.resolved.nodes[1][2];
    s0.t_i = r.resolved.t_i;
    const Certificate c0 = certify(s0, Certify_options{});
    REQUIRE(c0.curves.size() == 2);
    const int flipped = 1 - honest["witness"]["segments"][0]["chosen"].get<int>();
    const Rational_curve& picked = c0.curves[static_cast<std::size_t>(flipped)];
    const Rational_jet end = evaluate(picked, Rational(1));
    Segment_input s1;
    s1.p_i = r.resolved.nodes[1][0], s1.u_i = r.resolved.nodes[1][1], s1.v_i = r.resolved.nodes[1][2];
    s1.p_f = r.resolved.nodes[2][0], s1.u_f = r.resolved.nodes[2][1], s1.v_f = r.resolved.nodes[2][2];
    for (int k = 0; k < 3; ++k) s1.t_i[static_cast<std::size_t>(k)] = Expr::parse(to_string(round_to_bits(end.velocity[k], 64)), "t_i");
    Certify_options pinned;
    pinned.pin_start = &picked;
    const Certificate c1 = certify(s1, pinned);
    json forged = honest;
    forged["witness"]["segments"][0]["chosen"] = flipped;
    json w1 = witness_json(c1);
    w1["chosen"] = 0;
    forged["witness"]["segments"][1] = w1;
    forged["annotations"]["segments"][1] = {{"double_run", c1.double_run ? double_run_json(*c1.double_run) : json()},
                                            {"double_agreement", double_agreement_json(c1.double_agreement)},
                                            {"enclosures", c1.construction ? enclosures_json(*c1.construction) : json()},
                                            {"stages", c1.stages},
                                            {"deviations", json::array()}};
    if (c1.curves.empty()) {
        rejected_semantically("the branch of segment 0 flipped, segment 1 without interpolant", forged, "witness.segments[1]");
    } else {
        // that pick carries the motion on: the forgery is another motion through the same keys, as true
        never_false("the branch of segment 0 flipped", honest, forged, "witness.segments");
    }
}

TEST_CASE("semantics: a spline whose witness picks the branch of larger deviation says so, in the checker and the report", "[semantics]") {
    // the seventh outside red team: segment 0 has two interpolants; chosen flipped to the one of larger great-circle
    // deviation and the shape measured anew: valid, and nothing said that rmdf would pick the other
    const json honest = api::certify(redteam("J1_spline_segment_with_two_interpolants.json"), api::Options{}).certificate;
    REQUIRE(honest["witness"]["segments"][0]["curves"].size() == 2);
    const Verification hv = verify_certificate(honest.dump());
    REQUIRE(hv.ok());
    auto says = [](const Verification& v, const std::string& what) {
        for (const std::string& c : v.checked)
            if (c.find(what) != std::string::npos) return true;
        return false;
    };
    CHECK(says(hv, "branch picks: where a segment has two interpolants, the one of least great-circle deviation"));
    json f = honest;
    f["witness"]["segments"][0]["chosen"] = 1 - honest["witness"]["segments"][0]["chosen"].get<int>();
    const std::string t = forged(f);
    const Verification v = verify_certificate(t);
    REQUIRE(v.ok());  // (another motion through the same keys: every claim as true)
    CHECK(says(v, "segment 0 picks"));
    CHECK(says(v, "of larger great-circle deviation"));
    CHECK(html_report(json::parse(t)).find("not the least") != std::string::npos);
    CHECK(html_report(honest).find("not the least") == std::string::npos);
}

TEST_CASE("semantics: the third red team's forgeries -- a middle segment refuted by a curve turned 5e-10, enclosures off by 1e90", "[semantics]") {
    // F4: segment 0's curve turned by 5e-10 (within the interpolation tolerance) moves segment 1's t_i, the final
    // tangent of that curve, across (35): the same statement has a valid proved certificate
    const Verification v4 = verify_certificate(redteam("F4_spline_refuted_by_a_turned_curve.json"));
    REQUIRE(v4.status == Verification::Status::invalid);
    CHECK(v4.failures.front().find("the final tangent of segment 0's curve") != std::string::npos);
    CHECK(verify_certificate(redteam("F4_honest_proved.json")).ok());
    // F5: branch A 1e-45 inside (35): lambda 2e180 claimed in [1, 2], A_j in [7, 7]; the checker's 40-digit enclosure
    // is not finite there, so it rises in precision (then exact signs) and finds each claim false
    const Verification v5 = verify_certificate(redteam("F5_false_enclosures_near_35.json"));
    REQUIRE(v5.status == Verification::Status::invalid);
    CHECK(v5.failures.front().find("excludes the true value") != std::string::npos);
    CHECK(verify_certificate(redteam("F5_honest_proved.json")).ok());
    // F6 (the certifier): an audited curve whose Moebius factor a^2 is beyond double no longer ends in SIGFPE
    const json a = api::audit(text_of("examples/example1.json"), redteam("F6_audit_curve_a_beyond_double.json"), api::Options{});
    CHECK(verify_certificate(a.dump()).ok());
}

TEST_CASE("semantics: a spline is left undecided only by what its statement determines, not by the witness's choice", "[semantics]") {
    // F8 (the third outside red team): node 1 given by p only (F8_free.json) or t_i left to rmdf (F8_free_t.json), with
    // --max-degree 8: a roll (or t_i) chosen so that segment 0's branch B needs k = 10 leaves "interpolants" undecided,
    // where rmdf's own choice proves the motion; both forgeries carry the free statement and re-computed digests
    for (const char* f : {"F8_spline_undecided_by_its_free_roll.json", "F8_spline_undecided_by_its_t_i.json"}) {
        INFO(f);
        const Verification v = verify_certificate(redteam(f));
        REQUIRE(v.status == Verification::Status::invalid);
        CHECK(v.failures.front().find("is undecided for the data that the witness's choice gives it") != std::string::npos);
    }
    CHECK(verify_certificate(redteam("F8_honest_proved.json")).ok());
    api::Options o;
    o.parametrization = "paper";
    o.max_degree = 8;
    for (const char* f : {"F8_free.json", "F8_free_t.json"}) {
        INFO(f);
        const json honest = api::certify(redteam(f), o).certificate;
        CHECK(honest["verdict"] == "proved");
        CHECK(verify_certificate(honest.dump()).ok());
    }
    // a keyed spline whose segment 1 (t_i the final tangent of segment 0's curve) needs k above --max-degree 4 on one
    // branch: no certificate (it would say undecided of data the keys fix only within the tolerance), and the reason;
    // with the default degree limit the same keys are proved
    const std::string keyed = text_of("tests/data/spline_undecided_after_a_curve.json");
    api::Options low;
    low.max_degree = 4;
    try {
        (void)api::certify(keyed, low);
        FAIL("certified a spline undecided at segment 1");
    } catch (const Undecided_by_choice& e) {
        CHECK(std::string(e.what()).find("segment 1 (nodes 1 -> 2) is not proved") != std::string::npos);
        CHECK(std::string(e.what()).find("above max_degree 4") != std::string::npos);
    }
    const json full = api::certify(keyed, api::Options{}).certificate;
    CHECK(full["verdict"] == "proved");
    // segment 0 undecided by the keys alone (a branch above --max-degree 4), segment 1 without interpolant for the
    // data segment 0's curve gives it: no interpolant is said (exit 4), not a certificate the checker rejects
    try {
        (void)api::certify(text_of("tests/data/spline_undecided_then_no_interpolant.json"), low);
        FAIL("certified a spline whose segment 1 has no interpolant after a curve");
    } catch (const No_interpolant& e) {
        CHECK(std::string(e.what()).find("segment 1 (nodes 1 -> 2) admits no interpolant") != std::string::npos);
    }
}

TEST_CASE("semantics: a witness curve written with thousands of bits cannot make a verdict undecided", "[semantics]") {
    // G1 (the fourth outside red team): A1's w, y, z moved by a rational of ~3000 bits and size ~2^-60, vect(A2) = A1 i
    // A1* again, W from A, every derived field completed and the digests recomputed: the interpolation misses move by
    // 1e-18, but |A(t)|^2's Sturm sequence passes the exact stage's bound, so r-nonvanishing was undecided -- of the
    // witness's numbers, not of the statement (a spline fully keyed, and the same data as a segment, both proved).
    // The subdivision of the Bernstein form past the Sturm bound now decides it: the checker derives "proved" and
    // the certificate's "undecided" is rejected
    for (const char* f : {"G1_spline_undecided_by_long_numbers.json", "G1_segment_undecided_by_long_numbers.json"}) {
        INFO(f);
        const Verification v = verify_certificate(redteam(f));
        REQUIRE(v.status == Verification::Status::invalid);
        REQUIRE(!v.failures.empty());
        CHECK(v.failures.front().find("r-nonvanishing.verdict: is \"undecided\", the checker derives \"proved\"") != std::string::npos);
    }
    for (const char* f : {"G1_spline_honest_proved.json", "G1_segment_honest_proved.json"}) {
        INFO(f);
        const Verification v = verify_certificate(redteam(f));
        CHECK(v.ok());
        CHECK(v.verdict == "proved");
    }
}

TEST_CASE("semantics: a refusal by max_degree holds for every balancing a, or the branch is emitted with a/2", "[semantics]") {
    // a campaign case near -i (seed 11, case 27): branch A balances at a = 1 with k = 9 and at a = 1/2 with k = 5;
    // with --max-degree 8 the certifier emits it at a = 1/2 (k grows with a), and a certificate that refuses it at
    // a = 1 (completed with what the checker derives) is rejected: the refusal would rest on the witness's choice of a
    const std::string t = text_of("tests/data/balanced_refusal_at_half.json");
    Certify_options o;
    o.parametrization = Parametrization::balanced;
    const json full = segment_certificate(t, o);
    REQUIRE(full["witness"]["curves"].size() == 1);
    REQUIRE(full["witness"]["curves"][0]["rho"]["k"] == "9");
    o.max_degree = 8;
    const json limited = segment_certificate(t, o);
    REQUIRE(limited["witness"]["refused"].empty());
    REQUIRE(limited["witness"]["curves"].size() == 1);
    CHECK(limited["witness"]["curves"][0]["parametrization"]["a"] == "1/2");
    CHECK(limited["witness"]["curves"][0]["rho"]["k"] == "5");
    CHECK(verify_certificate(limited.dump()).ok());
    json forged = limited;
    forged["witness"]["curves"] = json::array();
    forged["witness"]["refused"] = json::array({{{"branch", "A"}, {"a", "1"}}});
    rejected_semantically("branch A refused at a = 1 where a = 1/2 emits it", forged, "witness.refused");
}

TEST_CASE("semantics: an audit by control points says the same whatever unit complex factor its recovered A holds", "[semantics]") {
    // the red team's data (Example 1 with u_f turned by 6e-10: interpolation holds with u_1 missed by 6e-10) and its two
    // forgeries (A times 1 -+ 4.5e-10 i, claims re-derived): rejected, and completed they say what the honest one says
    const json honest = json::parse(redteam("F3_audit_honest_proved.json"));
    REQUIRE(verify_certificate(honest.dump()).ok());
    for (const char* f : {"F3_audit_twisted_refuted.json", "F3_audit_twisted_other_evidence.json"}) {
        INFO(f);
        CHECK_FALSE(verify_certificate(redteam(f)).ok());
        never_false(std::string(f) + ", completed", honest, json::parse(redteam(f)), "claims");
        const Verification v = verify_certificate(forged(json::parse(redteam(f))));
        CHECK(v.ok());  // (the same claims: the turn changes nothing the checker derives)
    }
    // a larger turn, 3/5 + 4/5 i, completed: accepted with the honest verdicts and evidence
    json c = honest;
    const Quat<Q> z(Q(3, 5), Q(4, 5), 0, 0);
    for (auto& a : c["witness"]["recovered"]["A"]) a = quat_json(quat_of(a) * z);
    const std::string t = forged(c);
    REQUIRE(verify_certificate(t).ok());
    CHECK(json::parse(t)["claims"] == honest["claims"]);
}

TEST_CASE("semantics: o_f = -o_i with an irrational t_i certifies (the closed form of q has no value there)", "[semantics]") {
    const std::string t = redteam("F2_certify_internal_error_of_minus_oi.json");
    const json c = segment_certificate(t);
    CHECK(c["verdict"] == "proved");
    CHECK(verify_certificate(c.dump()).ok());
}

TEST_CASE("semantics: what the checker decides the certifier decides, and it writes no certificate the checker cannot verify", "[semantics]") {
    // the fifth outside red team: (A) p_f[0] = S - S with S 28 square roots deep (exactly 0): the tower of the whole
    // data is too tall, the checker's Lazy DAG decides it (S - S is one node: 0), the certifier took CORE in a child
    // (1.2 GB, out of time) and wrote a certificate without curves its checker rejected; (C) o_f within 1e-50 and
    // 1e-300 of +i (k about 1e52, and c_i about 1e-600): certify proved, the checker could not verify (a floor wider
    // than 2^64 at the digits the magnitude asks for; a sign past the tower's limit) -- certify wrote it anyway
    // (I1, the sixth: o_f within 1e-1300 and less of -i, c_i about 1e-2600: the interval runs after the exact
    // decisions stopped at 1280 digits, so the certifier had no curve where the checker derives one, and a spline
    // with a free roll said "no interpolant", exit 4)
    for (const char* f : {"H1_nested_square_roots_that_cancel.json", "H3_near_plus_i_k_about_1e52.json", "H3_near_plus_i_eps_1e-300.json",
                          "I1_near_minus_i_eps_1e-2000.json", "I1_spline_near_minus_i_free_roll.json"}) {
        INFO(f);
        const api::Certified c = api::certify(redteam(f), api::Options{});  // (its self-check: the checker accepts it)
        if (std::string(f).find("1e-300") == std::string::npos) CHECK(c.verdict == "proved");
        const Verification v = verify_certificate(c.certificate.dump(2) + "\n");
        CHECK(v.ok());
        CHECK(v.verdict == c.verdict);
    }
}

TEST_CASE("semantics: a spline segment left undecided by an exact budget is not one without interpolant", "[semantics]") {
    // the seventh outside red team: a level first pose at p_0 = (sqrt nested 9 deep of 2, 1, 1), one free node: the
    // tower's work budget leaves segment 0 undecided, and certify said "admits no interpolant" (exit 4), a false
    // statement; it is undecided after rmdf's choice (exit 6), naming the budget
    const std::string t = redteam("J6_spline_exact_budget_is_not_no_interpolant.json");
    try {
        api::certify(t, api::Options{});
        FAIL("certified");
    } catch (const No_interpolant& e) {
        FAIL(e.what());
    } catch (const Undecided_by_choice& e) {
        CHECK(std::string(e.what()).find("limb products") != std::string::npos);
    } catch (const Cannot_certify&) {
        SUCCEED("the checker could not verify it");
    }
}

TEST_CASE("semantics: a signature under a key of small order proves nothing, and is refused", "[semantics][signature]") {
    // H4 (the fifth outside red team): public key 01 00..00 (the identity point) and signature R = identity, S = 0
    // verify for every message; OpenSSL accepts them, libsodium refuses small-order keys and R
    const Verification v = verify_certificate(redteam("H4_signed_by_the_identity_point.json"));
    REQUIRE(!v.ok());
    std::string all;
    for (const std::string& f : v.failures) all += f;
    CHECK(all.find("small order") != std::string::npos);
    CHECK_THROWS_AS(api::verify(redteam("H4_signed_by_the_identity_point.json"), source_dir() + "/tests/data/redteam/H4_identity_point.pem"),
                    Signature_error);
    // I3 (the sixth): a --trust file of two keys counted only the first; a FIFO as the key file hung the checker
    try {
        api::verify(redteam("H4_signed_by_the_identity_point.json"), source_dir() + "/tests/data/redteam/I3_two_public_keys.pem");
        FAIL("no error");
    } catch (const Signature_error& e) {
        CHECK(std::string(e.what()).find("holds 2 PEM blocks") != std::string::npos);
    }
    const std::string fifo = std::string(RMDF_TEST_TMP) + "/trust.fifo";
    std::remove(fifo.c_str());
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
    try {
        api::verify(redteam("H4_signed_by_the_identity_point.json"), fifo);
        FAIL("no error");
    } catch (const Signature_error& e) {
        CHECK(std::string(e.what()).find("not a regular file") != std::string::npos);
    }
    std::remove(fifo.c_str());
}

TEST_CASE("semantics: whether an audited curve matches an interpolant is decided against the true interpolant, not the reference",
          "[semantics][audit]") {
    // H2 (the fifth outside red team): a curve 8e-12 past (and one within) the match threshold; the forger moves the
    // reference curve's A1 (j, k) by 1 -+ 1e-11 (still within the interpolation tolerance of the data), recomputes A2,
    // W, every derived field and the digests: matches-interpolant flipped, both certificates valid.  Now the checker
    // compares with the algebraic interpolant the statement determines; the reference's numbers play no part.
    const std::string data = text_of("examples/example1.json");
    const std::pair<const char*, const char*> cases[] = {
        {"H2_audit_curve_just_past_the_match_threshold.json", "H2_audit_past_forged_reference_says_matches.json"},
        {"H2_audit_curve_just_within_the_match_threshold.json", "H2_audit_within_forged_reference_says_no_match.json"}};
    std::vector<std::string> honest_verdicts;
    for (const auto& c : cases) {
        INFO(c.first);
        const json honest = api::audit(data, redteam(c.first), api::Options{});
        std::string mine;
        for (const json& x : honest["claims"])
            if (x["id"] == "matches-interpolant") mine = x["verdict"];
        honest_verdicts.push_back(mine);
        const std::string f = forged(json::parse(redteam(c.second)));  // completed with what the checker derives
        const Verification v = verify_certificate(f);
        const json fj = json::parse(f);
        for (const json& x : fj["claims"])
            if (x["id"] == "matches-interpolant") CHECK((!v.ok() || x["verdict"] == mine));
    }
    // (both refuted since each rho coefficient is held to its own size, at least the nearer key's distance, 2
    // here: the curves' rho_1 is 1/7 + 3e-6 -+ 6e-12, made for the earlier threshold of 1e-6 of the larger
    // distance, 3; the thirteenth red team's S1)
    CHECK(honest_verdicts == std::vector<std::string>{"refuted", "refuted"});
    // the same boundary for the rule now: rho_1 = 1/7 + 2e-6 -+ 1e-11
    std::vector<std::string> now;
    for (const char* f : {"S1_audit_curve_rho1_just_past_its_own_scale.json", "S1_audit_curve_rho1_just_within_its_own_scale.json"}) {
        const json a = api::audit(data, redteam(f), api::Options{});
        for (const json& x : a["claims"])
            if (x["id"] == "matches-interpolant") now.push_back(x["verdict"]);
        CHECK(verify_certificate(a.dump(2) + "\n").ok());
    }
    CHECK(now == std::vector<std::string>{"refuted", "proved"});
}

TEST_CASE("semantics: an audit's budgets: numbers of at most 4096 bits, a Moebius factor within 2^-512 .. 2^512", "[semantics][audit]") {
    // I2 (the sixth outside red team): Example 1's interpolant under a = 7/20 10^-3000, written as 1e-1000*...: 29 s to
    // audit, 24 s to verify (the exact claims on 10,000-bit numbers) -- now refused as input, naming the number; the same
    // curve at a = 7/20 10^-600 (numbers of at most 4,000 bits) is audited, its match undecided by the factor's budget
    const std::string data = text_of("examples/example1.json");
    try {
        api::audit(data, redteam("I2_audit_curve_of_10000_bit_numbers.json"), api::Options{});
        FAIL("no error");
    } catch (const Input_error& e) {
        CHECK(e.field == "curve.A[1][0]");
        CHECK(std::string(e.what()).find("at most 4096 bits") != std::string::npos);
    }
    const json a = api::audit(data, redteam("I2_audit_curve_moebius_factor_1e-600.json"), api::Options{});
    bool seen = false;
    for (const json& c : a["claims"])
        if (c["id"] == "matches-interpolant") {
            seen = true;
            CHECK(c["verdict"] == "undecided");
            CHECK(c["evidence"]["reason"].get<std::string>().find("beyond 2^-512 .. 2^512") != std::string::npos);
            CHECK(c["evidence"]["comparisons"][0]["compared"] == false);
        }
    CHECK(seen);
    CHECK(verify_certificate(a.dump(2) + "\n").ok());
}

TEST_CASE("semantics: a spline's shape is scale-free, a forged length of a small scene is rejected, a subnormal scene is bad input", "[semantics]") {
    // the scheme is scale-free: the orbit's keys times 1e-200 (or 1e200) must measure as the orbit,
    // lengths times the scale and angles equal (the squares of 1e-200 underflow: the certificate said
    // length 0, chord 0, great circle 0 under the checked banner, and a length of 1e-10 passed as
    // within 1e-9 of 2e-199)
    const json orbit = json::parse(text_of("examples/orbit_free.json"));
    auto scaled = [&](double s) {
        json j = orbit;
        for (json& n : j["nodes"])
            for (json& x : n["p"]) x = x.get<double>() * s;
        return j.dump();
    };
    const json base = api::certify(orbit.dump(), api::Options{}).certificate["annotations"]["shape"];
    REQUIRE(base.is_object());
    for (const double s : {1e-200, 1e200}) {
        INFO("scale " << s);
        const json c = api::certify(scaled(s), api::Options{}).certificate;
        REQUIRE(verify_certificate(c.dump()).ok());
        const json& sh = c["annotations"]["shape"];
        REQUIRE(sh.is_object());
        for (const char* f : {"length", "chord", "lowest_z"}) CHECK(std::abs(sh[f].get<double>() / s / base[f].get<double>() - 1) < 1e-6);
        for (const char* f : {"great_circle", "sweep", "length_over_chord", "sweep_over_great_circle", "horizon_tilt"})
            CHECK(std::abs(sh[f].get<double>() - base[f].get<double>()) < 1e-6);
        for (const json& seg : c["annotations"]["segments"]) CHECK(!seg["deviations"].empty());
        if (s < 1) {
            json forged_length = c;
            forged_length["annotations"]["shape"]["length"] = 1e-10;                        // (within an absolute 1e-9 of 2e-199)
            const Verification v = verify_certificate(reseal_plain(to_jv(forged_length)));  // (digests recomputed, nothing completed)
            CHECK(v.status == Verification::Status::invalid);
            CHECK((!v.failures.empty() && v.failures.front().find("annotations.shape: length") != std::string::npos));
        }
    }
    try {
        api::certify(scaled(1e-320), api::Options{});
        FAIL("a scene of subnormal keys was certified");
    } catch (const Input_error& e) {
        CHECK(e.field == "nodes[0].p");
        CHECK(std::string(e.what()).find("scale the scene") != std::string::npos);
    }
}

TEST_CASE("semantics: keys 1e-8 rad apart: the great circle is their angle, and no ratio or plane that their rounding decides", "[semantics]") {
    // (the fourteenth red team's A1: Example 1's first key and (2, 1e-8, sqrt(3) 1e-8), the same frame: the checked
    // shape said great_circle 0 (acos of a cosine within an ulp of 1) and sweep_over_great_circle 0, true 1.23)
    const json c = api::certify(text_of("tests/data/redteam/A1_spline_keys_1e-8_apart.json"), api::Options{}).certificate;
    REQUIRE(verify_certificate(c.dump()).ok());
    const json& sh = c["annotations"]["shape"];
    REQUIRE(sh.is_object());
    // the angle between (3, 0, 0) and (2, 1e-8, sqrt(3) 1e-8): atan(|(1e-8, sqrt(3) 1e-8)| / 2) = atan(1e-8)
    CHECK(std::abs(sh["great_circle"].get<double>() - std::atan(1e-8)) < 1e-22);
    CHECK(sh["sweep_over_great_circle"].is_null());
    CHECK(c["annotations"]["segments"][0]["deviations"].empty());
    // a forger's ratio or deviation is refused
    json forged = c;
    forged["annotations"]["shape"]["sweep_over_great_circle"] = 0.0;
    Verification v = verify_certificate(reseal_plain(to_jv(forged)));
    CHECK(v.status == Verification::Status::invalid);
    CHECK((!v.failures.empty() && v.failures.front().find("sweep_over_great_circle") != std::string::npos));
    forged = c;
    forged["annotations"]["segments"][0]["deviations"] = json::array({0.0});
    v = verify_certificate(reseal_plain(to_jv(forged)));
    CHECK(v.status == Verification::Status::invalid);
}

TEST_CASE("semantics: keys 6.4e-7 rad apart with two interpolants: the pick is said as it is, and the motion flown is the one certified",
          "[semantics]") {
    // (the fifteenth red team's P1: certify took the first interpolant, of larger deviation, the checker said "checked:
    // ... the one of least great-circle deviation", and rmdf spline flew the other)
    const std::string in = text_of("tests/data/redteam/P1_keys_6.4e-7_apart_two_interpolants.json");
    const json c = api::certify(in, api::Options{}).certificate;
    const Verification v = verify_certificate(c.dump());
    REQUIRE(v.ok());
    bool said = false;
    for (const std::string& x : v.checked) said = said || x.find("no great-circle deviation is measured") != std::string::npos;
    CHECK(said);
    const json& w = c["witness"]["segments"][0];
    REQUIRE(w["curves"].size() == 2);
    const std::string certified = w["curves"][w["chosen"].get<std::size_t>()]["branch"].get<std::string>();
    const json m = api::spline_json(in, api::Options{});
    CHECK(m["segments"][0]["chosen"].get<std::string>() == certified);
}

TEST_CASE("semantics: at the 1e-6 rad threshold the spline's pick and the checker's deviations decide alike, from the keys", "[semantics]") {
    // (one function, great_circle::fixed_by, for both: the numeric pick decided from the construction's o_f and the
    // checker from the keys, and a key within an ulp of the threshold could be measured by one and not the other)
    for (const double sine : {0.999e-6, 1.001e-6})
        for (const double side : {1.0, -1.0}) {  // (near the same direction, and near the opposite)
            const double c = side * std::sqrt(1 - sine * sine);
            const json in = {{"nodes",
                              {{{"p", {5, 0, 0}}, {"u", {0, 0, 1}}, {"v", {0, -1, 0}}},
                               {{"p", {5 * c, 5 * sine, 0}}, {"u", {0, 0, 1}}, {"v", {5 * sine / 5, -c, 0}}}}},
                             {"t_i", {0, 1, 1}}};
            INFO("sine " << sine << ", side " << side);
            const great_circle::D3 a{5, 0, 0}, b{5 * c, 5 * sine, 0};
            const bool fixed = great_circle::fixed_by(a, b);
            CHECK(fixed == (sine > 1e-6));
            const json cert = api::certify(in.dump(), api::Options{}).certificate;
            REQUIRE(verify_certificate(cert.dump()).ok());
            CHECK(cert["annotations"]["segments"][0]["deviations"].empty() == !fixed);
            const json m = api::spline_json(in.dump(), api::Options{});
            for (const json& d : m["segments"][0]["great_circle_deviation"]) CHECK(d["deviation"].is_null() == !fixed);
            if (side > 0) {  // (a great circle of 1e-6 rad gives no ratio, in rmdf spline as in the certificate)
                CHECK(m["shape"]["sweep_over_great_circle"].is_null() == !fixed);
                CHECK(cert["annotations"]["shape"]["sweep_over_great_circle"].is_null() == !fixed);
            }
        }
}

TEST_CASE("semantics: a refuted spline (no motion) measures no shape", "[semantics]") {
    // (the fifteenth red team's S5: its checked shape said length 0, "never below the lowest key")
    const json c = api::certify(text_of("tests/data/redteam/S5_refuted_spline.json"), api::Options{}).certificate;
    CHECK(c["verdict"] == "refuted");
    CHECK(c["annotations"]["shape"].is_null());
    REQUIRE(verify_certificate(c.dump()).ok());
    json forged = c;
    forged["annotations"]["shape"] = {{"length", 0.0}};
    CHECK(verify_certificate(reseal_plain(to_jv(forged))).status == Verification::Status::invalid);
}

TEST_CASE("semantics: a double is the number it denotes: another writer's text of the same doubles keeps the digests, another double does not",
          "[semantics]") {
    // Python writes -0.002489552872116868 where nlohmann wrote -0.0024895528721168682 (the same double):
    // rmdf.verify(rmdf.certify(...)) said "edited after the certificate was written".  Rewritten here
    // with %.17e (a third text for each double) the certificate must stay valid; one double moved
    // by an ulp must not
    const std::string cert = segment_certificate(text_of("examples/example2.json")).dump(2);
    std::string rewritten, moved;
    std::size_t floats = 0;
    bool moved_one = false;
    for (std::size_t i = 0; i < cert.size();) {
        // a JSON number outside strings: [-]digit... with '.' or 'e'
        const bool in_string = std::count(cert.begin(), cert.begin() + static_cast<long>(i), '"') % 2 == 1;
        const char c = cert[i];
        if (!in_string && (c == '-' || (c >= '0' && c <= '9')) && i > 0 && (cert[i - 1] == ' ' || cert[i - 1] == '[' || cert[i - 1] == ':')) {
            std::size_t j = i + 1;
            while (j < cert.size() && std::strchr("0123456789.eE+-", cert[j])) ++j;
            const std::string lit = cert.substr(i, j - i);
            if (lit.find_first_of(".eE") != std::string::npos) {
                const double x = std::strtod(lit.c_str(), nullptr);
                char buf[64];
                std::snprintf(buf, sizeof buf, "%.17e", x);
                rewritten += buf;
                if (!moved_one && x != 0) {
                    std::snprintf(buf, sizeof buf, "%.17e", std::nextafter(x, 2 * x));
                    moved_one = true;
                }
                moved += buf;
                ++floats;
            } else {
                rewritten += lit;
                moved += lit;
            }
            i = j;
            continue;
        }
        rewritten += c;
        moved += c;
        ++i;
    }
    REQUIRE(floats > 20);
    CHECK(rewritten != cert);
    const Verification same = verify_certificate(rewritten);
    INFO((same.failures.empty() ? std::string() : same.failures.front()));
    CHECK(same.ok());
    const Verification other = verify_certificate(moved);
    CHECK(other.status == Verification::Status::invalid);
}

TEST_CASE("semantics: a spline's checked length and lowest point are the curve's, inside rho's boundary layer too", "[semantics]") {
    // L1 (the ninth outside red team): two keys and a t_i 3.5e-5 rad from radial, k = 129135: rho falls
    // from 30 to 3.2 within t ~ 1e-4, which a Gauss rule with nodes from t = 0.0099 never saw (length
    // 18.25 recorded and checked, "0.662 x the chord"; the curve's is 45.05).  Reference: the polyline
    // through 200,001 points of the double run's curve, graded as t = s^4 towards the layer
    const std::string text = redteam("L1_spline_boundary_layer.json");
    const json c = api::certify(text, api::Options{}).certificate;
    REQUIRE(verify_certificate(c.dump()).ok());
    const json& sh = c["annotations"]["shape"];
    const std::vector<Spline_segment<double>> sp = api::spline(text, api::Options{});
    REQUIRE(sp.size() == 1);
    double length = 0, lowest = HUGE_VAL;
    Vec3<double> last = evaluate_spline(sp, 0.0).position;
    for (int q = 1; q <= 200000; ++q) {
        const double s = q / 200000.0;
        const Vec3<double> p = evaluate_spline(sp, s * s * s * s).position;
        length += norm(p - last);
        lowest = std::min(lowest, p.z);
        last = p;
    }
    INFO("recorded length " << sh["length"] << ", polyline " << length << "; lowest_z " << sh["lowest_z"] << ", sampled " << lowest);
    CHECK(std::abs(sh["length"].get<double>() - length) < 1e-6 * length);
    CHECK(sh["length_over_chord"].get<double>() > 1);
    CHECK(sh["lowest_z"].get<double>() <= lowest + 1e-9);
    CHECK(sh["lowest_z"].get<double>() >= lowest - 1e-6);
}

TEST_CASE("semantics: a spline's checked lowest point, tilt and deviations are the curve's extremes, between the samples too", "[semantics]") {
    // M1 (the tenth outside red team): a dip of 1e-4 below the lowest key between t = 32/64 and 33/64,
    // where both samples lie above it, recorded as 0; a tilt 8e-3 rad and a deviation 1e-3 above their
    // largest samples.  Reference: 100,001 points of the double run's curves
    for (const char* f : {"M1_dip_missed.json", "M1_tilt_missed.json", "M1_dev_missed.json"}) {
        INFO(f);
        const std::string text = redteam(f);
        const json c = api::certify(text, api::Options{}).certificate;
        REQUIRE(verify_certificate(c.dump()).ok());
        const json& sh = c["annotations"]["shape"];
        const std::vector<Spline_segment<double>> sp = api::spline(text, api::Options{});
        const Spline_input in = read_spline(parse_json_keeping_numbers(text));
        double lowest = HUGE_VAL, tilt = 0;
        for (std::size_t j = 0; j < sp.size(); ++j) {
            auto key = [&](std::size_t k) { return evaluate_vector_double(in.nodes[k][0], "p"); };
            const Vec3<double> n = cross(key(j), key(j + 1)) / norm(cross(key(j), key(j + 1)));
            double dev = 0;
            for (int q = 0; q <= 100000; ++q) {
                const Frame_jet<double> x = evaluate_spline(sp, static_cast<double>(j) + q / 100000.0);
                lowest = std::min(lowest, x.position.z);
                tilt = std::max(tilt, std::asin(std::min(1.0, std::abs(x.u.z) / norm(x.u))));
                dev = std::max(dev, std::abs(dot(x.position / norm(x.position), n)));
            }
            const json& devs = c["annotations"]["segments"][j]["deviations"];
            const double recorded = devs[c["witness"]["segments"][j]["chosen"].get<std::size_t>()].get<double>();
            CHECK(recorded >= dev - 1e-9);
            CHECK(recorded <= dev + 1e-6);
        }
        CHECK(sh["lowest_z"].get<double>() <= lowest + 1e-9);
        CHECK(sh["lowest_z"].get<double>() >= lowest - 1e-6);
        CHECK(sh["horizon_tilt"].get<double>() >= tilt - 1e-9);
        CHECK(sh["horizon_tilt"].get<double>() <= tilt + 1e-6);
    }
}

TEST_CASE("semantics: a spline whose key distance is no normal double has no shape measures, not false ones", "[semantics][spline]") {
    // (the thirteenth red team's L2: Example 1 as a keyed spline with p_f = (0, 2e-400, 0): in double p_f is 0,
    // and the checked annotation said great_circle 0 for keys 90 degrees apart)
    const api::Certified c = api::certify(redteam("L2_spline_p_f_2e-400.json"), api::Options{});
    CHECK(c.verdict == "proved");
    CHECK(c.certificate["annotations"]["shape"].is_null());
    const Verification v = verify_certificate(c.text);
    INFO((v.failures.empty() ? std::string() : v.failures[0]));
    CHECK(v.ok());
    // and a forger who writes the measures in is refused: they are not what the checker derives
    json f = c.certificate;
    f["annotations"]["shape"] = json::parse(R"({"great_circle": 0.0})");
    CHECK_FALSE(verify_certificate(reseal_plain(to_jv(f))).ok());
}

TEST_CASE("semantics: a long string that differs from the derived one is shown about its first difference", "[semantics]") {
    // (the eleventh run-through's F9: a claim statement with one space appended read 'is "o_f != o_i and ...", the
    // checker derives "o_f != o_i and ..."', both cut at the same point)
    json c = segment_certificate(text_of("examples/example1.json"));
    c["claims"][0]["statement"] = c["claims"][0]["statement"].get<std::string>() + " ";
    const Verification v = verify_certificate(reseal_plain(to_jv(c)));
    REQUIRE(v.status == Verification::Status::invalid);
    REQUIRE(!v.failures.empty());
    CHECK(v.failures.front().find("differs from what the checker derives at byte") != std::string::npos);
    CHECK(v.failures.front().find("data) \"") != std::string::npos);
}
