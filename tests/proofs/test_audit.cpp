// `rmdf audit`: curves made elsewhere get certified verdicts.
#include "../support.hpp"

#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/certify.hpp"
#include "rmdf/exact/recover.hpp"

#include <random>
#include <sstream>

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;

namespace {

std::string example_text(int n) { return read_file_limited(source_dir() + "/examples/example" + std::to_string(n) + ".json"); }

/// `rmdf audit` on data and a curve given as JSON.
json audit_curve(const std::string& data, const json& curve, const Certify_options& opt) { return rmdf::audit_curve(data, curve.dump(), opt); }

/// The emitted curve of an example, in the audit's input form.
json own_curve(int n) {
    const Certificate c = certify(load_example(n), Certify_options{});
    const json j = curve_json(c.curves[0]);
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
        CHECK(claim(cert, "omega-dot-o")["evidence"]["branches"][0]["identity_holds"] == true);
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
    const json& sup = claim(cert, "omega-dot-o")["evidence"]["branches"][0]["sup_abs_u_prime_dot_v"];
    const double b = std::stod(sup["upper_bound"].get<std::string>()), lo = std::stod(sup["attained_lower_bound"].get<std::string>());
    CHECK(b > 0);
    CHECK(b < 1e-2);
    CHECK(lo <= b);
    CHECK(2 * lo >= b * 0.999);  // within 2x of a value attained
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

TEST_CASE("the rotation may be given as a 3x3 matrix: exact, rounded, or refused", "[audit]") {
    // Example 3 in the user frame R(1 + 2i + 3j + 4k) (as in test_certify.cpp), so that the emitted rotation is not 1
    const Segment_input ex3 = load_example(3);
    json data;
    for (int n = 0; n < 7; ++n) {
        VR v;
        for (int k = 0; k < 3; ++k)
            v[k] = n == 6 ? Rational(std::vector<int>{1, -2, -3}[static_cast<std::size_t>(k)])
                          : evaluate_rational(ex3.field(n)[static_cast<std::size_t>(k)], "x");
        const VR r = rotate(QR(1, 2, 3, 4), v);
        data[Segment_input::field_names[n]] = {to_string(r.x), to_string(r.y), to_string(r.z)};
    }
    const std::string text = data.dump();
    const Certificate c = certify(read_segment(parse_json_keeping_numbers(text)), Certify_options{});
    REQUIRE(c.overall() == Verdict::proved);
    const QR q = c.curves[0].q;
    const VR col[3] = {rotate(q, VR(1, 0, 0)), rotate(q, VR(0, 1, 0)), rotate(q, VR(0, 0, 1))};
    auto matrix = [&](auto entry) {
        json m = json::array();
        for (int r = 0; r < 3; ++r) m.push_back({entry(col[0][r]), entry(col[1][r]), entry(col[2][r])});
        return m;
    };
    const json j = curve_json(c.curves[0]);
    json curve = {{"A", j["A"]}, {"rho", j["rho"]}, {"frame", "standard"}};
    curve["rotation_matrix"] = matrix([](const Rational& x) { return to_string(x); });
    const json exact = audit_curve(text, curve, Certify_options{});
    CHECK(exact["verdict"] == "proved");
    CHECK(exact["parsed"]["curve"]["rotation_from_matrix"]["max_abs_R_q_minus_M"] == "0");
    CHECK(verify_certificate(exact.dump()).ok());
    // rounded to 12 decimals, as another program would print it: accepted, the distance to R(q) recorded
    curve["rotation_matrix"] = matrix([](const Rational& x) {
        std::ostringstream o;
        o.precision(12);
        o << std::fixed << x.get_d();
        return o.str();
    });
    const json rounded = audit_curve(text, curve, Certify_options{});
    CHECK(rounded["verdict"] == "proved");
    const double off = Rational(rounded["parsed"]["curve"]["rotation_from_matrix"]["max_abs_R_q_minus_M"].get<std::string>()).get_d();
    CHECK(off > 0);
    CHECK(off < 1e-11);
    // a matrix scaled by 1.01 is not a rotation, and neither is a reflection
    json scaled = curve;
    scaled["rotation_matrix"] = matrix([](const Rational& x) { return to_string(x * Rational(101, 100)); });
    try {
        audit_curve(text, scaled, Certify_options{});
        FAIL("accepted");
    } catch (const Input_error& e) {
        CHECK(e.field == "curve.rotation_matrix");
    }
    json reflected = curve;
    reflected["rotation_matrix"] = matrix([](const Rational& x) { return to_string(-x); });
    CHECK_THROWS_AS(audit_curve(text, reflected, Certify_options{}), Input_error);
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

bool is_zero(const VR& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

/// The control points (11) of an emitted curve, in the user's coordinates, computed exactly from its A.
json control_points_json(const Rational_curve& rc) {
    VR P[5];
    control_points_of(rc.A, P);
    json cp = json::array();
    for (const VR& p0 : P) {
        const VR p = rotate(rc.q, p0);
        cp.push_back({to_string(p.x), to_string(p.y), to_string(p.z)});
    }
    return cp;
}

json rho_json(const Rational_curve& rc) { return rmdf::rho_json(rc.rho); }

TEST_CASE("control points: A is recovered exactly and every claim is decided", "[audit]") {
    for (int n = 1; n <= 3; ++n) {
        INFO("Example " << n);
        const Certificate c = certify(load_example(n), Certify_options{});
        const Rational_curve& rc = c.curves[0];
        const json curve = {{"control_points", control_points_json(rc)}, {"rho", rho_json(rc)}};
        const json cert = audit_curve(example_text(n), curve, Certify_options{});
        for (const json& k : cert["claims"]) {
            INFO(k["id"] << " " << k["evidence"].dump());
            CHECK(k["verdict"] == "proved");
        }
        CHECK(cert["claims"][0]["id"] == "pythagorean");
        CHECK(claim(cert, "omega-dot-o")["evidence"]["branches"][0]["identity_holds"] == true);
        // the recovered A reproduces the control points up to the positive scale it records: an independent exact check
        QR A[3];
        for (int j = 0; j < 3; ++j) {
            const json& a = cert["witness"]["recovered"]["A"][j];
            A[j] = QR(Rational(a[0].get<std::string>()), Rational(a[1].get<std::string>()), Rational(a[2].get<std::string>()),
                      Rational(a[3].get<std::string>()));
        }
        VR back[5], given[5];
        control_points_of(A, back);
        control_points_of(rc.A, given);
        for (VR& p : given) p = rotate(rc.q, p);
        const Rational s = back[0].x / given[0].x;  // p0 . i is nonzero for these data
        CHECK(s > 0);
        for (int k = 0; k < 5; ++k) CHECK(is_zero(back[k] - Rational(s) * given[k]));
        const Verification v = verify_certificate(cert.dump());
        INFO((v.failures.empty() ? "" : v.failures[0]));
        CHECK(v.ok());
    }
}

TEST_CASE("control points: the frame is turned so that u(0) = u_i exactly when u_i is rational", "[audit]") {
    const Certificate c = certify(load_example(1), Certify_options{});
    const json curve = {{"control_points", control_points_json(c.curves[0])}, {"rho", rho_json(c.curves[0])}};
    const json cert = audit_curve(example_text(1), curve, Certify_options{});
    CHECK(claim(cert, "interpolation")["evidence"]["branches"][0]["upper_bounds"]["u_0"] == "0");
    CHECK(claim(cert, "interpolation")["evidence"]["branches"][0]["upper_bounds"]["v_0"] == "0");
}

TEST_CASE("control points: not a P quartic is refuted, an irrational preimage is undecided", "[audit]") {
    const Certificate c = certify(load_example(1), Certify_options{});
    json curve = {{"control_points", control_points_json(c.curves[0])}, {"rho", rho_json(c.curves[0])}};
    curve["control_points"][2][1] = curve["control_points"][2][1].get<std::string>() + " + 1/1000";
    const json bad = audit_curve(example_text(1), curve, Certify_options{});
    CHECK(bad["claims"][0]["id"] == "pythagorean");
    CHECK(bad["claims"][0]["verdict"] == "refuted");
    CHECK(bad["verdict"] == "refuted");
    CHECK(bad["witness"]["recovered"].is_null());
    CHECK(verify_certificate(bad.dump()).ok());
    // a forger who marks it proved and recomputes the digests is caught: verify re-derives the P-quartic test
    json forged = bad;
    forged["claims"][0]["verdict"] = "proved";
    seal(forged);
    const Verification fv = verify_certificate(forged.dump());
    CHECK_FALSE(fv.ok());
    bool named = false;
    for (const std::string& f : fv.failures) named = named || f.rfind("claims.pythagorean", 0) == 0;
    CHECK(named);
    // a constant r = (1, 1, 0): a P curve with |r| = sqrt(2), whose preimages A are irrational
    json flat = {{"control_points", json::array()}, {"rho", {"1", "1"}}};
    for (int k = 0; k < 5; ++k) flat["control_points"].push_back({"1", "1", "0"});
    const json und = audit_curve(example_text(1), flat, Certify_options{});
    CHECK(und["claims"][0]["verdict"] == "undecided");
    CHECK(und["claims"][0]["evidence"]["reason"].get<std::string>().find("sqrt(2)") != std::string::npos);
}

TEST_CASE("control points with r(0) = 0: r vanishes, the preimage is not unique, nothing divides by zero", "[audit]") {
    // A0 = 0 makes t a common real factor of a and b, so gcd(a b, |a|^2) has an extra root and the
    // recovery reports the preimage undecided (r = t^2 r^ has the preimages t A^ for every A^ of r^)
    const QR A[3] = {QR(0, 0, 0, 0), QR(1, 2, 0, 1), QR(0, 1, 1, 0)};
    VR P[5];
    control_points_of(A, P);
    json cp = json::array();
    for (const VR& p : P) cp.push_back({to_string(p.x), to_string(p.y), to_string(p.z)});
    const json cert = audit_curve(example_text(1), json{{"control_points", cp}, {"rho", {"1", "2", "3"}}}, Certify_options{});
    INFO(claim(cert, "pythagorean").dump());
    CHECK(claim(cert, "pythagorean")["verdict"] == "undecided");
    CHECK(claim(cert, "r-nonvanishing")["verdict"] == "refuted");
    CHECK(cert["witness"]["recovered"].is_null());
    const Verification v = verify_certificate(cert.dump());
    INFO((v.failures.empty() ? "" : v.failures[0]));
    CHECK(v.ok());
}

TEST_CASE("recover_preimage: random rational A are recovered up to a complex factor and a positive scale", "[audit]") {
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<int> d(-9, 9);
    int found = 0;
    for (int n = 0; n < 200; ++n) {
        QR A[3];
        for (QR& a : A) a = QR(Rational(d(rng), 3), Rational(d(rng), 2), Rational(d(rng)), Rational(d(rng), 5));
        if (norm2(A[0]) == 0 || norm2(A[2]) == 0) continue;
        VR P[5];
        control_points_of(A, P);
        const Vec3<Poly> r = quartic_from_control_points(P);
        const Preimage pre = recover_preimage(r);
        if (pre.status != Preimage::Status::found) {
            INFO(pre.reason);
            CHECK(pre.status == Preimage::Status::undecided);  // only the degenerate cases, never a false refutation
            continue;
        }
        ++found;
        VR Q[5];
        control_points_of(pre.A, Q);
        for (int k = 0; k < 5; ++k) CHECK(is_zero(Q[k] - pre.scale * P[k]));
        // a preimage of the same r is A e^(i theta) times sqrt(scale) (or a genuinely different A in the degenerate
        // cases, which must be reported undecided): then the residual of (12) scales by exactly `scale`
        CHECK(is_zero(constraint12_residual(pre.A) - pre.scale * constraint12_residual(A)));
    }
    CHECK(found >= 190);
}

#include "rmdf/io/export.hpp"
#include "rmdf/io/track.hpp"
#include "rmdf/api/api.hpp"
#include "rmdf/reports/track_report.hpp"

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
    CHECK(a.keeps_target_in_view);
    CHECK(a.max_off_axis < 1e-12);
}

TEST_CASE("audit-track: an exported rotation-minimizing motion shows only sampling error", "[track]") {
    const Spline_input si = read_spline(parse_json_keeping_numbers(read_file_limited(source_dir() + "/examples/helix4_full.json")));
    const auto sp = construct_spline(evaluate_nodes_double(si), evaluate_vector_double(si.t_i, "t_i"), 1e-5);
    const Track_audit coarse = audit_track(read_track(to_gltf(keyframes(sp, 30, 4, false)), "gltf"));
    const Track_audit fine = audit_track(read_track(to_csv(keyframes(sp, 120, 4, false)), "csv"));
    CHECK(coarse.total_excess < 1e-3);
    // the transport is second order: 4 times the samples, about 1/16 of the excess
    CHECK(fine.total_excess < coarse.total_excess / 10);
    CHECK(coarse.keeps_target_in_view);
    CHECK_THROWS_AS(read_track("t,x,y,z,qw,qx,qy,qz\n0,1,0,0,1,0,0,0\n", "csv"), Input_error);
}

TEST_CASE("audit-track about a target away from the origin: on axis, and pi of excess roll over a turn at 30 degrees", "[track]") {
    const double pi = 3.14159265358979323846, rho = 6, e = pi / 6;
    const Vec3<double> c(1, 0.5, 0.5);
    const int n = 3000;
    std::string csv = "t,x,y,z,qw,qx,qy,qz\n";
    char line[400];
    for (int k = 0; k <= n; ++k) {
        const double t = 10.0 * k / n, az = 2 * pi * k / n;
        const Vec3<double> d(std::cos(e) * std::cos(az), std::cos(e) * std::sin(az), std::sin(e));
        const Vec3<double> p = c + rho * d;
        Vec3<double> Y = Vec3<double>::k() - d.z * d;  // a level horizon, looking at c
        Y = Y / norm(Y);
        const Quat<double> q = camera_rotation(cross(Y, d), Y, d);
        std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t, p.x, p.y, p.z, q.w, q.x, q.y, q.z);
        csv += line;
    }
    Track_audit a = api::audit_track(csv, "csv", 0.4, "", "", c);
    CHECK(a.max_off_axis < 1e-6);
    // the page names what was read and what it measured against, and the signed end value
    a.source = "orbit <1>.csv";
    const std::string page = track_html(a);
    CHECK(page.find("orbit &lt;1&gt;.csv") != std::string::npos);
    CHECK(page.find("(1, 0.5, 0.5)") != std::string::npos);
    CHECK(page.find("excess roll at the end (signed") != std::string::npos);
    CHECK(std::abs(a.total_excess - pi) < 1e-4);  // 2 pi sin(30 deg)
    CHECK(a.keeps_target_in_view);
    // about the origin the same track reads off axis (the add-on's target at (1, 0.5, 0.5): 0.2 rad and more)
    const Track_audit o = api::audit_track(csv, "csv", 0.4, "", "");
    CHECK(o.max_off_axis > 0.1);
    // degenerate samples are errors naming the sample, never NaN
    auto field_of = [&](const std::string& bad_line) {
        try {
            api::audit_track("t,x,y,z,qw,qx,qy,qz\n0,5,0,0,0.5,0.5,0.5,0.5\n0.5,4,3,0,0.5,0.5,0.5,0.5\n" + bad_line, "csv", 0.4, "", "");
        } catch (const Input_error& x) {
            return x.field;
        }
        return std::string("accepted");
    };
    // q = (1 + i + j + k)/2 turns x to y, y to z, z to x: the camera's X is (0, 1, 0), its Z (1, 0, 0)
    CHECK(field_of("1,5,0,1,0.5,0.5,0.5,0.5\n") == "accepted");
    CHECK(field_of("1,5,0,1,0.25,0.25,0.25,0.25\n").find("track sample 2") == 0);  // |q| = 1/2: no orthonormal frame
    CHECK(field_of("1,0,0,0,0.5,0.5,0.5,0.5\n").find("track sample 2") == 0);      // at the target
    CHECK(field_of("1,nan,0,1,0.5,0.5,0.5,0.5\n") == "line 4, column x");          // the reader names the line and column
    // the line of sight along the image x-axis: the camera at (0, 5, 0) with X = (0, 1, 0)
    CHECK(field_of("1,0,5,0,0.5,0.5,0.5,0.5\n") == "track sample 2.rotation");
}

TEST_CASE("audit-track: positions whose distance from the target exceeds the largest double are measured by their direction", "[track]") {
    // (the eighth red team: p = (1.7e308, 0, 1.7e308) has |p| = inf, and p / |p| = 0 read "in view, 0 rad off axis")
    const std::string huge = read_file_limited(source_dir() + "/tests/data/redteam/K2_track_beyond_the_largest_norm.csv");
    // the same track 1e300 times smaller: the same directions from the target, so the same angles
    std::istringstream in(huge);
    std::string line, small;
    std::getline(in, line);
    small = line + "\n";
    while (std::getline(in, line)) {
        double v[8];
        REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", v, v + 1, v + 2, v + 3, v + 4, v + 5, v + 6, v + 7) == 8);
        char b[400];
        std::snprintf(b, sizeof b, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", v[0], v[1] * 1e-300, v[2] * 1e-300, v[3] * 1e-300, v[4], v[5],
                      v[6], v[7]);
        small += b;
    }
    const Track_audit a = api::audit_track(huge, "csv", 0.4, "", ""), b = api::audit_track(small, "csv", 0.4, "", "");
    REQUIRE(b.max_off_axis > 0.4);  // (the scaled-down track is off axis: its camera does not look at the origin)
    CHECK(std::abs(a.max_off_axis - b.max_off_axis) < 1e-12);
    CHECK(!a.keeps_target_in_view);
    CHECK(std::abs(a.total_excess - b.total_excess) < 1e-12);
    // a target as far on the other side: p - target itself overflows, finite points both
    const Track_audit c = api::audit_track(small, "csv", 0.4, "", "", Vec3<double>(-1.7e8, 0, -1.7e8));
    const Track_audit d = api::audit_track(huge, "csv", 0.4, "", "", Vec3<double>(-1.7e308, 0, -1.7e308));
    REQUIRE(c.max_off_axis > 0);
    CHECK(std::abs(c.max_off_axis - d.max_off_axis) < 1e-9);
}

TEST_CASE("an audited rho is a polynomial: written in a higher degree it is the interpolant's, and the checker agrees", "[audit]") {
    // (the eleventh red team: Example 1's interpolant with rho elevated from degree 3 to 4, exactly the same function,
    // was "matches-interpolant refuted", and the checker accepted the refutation)
    for (const char* f : {"N1_audit_curve_rho_degree_elevated.json", "N1b_audit_control_points_rho_degree_elevated.json"}) {
        const std::string curve = read_file_limited(source_dir() + "/tests/data/redteam/" + f);
        const json cert = audit_curve(example_text(1), curve, Certify_options{});
        INFO(f << ": " << claim(cert, "matches-interpolant").dump());
        CHECK(claim(cert, "matches-interpolant")["verdict"] == "proved");
        const Verification v = verify_certificate(cert.dump(2) + "\n");
        INFO((v.failures.empty() ? "" : v.failures[0]));
        CHECK(v.ok());
        CHECK(v.verdict == "proved");
    }
    // the same list with one coefficient moved by 1e-3 is another polynomial: refuted, and that verifies
    json moved = json::parse(read_file_limited(source_dir() + "/tests/data/redteam/N1_audit_curve_rho_degree_elevated.json"));
    moved["rho"][2] = to_string(Rational(moved["rho"][2].get<std::string>()) + Rational(1, 1000));
    const json cert = audit_curve(example_text(1), moved.dump(), Certify_options{});
    CHECK(claim(cert, "matches-interpolant")["verdict"] == "refuted");
    CHECK(verify_certificate(cert.dump(2) + "\n").ok());
}

TEST_CASE("control points whose recovered A has no frame (13) are refused naming them, not a division by zero", "[audit]") {
    // (the eleventh red team: "5/9" given to a floating-point reader, then a SIGFPE in W of (14))
    const std::string curve = read_file_limited(source_dir() + "/tests/data/redteam/N8_audit_control_points_internal_error.json");
    try {
        audit_curve(example_text(1), curve, Certify_options{});
        FAIL("accepted");
    } catch (const Input_error& e) {
        CHECK(e.field == "curve.control_points");
    }
    // a generic P quartic that starts off o_i: its frame is turned by an irrational angle; refuted, and that verifies
    const std::string generic = read_file_limited(source_dir() + "/tests/data/redteam/N8c_audit_control_points_internal_error_generic.json");
    const json cert = audit_curve(example_text(1), generic, Certify_options{});
    CHECK(claim(cert, "pythagorean")["verdict"] == "proved");
    CHECK(claim(cert, "interpolation")["verdict"] == "refuted");
    CHECK(verify_certificate(cert.dump(2) + "\n").ok());
}

TEST_CASE("a point's miss is held to its own distance: a curve 50% off the nearer key is no interpolant", "[audit]") {
    // (the thirteenth red team's S1: p_i 3e9 from the object, p_f 2; Example 1's interpolant with its last rho
    // coefficients moved from 2 to 3 ends at (0, 3, 0): "interpolation" and "matches-interpolant" were proved,
    // both measured over the larger distance; a forged segment certificate of it was accepted)
    const std::string data = read_file_limited(source_dir() + "/tests/data/redteam/S1_far_pi_3e9_input.json");
    const json off = audit_curve(data, read_file_limited(source_dir() + "/tests/data/redteam/S1_audit_curve_ends_at_0_3_0.json"), Certify_options{});
    CHECK(claim(off, "interpolation")["verdict"] == "refuted");
    CHECK(claim(off, "matches-interpolant")["verdict"] == "refuted");
    Verification v = verify_certificate(off.dump(2) + "\n");
    CHECK(v.ok());
    CHECK(v.verdict == "refuted");
    // the honest interpolant of the same data: both proved, and that verifies
    const json honest = audit_curve(data, read_file_limited(source_dir() + "/tests/data/redteam/S1_audit_curve_honest.json"), Certify_options{});
    CHECK(claim(honest, "interpolation")["verdict"] == "proved");
    CHECK(claim(honest, "matches-interpolant")["verdict"] == "proved");
    CHECK(verify_certificate(honest.dump(2) + "\n").ok());
    // the forged segment certificate (the curve's rho_f 2 -> 3, its digests and bounds recomputed): rejected
    v = verify_certificate(read_file_limited(source_dir() + "/tests/data/redteam/S1_segment_forged_curve_ends_at_0_3_0.json"));
    CHECK_FALSE(v.ok());
    REQUIRE_FALSE(v.failures.empty());
    CHECK(v.failures[0].find("position_1") != std::string::npos);
}

TEST_CASE("audit-track: a glTF node of two parents is refused, naming it (the measure depended on the nodes' order)", "[track]") {
    // (the fourteenth red team's T1: the camera node listed as a child of two nodes was measured through the last,
    // 0.748 or 3.150 rad of excess roll as the parents were ordered)
    const std::string g = read_file_limited(source_dir() + "/tests/data/redteam/T1_gltf_camera_with_two_parents.gltf");
    try {
        read_track(g, "gltf");
        FAIL("a node of two parents was read");
    } catch (const Input_error& e) {
        CHECK(e.field == "gltf.nodes[0]");
        CHECK(std::string(e.what()).find("at most one parent") != std::string::npos);
    }
}
