// Near o_f = +i: rho of any degree, the closed forms of beta and of the degree
// bound, the balanced parametrization, completeness, refusal by --max-degree, the emitted
// curve's own interpolation, and the refined bound of sup |omega . o|.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "../support.hpp"

#include "rmdf/campaign/campaign.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/claims.hpp"
#include "rmdf/exact_core/core_exact.hpp"
#include "rmdf/numeric/degree_bound.hpp"
#include "rmdf/exact/quadratic_tower.hpp"

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;

namespace {

const Claim& claim(const Certificate& c, const std::string& id) {
    for (const Claim& cl : c.claims)
        if (cl.id == id) return cl;
    FAIL("no claim " << id);
    throw 0;
}

/// Case `index` of a campaign near `pole` with eps in [lo, hi] (and its text).
Segment_input campaign_input(const char* pole, long index, double lo, double hi, double& eps, std::uint64_t seed = 5, std::string* text = nullptr) {
    Campaign_options o;
    o.near = pole;
    o.seed = seed;
    o.eps_min = lo;
    o.eps_max = hi;
    std::string near;
    const std::string t = campaign_case_data(o, index, eps, near).dump();
    if (text) *text = t;
    return read_segment(parse_json_keeping_numbers(t));
}

}  // namespace

TEST_CASE("beta = arg(e^{i eta} - delta) solves the unsquared (51) exactly (random data, MPFR)", "[near-pole][construction]") {
    const Mpfr_precision prec;
    std::mt19937_64 rng(77);
    using Tr = Scalar_traits<Mpfr>;
    for (int trial = 0; trial < 200; ++trial) {
        const Built<Mpfr> b(random_segment<Mpfr>(rng));
        const Construction<Mpfr>& c = b.c;
        for (const Beta_branch<Mpfr>& B : c.branch) {
            // z(beta) of (51) must be a positive multiple of e^{i eta}
            const Mpfr sb = B.sin_beta, cb = B.cos_beta, d = c.delta;
            const Mpfr zr = d * Tr::sqrt(1 - d * d * sb * sb) + cb, zi = (1 - d * d) * sb;
            const Mpfr F = zi * B.cos_eta - zr * B.sin_eta, G = zr * B.cos_eta + zi * B.sin_eta;
            INFO("trial " << trial << " branch " << B.label);
            CHECK(std::abs(dbl(F)) < 1e-50);
            CHECK(dbl(G) > 0);
            // and beta_A in [0, pi], beta_B in [-pi, 0]
            CHECK((B.label == 'A' ? dbl(sb) >= 0 : dbl(sb) <= 0));
        }
    }
}

TEST_CASE("the closed form of the degree bound equals -mu s_i / c_i of the construction, and is exact in the tower", "[near-pole][exact]") {
    const Mpfr_precision prec;
    for (const char* pole : {"+i", "-i"})
        for (long i = 0; i < 12; ++i) {
            double eps = 0;
            const Segment_input in = campaign_input(pole, i, 1e-12, 1e-1, eps);
            const Segment<Mpfr> s = evaluate_mpfr(in);
            const Built<Mpfr> b(s);
            // (at an exact zero of j2 . v_f, MPFR's sign of it is noise: only the exact tower is compared there)
            const bool degenerate = exact_data(in).signs.j2_dot_vf == 0;
            for (int n = 0; n < b.c.count; ++n) {
                const Solution<Mpfr>& sol = b.c.solution[n];
                const Mpfr q = -sol.mu * b.c.s_i / b.c.c_i;
                const int br = sol.label == 'A' ? 0 : 1;
                INFO(pole << " case " << i << " eps " << eps << " branch " << sol.label);
                if (!degenerate) CHECK(std::abs(dbl(Mpfr((degree_bound(s, br) - q) / q))) < 1e-40);
                // the same in the tower, exactly: the sign of n - q for the integers around q
                Tower tower;
                const Tower::Scope scope(tower);
                const Tnum qt = degree_bound(evaluate_tower(in), br);
                if (degenerate) continue;
                const mpz_class k(Scalar_traits<Mpfr>::integer_text(sol.rho.k));
                CHECK((Tnum(Rational(k)) - qt).sign() > 0);                  // rho_1 > 0 at k
                if (k > 2) CHECK((Tnum(Rational(k - 1)) - qt).sign() <= 0);  // and not at k - 1
            }
        }
}

TEST_CASE("near +i a degree k beyond 64 bits is certified exactly, in a small certificate that verifies", "[near-pole][certify]") {
    int found = 0;
    for (long i = 0; i < 200 && found < 3; ++i) {
        double eps = 0;
        std::string given;
        const Segment_input in = campaign_input("+i", i, 1e-30, 1e-28, eps, 11, &given);
        const Certificate c = certify(in, Certify_options{});
        if (c.curves.empty() || c.curves[0].k() < (mpz_class(1) << 64)) continue;
        ++found;
        INFO("case " << i << " eps " << eps << " k = " << c.curves[0].k().get_str());
        CHECK(c.overall() != Verdict::undecided);
        CHECK(claim(c, "rho-positive").verdict == Verdict::proved);
        CHECK(claim(c, "interpolation").verdict == Verdict::proved);
        CHECK(claim(c, "interpolants").verdict == Verdict::proved);
        // the least k: rho_1 > 0 at k and not at k - 1, exactly in the tower
        Tower tower;
        const Tower::Scope scope(tower);
        const int br = c.curves[0].label == 'A' ? 0 : 1;
        const Tnum q = degree_bound(evaluate_tower(in), br);
        CHECK((Tnum(Rational(c.curves[0].k())) - q).sign() > 0);
        CHECK((Tnum(Rational(mpz_class(c.curves[0].k() - 1))) - q).sign() <= 0);
        const std::string text = certificate_file(c, given, in, Certify_options{}).dump(2);
        CHECK(text.size() < 100000);  // the size does not depend on k
        CHECK(verify_certificate(text).ok());
    }
    CHECK(found == 3);
}

TEST_CASE("the balanced parametrization is the same curve and RMDF, reparametrized, with a small k", "[near-pole][construction]") {
    const Mpfr_precision prec;
    Construct_options balanced;
    balanced.parametrization = Parametrization::balanced;
    for (long i = 0; i < 16; ++i) {
        double eps = 0;
        const Segment_input in = campaign_input("+i", i, 1e-12, 1e-2, eps);
        const Prepared<Mpfr> p = prepare(evaluate_mpfr(in), 1e-5);
        Context<Mpfr> c1, c2;
        Construction<Mpfr> paper, bal;
        construct(p.data, c1, paper);
        construct(p.data, c2, bal, balanced);
        REQUIRE(paper.count == bal.count);
        for (int n = 0; n < paper.count; ++n) {
            const Solution<Mpfr>&s = paper.solution[n], &b = bal.solution[n];
            INFO("case " << i << " eps " << eps << " branch " << s.label << " a = 2^" << b.a_exponent);
            CHECK(b.parametrization == Parametrization::balanced);
            CHECK(dbl(Mpfr(b.mu / s.mu / b.a)) == Approx(1).epsilon(1e-30));
            CHECK(b.rho.k <= 100);
            // A~_j = a^j A_j, and the frame at t is the paper's at s(t) = a t / ((1 - t) + a t)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 4; ++k) {
                    Mpfr aj = 1;
                    for (int m = 0; m < j; ++m) aj *= b.a;
                    CHECK(std::abs(dbl(Mpfr(b.A[j][k] - aj * s.A[j][k]))) <= 1e-40 * std::max(1.0, std::abs(dbl(b.A[j][k]))));
                }
            for (int m = 0; m <= 8; ++m) {
                const Mpfr t = Mpfr(m) / 8, st = b.a * t / ((1 - t) + b.a * t);
                Vec3<Mpfr> o1, u1, v1, o2, u2, v2;
                frame_at(b, t, o1, u1, v1);
                frame_at(s, st, o2, u2, v2);
                CHECK(dist(o1, o2) < 1e-40);
                CHECK(dist(u1, u2) < 1e-40);
                CHECK(dist(v1, v2) < 1e-40);
            }
            // the end speeds of the balanced curve agree within a factor 2.04
            const auto speed = [](const Solution<Mpfr>& x, int end) {
                const Quat<Mpfr> q = (end == 0 ? x.A[0] : x.A[2]).conj() * x.A[1];
                const Mpfr n = norm2(end == 0 ? x.A[0] : x.A[2]);
                return dbl(Mpfr(4 * Scalar_traits<Mpfr>::sqrt(q.y * q.y + q.z * q.z) / n));
            };
            const double ratio = speed(b, 1) / speed(b, 0);
            CHECK(ratio <= 2.05);
            CHECK(ratio >= 1 / 2.05);
        }
    }
}

TEST_CASE("completeness: every admissible interpolant is in the certificate, or the claim says why not", "[near-pole][certify]") {
    // two admissible interpolants with k = (several, several): refuse one of them by --max-degree
    for (long i = 0; i < 60; ++i) {
        double eps = 0;
        std::string given;
        const Segment_input in = campaign_input("+i", i, 1e-6, 1e-3, eps, 5, &given);
        const Certificate all = certify(in, Certify_options{});
        if (all.curves.size() != 2) continue;
        CHECK(claim(all, "interpolants").verdict == Verdict::proved);
        CHECK(claim(all, "interpolants").evidence["admissible"].size() == 2);
        Certify_options opt;
        opt.max_degree = std::min(all.curves[0].k(), all.curves[1].k()).get_si();
        if (all.curves[0].k() == all.curves[1].k()) continue;
        const Certificate some = certify(in, opt);
        INFO("case " << i << " k = " << all.curves[0].k().get_str() << ", " << all.curves[1].k().get_str());
        CHECK(some.curves.size() == 1);
        const Claim& c = claim(some, "interpolants");
        CHECK(c.verdict == Verdict::undecided);
        CHECK(c.evidence["refused"].size() == 1);
        CHECK(c.evidence["reason"].get<std::string>().find("max_degree") != std::string::npos);
        CHECK(some.overall() == Verdict::undecided);
        CHECK(verify_certificate(certificate_file(some, given, in, opt).dump()).ok());
        return;
    }
    FAIL("no near-+i case with two interpolants of different degrees among the first 60");
}

TEST_CASE("the emitted curve interpolates where mu is huge (its rho_1 from its own mu)", "[near-pole][certify]") {
    // the issue's case 170 of `rmdf fuzz --near both --cases 400 --seed 5` (near +i, eps ~ 3e-12), and its neighbours
    Campaign_options o;
    o.near = "both";
    o.seed = 5;
    for (long i : {170L, 140L, 258L, 224L}) {
        double eps;
        std::string near;
        const Segment_input in = read_segment(parse_json_keeping_numbers(campaign_case_data(o, i, eps, near).dump()));
        for (const Parametrization par : {Parametrization::paper, Parametrization::balanced}) {
            Certify_options opt;
            opt.parametrization = par;
            const Certificate c = certify(in, opt);
            INFO("case " << i << " eps " << eps << " " << to_string(par) << ": " << claim(c, "interpolation").evidence.dump());
            if (c.curves.empty()) continue;
            CHECK(claim(c, "interpolation").verdict == Verdict::proved);
            CHECK(claim(c, "constraint-12").verdict == Verdict::proved);
            CHECK(claim(c, "omega-dot-o").verdict == Verdict::proved);
        }
    }
}

TEST_CASE("the refined bound of sup |omega . o| is within 2x of a value attained, and never 'unbounded' when r != 0", "[near-pole][audit]") {
    // a perturbed A2: the frame is not rotation-minimizing; the bound is attained within a factor 2
    const Certificate c = certify(load_example(3), Certify_options{});
    QR A[3] = {c.curves[0].A[0], c.curves[0].A[1], c.curves[0].A[2]};
    A[2].z += Rational(1, 1000);
    QR W[3];
    rmdf_W(A, W);
    const Sup_bound b = sup_ratio(rm_polynomial(A, W), B_norm2(A, W));
    CHECK_FALSE(b.unbounded);
    CHECK(b.lower > 0);
    CHECK(b.upper >= b.lower);
    CHECK(b.upper <= 2 * b.lower);
    // the crude one-piece bound is far worse
    const Rational crude = bernstein_ratio_bound(rm_polynomial(A, W), B_norm2(A, W));
    CHECK((crude < 0 || crude > b.upper));
}

TEST_CASE("CORE writes nothing into the working directory", "[near-pole][exact]") {
    // seven distinct square roots: the tower is too tall, and the data predicates go to CORE (a child process)
    const std::string dir = std::string(RMDF_TEST_TMP) + "/core_cwd" + std::to_string(getpid());
    mkdir(dir.c_str(), 0755);
    const std::string input = dir + "/seven_roots.json";
    std::ofstream(input) << R"J({"p_i": ["sqrt(2)", "sqrt(3)", "sqrt(5)"], "u_i": ["sqrt(3)/sqrt(5)", "-sqrt(2)/sqrt(5)", 0],
        "v_i": ["1/sqrt(5)", "sqrt(3)/sqrt(10)", "-1/sqrt(2)"],
        "p_f": ["sqrt(7)", "sqrt(11)", "sqrt(13)"], "u_f": ["sqrt(11)/sqrt(18)", "-sqrt(7)/sqrt(18)", 0],
        "v_f": ["sqrt(91)/sqrt(558)", "sqrt(143)/sqrt(558)", "-18/sqrt(558)"], "t_i": ["sqrt(17)", 1, 1]})J";
    const std::string cmd = "cd " + dir + " && " + std::string(RMDF_BINARY) + " certify seven_roots.json > out.txt 2>&1";
    std::system(cmd.c_str());
    struct stat st;
    CHECK(stat((dir + "/Core_Diagnostics").c_str(), &st) != 0);
    std::ifstream out(dir + "/out.txt");
    const std::string text((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
    INFO(text);
    CHECK(text.find("overall:") != std::string::npos);
}

TEST_CASE("|A(t)|^2 > 0 with coefficients past the Sturm bound is proved by subdivision, and the checker agrees", "[near-pole][certify]") {
    // cases 486 and 1278 of `rmdf fuzz --near both --cases 2000 --seed 1 --eps-min 1e-300 --eps-max 1e-1`
    // (near +i): the Sturm sequence of |A(t)|^2 outgrows 16384 bits a coefficient, so the claim was
    // undecided and the self-check refused it (exit 10); the subdivision of the Bernstein form decides it
    for (const long index : {486L, 1278L}) {
        Campaign_options o;
        o.near = "both";
        o.seed = 1;
        o.cases = 2000;
        o.eps_min = 1e-300;
        o.eps_max = 1e-1;
        double eps = 0;
        std::string near;
        const std::string given = campaign_case_data(o, index, eps, near).dump();
        const Segment_input in = read_segment(parse_json_keeping_numbers(given));
        const Certificate c = certify(in, Certify_options{});
        INFO("case " << index << " near " << near << " eps " << eps);
        const Claim& rn = claim(c, "r-nonvanishing");
        CHECK(rn.verdict == Verdict::proved);
        CHECK(rn.evidence.dump().find("bernstein-subdivision") != std::string::npos);
        CHECK(c.overall() == Verdict::proved);
        CHECK(verify_certificate(certificate_file(c, given, in, Certify_options{}).dump(2)).ok());
    }
}
