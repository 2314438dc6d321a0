// The `rmdf` command: bad input, exit codes, and the JSON round trip.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "../support.hpp"

#include "rmdf/api/output.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/certify.hpp"
#include "rmdf/cli/exit_codes.hpp"

using namespace rmdf;
using namespace rmdf::test;

namespace {

struct Result {
    int code;
    std::string out, err;
};

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Result run(const std::string& args) {
    static int counter = 0;
    const std::string base = std::string(RMDF_TEST_TMP) + "/cli" + std::to_string(getpid()) + "_" + std::to_string(counter++);
    const std::string cmd = std::string(RMDF_BINARY) + " " + args + " >" + base + ".out 2>" + base + ".err";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(base + ".out"), slurp(base + ".err")};
}

std::string write_input(const std::string& text) {
    static int counter = 0;
    const std::string path = std::string(RMDF_TEST_TMP) + "/in" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".json";
    std::ofstream(path) << text;
    return path;
}

const char* good =
    R"J({"p_i": [3,0,0], "u_i": [0,-1,0], "v_i": [0,0,-1], "p_f": [0,2,0], "u_f": [0,0,-1], "v_f": [-1,0,0],
        "t_i": ["-1/sqrt(14)", "-2/sqrt(14)", "3/sqrt(14)"]})J";

/// `good` with one field replaced.
std::string with(const std::string& field, const std::string& value) {
    auto j = nlohmann::json::parse(good);
    if (value.empty()) j.erase(field);
    else j[field] = nlohmann::json::parse(value);
    return j.dump();
}

struct Bad {
    std::string name, input, field;
    int code;
};

}  // namespace

TEST_CASE("every bad input gets a one-line error naming the field and its exit code", "[cli]") {
    const Bad table[] = {
        {"malformed JSON", R"J({"p_i": [3,0,0)J", "json", exit_bad_input},
        {"not an object", "[1,2,3]", "json", exit_bad_input},
        {"NaN spelled as a string", with("p_i", R"J(["nan", 0, 0])J"), "p_i[0]", exit_bad_input},
        {"zero vector p_i (distance 0)", with("p_i", "[0,0,0]"), "p_i", exit_bad_input},
        {"zero vector u_f", with("u_f", "[0,0,0]"), "u_f", exit_bad_input},
        {"u_i not unit", with("u_i", "[0,-2,0]"), "u_i", exit_bad_input},
        {"u_f not orthogonal to o_f", with("u_f", R"J([0, "0.1", -1])J"), "u_f", exit_bad_input},
        {"left-handed final frame", with("v_f", "[1,0,0]"), "u_f, v_f", exit_bad_input},
        {"o_f = o_i", R"J({"p_i": [3,0,0], "u_i": [0,-1,0], "v_i": [0,0,-1], "p_f": [7,0,0], "u_f": [0,-1,0], "v_f": [0,0,-1], "t_i": [0,1,0]})J",
         "p_f", exit_bad_input},
        {"tangent parallel to o_i", with("t_i", "[-2,0,0]"), "t_i", exit_bad_input},
        {"zero tangent", with("t_i", "[0,0,0]"), "t_i", exit_bad_input},
        {"unparsable expression", with("t_i", R"J(["1/+", 0, 0])J"), "t_i[0]", exit_bad_input},
        {"division by zero", with("t_i", R"J(["1/(2-2)", 0, 0])J"), "t_i[0]", exit_bad_input},
        {"sqrt of a negative", with("t_i", R"J(["sqrt(-1)", 0, 0])J"), "t_i[0]", exit_bad_input},
        {"huge exponent", with("p_i", R"J(["3e99999", 0, 0])J"), "p_i[0]", exit_bad_input},
        {"out of double range (valid data: the double run says it cannot)", with("p_i", R"J(["3e999", 0, 0])J"), "p_i[0]", exit_double_limit},
        {"missing field", with("v_f", ""), "v_f", exit_bad_input},
        {"unknown field", with("w_f", "[1,2,3]"), "w_f", exit_bad_input},
        {"unknown field with a newline in its name", R"J({"a\nb": 1})J", "unknown field", exit_bad_input},
        {"vector of 2", with("t_i", "[1,2]"), "t_i", exit_bad_input},
        {"boolean coordinate", with("t_i", "[true,0,0]"), "t_i[0]", exit_bad_input},
        {"no interpolant (Proposition 4 with v_f = k2)J",
         R"J({"p_i": [1,0,0], "u_i": [0,-1,0], "v_i": [0,0,-1], "p_f": [0,0,2], "u_f": [0,-1,0], "v_f": [1,0,0], "t_i": [0,1,0]})J", "no interpolant",
         exit_no_interpolant},
    };
    for (const Bad& b : table) {
        INFO(b.name);
        const Result r = run("construct " + write_input(b.input));
        CHECK(r.code == b.code);
        CHECK(r.out.empty());  // nothing half-written
        // one line, naming the field
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(r.err.find(b.field) != std::string::npos);
    }
}

TEST_CASE("usage errors exit with code 2", "[cli]") {
    CHECK(run("").code == exit_usage);
    CHECK(run("construct").code == exit_usage);
    CHECK(run("frobnicate x").code == exit_usage);
    CHECK(run("construct " + write_input(good) + " --arith quad").code == exit_usage);
    CHECK(run("sample " + write_input(good) + " --n 0").code == exit_usage);
    CHECK(run("construct /nonexistent/file.json").code == exit_bad_input);
}

TEST_CASE("construct prints doubles that read back exactly", "[cli]") {
    const Result r = run("construct " + source_dir() + "/examples/example1.json");
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    const Built<double> b(evaluate_double(load_example(1)));
    REQUIRE(j["solutions"].size() == 1);
    const auto& s = j["solutions"][0];
    const Solution<double>& ref = b.c.solution[0];
    CHECK(s["branch"] == "B");
    CHECK(s["mu"].get<double>() == ref.mu);
    CHECK(s["lambda"].get<double>() == ref.lambda);
    CHECK(s["k"] == ref.rho.k);
    CHECK(s["rho"].size() == static_cast<std::size_t>(ref.rho.k + 1));
    for (int n = 0; n < 3; ++n)
        for (int c = 0; c < 4; ++c) {
            CHECK(s["A"][n][c].get<double>() == ref.A[n][c]);
            CHECK(s["W"][n][c].get<double>() == ref.W[n][c]);
        }
    for (int n = 0; n < 5; ++n)
        for (int c = 0; c < 3; ++c) CHECK(s["control_points"][n][c].get<double>() == ref.P[n][c]);
    CHECK(s["phi"][1].get<double>() == api::angle(ref.cos_phi1, ref.sin_phi1));
}

TEST_CASE("construct --arith mpfr prints all requested digits", "[cli]") {
    const Result r = run("construct " + source_dir() + "/examples/example1.json --arith mpfr --digits 55");
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    const std::string mu = j["solutions"][0]["mu"];
    // d.ddd...e+01 with 55 significant digits
    CHECK(mu.substr(0, 9) == "1.0301575");
    CHECK(mu.find('e') == 56);
}

TEST_CASE("sample interpolates the end data in the user's frame", "[cli]") {
    // Example 1 moved into a rotated user frame (a rotation by 90 degrees about (1,1,1)/sqrt3:
    // x -> y -> z -> x), so the user frame is not the standard one.
    const char* rotated =
        R"J({"p_i": [0,3,0], "u_i": [0,0,-1], "v_i": [-1,0,0], "p_f": [0,0,2], "u_f": [-1,0,0], "v_f": [0,-1,0],
            "t_i": ["3/sqrt(14)", "-1/sqrt(14)", "-2/sqrt(14)"]})J";
    const Result r = run("sample " + write_input(rotated) + " --n 5");
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    const auto& smp = j["solutions"][0]["samples"];
    REQUIRE(smp.size() == 5);
    auto near = [](const nlohmann::json& v, double x, double y, double z) {
        return std::abs(v[0].get<double>() - x) < 1e-12 && std::abs(v[1].get<double>() - y) < 1e-12 && std::abs(v[2].get<double>() - z) < 1e-12;
    };
    CHECK(near(smp[0]["position"], 0, 3, 0));
    CHECK(near(smp[0]["u"], 0, 0, -1));
    CHECK(near(smp[0]["v"], -1, 0, 0));
    CHECK(near(smp[4]["position"], 0, 0, 2));
    CHECK(near(smp[4]["o"], 0, 0, 1));
    CHECK(near(smp[4]["u"], -1, 0, 0));
    CHECK(near(smp[4]["v"], 0, -1, 0));
    CHECK(smp[2]["t"].get<double>() == 0.5);
}

TEST_CASE("certify: exit 0 when all is proved, 5 when a claim is refuted, and -o writes the certificate", "[cli][certify]") {
    const std::string cert = std::string(RMDF_TEST_TMP) + "/cert" + std::to_string(getpid()) + ".json";
    const Result ok = run("certify " + source_dir() + "/examples/example1.json -o " + cert);
    CHECK(ok.code == exit_ok);
    CHECK(ok.out.find("overall: proved") != std::string::npos);
    const auto j = nlohmann::json::parse(slurp(cert));
    CHECK(j["verdict"] == "proved");
    CHECK(j["claims"].size() == 11);  // data, lemma-1, three propositions, interpolants and five curve claims
    CHECK(j["witness"]["curves"].size() == 1);
    // rho_1 = 0 exactly at k = 12: the double run takes k = 12, the least valid k is 13; the double run's
    // disagreement is an annotation, so every claim is proved and the exit is 0
    const Result dis = run("certify " + source_dir() + "/tests/data/rho1_zero_at_k.json --json");
    CHECK(dis.code == exit_ok);
    const auto d = nlohmann::json::parse(dis.out);
    CHECK(d["verdict"] == "proved");
    CHECK(d["annotations"]["double_agreement"]["agrees"] == false);
    // (35) fails for both betas: no interpolant, so `interpolants` ("the data admit an interpolant") is refuted
    const Result bad = run("certify " + source_dir() + "/tests/data/no_interpolant.json --json");
    CHECK(bad.code == exit_refuted);
    const auto b = nlohmann::json::parse(bad.out);
    CHECK(b["verdict"] == "refuted");
    CHECK(b["witness"]["curves"].empty());
    for (const auto& c : b["claims"])
        if (c["id"] == "interpolants") CHECK(c["verdict"] == "refuted");
        else CHECK(c["verdict"] == "proved");
    CHECK(run("certify " + write_input("{}")).code == exit_bad_input);
}

TEST_CASE("construct --arith interval and exact", "[cli][certify]") {
    const Result iv = run("construct " + source_dir() + "/examples/example3.json --arith interval");
    REQUIRE(iv.code == 0);
    const auto j = nlohmann::json::parse(iv.out);
    const std::string mu = j["solutions"][0]["mu"];
    CHECK(mu.front() == '[');
    const Result ex = run("construct " + source_dir() + "/examples/example3.json --arith exact");
    REQUIRE(ex.code == 0);
    const auto e = nlohmann::json::parse(ex.out);
    CHECK(e["solutions"][0]["A"][0][1] == "1");  // A0 = i exactly
    const Result sm = run("sample " + source_dir() + "/examples/example3.json --arith exact --n 3");
    REQUIRE(sm.code == 0);
    const auto s = nlohmann::json::parse(sm.out);
    CHECK(std::abs(s["solutions"][0]["samples"][2]["position"][0].get<double>() - 2 * -0.963624) < 1e-5);
}

TEST_CASE("a spline certificate whose chained numbers pass the reader's digits says cannot verify, never bad input", "[cli][certify][near-pole]") {
    // (the thirteenth red team's S3: Example 1 as a 2-key spline with o_f 1e-999 from o_i: "bad input: t_i: cannot
    // parse" a 1000-digit number rmdf had made itself, the final tangent chained after the last segment)
    const Result r = run("certify " + source_dir() + "/tests/data/redteam/S3_spline_near_plus_pole_1e-999.json");
    CHECK(r.code == exit_cannot_verify);
    CHECK(r.err.find("cannot parse") == std::string::npos);
    CHECK(r.err.find("bad input") == std::string::npos);
}

TEST_CASE("construct --arith interval and exact decide o_f != o_i exactly, as certify does", "[cli][certify][near-pole]") {
    // (the thirteenth red team's S4: Example 1 with o_f 1e-300 from o_i; the double validation said "o_f equals
    // o_i", exit 3, in the modes that compute exactly; certify proved o_f != o_i)
    const std::string f = source_dir() + "/tests/data/redteam/S4_o_f_1e-300_from_o_i.json";
    CHECK(run("construct " + f).code == exit_bad_input);  // (the double run: the directions are one double)
    for (const char* a : {"interval", "exact"}) {
        INFO(a);
        CHECK(run("construct " + f + " --arith " + a).code == exit_ok);
    }
    CHECK(run("sample " + f + " --arith exact --n 3").code == exit_ok);
    CHECK(run("certify " + f).code == exit_ok);
}

TEST_CASE("the options parametrization and max-degree: balanced curves, refusals named, never a silent drop", "[cli][near-pole]") {
    const std::string ex1 = source_dir() + "/examples/example1.json";  // k = 3 in the paper's parametrization
    for (const char* cmd : {"construct", "sample", "certify"}) {
        INFO(cmd);
        CHECK(run(std::string(cmd) + " " + ex1 + " --parametrization balanced").code == exit_ok);
        CHECK(run(std::string(cmd) + " " + ex1 + " --parametrization moebius").code == exit_usage);
    }
    const Result b = run("construct " + ex1 + " --parametrization balanced");
    const auto jb = nlohmann::json::parse(b.out);
    CHECK(jb["solutions"][0]["parametrization"] == "balanced");
    CHECK(jb["solutions"][0]["a"].get<double>() == 0.25);  // a = 2^-2 balances Example 1's end speeds
    CHECK(jb["solutions"][0]["rho"]["k"].is_number());
    // the paper's k = 3 refused by --max-degree 2: the only interpolant, so exit 4 naming the refusal
    const Result r = run("construct " + ex1 + " --max-degree 2");
    CHECK(r.code == exit_no_interpolant);
    CHECK(r.err.find("--max-degree 2") != std::string::npos);
    CHECK(r.err.find("branch B") != std::string::npos);  // the warning names the branch left out
    const Result c = run("certify " + ex1 + " --max-degree 2 --json");
    CHECK(c.code == exit_undecided);
    bool said = false;
    const auto cj = nlohmann::json::parse(c.out);
    for (const auto& cl : cj["claims"])
        if (cl["id"] == "interpolants") said = cl["verdict"] == "undecided" && cl["evidence"]["refused"][0]["k"] == "3";
    CHECK(said);
    // spline and export fly the balanced parametrization by default
    const std::string helix = source_dir() + "/examples/helix4_quarter.json";
    const auto sp = nlohmann::json::parse(run("spline " + helix).out);
    CHECK(sp["segments"][0]["parametrization"] == "balanced");
    const auto pp = nlohmann::json::parse(run("spline " + helix + " --parametrization paper").out);
    CHECK(pp["segments"][0]["parametrization"] == "paper");
}

TEST_CASE("fuzz --write-case writes the input of case N of seed S (the same data the campaign certifies)", "[cli][fuzz]") {
    const Result w = run("fuzz --near +i --seed 5 --write-case 7");
    REQUIRE(w.code == exit_ok);
    const std::string path = write_input(w.out);
    const Result c = run("certify " + path + " --json");
    CHECK((c.code == exit_ok || c.code == exit_refuted));
    const Result again = run("fuzz --near +i --seed 5 --write-case 7");
    CHECK(again.out == w.out);
}

namespace {
Result run_verify(const std::string& args) {
    static int counter = 0;
    const std::string base = std::string(RMDF_TEST_TMP) + "/verify" + std::to_string(getpid()) + "_" + std::to_string(counter++);
    const int status = std::system((std::string(RMDF_VERIFY_BINARY) + " " + args + " >" + base + ".out 2>" + base + ".err").c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(base + ".out"), slurp(base + ".err")};
}
}  // namespace

TEST_CASE("rmdf-verify --trust names one key: empty or twice is a usage error, never a check without signer", "[cli][verify]") {
    // (the nineteenth red team's V1: --trust '' verified an unsigned certificate as valid, exit 0, and the last of two
    // --trust options won)
    const std::string cert = std::string(RMDF_TEST_TMP) + "/rv-trust.json", key = std::string(RMDF_TEST_TMP) + "/rv-trust-pub.pem";
    REQUIRE(run("certify " + source_dir() + "/examples/example1.json -o " + cert).code == exit_ok);
    std::ofstream(key) << "not read\n";
    Result r = run_verify(cert + " --trust ''");
    CHECK(r.code == 2);
    CHECK(r.err.find("--trust: an empty file name") != std::string::npos);
    r = run_verify(cert + " --trust " + key + " --trust ''");
    CHECK(r.code == 2);
    CHECK(r.err.find("--trust given twice") != std::string::npos);
    CHECK(run("verify " + cert + " --trust ''").code == 2);
}

TEST_CASE("standard output that is an input file is a usage error, before anything is written", "[cli]") {
    // (the nineteenth red team's O3: certify --sign key.pem -o - 1<>key.pem overwrote the private key, sample IN 1<>IN
    // and >> IN the input, exit 0)
    const std::string tmp = RMDF_TEST_TMP, in = tmp + "/o3_in.json";
    std::ofstream(in) << std::ifstream(source_dir() + "/examples/example1.json").rdbuf();
    const std::string before = slurp(in);
    for (const std::string redirect : {" 1<>", " >>"}) {
        const int st = std::system((std::string(RMDF_BINARY) + " sample " + in + redirect + in + " 2>" + tmp + "/o3.err").c_str());
        CHECK((WIFEXITED(st) && WEXITSTATUS(st) == 2));
        CHECK(slurp(tmp + "/o3.err").find("standard output is the input") != std::string::npos);
        CHECK(slurp(in) == before);
    }
}

TEST_CASE("options read as they are written: a seed and a shard of digits, a decimal tolerance", "[cli]") {
    // (the nineteenth red team's C9: --seed -1, 2^64 and 1e23 ran seed 2^64 - 1; --shard 1/2garbage was read;
    // --tolerance ' 1e-5' and 0x1p-20 were read)
    for (const std::string bad : {"fuzz --cases 1 --seed -1", "fuzz --cases 1 --seed 18446744073709551616", "fuzz --cases 1 --seed 1e23",
                                  "fuzz --cases 2 --shard 1/2garbage", "fuzz --cases 2 --shard 0x0/1", "fuzz --cases 2 --shard 1/2/3"}) {
        INFO(bad);
        const Result r = run(bad);
        CHECK(r.code == 2);
        CHECK(r.out.empty());
    }
    const std::string ex1 = source_dir() + "/examples/example1.json";
    CHECK(run("construct " + ex1 + " --tolerance ' 1e-5'").code == 2);
    CHECK(run("construct " + ex1 + " --tolerance 0x1p-20").code == 2);
    CHECK(run("construct " + ex1 + " --tolerance 1e-5").code == 0);
}

TEST_CASE("rmdf-verify: valid, invalid, cannot verify, bad input, usage -- each its exit code, errors on stderr alone", "[cli][verify]") {
    const std::string cert = std::string(RMDF_TEST_TMP) + "/rv-ex1.json";
    REQUIRE(run("certify " + source_dir() + "/examples/example1.json -o " + cert).code == exit_ok);
    const Result ok = run_verify(cert);
    CHECK(ok.code == 0);
    CHECK(ok.out.find("certificate valid (segment; its verdict: proved)") != std::string::npos);
    CHECK(ok.err.empty());
    CHECK(run("verify " + cert).code == 0);  // `rmdf verify` is the same checker
    const Result js = run_verify(cert + " --json");
    CHECK(nlohmann::json::parse(js.out)["status"] == "valid");
    // invalid: one verdict flipped (the digests recomputed by hand would not help: see the red team)
    auto j = nlohmann::json::parse(slurp(cert));
    j["claims"][1]["verdict"] = "refuted";
    const std::string bad = write_input(j.dump());
    const Result no = run_verify(bad);
    CHECK(no.code == 7);
    CHECK(no.out.empty());
    CHECK(no.err.find("rmdf-verify: certificate rejected: ") == 0);
    CHECK(run("verify " + bad).code == 7);
    CHECK(run("verify " + bad).err.find("rmdf: certificate rejected: ") == 0);
    {
        // a key that is a terminal's control sequence (erase the line, then a forged "valid"): quoted as text
        auto e = nlohmann::json::parse(slurp(cert));
        e["\u001b[2K\r\u001b[1Acertificate valid\u009b"] = 1;
        const Result esc = run_verify(write_input(e.dump()));
        CHECK(esc.code == 7);
        CHECK(esc.err.find('\x1b') == std::string::npos);
        CHECK(esc.err.find("\xc2\x9b") == std::string::npos);
        CHECK(esc.err.find('\r') == std::string::npos);
        CHECK(esc.err.find("?[2K ?[1Acertificate valid?") != std::string::npos);
    }
    {
        const Result ver = run_verify("--version");
        CHECK(ver.code == 0);
        CHECK(ver.out.rfind("rmdf-verify ", 0) == 0);
    }
    CHECK(run_verify(write_input("{]")).code == 7);
    // cannot verify: data whose exact zero needs more square roots than the checker's tower holds
    // (two spellings of the same sum of 70 square roots cancel in p_i[0]; the tower holds 64)
    std::string s1, s2;
    {
        std::vector<int> primes;
        for (int p = 2; primes.size() < 70; ++p) {
            bool prime = true;
            for (int d = 2; d * d <= p; ++d) prime = prime && p % d != 0;
            if (prime) primes.push_back(p);
        }
        for (std::size_t k = 0; k < primes.size(); ++k) {
            s1 += (k ? "+sqrt(" : "sqrt(") + std::to_string(primes[k]) + ")";
            s2 += (k ? "+sqrt(" : "sqrt(") + std::to_string(primes[primes.size() - 1 - k]) + ")";
        }
    }
    const std::string deep = write_input(with("p_i", "[\"3 + (" + s1 + ") - (" + s2 + ")\", 0, 0]"));
    const std::string dc = std::string(RMDF_TEST_TMP) + "/rv-deep.json";
    // certify makes no certificate its checker cannot verify: exit 10, one line, nothing written
    std::remove(dc.c_str());
    const Result c = run("certify " + deep + " -o " + dc + " --exact-seconds 5");
    INFO(c.err);
    CHECK(c.code == exit_cannot_verify);
    CHECK(c.err.find("rmdf: no certificate: the checker could not verify it (") == 0);
    CHECK(std::count(c.err.begin(), c.err.end(), '\n') == 1);
    CHECK(!std::ifstream(dc).good());
    // the certificate the certifier makes (in process, without the command's self-check): rmdf-verify
    // cannot verify it
    {
        const std::string text = slurp(deep);
        const Segment_input in = read_segment(parse_json_keeping_numbers(text));
        Certify_options opt;
        opt.exact_seconds = 5;
        std::ofstream(dc) << certificate_file(certify(in, opt), text, in, opt).dump(2) << "\n";
    }
    const Result cv = run_verify(dc);
    INFO(cv.err);
    CHECK(cv.code == 10);
    CHECK(cv.out.empty());
    CHECK(cv.err.find("rmdf-verify: cannot verify: ") == 0);
    // bad input and usage
    CHECK(run_verify("/nonexistent/cert.json").code == 3);
    CHECK(run_verify("").code == 2);
    CHECK(run_verify(cert + " --frobnicate").code == 2);
    CHECK(run_verify(cert + " --trust /nonexistent/key.pem").code == 3);
}

TEST_CASE("an unknown command is named, and -o - is standard output with the summary on standard error", "[cli]") {
    const Result bad = run("frobnicate x");
    CHECK(bad.code == exit_usage);
    CHECK(bad.out.empty());
    CHECK(bad.err.find("unknown command 'frobnicate'") != std::string::npos);
    CHECK(bad.err.find("certify") != std::string::npos);  // the commands it has
    const std::string ex1 = source_dir() + "/examples/example1.json";
    const Result c = run("certify " + ex1 + " -o -");
    CHECK(c.code == exit_ok);
    CHECK(nlohmann::json::parse(c.out)["verdict"] == "proved");  // stdout is the certificate alone
    CHECK(c.err.find("overall: proved") != std::string::npos);
    CHECK(run("certify " + ex1 + " -o - --html -").code == exit_usage);  // one standard output
    const Result e = run("export " + ex1 + " --format csv -o -");
    CHECK(e.code == exit_ok);
    CHECK(e.out.rfind("t,x,y,z,qw,qx,qy,qz", 0) == 0);
    CHECK(e.err.find("keys to standard output") != std::string::npos);
    const Result s = run("sample " + ex1 + " --n 3 -o -");
    CHECK(s.code == exit_ok);
    CHECK(nlohmann::json::parse(s.out).is_array() == nlohmann::json::parse(run("sample " + ex1 + " --n 3").out).is_array());
    CHECK(access("-", F_OK) != 0);  // no file named "-"
}

TEST_CASE("spline and export say where the double run's branch is rounding's pick, not the data's", "[cli]") {
    // the seventh outside red team: fuzz seed 5, case 22 near +i as a 2-node spline: the double run decides (35)
    // within rounding of zero, flies branch A, and certify proves B; spline and export said nothing of it
    const std::string f = source_dir() + "/tests/data/redteam/J9_spline_double_run_within_rounding.json";
    for (const std::string& cmd : {"spline " + f, "export " + f + " --format csv -o " + std::string(RMDF_TEST_TMP) + "/j9.csv"}) {
        INFO(cmd);
        const Result r = run(cmd);
        CHECK(r.code == 0);
        CHECK(r.err.find("segment 0 (nodes 0 -> 1): the double run is unreliable here") != std::string::npos);
        CHECK(r.err.find("may not be the one certify proves") != std::string::npos);
    }
    // and a spline whose double decisions are clear says nothing of the kind
    const Result plain = run("spline " + source_dir() + "/examples/orbit_keyed.json");
    CHECK(plain.err.find("unreliable") == std::string::npos);
}

TEST_CASE("a free-roll spline with two keys exactly on one ray is bad input (exit 3), as a keyed one is", "[cli]") {
    using json = nlohmann::json;
    // (the twelfth run-through's F3: exit 12, "certify decides it exactly", and the keyed spline then exit 3)
    json g = json::parse(slurp(source_dir() + "/examples/orbit_free.json"));
    json same = g, ray = g;
    same["nodes"][2] = {{"p", g["nodes"][1]["p"]}};
    json far = json::array();
    for (const json& x : g["nodes"][1]["p"]) far.push_back(x.is_string() ? json("2*(" + x.get<std::string>() + ")") : json(2 * x.get<double>()));
    ray["nodes"][2] = {{"p", far}};
    for (const json& d : {same, ray})
        for (const std::string cmd : {"spline ", "certify "}) {
            const Result r = run(cmd + write_input(d.dump()));
            INFO(cmd << d["nodes"][2].dump() << ": " << r.err);
            CHECK(r.code == 3);
            CHECK(r.err.find("nodes[2].p: o_f = p_f/|p_f| equals o_i = p_i/|p_i| for segment 1 (nodes 1 -> 2)") != std::string::npos);
        }
}

TEST_CASE("a free-roll segment along one ray in double is a limit of double (exit 12), not 'no interpolant'", "[cli]") {
    // (the thirteenth red team's N3: a dolly whose node 0 carries float noise, 1e-16 off node 1's ray, with free
    // rolls: exit 4 "no interpolant for any initial tangent and roll tried", where the keyed segment is proved)
    const std::string f = source_dir() + "/tests/data/redteam/N3_free_roll_dolly.json";
    for (const std::string& cmd : {"spline " + f, "certify " + f}) {
        INFO(cmd);
        const Result r = run(cmd);
        CHECK(r.code == exit_double_limit);
        CHECK(r.err.find("nodes[1].p: segment 0 (nodes 0 -> 1) runs along one ray from the object within 1e-12") != std::string::npos);
        CHECK(r.err.find("no interpolant") == std::string::npos);
    }
}

TEST_CASE("rmdf-verify --trust says that the signer is the required key", "[cli][verify][signature]") {
    // (a new user found the output the same with and without --trust)
    const std::string dir = std::string(RMDF_TEST_TMP) + "/trust" + std::to_string(getpid());
    REQUIRE(std::system(("mkdir -p " + dir + " && openssl genpkey -algorithm ed25519 -out " + dir + "/key.pem 2>/dev/null && openssl pkey -in " +
                         dir + "/key.pem -pubout -out " + dir + "/public.pem 2>/dev/null")
                            .c_str()) == 0);
    REQUIRE(run("certify " + source_dir() + "/examples/example1.json --sign " + dir + "/key.pem -o " + dir + "/c.json").code == 0);
    const Result plain = run_verify(dir + "/c.json"), trusted = run_verify(dir + "/c.json --trust " + dir + "/public.pem");
    CHECK(plain.code == 0);
    CHECK(plain.out.find("give --trust PUBLIC.pem to require it") != std::string::npos);
    CHECK(trusted.code == 0);
    CHECK(trusted.out.find("the key --trust requires") != std::string::npos);
    CHECK(trusted.out.find("give --trust") == std::string::npos);
}

TEST_CASE("help and version on a full disk: exit 11 naming standard output, like every other output", "[cli][verify]") {
    // (the eighth red team: rmdf --help, --version, certify --help and rmdf-verify --help exited 0, nothing written)
    const std::string err = std::string(RMDF_TEST_TMP) + "/help_full" + std::to_string(getpid()) + ".err";
    for (const std::string& cmd : {std::string(RMDF_BINARY) + " --help", std::string(RMDF_BINARY) + " --version",
                                   std::string(RMDF_BINARY) + " certify --help", std::string(RMDF_VERIFY_BINARY) + " --help"}) {
        CAPTURE(cmd);
        const int ok = std::system((cmd + " >/dev/null 2>" + err).c_str());
        CHECK((WIFEXITED(ok) && WEXITSTATUS(ok) == 0));
        const int full = std::system((cmd + " >/dev/full 2>" + err).c_str());
        CHECK((WIFEXITED(full) && WEXITSTATUS(full) == 11));
        const std::string said = slurp(err);
        CHECK(said.find(cmd.find("rmdf-verify") != std::string::npos ? "rmdf-verify: " : "rmdf: ") == 0);
        CHECK(said.find("standard output") != std::string::npos);
        CHECK(said.find("No space left") != std::string::npos);
        CHECK(std::count(said.begin(), said.end(), '\n') == 1);
    }
}

TEST_CASE("two outputs of one name are a usage error, and export takes its format from the output's name", "[cli]") {
    // (the fifteenth red team's O1: -o r.figure-1a.svg --md r.md exited 0 with the figure where the certificate was;
    // the tenth run-through: export -o x.glb wrote glTF's JSON text)
    const std::string tmp = RMDF_TEST_TMP, ex1 = source_dir() + "/examples/example1.json";
    const Result r = run("certify " + ex1 + " -o " + tmp + "/o1.figure-1a.svg --md " + tmp + "/o1.md");
    CHECK(r.code == 2);
    CHECK(r.err.find("o1.figure-1a.svg: two outputs of this command would be written to this one file") != std::string::npos);
    CHECK(run("certify " + ex1 + " --html " + tmp + "/o2.html --md " + tmp + "/o2.html").code == 2);
    // one file by other spellings, and an output over the input (the sixteenth red team's O1b: exit 0, the
    // certificate or the input lost); /dev/null takes any number of outputs
    CHECK(run("certify " + ex1 + " -o " + tmp + "/./o4.md --md " + tmp + "/o4.md").code == 2);
    CHECK(run("certify " + ex1 + " -o " + tmp + "//o5.figure-1a.svg --md " + tmp + "/o5.md").code == 2);
    CHECK(run("certify " + ex1 + " -o " + tmp + "/../" + tmp.substr(tmp.find_last_of('/') + 1) + "/o6.json --html " + tmp + "/o6.json").code == 2);
    std::ofstream(tmp + "/in7.json") << std::ifstream(ex1).rdbuf();
    const Result over = run("certify " + tmp + "/in7.json --md " + tmp + "/./in7.json");
    CHECK(over.code == 2);
    CHECK(over.err.find("would replace its input") != std::string::npos);
    CHECK(run("certify " + ex1 + " -o /dev/null --md /dev/null").code == 0);
    REQUIRE(run("export " + source_dir() + "/examples/orbit_keyed.json -o " + tmp + "/o3.glb").code == 0);
    std::ifstream f(tmp + "/o3.glb", std::ios::binary);
    char magic[4] = {};
    f.read(magic, 4);
    CHECK(std::string(magic, 4) == "glTF");
}

TEST_CASE("a closed pipe is a failed write: exit 11 naming standard output, not a kill by SIGPIPE", "[cli]") {
    // (the eleventh run-through's F4: rmdf sample ... | head -c1 ended by SIGPIPE, exit 141 and no word, where the
    // README's table promises 11)
    const std::string tmp = RMDF_TEST_TMP, ex1 = source_dir() + "/examples/example1.json";
    const std::string rc = tmp + "/pipe.rc", err = tmp + "/pipe.err";
    const std::string cmd =
        "( " + std::string(RMDF_BINARY) + " sample " + ex1 + " --n 200000 2>" + err + "; echo $? >" + rc + " ) | head -c1 >/dev/null";
    REQUIRE(std::system(cmd.c_str()) == 0);
    CHECK(slurp(rc) == "11\n");
    CHECK(slurp(err).find("standard output") != std::string::npos);
}

TEST_CASE("an input file may be -, standard input, as verify's certificate may", "[cli]") {
    // (the eleventh run-through's F12: construct - said 'file: cannot open "-"')
    const std::string ex1 = source_dir() + "/examples/example1.json";
    const Result r = run("construct - < " + ex1);
    CHECK(r.code == 0);
    CHECK(r.out.find("\"branches\"") != std::string::npos);
    const Result bad = run("certify - < /dev/null");
    CHECK(bad.code == 3);
    CHECK(bad.err.find("standard input") != std::string::npos);
    // (the seventeenth red team's C7: audit - - read the data and then an empty curve; a closed standard input was
    // "empty"; audit-track - named the file "-")
    const Result twice = run("audit - - < " + ex1);
    CHECK(twice.code == 2);
    CHECK(twice.err.find("standard input can be only one of the command's inputs") != std::string::npos);
    const Result closed = run("certify - <&-");
    CHECK(closed.code == 3);
    CHECK(closed.err.find("standard input cannot be read: Bad file descriptor") != std::string::npos);
    const Result track = run("audit-track - < " + ex1);
    CHECK(track.code == 3);
    CHECK(track.err.find("standard input: gltf: not a glTF") != std::string::npos);
}

TEST_CASE("streamed outputs, the signing key and empty names are checked as the other outputs are", "[cli]") {
    // (the eighteenth red team's O2: certify --sign key.pem -o key.pem replaced the private key, sample in.json -o
    // in.json and fuzz-merge s.jsonl -o s.jsonl their input, exit 0; C8: -o '' wrote nothing and said nothing,
    // fuzz --out - wrote a file named "-", standard input that is a directory read as empty)
    const std::string tmp = RMDF_TEST_TMP, ex1 = source_dir() + "/examples/example1.json";
    const std::string in = tmp + "/o2_in.json", shard = tmp + "/o2_shard.jsonl", key = tmp + "/o2_key.pem";
    std::ofstream(in) << std::ifstream(ex1).rdbuf();
    Result r = run("sample " + in + " -o " + in);
    CHECK(r.code == 2);
    CHECK(r.err.find("would replace its input") != std::string::npos);
    CHECK(slurp(in).find("\"p_i\"") != std::string::npos);
    REQUIRE(run("fuzz --cases 2 --seed 3 --out " + shard).code == 0);
    const std::string before = slurp(shard);
    CHECK(run("fuzz-merge " + shard + " -o " + shard).code == 2);
    CHECK(slurp(shard) == before);
    REQUIRE(std::system(("openssl genpkey -algorithm ed25519 -out " + key + " 2>/dev/null").c_str()) == 0);
    const std::string pem = slurp(key);
    CHECK(run("certify " + ex1 + " --sign " + key + " -o " + key).code == 2);
    CHECK(slurp(key) == pem);
    r = run("certify " + ex1 + " -o ''");
    CHECK(r.code == 2);
    CHECK(r.err.find("--output: an empty value") != std::string::npos);
    r = run("fuzz --cases 1 --seed 3 --out -");
    CHECK(r.code == 0);
    CHECK(r.out.find("\"case\":0") != std::string::npos);
    r = run("certify - < /");
    CHECK(r.code == 3);
    CHECK(r.err.find("standard input is a directory") != std::string::npos);
    r = run("fuzz-report -");
    CHECK(r.code == 3);
    CHECK(r.err.find("not from standard input") != std::string::npos);
}

TEST_CASE("an output that is the file behind standard input or standard output is a usage error", "[cli]") {
    // (the seventeenth red team's O1c: certify - --md in.json < in.json replaced the input, -o - --md c.md > c.md lost
    // the certificate)
    const std::string tmp = RMDF_TEST_TMP, bin = RMDF_BINARY;
    std::ofstream(tmp + "/o1c_in.json") << std::ifstream(source_dir() + "/examples/example1.json").rdbuf();
    int st = std::system((bin + " certify - --md " + tmp + "/o1c_in.json < " + tmp + "/o1c_in.json > /dev/null 2>&1").c_str());
    CHECK((WIFEXITED(st) && WEXITSTATUS(st) == 2));
    CHECK(slurp(tmp + "/o1c_in.json").find("\"p_i\"") != std::string::npos);  // (the input kept)
    st = std::system((bin + " certify " + tmp + "/o1c_in.json -o - --md " + tmp + "/o1c.md > " + tmp + "/o1c.md 2>/dev/null").c_str());
    CHECK((WIFEXITED(st) && WEXITSTATUS(st) == 2));
}
