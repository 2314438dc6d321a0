// Hostile inputs against the checker's and the certifier's resources: small files that ask for
// exact work without end (a least degree k of tens of thousands of digits, values within 1e-340 of
// zero in a tower of 16 to 62 nested square roots, many generators of long digits).  Each runs as
// its own process under 1 GB of address space and a limit of 5 s of CPU (docs/trusted-base.md states
// the budgets): it must end within both, with a documented exit code -- valid, rejected, bad input
// or "cannot verify" (10), never a crash, a kill or a timeout.
#include <cstdio>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <fstream>
#include <functional>

#include "redteam.hpp"
#include "../support.hpp"
#include "certificates.hpp"

#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/certify.hpp"
#include "rmdf/verify/verify.hpp"
#include "rmdf/api/api.hpp"
#include "rmdf/api/motion.hpp"

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;

namespace {

/// 2 + sqrt(2 + ... sqrt(2 + 3)) with n square roots, and its value to 400 digits (a decimal that
/// differs from it by about 1e-340: the filter's 320 digits cannot tell them apart).
std::string nested(int n) {
    std::string s = "3";
    for (int k = 0; k < n; ++k) s = "sqrt(2+" + s + ")";
    return s;
}
std::string decimal_of(const std::string& expr) {
    const Interval_precision prec(420);
    const Expr e = Expr::parse(expr, "x");
    const Mpfr v = e.evaluate<Mpfr>([](const Expr_node& node) { return Mpfr(node.digits + "e" + std::to_string(node.exp10)); },
                                    [](const Mpfr& x) { return Mpfr(boost::multiprecision::sqrt(x)); }, [](const Mpfr& x) { return x == 0; }, "x");
    return v.str(340, std::ios_base::fixed).substr(0, 342);
}

json example1() { return json::parse(text_of("examples/example1.json")); }

/// The hostile inputs: name -> (segment JSON, tolerance text).
std::vector<std::tuple<std::string, json, std::string>> hostile_inputs() {
    std::vector<std::tuple<std::string, json, std::string>> out;
    for (int n : {2, 10, 19, 450}) {
        // t_i within 1e-(1000 n) of -o_i: c_i tiny, the least degree k of rho about 10^(1000 n)
        std::string eps = "1e-1000";
        for (int k = 1; k < n; ++k) eps += "*1e-1000";
        json d = example1();
        d["t_i"] = json::array({"-1", "-2*" + eps, "3*" + eps});
        out.emplace_back("t_i within 1e-" + std::to_string(1000 * n) + " of -o_i", d, "0.0");
    }
    for (int n : {16, 24, 40, 62}) {
        // |u_i|^2 - 1 about 1e-340 through n nested roots: undecided by every enclosure of the filter
        const std::string r = nested(n);
        json d = example1();
        d["u_i"] = json::array({"0", "-1-(" + r + "-" + decimal_of(r) + ")", "0"});
        out.emplace_back(std::to_string(n) + " nested square roots within 1e-340 of a decimal", d, "0.0");
    }
    {
        // valid data with 14 square roots of integers of 40 to 138 digits, exactly orthonormal frames
        // (tolerance 0: every frame check is an exact zero, in the tower of these roots)
        std::string N[14];
        for (int k = 0; k < 14; ++k) {
            N[k] = std::to_string(k + 1);
            while (N[k].size() < static_cast<std::size_t>(40 + 7 * k)) N[k] += std::to_string((3 * k + N[k].size()) % 10);
        }
        auto sum = [](const std::string& a, const std::string& b) { return mpz_class(mpz_class(a) + mpz_class(b)).get_str(); };
        const std::string a1 = "sqrt(" + N[0] + ")/sqrt(" + sum(N[0], N[1]) + ")", b1 = "sqrt(" + N[1] + ")/sqrt(" + sum(N[0], N[1]) + ")";
        const std::string a2 = "sqrt(" + N[2] + ")/sqrt(" + sum(N[2], N[3]) + ")", b2 = "sqrt(" + N[3] + ")/sqrt(" + sum(N[2], N[3]) + ")";
        json d = example1();
        d["u_i"] = json::array({"0", "-" + a1, "-" + b1});
        d["v_i"] = json::array({"0", b1, "-" + a1});
        d["u_f"] = json::array({"-" + b2, "0", "-" + a2});
        d["v_f"] = json::array({"-" + a2, "0", b2});
        d["t_i"] = json::array({"-1/sqrt(" + N[4] + ")", "-2/sqrt(" + N[5] + ")", "3/sqrt(" + N[6] + ")+sqrt(" + N[7] + ")/sqrt(" + N[8] + ")"});
        d["p_f"] = json::array(
            {"0", "2*sqrt(" + N[9] + ")*sqrt(" + N[10] + ")/sqrt(" + mpz_class(mpz_class(N[9]) * mpz_class(N[10])).get_str() + ")",
             "sqrt(" + N[11] + ")*sqrt(" + N[12] + ")-sqrt(" + mpz_class(mpz_class(N[11]) * mpz_class(N[12])).get_str() + ")+0*sqrt(" + N[13] + ")"});
        out.emplace_back("valid data over 14 roots of 40 to 138 digits, frames exact", d, "0.0");
    }
    {
        // 14 square roots of integers of 40 to 138 digits in the data, frames exact (tolerance 0)
        std::string g[14];
        for (int k = 0; k < 14; ++k) {
            g[k] = std::to_string(k + 2);
            while (g[k].size() < static_cast<std::size_t>(40 + 7 * k)) g[k] += std::to_string((7 * k + g[k].size()) % 10);
        }
        json d = example1();
        d["p_i"] = json::array({"3*sqrt(" + g[0] + ")/sqrt(" + g[0] + ")", "sqrt(" + g[1] + ")-sqrt(" + g[1] + ")", "0"});
        d["t_i"] = json::array({"-1+sqrt(" + g[2] + ")/sqrt(" + g[3] + ")-sqrt(" + g[2] + ")/sqrt(" + g[3] + ")",
                                "-2*sqrt(" + g[4] + ")/sqrt(" + g[5] + ")", "3*sqrt(" + g[6] + ")/sqrt(" + g[7] + ")"});
        d["p_f"] =
            json::array({"sqrt(" + g[8] + ")-sqrt(" + g[9] + ")+sqrt(" + g[9] + ")-sqrt(" + g[8] + ")", "2*sqrt(" + g[10] + ")/sqrt(" + g[10] + ")",
                         "sqrt(" + g[11] + ")*sqrt(" + g[12] + ")-sqrt(" + g[11] + ")*sqrt(" + g[12] + ")+0*sqrt(" + g[13] + ")"});
        out.emplace_back("14 generators of 40 to 138 digits", d, "0.0");
    }
    {
        // Examples 2 and 3 with p_i, p_f and t_i scaled by sums of k square roots of distinct primes, or by
        // n-deep nested roots: the directions, and with them the exact zeros (j2 . v_f = 0 and v_f = k2;
        // o_f . g_i = 0), stay.  The eleventh outside red team's N2 (each tower of the certifier and of its
        // self-check had a second of its own: 8.5 s); the twelfth's Q1 (the certifier's first tower spent the
        // run's budget, its construction then ran out where its checker did not: "internal error")
        const int primes[] = {2,  3,   5,   7,   11,  13,  17,  19,  23,  29,  31,  37,  41,  43,  47,  53,  59,  61,  67,  71,  73,  79,  83,  89,
                              97, 101, 103, 107, 109, 113, 127, 131, 137, 139, 149, 151, 157, 163, 167, 173, 179, 181, 191, 193, 197, 199, 211, 223};
        auto scaled = [&](const char* example, const std::function<std::string(int)>& scale, const std::string& name) {
            json d = json::parse(text_of(std::string("examples/") + example + ".json"));
            int field = 0;
            for (const char* f : {"p_i", "p_f", "t_i"}) {
                const std::string by = scale(field++);
                for (auto& c : d[f]) c = "(" + (c.is_string() ? c.get<std::string>() : c.dump()) + ")*" + by;
            }
            out.emplace_back(std::string(example) + " scaled by " + name, d, "1e-05");
        };
        for (const auto& [example, k] :
             std::vector<std::pair<const char*, int>>{{"example2", 5}, {"example2", 12}, {"example2", 16}, {"example3", 5}})
            scaled(
                example,
                [&, k = k](int field) {
                    std::string t;
                    for (int j = 0; j < k; ++j) t += (j ? "+sqrt(" : "sqrt(") + std::to_string(primes[field * k + j]) + ")";
                    return "(" + t + ")";
                },
                "sums of " + std::to_string(k) + " square roots");
        for (int depth : {5, 6})
            scaled(
                "example3",
                [depth](int field) {
                    std::string t = std::to_string(2 + 5 * field) + "+" + std::to_string(2 + 5 * field);
                    for (int j = 0; j < depth; ++j) t = "sqrt(" + t + ")" + (j + 1 < depth ? "+" + std::to_string(3 + 5 * field + j) : "");
                    return t;
                },
                std::to_string(depth) + "-deep nested square roots");
    }
    return out;
}

/// The bound of one hostile run: 5 s of CPU (user + sys of the process and its children, CORE's
/// included) in the ordinary build -- the figure that does not depend on the machine's load (on an idle
/// machine it is the wall time; under ctest -j on two cores a 3.4 s run took 9 s of wall time).
double bound() { return 5 * time_scale(); }

/// Runs `command` (by /bin/sh, its output discarded) under 1 GB of address space (not under ASan: see
/// `sanitized`) and 3 bound() seconds of CPU (RLIMIT_CPU: past it the kernel ends the process with
/// SIGXCPU, whatever the machine's load), killed after 30 bound() seconds of wall time (a hang that
/// burns no CPU); its exit code (128 + n: ended by signal n) and the CPU seconds (user + sys) it and its
/// children took, from wait4 -- a killed run's too.
int limited(const std::string& command, double& seconds) {
    const std::string line = "exec " + command;  // (built before the fork: the child only calls async-signal-safe functions)
    const rlim_t cpu = static_cast<rlim_t>(3 * bound());
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        setpgid(0, 0);
        if (!sanitized) {
            const rlimit as{rlim_t{1} << 30, rlim_t{1} << 30};
            setrlimit(RLIMIT_AS, &as);
        }
        const rlimit c{cpu, cpu + 1};
        setrlimit(RLIMIT_CPU, &c);
        const int null = open("/dev/null", O_WRONLY);
        dup2(null, 1);
        dup2(null, 2);
        execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    int status = 0;
    rusage r{};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(30 * bound());
    for (;;) {
        const pid_t w = wait4(pid, &status, WNOHANG, &r);
        if (w == pid) break;
        if (std::chrono::steady_clock::now() > deadline) {
            kill(-pid, SIGKILL);
            wait4(pid, &status, 0, &r);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    seconds = static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) + 1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void write(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary);
    f << text;
}

}  // namespace

TEST_CASE("resources: hostile statements end within 5 s and 1 GB in the checker, with a documented exit code", "[resources]") {
    const json honest = [] {
        const std::string t = text_of("examples/example1.json");
        const Segment_input in = read_segment(parse_json_keeping_numbers(t));
        return certificate_file(certify(in, Certify_options{}), t, in, Certify_options{});
    }();
    int n = 0;
    for (const auto& [name, data, tol] : hostile_inputs()) {
        INFO(name);
        // a certificate whose statement is the hostile input (the checker derives its facts from the
        // statement before it looks at the witness; completing it in this process would run the hostile
        // work here, unbounded)
        json c = honest;
        c["statement"]["input"] = data.dump();
        c["statement"]["options"]["tolerance"] = tol;
        try {
            c["parsed"] = parsed_json(read_segment(parse_json_keeping_numbers(data.dump())));  // (so that the facts are derived)
        } catch (const Input_error&) {}
        const std::string path = std::string(RMDF_TEST_TMP) + "/hostile-" + std::to_string(n++) + ".cert.json";
        write(path, reseal_plain(to_jv(c)));
        double s = 0;
        const int code = limited(std::string(RMDF_VERIFY_BINARY) + " " + path, s);
        INFO("rmdf-verify exit " << code << " after " << s << " s of CPU");
        CHECK((code == 0 || code == 3 || code == 7 || code == 10));
        CHECK(s < bound() + 0.5);
    }
}

TEST_CASE("resources: an audited curve whose rho has 65 coefficients of 600 digits is refused at once, and one at the budget ends within 5 s",
          "[resources]") {
    // the third outside red team's input: de Casteljau over Q (a gcd per step) took over a minute; over Z, seconds;
    // beside A at its budget 6.8 s (the eighteenth red team's R2d): rho's coefficients now hold at most
    // Audited_curve::max_total_bits in all
    double s = 0;
    const std::string dir = RMDF_TEST_TMP, ex1 = source_dir() + "/examples/example1.json";
    const std::string f7 = source_dir() + "/tests/data/redteam/F7_audit_curve_65_big_rho_coefficients.json";
    const std::string err = dir + "/audit65.err";
    int code = limited(std::string(RMDF_BINARY) + " audit " + ex1 + " " + f7 + " -o " + dir + "/audit65.cert.json 2>" + err, s);
    CHECK(code == 3);
    CHECK(s < 0.5);
    CHECK(read_file_limited(err).find("curve.rho: its 65 coefficients hold") != std::string::npos);
    // the same coefficients cut to 110 digits (65 of 366 bits: within the budget)
    json c = json::parse(read_file_limited(f7));
    for (auto& x : c["rho"])
        if (x.get<std::string>().size() > 110) x = x.get<std::string>().substr(0, 110);
    const std::string cut = dir + "/audit65_cut.json", out = dir + "/audit65_cut.cert.json";
    write(cut, c.dump());
    code = limited(std::string(RMDF_BINARY) + " audit " + ex1 + " " + cut + " -o " + out, s);
    INFO("rmdf audit exit " << code << " after " << s << " s of CPU");
    CHECK(code == 5);  // (refuted: not an interpolant of Example 1)
    CHECK(s < bound() + 0.5);
    const int v = limited(std::string(RMDF_VERIFY_BINARY) + " " + out, s);
    CHECK(v == 0);
    CHECK(s < bound() + 0.5);
}

TEST_CASE("resources: an audited curve of twelve independent long denominators is refused at once, and one at the budget ends within 5 s",
          "[resources]") {
    // (the sixteenth red team's R2: A of 12 random rationals of 611 digits over 611 digits, within the 4096 bits a
    // number, took rmdf audit 35 s and the checker 24-28 s; the budget is on A, W and q over one denominator each)
    const std::string dir = RMDF_TEST_TMP, ex1 = source_dir() + "/examples/example1.json", data = source_dir() + "/tests/data/redteam/";
    double s = 0;
    const std::string at = dir + "/r2_at_budget.cert.json";
    int code = limited(std::string(RMDF_BINARY) + " audit " + ex1 + " " + data + "R2_audit_curve_A_random_100_digits_at_budget.json -o " + at, s);
    INFO("rmdf audit exit " << code << " after " << s << " s of CPU");
    CHECK(code == 5);  // (refuted: random numbers are no interpolant of Example 1)
    CHECK(s < bound() + 0.5);
    code = limited(std::string(RMDF_VERIFY_BINARY) + " " + at, s);
    INFO("rmdf-verify exit " << code << " after " << s << " s of CPU");
    CHECK(code == 0);
    CHECK(s < bound() + 0.5);
    code =
        limited(std::string(RMDF_BINARY) + " audit " + ex1 + " " + data + "R2_audit_curve_A_random_200_digits.json -o " + dir + "/r2.cert.json", s);
    CHECK(code == 3);
    CHECK(s < 1);
    // (the seventeenth red team's R2c: twelve 4080-bit integers over one small denominator passed that budget and took
    // the checker 5.3 s; the numbers' bits in all are budgeted too)
    code = limited(
        std::string(RMDF_BINARY) + " audit " + ex1 + " " + data + "R2c_audit_curve_A_12_integers_of_4080_bits.json -o " + dir + "/r2c.cert.json", s);
    CHECK(code == 3);
    CHECK(s < 1);
    // the checker, given a certificate whose statement holds that curve, refuses it as fast
    json c = json::parse(read_file_limited(at));
    c["statement"]["curve"] = read_file_limited(data + "R2_audit_curve_A_random_200_digits.json");
    const std::string forged = dir + "/r2_forged.cert.json";
    write(forged, reseal_plain(to_jv(c)));
    code = limited(std::string(RMDF_VERIFY_BINARY) + " " + forged, s);
    CHECK(code == 7);
    CHECK(s < 1);
}

TEST_CASE("resources: a certificate on standard input is read only up to the limit, by rmdf-verify and rmdf verify", "[resources]") {
    // (the seventeenth red team's R3: rmdf-verify - read all of standard input first: 300 MB took 797 MB, /dev/zero
    // 2.5 GB after 40 s)
    for (const std::string cmd : {std::string(RMDF_VERIFY_BINARY) + " -", std::string(RMDF_BINARY) + " verify -"}) {
        double s = 0;
        const int code = limited("head -c 400000000 /dev/zero | " + cmd, s);
        INFO(cmd << " exit " << code << " after " << s << " s of CPU");
        CHECK(code == 3);
        CHECK(s < 2);
    }
}

TEST_CASE("resources: rmdf sample of a spline streams its samples, 1e7 of them under 1 GB", "[resources]") {
    // (the sixteenth red team's R1: the spline's samples were all held, 1.6 GB at the allowed 1e7; a segment's streamed)
    double s = 0;
    const int code =
        limited(std::string(RMDF_BINARY) + " sample " + source_dir() + "/examples/orbit_free.json --n 10000000 --format npy -o /dev/null", s);
    INFO("rmdf sample exit " << code << " after " << s << " s of CPU");
    CHECK(code == 0);
    CHECK(s < bound() + 0.5);
}

TEST_CASE("resources: a two-key spline whose key directions agree in double ends at once in rmdf certify", "[resources]") {
    // (the thirteenth red team's S2: a dolly along one ray, 3 (1, 2, 3) with float noise then (1, 2, 3), and Example 1
    // with o_f 1e-300 from o_i; the shape's view sweep, rounding noise throughout, refined a full tree of 48
    // levels: 10 minutes of CPU and counting; quadrature.hpp's max_refinements)
    for (const char* f : {"S2_spline_dolly_keyed.json", "S2b_spline_near_plus_pole_1e-300.json"}) {
        const std::string in = source_dir() + "/tests/data/redteam/" + f, cert = std::string(RMDF_TEST_TMP) + "/s2.cert.json";
        double s = 0;
        const int code = limited(std::string(RMDF_BINARY) + " certify " + in + " -o " + cert, s);
        INFO(f << ": rmdf certify exit " << code << " after " << s << " s of CPU");
        CHECK(code == 0);  // (proved: the segment certifier proves o_f != o_i exactly)
        CHECK(s < bound());
        CHECK(limited(std::string(RMDF_VERIFY_BINARY) + " " + cert, s) == 0);
        CHECK(s < bound());
    }
}

TEST_CASE("resources: a spline whose exact curves would pass the checker's budget ends within 5 s in both", "[resources]") {
    // the third outside red team's input: 256 helix keys, 14 MB of exact curves (each pinned to the one before):
    // 194 s to certify, 52 s to verify; now the certifier stops at once, naming the budget, and the checker
    // says "cannot verify" (10) before any exact work
    const std::string in = std::string(RMDF_TEST_TMP) + "/helix256.json", cert = std::string(RMDF_TEST_TMP) + "/helix256.cert.json";
    write(in, api::helix_input(Helix{2, 1}, 2 * 3.14159265358979323846, 256).dump());
    double s = 0;
    const int code = limited(std::string(RMDF_BINARY) + " certify " + in + " -o " + cert, s);
    INFO("rmdf certify exit " << code << " after " << s << " s of CPU");
    CHECK(code == 3);
    CHECK(s < bound() + 0.5);
    // a spline certificate whose witness holds more bytes than the budget (a string of 1.1 MB), re-digested
    json c = json::parse(api::certify(text_of("examples/helix4_quarter.json"), api::Options{}).certificate.dump());
    c["witness"]["segments"][0]["pad"] = std::string(1100000, '7');
    const std::string path = std::string(RMDF_TEST_TMP) + "/padded.cert.json";
    write(path, reseal_plain(to_jv(c)));
    const int v = limited(std::string(RMDF_VERIFY_BINARY) + " " + path, s);
    INFO("rmdf-verify exit " << v << " after " << s << " s of CPU");
    CHECK(v == 10);
    CHECK(s < bound() + 0.5);
}

TEST_CASE("resources: rolls left free on 32 keys of an orbit end within 5 s in rmdf spline and rmdf certify", "[resources]") {
    // the twelfth outside red team's P1: the search had no bound (14.7 million segment constructions,
    // 46 s); now Choice_options::max_constructions
    const std::string in = source_dir() + "/tests/data/redteam/P1_orbit_32_free_nodes.json", cert = std::string(RMDF_TEST_TMP) + "/p1.cert.json";
    double s = 0;
    int code = limited(std::string(RMDF_BINARY) + " spline " + in, s);
    INFO("rmdf spline exit " << code << " after " << s << " s of CPU");
    CHECK(code == 0);
    CHECK(s < bound() + 0.5);
    code = limited(std::string(RMDF_BINARY) + " certify " + in + " -o " + cert, s);
    INFO("rmdf certify exit " << code << " after " << s << " s of CPU");
    CHECK(code == 0);
    CHECK(s < bound() + 0.5);
    CHECK(limited(std::string(RMDF_VERIFY_BINARY) + " " + cert, s) == 0);
}

TEST_CASE("resources: hostile inputs end within 5 s and 1 GB in the certifier, with a documented exit code", "[resources]") {
    int n = 0;
    for (const auto& [name, data, tol] : hostile_inputs()) {
        INFO(name);
        const std::string path = std::string(RMDF_TEST_TMP) + "/hostile-" + std::to_string(n++) + ".json";
        write(path, data.dump());
        double s = 0;
        const std::string cert = path + ".certified.json";
        std::remove(cert.c_str());
        const int code = limited(std::string(RMDF_BINARY) + " certify " + path + " --tolerance " + (tol == "0.0" ? "0" : tol) + " -o " + cert, s);
        INFO("rmdf certify exit " << code << " after " << s << " s of CPU");
        CHECK((code == 0 || code == 3 || code == 4 || code == 5 || code == 6 || code == 10));
        CHECK(s < bound() + 0.5);
        if (code != 0 && code != 5 && code != 6) continue;
        // the certificate it wrote, checked under the same limits
        const int v = limited(std::string(RMDF_VERIFY_BINARY) + " " + cert, s);
        INFO("rmdf-verify of that certificate: exit " << v << " after " << s << " s of CPU");
        CHECK((v == 0 || v == 10));
        CHECK(s < bound() + 0.5);
    }
}

namespace {
/// RFC 4648 base64 of bytes (a glTF's data URI).
std::string base64(const std::string& in) {
    static const char* const abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t k = 0;
    for (; k + 2 < in.size(); k += 3) {
        const unsigned v =
            static_cast<unsigned char>(in[k]) << 16 | static_cast<unsigned char>(in[k + 1]) << 8 | static_cast<unsigned char>(in[k + 2]);
        out += {abc[v >> 18], abc[(v >> 12) & 63], abc[(v >> 6) & 63], abc[v & 63]};
    }
    if (k + 1 == in.size()) {
        const unsigned v = static_cast<unsigned char>(in[k]) << 16;
        out += {abc[v >> 18], abc[(v >> 12) & 63], '=', '='};
    } else if (k + 2 == in.size()) {
        const unsigned v = static_cast<unsigned char>(in[k]) << 16 | static_cast<unsigned char>(in[k + 1]) << 8;
        out += {abc[v >> 18], abc[(v >> 12) & 63], abc[(v >> 6) & 63], '='};
    }
    return out;
}
}  // namespace

TEST_CASE("resources: camera tracks that would take 2 GB or 20 s of rmdf audit-track end within 5 s and 1 GB", "[resources]") {
    // the fourteenth outside red team's T4 and T3
    const std::string dir = RMDF_TEST_TMP;
    double s = 0;
    // T4: a JSON track of 3 samples and an ignored member of 21 million empty arrays (63 MB, under the 64 MiB limit):
    // 2 GB as a document, now read as it is parsed -- audited
    {
        std::string t = R"({"samples": [{"t": 0, "position": [0, 0, 5], "rotation": [1, 0, 0, 0]},)"
                        R"({"t": 1, "position": [0, 0.1, 5], "rotation": [0.99999, -0.00999983, 0, 0]},)"
                        R"({"t": 2, "position": [0, 0.2, 5], "rotation": [0.9999200, -0.0199973, 0, 0]}], "pad": [)";
        t.reserve(t.size() + 3 * 21000000);
        for (int k = 0; k < 21000000; ++k) t += k ? ",[]" : "[]";
        t += "]}";
        write(dir + "/padded_track.json", t);
        const int code = limited(std::string(RMDF_BINARY) + " audit-track " + dir + "/padded_track.json --json", s);
        INFO("exit " << code << " after " << s << " s of CPU");
        CHECK(code == 0);
        CHECK(s < bound());
    }
    // T4 as a glTF: the same padding in its "extras" is refused (tinygltf reads a document), exit 3
    {
        REQUIRE(limited(std::string(RMDF_BINARY) + " export " + source_dir() + "/examples/orbit_keyed.json --format gltf -o " + dir + "/orbit.gltf",
                        s) == 0);
        std::ifstream f(dir + "/orbit.gltf");
        std::string g((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        REQUIRE(g.rfind('}') != std::string::npos);
        g.erase(g.rfind('}'));
        g += R"(, "extras": [)";
        for (int k = 0; k < 21000000; ++k) g += k ? ",[]" : "[]";
        g += "]}";
        write(dir + "/padded.gltf", g);
        const int code = limited(std::string(RMDF_BINARY) + " audit-track " + dir + "/padded.gltf --json", s);
        INFO("exit " << code << " after " << s << " s of CPU");
        CHECK(code == 3);
        CHECK(s < bound());
    }
    // T3: a camera 64 nodes deep, each of its 63 parents moved by a CUBICSPLINE translation channel of 200 keys at
    // times of its own: about 140,000 samples through 63 animated nodes, 8.8 M transforms -- refused at once, exit 3
    {
        const int K = 200, depth = 64;
        std::string buffer, values, views, accessors, channels, samplers, nodes;
        for (int k = 0; k < K; ++k)
            for (int part = 0; part < 3; ++part)
                for (int c = 0; c < 3; ++c) {
                    const float v = part == 1 ? (c == 0 ? 0.01f * static_cast<float>(k % 7) : (c == 2 ? 0.1f : 0.0f)) : 0.0f;
                    values.append(reinterpret_cast<const char*>(&v), 4);
                }
        buffer = values;
        views = R"({"buffer": 0, "byteLength": )" + std::to_string(values.size()) + "}";
        accessors = R"({"bufferView": 0, "componentType": 5126, "count": )" + std::to_string(3 * K) + R"(, "type": "VEC3"})";
        for (int n = 0; n < depth; ++n) {
            nodes += std::string(n ? "," : "") + "{" + (n + 1 < depth ? "\"children\": [" + std::to_string(n + 1) + "]" : "\"camera\": 0") + "}";
            if (n + 1 == depth) break;
            std::string times;
            for (int k = 0; k < K; ++k) {
                const float t = (static_cast<float>(k) + static_cast<float>(n) / 64.0f) / 24.0f;
                times.append(reinterpret_cast<const char*>(&t), 4);
            }
            views += R"(, {"buffer": 0, "byteOffset": )" + std::to_string(buffer.size()) + R"(, "byteLength": )" + std::to_string(times.size()) + "}";
            buffer += times;
            accessors += R"(, {"bufferView": )" + std::to_string(n + 1) + R"(, "componentType": 5126, "count": )" + std::to_string(K) +
                         R"(, "type": "SCALAR", "min": [)" + std::to_string(n / 64.0 / 24.0) + "], \"max\": [" +
                         std::to_string((K - 1 + n / 64.0) / 24.0) + "]}";
            channels += std::string(n ? "," : "") + "{\"sampler\": " + std::to_string(n) + ", \"target\": {\"node\": " + std::to_string(n) +
                        ", \"path\": \"translation\"}}";
            samplers += std::string(n ? "," : "") + "{\"input\": " + std::to_string(n + 1) + R"(, "output": 0, "interpolation": "CUBICSPLINE"})";
        }
        const std::string g = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [)" + nodes +
                              R"(], "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}], "buffers": [{"byteLength": )" +
                              std::to_string(buffer.size()) + R"(, "uri": "data:application/octet-stream;base64,)" + base64(buffer) +
                              R"("}], "bufferViews": [)" + views + "], \"accessors\": [" + accessors + "], \"animations\": [{\"channels\": [" +
                              channels + "], \"samplers\": [" + samplers + "]}]}";
        write(dir + "/deep.gltf", g);
        const int code = limited(std::string(RMDF_BINARY) + " audit-track " + dir + "/deep.gltf --json", s);
        INFO("exit " << code << " after " << s << " s of CPU");
        CHECK(code == 3);
        CHECK(s < bound());
    }
}

TEST_CASE("resources: glTF tracks and campaign lines that crashed or took 3 GB end at once, exit 3", "[resources]") {
    // the fifteenth outside red team's T6, T7 and F1
    const std::string dir = RMDF_TEST_TMP;
    double s = 0;
    REQUIRE(limited(std::string(RMDF_BINARY) + " export " + source_dir() + "/examples/orbit_keyed.json --format gltf -o " + dir + "/orbit2.gltf",
                    s) == 0);
    std::ifstream f(dir + "/orbit2.gltf");
    std::string g((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    REQUIRE(g.rfind('}') != std::string::npos);
    g.erase(g.rfind('}'));
    auto run = [&](const std::string& name, const std::string& text, const std::string& command) {
        write(dir + "/" + name, text);
        const int code = limited(command + " " + dir + "/" + name, s);
        INFO(name << ": exit " << code << " after " << s << " s of CPU");
        CHECK(code == 3);
        CHECK(s < bound());
    };
    // T7: extras nested 100,000 deep (SIGSEGV in tinygltf's recursion)
    run("deep_extras.gltf", g + ", \"extras\": " + std::string(100000, '[') + std::string(100000, ']') + "}",
        std::string(RMDF_BINARY) + " audit-track");
    // T6: a million empty materials (3.4 GB)
    {
        std::string m = g + ", \"materials\": [";
        for (int k = 0; k < 1000000; ++k) m += k ? ",{}" : "{}";
        run("materials.gltf", m + "]}", std::string(RMDF_BINARY) + " audit-track");
    }
    // F1: a campaign line nested 100,000 deep (SIGSEGV in fuzz-report and fuzz-merge)
    const std::string line = "{\"case\": 0, \"pad\": " + std::string(100000, '[') + std::string(100000, ']') + "}\n";
    run("deep.jsonl", line, std::string(RMDF_BINARY) + " fuzz-report");
    run("deep2.jsonl", line, std::string(RMDF_BINARY) + " fuzz-merge -o " + dir + "/merged.jsonl");
}
