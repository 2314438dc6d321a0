// `rmdf audit`: curves made elsewhere get certified verdicts.
#include "support.hpp"

#include "rmdf/certificate.hpp"
#include "rmdf/certify.hpp"

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;

namespace {

std::string example_text(int n) { return read_file_limited(source_dir() + "/examples/example" + std::to_string(n) + ".json"); }

/// The emitted curve of an example, in the audit's input form.
json own_curve(int n) {
    const Certificate c = certify(load_example(n), Certify_options{});
    const json j = c.to_json()["curves"][0];
    return {{"A", j["A"]}, {"W", j["W"]}, {"rho", j["rho"]}, {"frame", "standard"}, {"rotation_quaternion", j["rotation_quaternion"]}};
}

const json& claim(const json& cert, const std::string& id) {
    for (const json& c : cert["claims"])
        if (c["id"] == id) return c;
    FAIL("no claim " << id);
    throw 0;
}

}  // namespace

TEST_CASE("auditing rmdf's own emitted curves proves everything, and the certificate verifies", "[audit]") {
    for (int n = 1; n <= 3; ++n) {
        INFO("Example " << n);
        const json cert = audit_curve(example_text(n), own_curve(n), Certify_options{});
        for (const json& c : cert["claims"]) {
            INFO(c["id"]);
            CHECK(c["verdict"] == "proved");
        }
        CHECK(claim(cert, "omega-dot-o")["evidence"]["branches"][0]["sup_abs_omega_dot_o_bound"] == "0");
        const Verification v = verify_certificate(cert.dump());
        INFO((v.failures.empty() ? "" : v.failures[0]));
        CHECK(v.ok());
    }
}

TEST_CASE("a curve with one coefficient perturbed is refuted on (12) with a bound on omega . o", "[audit]") {
    json curve = own_curve(3);
    curve.erase("W");  // W from the (perturbed) A by the formulas after (14)
    curve["A"][2][3] = curve["A"][2][3].get<std::string>() + " + 1/1000000";
    const json cert = audit_curve(example_text(3), curve, Certify_options{});
    CHECK(claim(cert, "constraint-12")["verdict"] == "refuted");
    CHECK(claim(cert, "omega-dot-o")["verdict"] == "refuted");
    const double b = std::stod(claim(cert, "omega-dot-o")["evidence"]["branches"][0]["sup_abs_omega_dot_o_bound"].get<std::string>());
    CHECK(b > 0);
    CHECK(b < 1e-2);
    CHECK(cert["verdict"] == "refuted");
    CHECK(verify_certificate(cert.dump()).ok());  // the refutation itself verifies
}

TEST_CASE("a curve that interpolates other data is caught with the size of the miss", "[audit]") {
    const json cert = audit_curve(example_text(2), own_curve(1), Certify_options{});
    const json& ip = claim(cert, "interpolation");
    CHECK(ip["verdict"] == "refuted");
    CHECK(std::stod(ip["evidence"]["branches"][0]["upper_bounds"]["position_1"].get<std::string>()) > 0.1);
    CHECK(claim(cert, "matches-interpolant")["verdict"] == "refuted");
    // its own laws still hold: it is a valid RMDF curve, just not of these data
    CHECK(claim(cert, "constraint-12")["verdict"] == "proved");
}

TEST_CASE("audit input errors name the field", "[audit]") {
    json c = own_curve(1);
    c["A"][1][0] = "sqrt(2)";
    CHECK_THROWS_AS(audit_curve(example_text(1), c, Certify_options{}), Input_error);
    json d = own_curve(1);
    d.erase("rotation_quaternion");
    try {
        audit_curve(example_text(1), d, Certify_options{});
        FAIL("accepted");
    } catch (const Input_error& e) {
        CHECK(e.field == "curve.rotation_quaternion");
    }
    CHECK_THROWS_AS(audit_curve(example_text(1), json{{"control_points", json::array()}}, Certify_options{}), Input_error);
}

TEST_CASE("control points: those of a P quartic pass the exact test, others are refuted", "[audit]") {
    // the control points (11) of Example 1's emitted curve, computed exactly from its A
    const Certificate c = certify(load_example(1), Certify_options{});
    const Rational_curve& rc = c.curves[0];
    const VR i(1, 0, 0);
    const VR P[5] = {sandwich(rc.A[0], i), sandwich2(rc.A[0], i, rc.A[1]) / Rational(2),
                     (sandwich2(rc.A[0], i, rc.A[2]) + Rational(4) * sandwich(rc.A[1], i)) / Rational(6),
                     sandwich2(rc.A[1], i, rc.A[2]) / Rational(2), sandwich(rc.A[2], i)};
    json cp = json::array();
    for (const VR& p : P) cp.push_back({to_string(p.x), to_string(p.y), to_string(p.z)});
    json curve = {{"control_points", cp}, {"rho", {"3", "2", "2", "2"}}};
    const json ok = audit_curve(example_text(1), curve, Certify_options{});
    CHECK(ok["claims"][0]["id"] == "pythagorean");
    CHECK(ok["claims"][0]["verdict"] == "proved");
    CHECK(ok["verdict"] == "undecided");  // what needs A is left undecided, with the reason
    curve["control_points"][2][1] = to_string(P[2].y + Rational(1, 1000));
    const json bad = audit_curve(example_text(1), curve, Certify_options{});
    CHECK(bad["claims"][0]["verdict"] == "refuted");
    CHECK(bad["verdict"] == "refuted");
}

#include "rmdf/export.hpp"
#include "rmdf/track.hpp"

TEST_CASE("audit-track: a look-at camera with world up on a circle rolls at Omega sin(elevation)", "[track]") {
    // The polar curve o(t) is the parallel at latitude e, traversed at speed Omega cos e. A
    // look-at frame with world up z keeps u along the parallel; the RMDF turns against it at
    // the geodesic curvature (tan e) times the speed: Omega sin e.
    const double rho = 5, e = 0.6, Omega = 0.7, T = 2 * 3.14159265358979323846 / Omega;
    std::vector<Track_sample> s;
    const int n = 4000;
    for (int k = 0; k <= n; ++k) {
        const double t = T * k / n;
        const Vec3<double> p(rho * std::cos(e) * std::cos(Omega * t), rho * std::cos(e) * std::sin(Omega * t), rho * std::sin(e));
        const Vec3<double> Z = p / norm(p);  // the camera looks along -Z = -o, at the origin
        Vec3<double> Y = Vec3<double>::k() - Z.z * Z;
        Y = Y / norm(Y);
        const Vec3<double> X = cross(Y, Z);
        s.push_back({t, p, camera_rotation(X, Y, Z)});
    }
    const Track_audit a = audit_track(s);
    const double rate = a.excess_roll.back() / T;
    CHECK(std::abs(std::abs(rate) - Omega * std::sin(e)) < 1e-3 * Omega * std::sin(e));
    CHECK(std::abs(a.total_excess - 2 * 3.14159265358979323846 * std::sin(e)) < 1e-3);
    CHECK(a.keeps_origin_in_view);
    CHECK(a.max_off_axis < 1e-12);
}

TEST_CASE("audit-track: an exported rotation-minimizing motion shows only sampling error", "[track]") {
    const Spline_input si =
        read_spline(parse_json_keeping_numbers(read_file_limited(source_dir() + "/examples/helix4_full.json")));
    const auto sp = construct_spline(evaluate_nodes_double(si), evaluate_vector_double(si.t_i, "t_i"), 1e-5);
    const Track_audit coarse = audit_track(read_track(to_gltf(keyframes(sp, 30, 4, false)), "gltf"));
    const Track_audit fine = audit_track(read_track(to_csv(keyframes(sp, 120, 4, false)), "csv"));
    CHECK(coarse.total_excess < 1e-3);
    // the transport is second order: 4 times the samples, about 1/16 of the excess
    CHECK(fine.total_excess < coarse.total_excess / 10);
    CHECK(coarse.keeps_origin_in_view);
    CHECK_THROWS_AS(read_track("t,x,y,z,qw,qx,qy,qz\n0,1,0,0,1,0,0,0\n", "csv"), Input_error);
}
