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
