// G1 splines, the helix of Example 4 and its RMDF, export to glTF and CSV.
#include <cstdlib>
#include <fstream>

#include "support.hpp"

#include "rmdf/api/api.hpp"
#include "rmdf/api/motion.hpp"
#include "rmdf/io/track.hpp"

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;

namespace {

std::vector<Spline_segment<double>> helix_spline(const Helix& h, double theta_max, int n) {
    const Spline_input si = read_spline(parse_json_keeping_numbers(api::helix_input(h, theta_max, n).dump()));
    return construct_spline(evaluate_nodes_double(si), evaluate_vector_double(si.t_i, "t_i"), 1e-5);
}
const double pi = 3.14159265358979323846;

}  // namespace

TEST_CASE("the helix RMDF by quadrature and by ODE integration agree to 1e-12", "[helix]") {
    const Helix h{2, 1};
    for (double th : {0.0, 0.3, 1.0, pi / 2, pi, 2 * pi}) {
        Vec3<double> u1, v1, u2, v2, o, o1, o2;
        helix_rmdf_quadrature(h, th, u1, v1);
        helix_rmdf_ode(h, th, u2, v2);
        h.polar(th, o, o1, o2);
        INFO("theta = " << th);
        CHECK(norm(u1 - u2) < 1e-12);
        CHECK(norm(v1 - v2) < 1e-12);
        CHECK(std::abs(dot(u1, o)) < 1e-14);
        CHECK(std::abs(norm(u1) - 1) < 1e-14);
    }
    // and they are not trivially equal: a coarse ODE run is measurably off
    Vec3<double> u1, v1, u2, v2;
    helix_rmdf_quadrature(h, 2 * pi, u1, v1);
    helix_rmdf_ode(h, 2 * pi, u2, v2, 4);
    CHECK(norm(u1 - u2) > 1e-8);
}

TEST_CASE("Example 4: the three helix configurations give G1 motions", "[helix][spline]") {
    const Helix h{2, 1};
    for (double tm : {pi / 2, pi, 2 * pi}) {
        INFO("theta_max = " << tm);
        const auto sp = helix_spline(h, tm, 4);
        REQUIRE(sp.size() == 3);
        for (std::size_t j = 0; j + 1 < sp.size(); ++j) {
            const Frame_jet<double> a = evaluate_spline(sp, static_cast<double>(j) + 1 - 1e-300),
                                    b = evaluate_spline(sp, static_cast<double>(j + 1));
            const Frame_jet<double> e = evaluate(sp[j].c.solution[sp[j].chosen], 1.0);
            const Vec3<double> pe = sp[j].p.R * e.position, ve = sp[j].p.R * e.velocity;
            CHECK(norm(pe - b.position) < 1e-12);                                         // G0
            CHECK(norm(sp[j].p.R * e.u - b.u) < 1e-12);                                   // frames
            CHECK(norm(Vec3<double>(ve / norm(ve)) - Vec3<double>(b.velocity / norm(b.velocity))) < 1e-12);  // G1
            (void)a;
        }
        // the nodes are interpolated
        Vec3<double> u, v;
        helix_rmdf_quadrature(h, tm, u, v);
        const Frame_jet<double> end = evaluate_spline(sp, 3.0);
        CHECK(norm(end.position - h.r(tm)) < 1e-12);
        CHECK(norm(end.u - u) < 1e-12);
    }
}

TEST_CASE("the spline converges to the helix and its RMDF with order 3", "[helix][spline]") {
    const Helix h{2, 1};
    const api::Deviation d16 = api::spline_deviation(h, helix_spline(h, 2 * pi, 16), 2 * pi);
    const api::Deviation d32 = api::spline_deviation(h, helix_spline(h, 2 * pi, 32), 2 * pi);
    const double ratio = std::log((2 * pi / 15) / (2 * pi / 31));
    CHECK(std::log(d16.position / d32.position) / ratio > 2.8);
    CHECK(std::log(d16.frame / d32.frame) / ratio > 2.8);
    CHECK(d32.position < 1e-4);
}

TEST_CASE("a spline whose middle segment admits no interpolant names the segment", "[spline]") {
    const Spline_input si =
        read_spline(parse_json_keeping_numbers(read_file_limited(source_dir() + "/tests/data/spline_middle_fails.json")));
    try {
        construct_spline(evaluate_nodes_double(si), evaluate_vector_double(si.t_i, "t_i"), 1e-5);
        FAIL("constructed");
    } catch (const Spline_error& e) {
        CHECK(e.segment == 1);
        CHECK(std::string(e.what()).find("segment 1 (nodes 1 -> 2)") != std::string::npos);
        CHECK(std::string(e.what()).find("(35)") != std::string::npos);
    }
    CHECK_THROWS_AS(read_spline(json::parse(R"J({"nodes": [{"p": [1,0,0], "u": [0,1,0]}], "t_i": [0,1,0]})J")), Input_error);
}

namespace {

std::vector<float> floats(const std::string& bytes, std::size_t off, std::size_t n) {
    std::vector<float> f(n);
    std::memcpy(f.data(), bytes.data() + off, 4 * n);
    return f;
}
std::string unbase64(const std::string& s) {
    std::string out;
    int val = 0, bits = -8;
    for (char c : s) {
        const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const char* p = std::strchr(t, c);
        if (!p || c == 0) break;
        val = ((val << 6) + static_cast<int>(p - t)) & 0xffffff;  // keep 24 bits: no signed overflow
        bits += 6;
        if (bits >= 0) {
            out += static_cast<char>((val >> bits) & 0xff);
            bits -= 8;
        }
    }
    return out;
}

}  // namespace

TEST_CASE("the glTF export reads back to the curve's poses at the keyed times", "[export]") {
    const Helix h{2, 1};
    const auto sp = helix_spline(h, pi, 4);
    for (bool arc : {false, true}) {
        const std::vector<Keyframe> keys = keyframes(sp, 24, 2, arc);
        REQUIRE(keys.size() == 49);
        const json g = json::parse(to_gltf(keys));
        const std::string uri = g["buffers"][0]["uri"];
        const std::string bytes = unbase64(uri.substr(uri.find(',') + 1));
        REQUIRE(bytes.size() == g["buffers"][0]["byteLength"].get<std::size_t>());
        const std::size_t n = keys.size();
        const auto t = floats(bytes, 0, n), p = floats(bytes, 4 * n, 3 * n), q = floats(bytes, 16 * n, 4 * n);
        for (std::size_t k = 0; k < n; ++k) {
            const Frame_jet<double> f = evaluate_spline(sp, keys[k].s);
            CHECK(std::abs(t[k] - keys[k].time) < 1e-6);
            CHECK(norm(Vec3<double>(p[3 * k], p[3 * k + 1], p[3 * k + 2]) - f.position) < 1e-5);
            // the camera's local axes X, Y, Z are u, v, o: rotate them back from the stored quaternion
            const Quat<double> r(q[4 * k + 3], q[4 * k], q[4 * k + 1], q[4 * k + 2]);
            CHECK(norm(sandwich(r, Vec3<double>::i()) - f.u) < 1e-5);
            CHECK(norm(sandwich(r, Vec3<double>::j()) - f.v) < 1e-5);
            CHECK(norm(sandwich(r, Vec3<double>::k()) - f.o) < 1e-5);  // looks along -o, at the origin
        }
        if (arc) {  // equal arc length between keys
            const double d0 = norm(keys[1].position - keys[0].position), d1 = norm(keys[30].position - keys[29].position);
            CHECK(std::abs(d0 - d1) < 1e-3 * d0);
        }
    }
    const std::string csv = to_csv(keyframes(sp, 10, 1, false));
    CHECK(csv.rfind("t,x,y,z,qw,qx,qy,qz\n", 0) == 0);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 12);
}

TEST_CASE("a .glb export reads back through the glTF reader to the same keys, and bad files are refused", "[export]") {
    const Helix h{2, 1};
    const std::vector<Keyframe> keys = keyframes(helix_spline(h, pi, 4), 24, 2, false);
    const std::string glb = to_glb(keys);
    REQUIRE(glb.compare(0, 4, "glTF") == 0);
    for (const std::string& file : {glb, to_gltf(keys)}) {
        const std::vector<Track_sample> s = read_track(file, "gltf");
        REQUIRE(s.size() == keys.size());
        for (std::size_t k = 0; k < s.size(); ++k) {
            CHECK(std::abs(s[k].t - keys[k].time) < 1e-6);
            CHECK(norm(s[k].position - keys[k].position) < 1e-5);
            CHECK(std::abs(std::abs(dot(s[k].rotation, keys[k].rotation)) - 1) < 1e-6);
        }
    }
    std::string cut = glb.substr(0, glb.size() / 2);
    CHECK_THROWS_AS(read_track(cut, "gltf"), Input_error);
    CHECK_THROWS_AS(read_track("{\"asset\": {\"version\": \"2.0\"}}", "gltf"), Input_error);  // no camera
}

#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/certify.hpp"

TEST_CASE("spline certificates: segments chained exactly, joints proved, and they verify", "[spline][certify]") {
    for (const char* name : {"helix4_quarter", "helix4_half", "helix4_full"}) {
        INFO(name);
        const std::string text = read_file_limited(source_dir() + "/examples/" + name + ".json");
        const json cert = certify_spline(text, read_spline(parse_json_keeping_numbers(text)), Certify_options{});
        CHECK(cert["verdict"] == "proved");
        CHECK(cert["kind"] == "spline");
        REQUIRE(cert["segments"].size() == 3);
        REQUIRE(cert["joints"].size() == 2);
        for (const json& j : cert["joints"]) {
            CHECK(j["verdict"] == "proved");
            CHECK(j["evidence"]["position_and_frame_equal"] == true);
        }
        const Verification v = verify_certificate(cert.dump());
        INFO((v.failures.empty() ? "" : v.failures[0]));
        CHECK(v.ok());
        // tampering: the second segment's curve moved (its start no longer the first one's end), the gap bound lowered
        json e = cert;
        json& q = e["witness"]["segments"][1]["curves"][0]["rotation_quaternion"][0];
        q = to_string(Rational(q.get<std::string>()) + Rational(1, 1000));
        seal(e);
        CHECK_FALSE(verify_certificate(e.dump()).ok());
        json e2 = cert;
        e2["joints"][0]["evidence"]["tangent_gap_bound"] = "0";
        seal(e2);
        CHECK_FALSE(verify_certificate(e2.dump()).ok());
    }
    const std::string text = read_file_limited(source_dir() + "/tests/data/spline_middle_fails.json");
    const json cert = certify_spline(text, read_spline(parse_json_keeping_numbers(text)), Certify_options{});
    CHECK(cert["verdict"] == "refuted");
    REQUIRE(cert["segments"].size() == 2);  // the motion stops at the segment without an interpolant
    CHECK(cert["segments"][1]["verdict"] == "refuted");
    CHECK(cert["joints"].size() == 0);
    CHECK(verify_certificate(cert.dump()).ok());
}

// ---- free rolls and a chosen initial tangent (issue 21)

namespace {
std::string example(const std::string& name) { return read_file_limited(source_dir() + "/examples/" + name + ".json"); }
std::string failures_of(const Verification& v) {
    std::string all;
    for (const std::string& f : v.failures) all += f + "\n";
    return all;
}
}  // namespace

TEST_CASE("free rolls and a free t_i: a four-key orbit flown short, certified and verified", "[spline][motion]") {
    api::Options o;
    // the same positions keyed level with the chord tangent: a loop of 4.6 x the polyline
    const json keyed = api::spline_json(example("orbit_keyed"), o);
    CHECK(keyed["shape"]["length_over_chord"].get<double>() > 3);
    CHECK(keyed["choice"]["frames"].empty());
    const json free = api::spline_json(example("orbit_free"), o);
    const json& shape = free["shape"];
    CHECK(shape["length_over_chord"].get<double>() < 1.2);
    CHECK(shape["sweep_over_great_circle"].get<double>() < 1.2);
    CHECK(shape["length_over_chord"].get<double>() >= 1.0);  // no path is shorter than the polyline through its keys
    REQUIRE(free["choice"]["frames"].size() == 3);
    CHECK_FALSE(free["choice"]["t_i"].is_null());
    // the chosen frames are camera frames at their nodes: unit, orthogonal, u x v = p/|p|
    const Spline_input in = read_spline(parse_json_keeping_numbers(example("orbit_free")));
    for (const json& f : free["choice"]["frames"]) {
        const std::size_t k = f["node"].get<std::size_t>();
        const Vec3<double> p = evaluate_vector_double(in.nodes[k][0], "p");
        const Vec3<double> u(std::stod(f["u"][0].get<std::string>()), std::stod(f["u"][1].get<std::string>()), std::stod(f["u"][2].get<std::string>()));
        const Vec3<double> v(std::stod(f["v"][0].get<std::string>()), std::stod(f["v"][1].get<std::string>()), std::stod(f["v"][2].get<std::string>()));
        CHECK(std::abs(norm(u) - 1) < 1e-14);
        CHECK(std::abs(dot(u, v)) < 1e-14);
        CHECK(norm(cross(u, v) - p / norm(p)) < 1e-14);
    }
    // certified and verified: the certificate's statement is the input as given, the choice its witness
    const api::Certified c = api::certify(example("orbit_free"), o);
    CHECK(c.verdict == "proved");
    CHECK(c.certificate["statement"]["input"] == example("orbit_free"));
    CHECK(c.certificate["witness"]["choice"]["frames"] == free["choice"]["frames"]);
    // (the certificate's shape is measured on its exact curves, the spline's on the double construction:
    // the same motion, to rounding)
    CHECK(c.certificate["annotations"]["shape"]["length_over_chord"].get<double>() == Approx(shape["length_over_chord"].get<double>()).epsilon(1e-9));
    const Verification v = verify_certificate(c.certificate.dump());
    INFO(failures_of(v));
    CHECK(v.ok());
}

TEST_CASE("a spline certificate's choice must fill exactly what the statement leaves free", "[spline][motion][forgery]") {
    const json cert = api::certify(example("orbit_free"), api::Options{}).certificate;
    auto rejected = [](json c, const std::string& field) {
        seal(c);
        const Verification v = verify_certificate(c.dump());
        INFO(failures_of(v));
        CHECK(v.status == Verification::Status::invalid);
        CHECK(failures_of(v).find(field) != std::string::npos);
    };
    json a = cert;
    a["witness"]["choice"]["frames"].erase(1);
    rejected(a, "witness.choice.frames");
    json b = cert;
    b["witness"]["choice"]["t_i"] = nullptr;
    rejected(b, "witness.choice.t_i");
    json c = cert;
    c["witness"]["choice"]["frames"][0]["node"] = 0;  // the first node is keyed
    rejected(c, "witness.choice.frames[0].node");
    json d = cert;
    d["witness"]["choice"]["frames"][1]["u"][0] = "0x1p-3";  // not decimal text
    rejected(d, "witness.choice.frames[1].u[0]");
    json d2 = cert;
    d2["witness"]["choice"]["frames"][1]["u"][0] = "0.001";  // no camera frame: the segments' data checks refuse it
    rejected(d2, "u_f: not a unit vector");
    // another roll at node 2 (still a camera frame) without the segments re-derived
    json e = cert;
    auto& f = e["witness"]["choice"]["frames"][1];
    std::swap(f["u"], f["v"]);
    for (auto& x : f["v"]) x = x.get<std::string>()[0] == '-' ? x.get<std::string>().substr(1) : "-" + x.get<std::string>();
    rejected(e, "segments");
    // a keyed spline's choice is empty
    json g = api::certify(example("orbit_keyed"), api::Options{}).certificate;
    CHECK(g["witness"]["choice"]["frames"].empty());
    CHECK(g["witness"]["choice"]["t_i"].is_null());
    g["witness"]["choice"]["t_i"] = {"1", "0", "0"};
    rejected(g, "witness.choice.t_i");
}

TEST_CASE("spline input: which nodes may leave their roll to rmdf", "[spline][motion][input]") {
    auto field_of = [](const std::string& text) {
        try {
            read_spline(parse_json_keeping_numbers(text));
        } catch (const Input_error& e) {
            return e.field;
        }
        return std::string("accepted");
    };
    CHECK(field_of(R"({"nodes": [{"p": [1, 0, 0]}, {"p": [0, 1, 0]}]})") == "nodes[0].u");
    CHECK(field_of(R"({"nodes": [{"p": [1, 0, 0], "u": [0, 1, 0], "v": [0, 0, 1]}, {"p": [0, 1, 0], "u": [1, 0, 0]}]})") == "nodes[1].v");
    CHECK(field_of(R"({"nodes": [{"p": [1, 0, 0], "u": [0, 1, 0], "v": [0, 0, 1]}, {"p": [0, 1, 0]}]})") == "accepted");
    const Spline_input s = read_spline(parse_json_keeping_numbers(R"({"nodes": [{"p": [1, 0, 0], "u": [0, 1, 0], "v": [0, 0, 1]}, {"p": [0, 1, 0]}]})"));
    CHECK(s.free_tangent);
    CHECK(s.free_roll == std::vector<char>{0, 1});
    CHECK_THROWS_AS(certify_spline("", s, Certify_options{}), Input_error);  // a free parameter must be chosen first
}

TEST_CASE("keyed rolls, t_i left to rmdf: the chosen tangent gives a motion where the typed one has none", "[spline][motion]") {
    // tests/data/spline_middle_fails.json: with its t_i, segment 1 admits no interpolant
    json j = json::parse(read_file_limited(source_dir() + "/tests/data/spline_middle_fails.json"));
    CHECK_THROWS_AS(api::spline_json(j.dump(), api::Options{}), Spline_error);
    j.erase("t_i");
    const json m = api::spline_json(j.dump(), api::Options{});
    CHECK(m["segments"].size() == 2);
    CHECK(m["choice"]["frames"].empty());
    CHECK_FALSE(m["choice"]["t_i"].is_null());
    // natural keys (scene 142 of scripts/natural_keys.py --seed 7): no direction of the grid around the chord
    // works; the search over the whole sphere finds one.  With the sphere left out the error names the
    // segment and the keyed node whose roll to free; freed, the motion exists
    const std::string blocked = read_file_limited(source_dir() + "/tests/data/keyed_blocked.json");
    CHECK(api::spline_json(blocked, api::Options{})["segments"].size() == 3);
    const Spline_input in = read_spline(parse_json_keeping_numbers(blocked));
    Motion_freedom mf;
    for (const auto& nd : in.nodes) {
        mf.p.push_back(evaluate_vector_double(nd[0], "p"));
        mf.frame.push_back(std::array<Vec3<double>, 2>{evaluate_vector_double(nd[1], "u"), evaluate_vector_double(nd[2], "v")});
    }
    Choice_options grid_only;
    grid_only.keyed_sphere = 0;
    try {
        choose_motion(mf, 1e-5, grid_only);
        FAIL("a motion was found");
    } catch (const Spline_error& e) {
        CHECK(e.segment == 2);
        CHECK(std::string(e.what()).find("node 3's roll is keyed: freeing it") != std::string::npos);
    }
    json freed = json::parse(blocked);
    freed["nodes"][3].erase("u");
    freed["nodes"][3].erase("v");
    CHECK(api::spline_json(freed.dump(), api::Options{})["segments"].size() == 3);
}
