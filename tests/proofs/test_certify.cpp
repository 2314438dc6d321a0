// The certifier: the paper's examples fully proved with their degeneracies decided
// exactly, a broken curve refuted, and containment of every enclosure.
#include <cstdlib>

#include "../support.hpp"

#include "rmdf/proofs/claims.hpp"
#include "rmdf/exact_core/core_exact.hpp"

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;

namespace {

Segment_input load(const std::string& path) { return read_segment(parse_json_keeping_numbers(read_file_limited(path))); }

const Claim& claim(const Certificate& c, const std::string& id) {
    for (const Claim& cl : c.claims)
        if (cl.id == id) return cl;
    FAIL("no claim " << id);
    throw 0;
}

bool lists(const json& disagreements, const std::string& key, const std::string& what) {
    for (const json& d : disagreements)
        if (d.contains(key) && d[key] == what) return true;
    return false;
}

}  // namespace

TEST_CASE("Examples 1-3: every claim is proved", "[certify][paper]") {
    for (int n = 1; n <= 3; ++n) {
        INFO("Example " << n);
        const Certificate c = certify(load_example(n), Certify_options{});
        for (const Claim& cl : c.claims) {
            INFO(cl.id << ": " << cl.evidence.dump());
            CHECK(cl.verdict == Verdict::proved);
        }
        CHECK(c.overall() == Verdict::proved);
        REQUIRE(c.curves.size() == 1);
    }
}

TEST_CASE("Example 1: Proposition 1 applies with k2 . v_f = cos 2eta^ exactly", "[certify][paper]") {
    const Exact_data ex = exact_data(load_example(1));
    CHECK(ex.signs.which() == 1);
    CHECK(ex.signs.k2vf_minus_cos == 0);  // the paper: k2 . v_f = 0 = cos 2eta^
    CHECK(ex.signs.hypotheses());
    // Here the zero is proved by a point interval [0, 0] (every operation was exact in
    // floating point) or by the exact stage; either way it is decided, not observed.
    CHECK((ex.method == "interval" || ex.method == "exact-algebraic"));
}

TEST_CASE("Example 2: j2 . v_f = 0 is decided exactly and double's decisions are shown", "[certify][paper]") {
    const Exact_data ex = exact_data(load_example(2));
    CHECK(ex.signs.j2_dot_vf == 0);
    CHECK(ex.signs.vf_minus_k2 == 0);  // v_f = k2 exactly
    CHECK(ex.method == "exact-algebraic");
    CHECK(ex.known.get(Branch::eta_S) == 0);
    // v_f = k2: eta_A = 0, beta_A = 0, beta_B = -pi exactly, and (35) is +-(o_f . f_i): data-level signs
    CHECK(ex.known.get(Branch::admissible_A) == ex.signs.of_dot_f);
    CHECK(ex.known.get(Branch::admissible_B) == -ex.signs.of_dot_f);
    const Certificate c = certify(load_example(2), Certify_options{});
    const json& dis = c.double_agreement->evidence["disagreements"];
    // with beta = arg(e^{i eta} - delta) (construction.hpp) the double run needs no root selection at this double
    // root of the squared (51): it finds the one interpolant, A, as the certificate does
    CHECK(dis.empty());
    REQUIRE(c.double_agreement);
    CHECK(c.double_agreement->verdict == Verdict::proved);
    CHECK(claim(c, "proposition-1").evidence["applies"] == true);
    // with eta_A = 0 exactly, the one interpolant is beta_A = 0
    CHECK(c.curves[0].label == 'A');
}

TEST_CASE("Example 3: o_f . g_i = 0 is decided exactly, so Proposition 3 applies", "[certify][paper]") {
    const Certificate c = certify(load_example(3), Certify_options{});
    const Claim& p3 = claim(c, "proposition-3");
    CHECK(p3.evidence["applies"] == true);
    CHECK(p3.evidence["hypotheses"] == true);
    CHECK(p3.verdict == Verdict::proved);
    CHECK(claim(c, "proposition-1").evidence["applies"] == false);
}

TEST_CASE("Example 3 in a rotated user frame: double sees o_f . g_i != 0, the certificate says where", "[certify][paper]") {
    // Rotate every vector of Example 3 by the rational rotation R(q), q = 1 + 2i + 3j + 4k: the
    // data stay exact (rational expressions) and o_f . g_i = 0 still holds exactly.
    const Segment_input ex3 = load_example(3);
    const QR q(1, 2, 3, 4);
    json j;
    for (int n = 0; n < 7; ++n) {
        VR v;
        for (int c = 0; c < 3; ++c) {
            const Expr& e = ex3.field(n)[static_cast<std::size_t>(c)];
            // sqrt only in t_i: multiply its direction by sqrt(14), which changes no direction
            v[c] = n == 6 ? Rational(std::vector<int>{1, -2, -3}[static_cast<std::size_t>(c)]) : evaluate_rational(e, "x");
        }
        const VR r = rotate(q, v);
        j[Segment_input::field_names[n]] = {to_string(r.x), to_string(r.y), to_string(r.z)};
    }
    const Certificate c = certify(read_segment(parse_json_keeping_numbers(j.dump())), Certify_options{});
    CHECK(c.overall() == Verdict::proved);
    CHECK(claim(c, "proposition-3").evidence["applies"] == true);
    CHECK(claim(c, "proposition-3").method == "exact-algebraic");  // decided exactly (intervals cannot see the zero)
    const json& dis = c.double_agreement->evidence["disagreements"];
    CHECK(lists(dis, "predicate", "o_f . g_i"));
    CHECK(lists(dis, "proposition", "which applies"));
}

TEST_CASE("o_f = -o_i exactly: n2 = j and everything is proved", "[certify][degenerate]") {
    const char* text = R"J({"p_i": [2,0,0], "u_i": [0,-1,0], "v_i": [0,0,-1], "p_f": [-3,0,0],
        "u_f": ["3/5", "4/5", 0], "v_f": [0, 0, 1], "t_i": [1, 2, -1]})J";
    // (o_f, u_f, v_f) = (-i, (0,3/5,4/5)... ) must be right-handed: u x v = o
    json j = json::parse(text);
    j["u_f"] = {"0", "3/5", "4/5"};
    j["v_f"] = {"0", "4/5", "-3/5"};  // u x v = (-1, 0, 0) = o_f
    const Segment_input in = read_segment(parse_json_keeping_numbers(j.dump()));
    const Exact_data ex = exact_data(in);
    CHECK(ex.o_f_equals_minus_o_i);
    CHECK(ex.known.get(Branch::of_is_minus_i) == 0);
    const Certificate c = certify(in, Certify_options{});
    CHECK(c.overall() == Verdict::proved);
    CHECK(claim(c, "data").verdict == Verdict::proved);
}

TEST_CASE("data violating Proposition 1's hypotheses still get a certified interpolant", "[certify]") {
    const Certificate c = certify(load(source_dir() + "/tests/data/prop1_violated.json"), Certify_options{});
    const Claim& p1 = claim(c, "proposition-1");
    CHECK(p1.evidence["applies"] == true);
    CHECK(p1.evidence["hypotheses"] == false);
    CHECK(p1.evidence["admissible_betas"].get<int>() >= 1);
    CHECK(c.overall() == Verdict::proved);
}

TEST_CASE("a curve with A2 perturbed is refuted on (12) and on omega . o", "[certify]") {
    const Certificate c = certify(load_example(1), Certify_options{});
    std::vector<Rational_curve> curves = c.curves;
    REQUIRE(prove_constraint_12(curves).verdict == Verdict::proved);
    REQUIRE(prove_omega_dot_o(curves).verdict == Verdict::proved);
    curves[0].A[2].y += Rational(1, 1000000);
    rmdf_W(curves[0].A, curves[0].W);  // W recomputed from the perturbed A, as an implementation would
    const Claim c12 = prove_constraint_12(curves), rm = prove_omega_dot_o(curves);
    CHECK(c12.verdict == Verdict::refuted);
    CHECK(rm.verdict == Verdict::refuted);
    // the bound on |u' . v| that the perturbation causes is positive and small
    const std::string b = rm.evidence["branches"][0]["sup_abs_u_prime_dot_v"]["upper_bound"];
    CHECK(std::stod(b) > 0);
    CHECK(std::stod(b) < 1e-3);
}

TEST_CASE("emitted curves satisfy the RM identity in both of its forms", "[certify]") {
    // U' . V (degree 15) and 2 |B|^2 (B* B')_i agree on a non-RM curve (docs/derivations.md, 6)
    Rational_curve rc = certify(load_example(3), Certify_options{}).curves[0];
    rc.A[1].z += Rational(1, 1000);
    rmdf_W(rc.A, rc.W);
    const QPoly A = bernstein_quadratic(rc.A), W = bernstein_quadratic(rc.W);
    const QPoly B = A * W.conj();
    auto d = [](const QPoly& p) { return QPoly(p.w.derivative(), p.x.derivative(), p.y.derivative(), p.z.derivative()); };
    const QPoly U = B * QPoly::pure(Vec3<Poly>(Poly(0), Poly(1), Poly(0))) * B.conj();
    const QPoly V = B * QPoly::pure(Vec3<Poly>(Poly(0), Poly(0), Poly(1))) * B.conj();
    const Poly lhs = dot(d(U).vect(), V.vect());
    const Poly rhs = Poly(2) * norm2(B) * rm_polynomial(rc.A, rc.W);
    CHECK_FALSE(lhs.is_zero());
    CHECK((lhs - rhs).is_zero());
}

TEST_CASE("exact positivity on [0, 1]", "[exact]") {
    const Poly t = Poly::t();
    const Poly h = t - Poly(Rational(1, 2));
    CHECK(positive_on_unit_interval(h * h + Poly(Rational(1, 1000000000))).positive);
    CHECK_FALSE(positive_on_unit_interval(h * h).positive);
    CHECK_FALSE(positive_on_unit_interval(h * (t - Poly(2)) * Poly(-1) + Poly(Rational(-1, 10))).positive);
    const Positivity p = positive_on_unit_interval(h * h * Poly(4) + Poly(Rational(1, 100)));
    CHECK(p.positive);
    // a positive polynomial whose Bernstein coefficients are not all positive: Sturm decides
    const Poly q = (t - Poly(Rational(1, 3))) * (t - Poly(Rational(1, 3))) + Poly(Rational(1, 100));
    const Positivity pq = positive_on_unit_interval(q * q);
    CHECK(pq.positive);
    CHECK(sturm_roots_in_open_unit_interval((t - Poly(Rational(1, 4))) * (t - Poly(Rational(3, 4))) * (t - Poly(2))) == 2);
}

TEST_CASE("interval signs are three-valued", "[exact]") {
    const Interval_precision p(20);
    using Tr = Scalar_traits<Interval>;
    CHECK(Tr::sign(enclose(Rational(1, 3))).certainly_positive());
    CHECK(Tr::sign(enclose(Rational(-1, 3))).certainly_negative());
    CHECK(Tr::sign(Interval(0)).certainly_zero());
    const Interval x = enclose(Rational(1, 3)) - enclose(Rational(1, 3));
    CHECK_FALSE(Tr::sign(x * Interval(3) - (enclose(Rational(1, 3)) * Interval(3) - Interval(1))).is_certain());
    Context<Interval> ctx;
    CHECK_THROWS_AS(ctx.sign(Branch::eta_S, Tr::hull(Interval(-1), Interval(1))), Undecided);
}

namespace {

int containment_cases() {
    const char* e = std::getenv("RMDF_CONTAINMENT_CASES");
    return e ? std::max(1, std::atoi(e)) : 12;
}

/// A random rational rotation R(q), q with small integer entries.
Mat3<Rational> rational_rotation(std::mt19937_64& rng) {
    std::uniform_int_distribution<int> d(-6, 6);
    QR q;
    do q = QR(d(rng), d(rng), d(rng), d(rng));
    while (norm2(q) == 0);
    const VR c0 = rotate(q, VR(1, 0, 0)), c1 = rotate(q, VR(0, 1, 0)), c2 = rotate(q, VR(0, 0, 1));
    return Mat3<Rational>::from_columns(c0, c1, c2);
}

std::string str(const Rational& x) { return to_string(x); }

}  // namespace

TEST_CASE("every enclosure contains the 100-digit MPFR value (random exact data)", "[certify][containment]") {
    std::mt19937_64 rng(314159);
    const int cases = containment_cases();
    int checked = 0;
    for (int trial = 0; checked < cases && trial < 50 * cases; ++trial) {
        const Mat3<Rational> Ri = rational_rotation(rng), Rf = rational_rotation(rng);
        std::uniform_int_distribution<int> d(1, 4), t(-3, 3);
        auto col = [](const Mat3<Rational>& R, int c) { return VR(R.row[0][c], R.row[1][c], R.row[2][c]); };
        json j;
        auto put = [&](const char* f, const VR& v) { j[f] = {str(v.x), str(v.y), str(v.z)}; };
        put("p_i", Rational(d(rng)) * col(Ri, 0));
        put("u_i", col(Ri, 1));
        put("v_i", col(Ri, 2));
        put("p_f", Rational(d(rng)) * col(Rf, 0));
        put("u_f", col(Rf, 1));
        put("v_f", col(Rf, 2));
        put("t_i", VR(t(rng), t(rng), t(rng)));
        Segment_input in;
        try {
            in = read_segment(parse_json_keeping_numbers(j.dump()));
            prepare(evaluate_double(in), 1e-5);
        } catch (const Input_error&) {
            continue;  // e.g. a tangent parallel to o_i
        }
        const Exact_data ex = exact_data(in);
        if (ex.o_f_equals_o_i) continue;
        // both parametrizations, alternately
        Certify_options opt;
        opt.parametrization = trial % 2 ? Parametrization::balanced : Parametrization::paper;
        const Certified_construction cc = certified_construction(in, opt, ex.known);
        INFO(j.dump() << " " << cc.stages.dump() << " " << to_string(opt.parametrization));
        REQUIRE(cc.decided);
        // the reference: MPFR at 100 digits on the same data
        const unsigned saved = Mpfr::default_precision();
        Mpfr::default_precision(100);
        const Prepared<Mpfr> pm = prepare(evaluate_mpfr(in), 1e-5);
        Context<Mpfr> ctx;
        // the exact data-level decisions (an exact zero is noise in MPFR), and the same choice of a = 2^e
        Decision_log known = ex.known;
        for (int b = 0; b < 2; ++b) known.set_exponent(b, cc.c.log.get_exponent(b));
        ctx.known = &known;
        Construction<Mpfr> cm;
        construct(pm.data, ctx, cm, construct_options(opt));
        REQUIRE(cm.count == cc.c.count);
        auto in_ = [&](const Interval& x, const Mpfr& v) { return contains(x, v); };
        for (int n = 0; n < cm.count; ++n) {
            INFO("data " << j.dump() << " branch " << cm.solution[n].label);
            const Solution<Mpfr>& sm = cm.solution[n];
            // Match by the curve, not the label: where a sign is exactly zero (eta_S on
            // degenerate data) MPFR's label is noise, as in the paper's Example 2.
            int best = 0;
            double dmin = 1e300;
            for (int m = 0; m < cc.c.count; ++m) {
                double dd = 0;
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 4; ++b)
                        dd = std::max(dd, std::abs(Scalar_traits<Interval>::to_double(cc.c.solution[m].A[a][b]) - dbl(sm.A[a][b])));
                if (dd < dmin) {
                    dmin = dd;
                    best = m;
                }
            }
            const Solution<Interval>& si = cc.c.solution[best];
            CHECK(in_(si.cos_beta, sm.cos_beta));
            CHECK(in_(si.sin_beta, sm.sin_beta));
            CHECK(in_(si.cos_phi1, sm.cos_phi1));
            CHECK(in_(si.sin_phi1, sm.sin_phi1));
            CHECK(in_(si.lambda, sm.lambda));
            CHECK(in_(si.mu, sm.mu));
            CHECK(si.k_minimal);
            CHECK(si.rho.k == mpz_class(Scalar_traits<Mpfr>::integer_text(sm.rho.k)));
            CHECK(in_(si.rho.rho1, sm.rho.rho1));
            CHECK(si.a_exponent == sm.a_exponent);
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 4; ++b) {
                    CHECK(in_(si.A[a][b], sm.A[a][b]));
                    CHECK(in_(si.W[a][b], sm.W[a][b]));
                }
            for (int a = 0; a < 5; ++a)
                for (int b = 0; b < 3; ++b) CHECK(in_(si.P[a][b], sm.P[a][b]));
        }
        Mpfr::default_precision(saved);
        ++checked;
    }
    CHECK(checked == cases);
}

TEST_CASE("exact positivity past the Sturm bit limit: the subdivision names a point where p <= 0", "[certify][limits]") {
    // a degree-200 polynomial with 200-bit coefficients, positive at 0 and 1 but with negative
    // Bernstein coefficients: its Sturm sequence over Q grows past max_exact_bits; the subdivision of
    // its Bernstein form then finds a dyadic point where it is not positive (checked here exactly)
    std::mt19937_64 rng(11);
    std::vector<Rational> c;
    for (int j = 0; j <= 200; ++j) {
        mpz_class x = 0;
        for (int w = 0; w < 4; ++w) x = (x << 50) + mpz_class(static_cast<unsigned long>(rng() >> 14));
        c.push_back(Rational((rng() & 1) ? x : mpz_class(-x)));
    }
    c[0] = abs(c[0]);
    Poly p(c);
    if (p(Rational(1)) <= 0) p = p + Poly(Rational(1) - p(Rational(1)) + abs(c[0]));
    const Positivity r = positive_on_unit_interval(p);
    INFO(r.method << ": " << r.evidence);
    CHECK(r.decided);
    CHECK_FALSE(r.positive);
    CHECK(r.evidence.find("exceeded 16384 bits") != std::string::npos);
    const std::size_t at = r.evidence.find("p(t = ");
    REQUIRE(at != std::string::npos);
    const Rational t(r.evidence.substr(at + 6, r.evidence.find(')', at) - at - 6));
    CHECK(t > 0);
    CHECK(t < 1);
    CHECK(p(t) <= 0);
}
