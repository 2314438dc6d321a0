// G1 splines, the helix of Example 4 and its RMDF, export to glTF and CSV.
#include <cstdlib>
#include <fstream>

#include "../support.hpp"

#include "rmdf/api/api.hpp"
#include "rmdf/api/motion.hpp"
#include "rmdf/io/track.hpp"

#include <algorithm>
#include <random>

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
            const Frame_jet<double> a = evaluate_spline(sp, static_cast<double>(j) + 1 - 1e-300), b = evaluate_spline(sp, static_cast<double>(j + 1));
            const Frame_jet<double> e = evaluate(sp[j].c.solution[sp[j].chosen], 1.0);
            const Vec3<double> pe = sp[j].p.R * e.position, ve = sp[j].p.R * e.velocity;
            CHECK(norm(pe - b.position) < 1e-12);                                                            // G0
            CHECK(norm(sp[j].p.R * e.u - b.u) < 1e-12);                                                      // frames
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
    const Spline_input si = read_spline(parse_json_keeping_numbers(read_file_limited(source_dir() + "/tests/data/spline_middle_fails.json")));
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
    // a middle segment without interpolant refutes nothing about the keys: its t_i is the final
    // tangent of the curve before it, which the keys fix only within the interpolation tolerance
    const std::string text = read_file_limited(source_dir() + "/tests/data/spline_middle_fails.json");
    try {
        certify_spline(text, read_spline(parse_json_keeping_numbers(text)), Certify_options{});
        FAIL("a refutation resting on segment 0's curve was certified");
    } catch (const No_interpolant& e) {
        CHECK(std::string(e.what()).find("segment 1 (nodes 1 -> 2)") != std::string::npos);
        CHECK(std::string(e.what()).find("no refutation of the keys") != std::string::npos);
    }
    // the same two keys as a spline of their own, t_i given (segment 0's final tangent, in decimals):
    // refuted, and the refutation verifies
    const std::string first = read_file_limited(source_dir() + "/tests/data/spline_first_fails.json");
    const json cert = certify_spline(first, read_spline(parse_json_keeping_numbers(first)), Certify_options{});
    CHECK(cert["verdict"] == "refuted");
    REQUIRE(cert["segments"].size() == 1);
    CHECK(cert["segments"][0]["verdict"] == "refuted");
    CHECK(cert["joints"].size() == 0);
    CHECK(verify_certificate(cert.dump()).ok());
}

// ---- free rolls and a chosen initial tangent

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
        const Vec3<double> u(std::stod(f["u"][0].get<std::string>()), std::stod(f["u"][1].get<std::string>()),
                             std::stod(f["u"][2].get<std::string>()));
        const Vec3<double> v(std::stod(f["v"][0].get<std::string>()), std::stod(f["v"][1].get<std::string>()),
                             std::stod(f["v"][2].get<std::string>()));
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
    CHECK(field_of(R"({"nodes": [{"p": [1, 0, 0]}, {"p": [0, 1, 0]}]})") == "accepted");    // (the first pose: level, at the target)
    CHECK(field_of(R"({"nodes": [{"p": [0, 0, 1]}, {"p": [0, 1, 0]}]})") == "nodes[0].p");  // (straight down: no level roll)
    CHECK(field_of(R"({"nodes": [{"p": [1, 0, 0], "time": 0}, {"p": [0, 1, 0]}]})") == "nodes[1].time");
    CHECK(field_of(R"({"nodes": [{"p": [1, 0, 0], "time": 1}, {"p": [0, 1, 0], "time": 1}]})") == "nodes[1].time");
    CHECK(field_of(R"({"nodes": [{"p": [1, 0, 0], "time": "1s"}, {"p": [0, 1, 0], "time": 2}]})") == "nodes[0].time");
    CHECK(field_of(R"({"nodes": [{"p": [1, 0, 0], "u": [0, 1, 0], "v": [0, 0, 1]}, {"p": [0, 1, 0], "u": [1, 0, 0]}]})") == "nodes[1].v");
    CHECK(field_of(R"({"nodes": [{"p": [1, 0, 0], "u": [0, 1, 0], "v": [0, 0, 1]}, {"p": [0, 1, 0]}]})") == "accepted");
    const Spline_input s =
        read_spline(parse_json_keeping_numbers(R"({"nodes": [{"p": [1, 0, 0], "u": [0, 1, 0], "v": [0, 0, 1]}, {"p": [0, 1, 0]}]})"));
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

namespace {

/// A natural scene (as scripts/natural_keys.py): n poses on a rough orbit around the origin, azimuth
/// steps 30-90 degrees, elevation 10-50, distance 5-10; the first node by position only (the level
/// pose rmdf gives it), later ones by position only (free rolls), key times when `timed`.
json natural_scene(std::mt19937_64& rng, int n, bool timed) {
    std::uniform_real_distribution<double> U(0, 1);
    double az = 2 * pi * U(rng), t = 0;
    json nodes = json::array();
    for (int k = 0; k < n; ++k) {
        if (k) az += (30 + 60 * U(rng)) * pi / 180;
        const double el = (10 + 40 * U(rng)) * pi / 180, d = 5 + 5 * U(rng);
        json node = {{"p", {d * std::cos(el) * std::cos(az), d * std::cos(el) * std::sin(az), d * std::sin(el)}}};
        if (timed) {
            if (k) t += 0.5 + 2 * U(rng);
            node["time"] = t;
        }
        nodes.push_back(node);
    }
    return {{"nodes", nodes}};
}

double relative(const Vec3<double>& a, const Vec3<double>& b) { return norm(a - b) / std::max(norm(a), norm(b)); }

}  // namespace

TEST_CASE("key times: every key at its time on a sample, the velocity and angular velocity continuous at every key", "[spline][motion][export]") {
    std::mt19937_64 rng(29);
    const api::Options o;
    int scenes = 0;
    double worst_v = 0, worst_w = 0, worst_key = 0, linear_median_jump = 0;
    std::vector<double> linear_jumps;
    for (int s = 0; s < 24; ++s) {
        const bool timed = s % 3 != 2;  // (every third scene without times: chord-length spacing)
        const std::string text = natural_scene(rng, 3 + s % 3, timed).dump();
        INFO("scene " << s << ": " << text);
        Motion_timing m;
        const std::vector<Keyframe> keys = api::keys(text, o, 30, 5, "keys", &m);
        const std::vector<Spline_segment<double>> sp = api::spline(text, o);
        const Spline_input in = read_spline(parse_json_keeping_numbers(text));
        REQUIRE(m.key_time.size() == sp.size() + 1);
        if (timed) CHECK(m.key_time == in.times);
        else CHECK(m.key_time.back() == 5.0);
        for (std::size_t j = 0; j < m.key_time.size(); ++j) {
            // the key's pose is a sample of the file, at the key's time
            const auto at = std::find_if(keys.begin(), keys.end(), [&](const Keyframe& k) { return k.time == m.key_time[j]; });
            REQUIRE(at != keys.end());
            const Vec3<double> p = evaluate_vector_double(in.nodes[j][0], "p");
            worst_key = std::max(worst_key, relative(at->position, p));
            if (j == 0 || j + 1 == m.key_time.size()) continue;
            // the two one-sided jets at an interior key
            const Frame_jet<double> L = evaluate_timed(sp, m, m.key_time[j], nullptr, true), R = evaluate_timed(sp, m, m.key_time[j]);
            CHECK(relative(L.position, R.position) < 1e-12);
            worst_v = std::max(worst_v, relative(L.velocity, R.velocity));
            worst_w = std::max(worst_w, relative(cross(L.o, L.do_), cross(R.o, R.do_)));  // omega = o x o' (an RMDF)
            // the plain linear map of each segment onto its span (every a_j = 1): the speed jumps
            const Motion_timing lin = key_timing(sp, m.key_time, 0, false);
            const Frame_jet<double> L0 = evaluate_timed(sp, lin, m.key_time[j], nullptr, true), R0 = evaluate_timed(sp, lin, m.key_time[j]);
            linear_jumps.push_back(relative(L0.velocity, R0.velocity));
        }
        // the factors stay moderate (the chain does not run away)
        for (double a : m.a) CHECK(std::abs(std::log(a)) < 2.5);
        // the file's times increase, start at the first key and end at the last
        CHECK(keys.front().time == m.key_time.front());
        CHECK(keys.back().time == m.key_time.back());
        for (std::size_t k = 1; k < keys.size(); ++k) CHECK(keys[k].time > keys[k - 1].time);
        ++scenes;
    }
    std::sort(linear_jumps.begin(), linear_jumps.end());
    linear_median_jump = linear_jumps[linear_jumps.size() / 2];
    INFO("worst key position " << worst_key << ", velocity jump " << worst_v << ", angular velocity jump " << worst_w << "; linear map: median jump "
                               << linear_median_jump);
    CHECK(scenes == 24);
    CHECK(worst_key < 1e-9);
    CHECK(worst_v < 1e-6);
    CHECK(worst_w < 1e-6);
    CHECK(linear_median_jump > 1e-2);  // (what the chained factors remove: the test can fail)
}

TEST_CASE("a first node by position only is level and looks at the target, and straight down is refused", "[spline][motion][input]") {
    const Spline_input in = read_spline(parse_json_keeping_numbers(R"({"nodes": [{"p": [6, 8, 3]}, {"p": [0, 9, 2]}]})"));
    CHECK(in.level_first);
    const std::vector<Node<double>> nodes = evaluate_nodes_double(in);
    const Vec3<double> p = nodes[0].p, u = nodes[0].u, v = nodes[0].v;
    CHECK(std::abs(u.z) < 1e-15);                    // the horizon level
    CHECK(norm(cross(u, v) - p / norm(p)) < 1e-15);  // u x v = o: the camera looks along -o, at the origin
    CHECK(v.z > 0);                                  // image up is world up's side
    CHECK(std::abs(norm(u) - 1) + std::abs(norm(v) - 1) < 1e-15);
    try {
        read_spline(parse_json_keeping_numbers(R"({"nodes": [{"p": [0, 0, 5]}, {"p": [0, 9, 2]}]})"));
        FAIL("a camera straight above the target was given a level pose");
    } catch (const Input_error& e) {
        CHECK(e.field == "nodes[0].p");
        CHECK(std::string(e.what()).find("straight down") != std::string::npos);
    }
}

TEST_CASE("glTF is +Y up: the exported keys are the input's (x, y, z) as (x, z, -y), the view turned alike", "[export]") {
    const std::string text = example("orbit_free");
    const std::vector<Keyframe> keys = api::keys(text, api::Options{}, 30, 5);
    const std::vector<Track_sample> y_up = read_track(api::export_bytes(keys, "glb", "z"), "gltf");
    const std::vector<Track_sample> as_is = read_track(api::export_bytes(keys, "glb", "y"), "gltf");
    REQUIRE(y_up.size() == keys.size());
    REQUIRE(as_is.size() == keys.size());
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const Vec3<double>& p = keys[k].position;
        CHECK(norm(y_up[k].position - Vec3<double>(p.x, p.z, -p.y)) < 1e-5 * norm(p));  // (glTF stores float)
        CHECK(norm(as_is[k].position - p) < 1e-5 * norm(p));
        // the camera looks along its local -Z, at the origin in both
        const Vec3<double> look = sandwich(y_up[k].rotation, Vec3<double>(0, 0, -1));
        CHECK(dot(look, -y_up[k].position / norm(y_up[k].position)) > 1 - 1e-9);
    }
}

namespace {
/// A natural scene's freedom as the search sees it: the positions, the first pose level, later rolls and t_i free.
Motion_freedom natural_freedom(const json& scene) {
    Motion_freedom m;
    for (const json& n : scene["nodes"]) m.p.push_back({n["p"][0].get<double>(), n["p"][1].get<double>(), n["p"][2].get<double>()});
    m.frame.resize(m.p.size());
    m.frame[0] = level_frame(m.p[0]);
    return m;
}
}  // namespace

TEST_CASE("free rolls stay above the lowest key: a motion that dips is searched again, never deeper, at a bounded price", "[spline][motion]") {
    // natural scenes (the first pose level, later ones by position, t_i free): the light floor penalty
    // alone (dip_allowance infinite, no flattening) against the default, which searches a dipping motion
    // again with the heavy weight (scripts/natural_keys.py measures the same on 200 scenes of five seeds)
    std::mt19937_64 rng(31);
    Choice_options light;
    light.dip_allowance = HUGE_VAL;
    light.flatten_lowest_tangent = false;
    const Choice_options dflt;
    int searched_again = 0, light_deep = 0;
    double worst = 0;
    for (int s = 0; s < 16; ++s) {
        const json scene = natural_scene(rng, 3 + s % 3, false);
        const Motion_freedom m = natural_freedom(scene);
        INFO("scene " << s << ": " << scene.dump());
        const Motion_choice a = choose_motion(m, 1e-5, light), b = choose_motion(m, 1e-5, dflt);
        CHECK(b.dip_relative <= a.dip_relative + 1e-12);
        if (a.dip_relative > dflt.dip_allowance) ++searched_again;
        if (a.dip_relative > dflt.deep_dip) ++light_deep;
        else CHECK(b.length_over_chord <= dflt.dip_length_price * a.length_over_chord * (1 + 1e-12));
        worst = std::max(worst, b.dip_relative);
    }
    INFO("searched again " << searched_again << ", the light choice deeper than 1e-3 in " << light_deep << ", the deepest dip now " << worst);
    CHECK(searched_again >= 1);  // (the second stage ran: the test can fail)
    CHECK(worst < 0.01);         // never deeper than 1% of the keys' mean distance
}

TEST_CASE("a dipping motion gets a horizontal tangent at its lowest key where that tangent is free: never deeper, at a bounded price",
          "[spline][motion]") {
    // natural scenes as above, the flattening step off against on: no scene dips deeper or costs more than
    // dip_length_price, and some scene dips less (the step ran: the test can fail)
    std::mt19937_64 rng(47);
    Choice_options off;
    off.flatten_lowest_tangent = false;
    const Choice_options on;
    int shallower = 0;
    for (int s = 0; s < 24; ++s) {
        const json scene = natural_scene(rng, 3 + s % 3, false);
        const Motion_freedom m = natural_freedom(scene);
        INFO("scene " << s << ": " << scene.dump());
        const Motion_choice a = choose_motion(m, 1e-5, off), b = choose_motion(m, 1e-5, on);
        CHECK(b.dip_relative <= a.dip_relative + 1e-12);
        CHECK(b.length_over_chord <= on.dip_length_price * a.length_over_chord * (1 + 1e-12));
        if (b.dip_relative < a.dip_relative - 1e-12) ++shallower;
    }
    CHECK(shallower >= 1);
}

TEST_CASE("a steep descent into a key just above the floor: tangents held level at two keys, the motion within 1% of the floor", "[spline][motion]") {
    // four natural scenes of scripts/natural_keys.py (the first pose level, later ones by position) whose
    // free motions dipped 1.4-3.5% of the keys' mean distance below the lowest key: the segment after a
    // key reached steeply downhill, the lowest key just beyond it.  Held level at the lowest key alone, the
    // search found no motion above the floor; now also at the key next to the deepest dip, and on the fine
    // grid of rolls.  Measured as the shape of the spline built from the choice (the certificate's measure).
    const std::pair<const char*, const char*> scenes[] = {
        {"seed 5 scene 59",
         R"({"nodes": [{"p": [-5.51765584695456, -4.62217709241475, 2.3874060366419743]}, {"p": [5.164745892524674, -7.738070388976914, 3.3060839300324685]}, {"p": [4.489550636992093, 0.5002891891626219, 2.177583214194864]}, {"p": [3.9771087241177807, 6.824720643535214, 2.4338740488601682]}, {"p": [-4.4856319627465355, 3.2901231612984714, 5.8430434509919005]}]})"},
        {"seed 13 scene 197",
         R"({"nodes": [{"p": [-5.845575736544684, -0.7915885076475905, 3.1539495813543623]}, {"p": [-0.2717320992762495, -7.971492597525211, 5.730171989011536]}, {"p": [3.2959758543695474, -4.0538082601404595, 2.35849215594494]}, {"p": [7.876849633750388, -0.9929939825810585, 2.339241347221023]}, {"p": [4.496383656454069, 4.099971844918052, 5.519762878949178]}]})"},
        {"seed 2 scene 169",
         R"({"nodes": [{"p": [0.23225440462038113, 4.598380457931175, 3.8205861686519307]}, {"p": [-8.534445413908253, 1.2988981283116525, 4.558436777747643]}, {"p": [-2.473039121902054, -3.9822728857249423, 3.7897280453844857]}, {"p": [2.8966844669531175, -2.3428228885998292, 4.378673821391224]}]})"},
        {"seed 4 scene 53",
         R"({"nodes": [{"p": [5.25707802321105, 2.9129625004188147, 6.597720742530533]}, {"p": [-0.4927340200122096, 5.3477953856918425, 3.3236875697899624]}, {"p": [-5.101147591445863, 6.367070300161805, 4.525778159361683]}, {"p": [-5.548568786377742, 0.8542698817007416, 3.0989788153963866]}, {"p": [-2.8750415961676135, -5.5713310365054225, 7.057814228965102]}]})"},
    };
    const api::Options o;
    for (const auto& [name, text] : scenes) {
        INFO(name);
        const json shape = api::spline_json(text, o)["shape"];
        CHECK(shape["below_relative"].get<double>() < 0.01);
        CHECK(shape["length_over_chord"].get<double>() < 1.6);
    }
}

TEST_CASE("sample of a spline: the whole motion in time, each sample with its segment, each key time's sample at the key", "[spline][motion][api]") {
    // key times 0, 1, 2.5: 6 samples over [0, 2.5] fall on 0, 0.5, 1, 1.5, 2, 2.5 -- the keys at 0, 1 and 2.5
    const std::string text = R"({"nodes": [{"p": [6, 0, 2], "time": 0}, {"p": [3, 5, 3], "time": 1}, {"p": [-6, -1, 4], "time": 2.5}]})";
    CHECK(api::is_spline_text(text));
    CHECK_FALSE(api::is_spline_text(read_file_limited(source_dir() + "/examples/example1.json")));
    api::Options o;
    o.samples = 6;
    const api::Spline_samples s = api::sample_spline(text, o);
    REQUIRE(s.time.size() == 6);
    CHECK(s.key_time == std::vector<double>{0, 1, 2.5});
    CHECK(s.segment == std::vector<int>{0, 0, 1, 1, 1, 1});
    const double keys[3][3] = {{6, 0, 2}, {3, 5, 3}, {-6, -1, 4}};
    const int at[3] = {0, 2, 5};
    for (int k = 0; k < 3; ++k) {
        const Vec3<double> p(s.position[3 * at[k]], s.position[3 * at[k] + 1], s.position[3 * at[k] + 2]);
        CHECK(relative(p, Vec3<double>(keys[k][0], keys[k][1], keys[k][2])) < 1e-9);
    }
    CHECK(s.t[2] == 0.0);  // (the key at 1: the segment that starts there, at its own t = 0)
    CHECK(s.t[5] == 1.0);
    // the same poses as the export's evaluation in time, and a frame looking at the target
    const std::vector<Spline_segment<double>> sp = api::spline(text, o);
    const Motion_timing m = key_timing(sp, {0, 1, 2.5}, 5);
    for (std::size_t j = 0; j < 6; ++j) {
        const Frame_jet<double> f = evaluate_timed(sp, m, s.time[j]);
        const Vec3<double> p(s.position[3 * j], s.position[3 * j + 1], s.position[3 * j + 2]), oo(s.o[3 * j], s.o[3 * j + 1], s.o[3 * j + 2]);
        CHECK(relative(p, f.position) < 1e-15);
        CHECK(norm(oo - p / norm(p)) < 1e-12);
    }
    o.arith = "mpfr";
    CHECK_THROWS_AS(api::sample_spline(text, o), Input_error);
}

TEST_CASE("helix and helix-study: one quadrature pass over [0, theta_max], the frames those of the quadrature from 0", "[helix]") {
    // (the eighth red team: each sample integrated from 0, samples x theta_max: helix --samples 10000 --theta-max 1000
    // ran past 60 s, helix-study --theta-max 1000 42 s)
    const Helix h{1.5, 0.7};
    const Helix_rmdf_table table(h, -1, 60);
    for (double th : {-0.7, 0.0, 1.0 / 64, 0.3, 1.0, pi, 17.25, 59.99}) {
        Vec3<double> u, v, u1, v1;
        helix_rmdf_quadrature(h, th, u, v);
        table.frame(th, u1, v1);
        CHECK(norm(u - u1) < 1e-11);
        CHECK(norm(v - v1) < 1e-11);
    }
    // (the sizes the red team ran: about 0.4 s now, more than 100 s before; timed in no test)
    const json in = api::helix_input(Helix{1, 0}, 1000, 10000);
    const std::string study = api::helix_study(Helix{1, 0}, 200, 1e-5);
    CHECK(in["nodes"].size() == 10000);
    CHECK(study.find("  1616 ") != std::string::npos);  // (101 nodes, 2 rad apart, doubled 4 times)
}

TEST_CASE("helix-study samples a long helix finely enough to be a spline: nodes at most 2 rad apart", "[helix]") {
    // (the eleventh run-through's F3: --r 2 --k 1 --theta-max 50 put its first row's 4 nodes 16 rad apart and stopped,
    // exit 4, "segment 3 (nodes 3 -> 4): condition (35) fails", naming nodes the user never gave)
    const std::string study = api::helix_study(Helix{2, 1}, 50, 1e-5);
    std::istringstream in(study);
    std::string line;
    int rows = 0;
    while (std::getline(in, line))
        if (line.find("e-") != std::string::npos) ++rows;
    CHECK(rows == 5);
    CHECK(study.find("    26 ") != std::string::npos);  // (ceil(50 / 2) + 1)
    CHECK(study.find("no interpolant") == std::string::npos);
}

TEST_CASE("helix-study refuses a helix it cannot sample naming the options, not the nodes it generated", "[helix]") {
    // (the eighth red team: --r 1e-6 --k 1e6 --theta-max 1000 blamed "nodes[1].u: not orthogonal")
    // a helix so steep that its frames in double are not orthogonal to o: refused naming the option, not the nodes
    try {
        api::helix_study(Helix{1e-6, 1e6}, 200, 1e-5);
        FAIL("accepted");
    } catch (const Input_error& e) {
        CHECK(e.field == "--k");
    }
    // a helix whose samples are no spline input: named by the options
    try {
        api::helix_study(Helix{1e-6, 1}, 200, 1e-5);
        FAIL("accepted");
    } catch (const Input_error& e) {
        CHECK(e.field == "--r, --k, --theta-max");
    }
}

TEST_CASE("33 keyed nodes with t_i left free are a motion: the 32-node limit is on free rolls", "[spline]") {
    // (the fourteenth red team's C1: "33 nodes with rolls or t_i left free", every roll keyed)
    const json m = api::spline_json(read_file_limited(source_dir() + "/tests/data/redteam/C1_33_keyed_nodes_t_i_free.json"), api::Options{});
    CHECK(m["segments"].size() == 32);
}
