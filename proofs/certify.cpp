#include "rmdf/certify.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>

#include "rmdf/core_exact.hpp"

namespace rmdf {

using json = nlohmann::json;

const char* to_string(Verdict v) {
    switch (v) {
        case Verdict::proved: return "proved";
        case Verdict::refuted: return "refuted";
        default: return "undecided";
    }
}

Verdict Certificate::overall() const {
    bool undecided = false;
    for (const Claim& c : claims) {
        if (c.verdict == Verdict::refuted) return Verdict::refuted;
        undecided = undecided || c.verdict == Verdict::undecided;
    }
    return undecided ? Verdict::undecided : Verdict::proved;
}

namespace {

Rational max_abs(const VR& v) {
    Rational m = abs(v.x);
    if (abs(v.y) > m) m = abs(v.y);
    if (abs(v.z) > m) m = abs(v.z);
    return m;
}

/// An upper bound of |a - b| for a rational vector a and an enclosed b.
Interval distance(const VR& a, const Vec3<Interval>& b) {
    const Vec3<Interval> d(enclose(a.x) - b.x, enclose(a.y) - b.y, enclose(a.z) - b.z);
    return Scalar_traits<Interval>::sqrt_nonneg(norm2(d));
}

/// Runs exact_construction_decisions in a child process with a time budget.
/// Returns false (and a reason) when the budget ran out or the child failed.
bool exact_stage(const Segment_input& in, const Decision_log& known, const Certify_options& opt, Decision_log& out,
                 std::string& why) {
    int fd[2];
    if (pipe(fd) != 0) {
        why = "pipe() failed";
        return false;
    }
    const pid_t pid = fork();
    if (pid < 0) {
        why = "fork() failed";
        return false;
    }
    if (pid == 0) {
        close(fd[0]);
        int signs[static_cast<int>(Branch::count) + 2];
        try {
            const Decision_log log = exact_construction_decisions(in, known, opt.tolerance, opt.max_degree);
            for (int b = 0; b < static_cast<int>(Branch::count); ++b) signs[b] = log.get(static_cast<Branch>(b));
            signs[static_cast<int>(Branch::count)] = log.get_k(0);
            signs[static_cast<int>(Branch::count) + 1] = log.get_k(1);
        } catch (...) {
            _exit(3);
        }
        const ssize_t n = write(fd[1], signs, sizeof signs);
        _exit(n == static_cast<ssize_t>(sizeof signs) ? 0 : 4);
    }
    close(fd[1]);
    pollfd p{fd[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(opt.exact_seconds * 1000));
    int signs[static_cast<int>(Branch::count) + 2];
    bool ok = false;
    if (ready > 0) {
        std::size_t got = 0;
        while (got < sizeof signs) {
            const ssize_t n = read(fd[0], reinterpret_cast<char*>(signs) + got, sizeof signs - got);
            if (n <= 0) break;
            got += static_cast<std::size_t>(n);
        }
        ok = got == sizeof signs;
        if (!ok) why = "the exact stage failed";
    } else {
        why = "the exact stage (CORE::Expr) exceeded its time budget of " + short_decimal(opt.exact_seconds) + " s";
        kill(pid, SIGKILL);
    }
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (ok)
        for (int b = 0; b < static_cast<int>(Branch::count); ++b)
            if (signs[b] != Decision_log::none) out.set(static_cast<Branch>(b), signs[b]);
    if (ok) {
        out.set_k(0, signs[static_cast<int>(Branch::count)]);
        out.set_k(1, signs[static_cast<int>(Branch::count) + 1]);
    }
    return ok;
}

Segment<Interval> interval_data(const Segment_input& in) { return evaluate_interval(in); }

/// Every value of every solution is a finite enclosure (near o_f = i, low precision may overflow).
bool finite(const Construction<Interval>& c) {
    using Tr = Scalar_traits<Interval>;
    for (int n = 0; n < c.count; ++n) {
        const Solution<Interval>& s = c.solution[n];
        bool ok = Tr::is_finite(s.lambda) && Tr::is_finite(s.mu) && Tr::is_finite(s.rho.rho1);
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k) ok = ok && Tr::is_finite(s.A[j][k]) && Tr::is_finite(s.W[j][k]);
        if (!ok) return false;
    }
    return true;
}

}  // namespace

Certified_construction certified_construction(const Segment_input& in, const Certify_options& opt,
                                              const Decision_log& known) {
    Certified_construction cc;
    json attempts = json::array();
    // One interval run at `digits`, taking `decisions` where an enclosure cannot decide.
    auto attempt = [&](unsigned digits, const Decision_log& decisions, json record) {
        const Interval_precision prec(digits);
        try {
            cc.p = prepare(interval_data(in), opt.tolerance);
            Context<Interval> ctx;
            ctx.known = &decisions;
            construct(cc.p.data, ctx, cc.c, opt.max_degree);
            if (!finite(cc.c)) throw Undecided("an enclosure of the solution is not finite");
            cc.digits10 = digits;
            cc.decided = true;
            record["result"] = "decided";
        } catch (const Undecided& u) {
            record["result"] = "undecided";
            record["at"] = u.what_id;
            cc.undecided_at = u.what_id;
        }
        attempts.push_back(record);
        return cc.decided;
    };
    const unsigned ladder[] = {20, 40, 80, 160, 320};  // decimal digits: about 64 ... 1064 bits
    for (unsigned digits : ladder)
        if (attempt(digits, known, {{"stage", "interval"}, {"digits", digits}})) break;
    if (!cc.decided) {
        Decision_log exact = known;
        std::string why;
        if (exact_stage(in, known, opt, exact, why)) {
            attempt(40, exact, {{"stage", "exact"}});
        } else {
            attempts.push_back({{"stage", "exact"}, {"result", "undecided"}, {"why", why}});
            cc.undecided_at += " (" + why + ")";
        }
    }
    cc.stages = attempts;
    return cc;
}

std::vector<Rational_curve> emit_curves(const Certified_construction& cc) {
    using Tr = Scalar_traits<Interval>;
    double M[3][3];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) M[r][c] = Tr::to_double(cc.p.R.row[r][c]);
    const QR q = rotation_quaternion(M);
    std::vector<Rational_curve> out;
    for (int n = 0; n < cc.c.count; ++n) {
        const Solution<Interval>& s = cc.c.solution[n];
        const double A1[4] = {Tr::to_double(s.A[1].w), Tr::to_double(s.A[1].x), Tr::to_double(s.A[1].y), Tr::to_double(s.A[1].z)};
        std::vector<double> rho;
        for (int j = 0; j <= s.rho.k; ++j) rho.push_back(Tr::to_double(s.rho.coefficient(j)));
        out.push_back(make_rational_curve(s.label, A1, Tr::to_double(s.A[2].w), rho, q));
    }
    return out;
}

void pin_to_end_of(Rational_curve& c, const Rational_curve& prev) {
    // the frame of prev at t = 1 is R(q B(1)) applied to (i, j, k); the frame of c at t = 0
    // is R(q' B'(0)) = R(q' i): so q' = q B(1) i^-1 = -q B(1) i (any nonzero multiple will do)
    const QR B1 = prev.A[2] * prev.W[2].conj();
    QR q = -(prev.q * B1 * QR(0, 1, 0, 0));
    // scale to a primitive integer quaternion (the same rotation, smaller numbers)
    mpz_class l = 1, g = 0;
    for (int k = 0; k < 4; ++k) l = lcm(l, mpz_class(q[k].get_den()));
    for (int k = 0; k < 4; ++k) g = gcd(g, mpz_class(Rational(q[k] * l).get_num()));
    for (int k = 0; k < 4; ++k) q[k] = q[k] * l / g;
    c.q = q;
    c.rho[0] = prev.rho.back();
}

Claim check_constraint12(const std::vector<Rational_curve>& curves) {
    Claim c{"constraint-12", "the emitted curve satisfies (12) A1 i A1* = vect(A2 i A0*) exactly over Q", Verdict::proved,
            "exact-rational", json::object()};
    json ev = json::array();
    for (const Rational_curve& rc : curves) {
        const VR res = constraint12_residual(rc.A);
        const bool zero = res.x == 0 && res.y == 0 && res.z == 0;
        if (!zero) c.verdict = Verdict::refuted;
        ev.push_back({{"branch", std::string(1, rc.label)}, {"emitted_residual_zero", zero},
                      {"emitted_residual_max_abs", upper_decimal(max_abs(res))}});
    }
    c.evidence = {{"branches", ev}};
    return c;
}

Claim check_rotation_minimizing(const std::vector<Rational_curve>& curves) {
    Claim c{"omega-dot-o", "the RMDF (13) of the emitted curve is rotation-minimizing: U' . V == 0 in Q[t]", Verdict::proved,
            "exact-rational", json::object()};
    json ev = json::array();
    for (const Rational_curve& rc : curves) {
        const Poly P = rm_polynomial(rc.A, rc.W);
        if (!P.is_zero()) c.verdict = Verdict::refuted;
        json e = {{"branch", std::string(1, rc.label)}, {"polynomial_is_zero", P.is_zero()}, {"degree_checked", 7}};
        if (!P.is_zero()) {
            // a rigorous bound of sup |u' . v| = sup 2 |(B* B')_i| / |B|^2 that the failure causes
            const Rational b = bernstein_ratio_bound(P, B_norm2(rc.A, rc.W));
            e["sup_abs_u_prime_dot_v_bound"] = b < 0 ? json("unbounded") : json(upper_decimal(Rational(2 * b)));
        }
        ev.push_back(e);
    }
    c.evidence = {{"branches", ev}, {"identity", "U' . V = 2 |B|^2 (B* B')_i (MATH-NOTES 6)"}};
    return c;
}

Certificate certify(const Segment_input& in, const Certify_options& opt) {
    using TrI = Scalar_traits<Interval>;
    Certificate cert;
    json stages = json::object();

    // ---- 1. the double run
    const Prepared<double> pd = prepare(evaluate_double(in), opt.tolerance);
    Context<double> ctx_d;
    Construction<double> cd;
    construct(pd.data, ctx_d, cd, opt.max_degree);
    const Data_predicates<double> dpd = data_predicates(pd.data, cd);
    {
        json sols = json::array();
        for (int n = 0; n < cd.count; ++n) {
            const Solution<double>& s = cd.solution[n];
            json A = json::array(), W = json::array(), rho = json::array();
            for (int j = 0; j < 3; ++j) {
                A.push_back({s.A[j].w, s.A[j].x, s.A[j].y, s.A[j].z});
                W.push_back({s.W[j].w, s.W[j].x, s.W[j].y, s.W[j].z});
            }
            for (int j = 0; j <= s.rho.k; ++j) rho.push_back(s.rho.coefficient(j));
            sols.push_back({{"branch", std::string(1, s.label)}, {"cos_beta", s.cos_beta}, {"sin_beta", s.sin_beta},
                            {"lambda", s.lambda}, {"mu", s.mu}, {"k", s.rho.k}, {"rho", rho}, {"A", A}, {"W", W}});
        }
        json dec = json::object();
        for (int b = 0; b < static_cast<int>(Branch::count); ++b)
            if (ctx_d.log.has(static_cast<Branch>(b))) dec[branch_name(static_cast<Branch>(b))] = ctx_d.log.get(static_cast<Branch>(b));
        cert.double_run = {{"count", cd.count},
                           {"solutions", sols},
                           {"decisions", dec},
                           {"predicates", {{"o_f . f_i", dpd.of_dot_f}, {"o_f . g_i", dpd.of_dot_g}, {"j2 . v_f", dpd.j2_dot_vf},
                                           {"k2 . v_f - cos 2eta^", dpd.k2vf_minus_cos}}}};
    }

    // ---- 2. the data, exactly
    const Exact_data ex = exact_data(in);
    stages["data_predicates"] = ex.method;
    const std::string data_method = ex.method;

    {
        Claim c;
        c.id = "data";
        c.statement = "o_f != o_i and c_i > 0 in (3) (the scheme's hypotheses on the data)";
        c.method = data_method;
        const bool ok = !ex.o_f_equals_o_i && ex.c_i_sign > 0;
        c.verdict = ok ? Verdict::proved : Verdict::refuted;
        json fd = json::object();
        auto defect = [](const Frame_defect<double>& d) {
            return json{{"unit_u", d.unit_u}, {"unit_v", d.unit_v}, {"u_dot_v", d.u_dot_v}, {"u_dot_o", d.u_dot_o},
                        {"v_dot_o", d.v_dot_o}, {"handedness", d.handedness}, {"completion_u", d.completion_u},
                        {"completion_v", d.completion_v}};
        };
        c.evidence = {{"o_f_equals_o_i", ex.o_f_equals_o_i},
                      {"o_f_equals_minus_o_i", ex.o_f_equals_minus_o_i},
                      {"c_i_positive", ex.c_i_sign > 0},
                      {"frame_defect", {{"initial", defect(pd.initial.defect)}, {"final", defect(pd.final_.defect)}}},
                      {"note", "the frames are completed to exactly orthonormal ones (o = p/|p|); the defect is that of the given frames (double)"}};
        cert.claims.push_back(c);
        if (!ok) {
            cert.stages = stages;
            return cert;
        }
    }

    // ---- 3. the certified construction
    const Certified_construction cc = certified_construction(in, opt, ex.known);
    stages["construction"] = cc.stages;
    const Interval_precision prec(cc.decided ? cc.digits10 : 40);
    if (cc.decided) {
        cert.curves = emit_curves(cc);
        if (opt.pin_start)
            for (Rational_curve& rc : cert.curves) pin_to_end_of(rc, *opt.pin_start);
        json enc = json::array();
        for (int n = 0; n < cc.c.count; ++n) {
            const Solution<Interval>& s = cc.c.solution[n];
            json A = json::array(), W = json::array();
            for (int j = 0; j < 3; ++j) {
                A.push_back({enclosure_text(s.A[j].w), enclosure_text(s.A[j].x), enclosure_text(s.A[j].y), enclosure_text(s.A[j].z)});
                W.push_back({enclosure_text(s.W[j].w), enclosure_text(s.W[j].x), enclosure_text(s.W[j].y), enclosure_text(s.W[j].z)});
            }
            enc.push_back({{"branch", std::string(1, s.label)}, {"cos_beta", enclosure_text(s.cos_beta)},
                           {"sin_beta", enclosure_text(s.sin_beta)}, {"cos_phi1", enclosure_text(s.cos_phi1)},
                           {"sin_phi1", enclosure_text(s.sin_phi1)}, {"lambda", enclosure_text(s.lambda)},
                           {"mu", enclosure_text(s.mu)}, {"k", s.rho.k}, {"rho1", enclosure_text(s.rho.rho1)}, {"A", A}, {"W", W}});
        }
        cert.enclosures = enc;
    }
    const auto undecided_claim = [&](const std::string& id, const std::string& st) {
        Claim c;
        c.id = id;
        c.statement = st;
        c.verdict = Verdict::undecided;
        c.method = "interval";
        c.evidence = {{"reason", "the construction stayed undecided at " + cc.undecided_at}};
        return c;
    };

    // ---- lemma-1
    if (cc.decided) {
        Claim c;
        c.id = "lemma-1";
        c.statement = "for each admissible beta, w, w x i, w1, w2 and g_i x (w1 x w2) are nonzero (Lemma 1)";
        c.method = "interval";
        bool all = true, refuted = false;
        json ev = json::array();
        const Vec3<Interval> i = Vec3<Interval>::i();
        for (int n = 0; n < cc.c.count; ++n) {
            const Solution<Interval>& s = cc.c.solution[n];
            const Beta_branch<Interval>& B = cc.c.branch[s.label == 'A' ? 0 : 1];
            const Interval q[5] = {norm2(B.w), norm2(cross(B.w, i)), norm2(s.w1), norm2(s.w2),
                                   norm2(cross(cc.c.g_i, cross(s.w1, s.w2)))};
            const char* names[5] = {"|w|^2", "|w x i|^2", "|w1|^2", "|w2|^2", "|g_i x (w1 x w2)|^2"};
            json e = json::object();
            for (int k = 0; k < 5; ++k) {
                e[names[k]] = enclosure_text(q[k]);
                all = all && TrI::sign(q[k]).certainly_positive();
                refuted = refuted || TrI::sign(q[k]).certainly_zero();
            }
            ev.push_back({{"branch", std::string(1, s.label)}, {"enclosures", e}});
        }
        c.verdict = refuted ? Verdict::refuted : (all ? Verdict::proved : Verdict::undecided);
        c.evidence = {{"branches", ev}};
        cert.claims.push_back(c);
    } else {
        cert.claims.push_back(undecided_claim("lemma-1", "w, w x i, w1, w2, g_i x (w1 x w2) nonzero"));
    }

    // ---- propositions 1, 3, 4
    {
        const Proposition_case& pc = ex.signs;
        const int which = pc.which();
        int admissible = -1;
        if (cc.decided) admissible = (cc.c.log.get(Branch::admissible_A) > 0) + (cc.c.log.get(Branch::admissible_B) > 0);
        const json signs = {{"o_f . f_i", pc.of_dot_f}, {"o_f . g_i", pc.of_dot_g}, {"j2 . v_f", pc.j2_dot_vf},
                            {"k2 . v_f - cos 2eta^", pc.k2vf_minus_cos}, {"v_f != k2", pc.vf_minus_k2 != 0}};
        for (int prop : {1, 3, 4}) {
            Claim c;
            c.id = "proposition-" + std::to_string(prop);
            c.method = data_method;
            c.evidence = {{"signs", signs}, {"applies", which == prop}, {"admissible_betas", admissible}};
            if (which != prop) {
                const char* why = prop == 1 ? (pc.of_dot_g == 0 ? "o_f . g_i = 0" : "o_f . f_i = 0")
                                  : prop == 3 ? "o_f . g_i != 0"
                                              : (pc.of_dot_f != 0 ? "o_f . f_i != 0" : "o_f . g_i = 0 (Proposition 3's case)");
                c.statement = "Proposition " + std::to_string(prop) + " does not apply: " + why;
                c.verdict = Verdict::proved;
            } else if (pc.hypotheses()) {
                c.statement = "Proposition " + std::to_string(prop) +
                              " applies and its hypotheses hold: exactly one of beta_A, beta_B satisfies (35)";
                c.evidence["hypotheses"] = true;
                if (admissible < 0) {
                    c.verdict = Verdict::undecided;
                    c.evidence["reason"] = "admissibility undecided at " + cc.undecided_at;
                } else {
                    c.verdict = admissible == 1 ? Verdict::proved : Verdict::refuted;
                    c.evidence["conclusion_decided_by"] = "the certified construction (interval, escalating)";
                }
            } else {
                c.statement = "Proposition " + std::to_string(prop) +
                              " applies but its hypotheses fail; the number of admissible beta is certified";
                c.evidence["hypotheses"] = false;
                c.verdict = admissible < 0 ? Verdict::undecided : Verdict::proved;
            }
            cert.claims.push_back(c);
        }
    }

    // ---- claims on the emitted curves
    std::vector<Poly> rm_polys;
    if (cc.decided && cc.c.count == 0) {
        Claim c;
        c.id = "interpolants";
        c.statement = "the data admit an interpolant";
        c.method = "interval";
        if (cc.c.branch[0].degree_limited || cc.c.branch[1].degree_limited) {
            // an interpolant exists; only its rho needs a degree above the limit
            c.verdict = Verdict::undecided;
            c.evidence = {{"reason", "an admissible beta exists but rho needs a degree k above --max-degree " + std::to_string(opt.max_degree)}};
        } else {
            c.verdict = Verdict::refuted;
            c.evidence = {{"reason", "(35) fails for both beta_A and beta_B (decided)"}};
        }
        cert.claims.push_back(c);
    }
    if (cc.decided && cc.c.count > 0) {
        Claim c12 = check_constraint12(cert.curves);
        Claim rm = check_rotation_minimizing(cert.curves);
        Claim rn{"r-nonvanishing", "|A(t)|^2 = |r(t)| > 0 on [0, 1] for the emitted curve (Proposition 2)", Verdict::proved,
                 "exact-rational", json::object()};
        Claim rp{"rho-positive", "rho(t) > 0 on [0, 1] for the emitted curve", Verdict::proved, "exact-rational", json::object()};
        Claim ip{"interpolation", "the emitted curve meets the end points, end frames and initial tangent to within " +
                                      short_decimal(opt.interpolation_threshold) + " (relative to the distances for points)",
                 Verdict::proved, "interval", json::object()};
        json ern = json::array(), erp = json::array(), eip = json::array();
        for (std::size_t n = 0; n < cert.curves.size(); ++n) {
            const Rational_curve& rc = cert.curves[n];
            const Solution<Interval>& si = cc.c.solution[n];
            const std::string lab(1, rc.label);
            // (12): the true interpolant (enclosed) and the double run
            const Vec3<Interval> res_true = sandwich(si.A[1], Vec3<Interval>::i()) -
                                            (si.A[2] * Quat<Interval>::pure(Vec3<Interval>::i()) * si.A[0].conj()).vect();
            json dres = nullptr;
            for (int m = 0; m < cd.count; ++m)
                if (cd.solution[m].label == rc.label) {
                    QR Ad[3];
                    for (int j = 0; j < 3; ++j)
                        Ad[j] = QR(exact(cd.solution[m].A[j].w), exact(cd.solution[m].A[j].x), exact(cd.solution[m].A[j].y),
                                   exact(cd.solution[m].A[j].z));
                    dres = upper_decimal(max_abs(constraint12_residual(Ad)));
                }
            c12.evidence["branches"][n]["true_interpolant_residual_bound"] = upper_decimal(TrI::sqrt_nonneg(norm2(res_true)));
            c12.evidence["branches"][n]["double_run_residual_max_abs"] = dres;
            // sup |u' . v| of the double run's curve (its coefficients taken as exact rationals)
            json dbound = nullptr;
            for (int m = 0; m < cd.count; ++m)
                if (cd.solution[m].label == rc.label) {
                    QR Ad[3], Wd[3];
                    for (int j = 0; j < 3; ++j) {
                        Ad[j] = QR(exact(cd.solution[m].A[j].w), exact(cd.solution[m].A[j].x), exact(cd.solution[m].A[j].y), exact(cd.solution[m].A[j].z));
                        Wd[j] = QR(exact(cd.solution[m].W[j].w), exact(cd.solution[m].W[j].x), exact(cd.solution[m].W[j].y), exact(cd.solution[m].W[j].z));
                    }
                    const Rational b = bernstein_ratio_bound(rm_polynomial(Ad, Wd), B_norm2(Ad, Wd));
                    dbound = b < 0 ? json("unbounded") : json(upper_decimal(Rational(2 * b)));
                }
            rm.evidence["branches"][n]["double_curve_sup_abs_u_prime_dot_v_bound"] = dbound;
            // |A|^2 > 0 and rho > 0
            const Positivity pa = positive_on_unit_interval(A_norm2(rc.A));
            if (!pa.decided && rn.verdict == Verdict::proved) rn.verdict = Verdict::undecided;
            else if (pa.decided && !pa.positive) rn.verdict = Verdict::refuted;
            ern.push_back({{"branch", lab}, {"method", pa.method}, {"evidence", pa.evidence}});
            const Positivity pr = positive_bernstein(rc.rho);
            if (!pr.decided && rp.verdict == Verdict::proved) rp.verdict = Verdict::undecided;
            else if (pr.decided && !pr.positive) rp.verdict = Verdict::refuted;
            erp.push_back({{"branch", lab}, {"method", pr.method}, {"evidence", pr.evidence}, {"k", rc.k()},
                           {"k_is_least", si.k_minimal ? "proved" : "undecided (rho_1 at k - 1 may be exactly 0; k is safe)"}});
            // interpolation bounds against the exact data (enclosed)
            const Rational_jet j0 = evaluate(rc, Rational(0)), j1 = evaluate(rc, Rational(1));
            const Prepared<Interval>& p = cc.p;
            const Interval dscale = TrI::to_double(p.initial.d) > TrI::to_double(p.final_.d) ? p.initial.d : p.final_.d;  // any positive scale
            const Vec3<Interval> pi = p.initial.d * p.initial.o, pf = p.final_.d * p.final_.o;
            const Vec3<Interval> ti = p.R * p.data.t_i;  // the user's t_i (exactly rotated back)
            const Vec3<Interval> tu = ti / norm(ti);
            const VR vel = j0.velocity;
            // the tangent direction: enclose the rational velocity, normalise in intervals
            const Vec3<Interval> ve(enclose(vel.x), enclose(vel.y), enclose(vel.z));
            const Vec3<Interval> vn = ve / norm(ve);
            const Interval miss[8] = {distance(j0.position, pi) / dscale, distance(j1.position, pf) / dscale,
                                      distance(j0.u, p.initial.u),        distance(j0.v, p.initial.v),
                                      distance(j1.o, p.final_.o),         distance(j1.u, p.final_.u),
                                      distance(j1.v, p.final_.v),         TrI::sqrt_nonneg(norm2(vn - tu))};
            const char* names[8] = {"position_0", "position_1", "u_0", "v_0", "o_1", "u_1", "v_1", "tangent_0"};
            json e = json::object();
            for (int k = 0; k < 8; ++k) {
                e[names[k]] = upper_decimal(miss[k]);
                const double hi = upper(miss[k]).convert_to<double>(), lo = lower(miss[k]).convert_to<double>();
                if (lo > opt.interpolation_threshold) ip.verdict = Verdict::refuted;
                else if (!(hi <= opt.interpolation_threshold) && ip.verdict == Verdict::proved) ip.verdict = Verdict::undecided;
            }
            eip.push_back({{"branch", lab}, {"upper_bounds", e}});
        }
        rn.evidence = {{"branches", ern}};
        rp.evidence = {{"branches", erp}};
        ip.evidence = {{"branches", eip}};
        cert.claims.push_back(c12);
        cert.claims.push_back(rm);
        cert.claims.push_back(rn);
        cert.claims.push_back(rp);
        cert.claims.push_back(ip);
    } else if (!cc.decided) {
        for (const char* id : {"constraint-12", "omega-dot-o", "r-nonvanishing", "rho-positive", "interpolation"})
            cert.claims.push_back(undecided_claim(id, "needs the certified construction"));
    }

    // ---- double-agreement
    {
        Claim c;
        c.id = "double-agreement";
        c.statement = "the double run returns the certified interpolants (same number, same degrees k, coefficients within 1e-6 relative)";
        c.method = "interval";
        json diffs = json::array();
        // decisions of the construction
        if (cc.decided) {
            for (int b = 0; b < static_cast<int>(Branch::count); ++b) {
                const Branch br = static_cast<Branch>(b);
                if (cc.c.log.has(br) && ctx_d.log.has(br) && cc.c.log.get(br) != ctx_d.log.get(br))
                    diffs.push_back({{"decision", branch_name(br)}, {"double", ctx_d.log.get(br)}, {"certified", cc.c.log.get(br)},
                                     {"decided_by", cc.c.log.from_known(br) ? "exact" : "interval"}});
            }
        }
        // the data predicates
        const auto sgn = [](double x) { return (x > 0) - (x < 0); };
        const Proposition_case& pc = ex.signs;
        const std::pair<const char*, std::pair<int, double>> preds[] = {
            {"o_f . f_i", {pc.of_dot_f, dpd.of_dot_f}},
            {"o_f . g_i", {pc.of_dot_g, dpd.of_dot_g}},
            {"j2 . v_f", {pc.j2_dot_vf, dpd.j2_dot_vf}},
            {"k2 . v_f - cos 2eta^", {pc.k2vf_minus_cos, dpd.k2vf_minus_cos}}};
        for (const auto& pr : preds)
            if (sgn(pr.second.second) != pr.second.first)
                diffs.push_back({{"predicate", pr.first}, {"double_value", pr.second.second}, {"certified_sign", pr.second.first},
                                 {"decided_by", data_method}});
        Proposition_case dcase;
        dcase.of_dot_f = sgn(dpd.of_dot_f);
        dcase.of_dot_g = sgn(dpd.of_dot_g);
        if (dcase.which() != pc.which())
            diffs.push_back({{"proposition", "which applies"}, {"double", dcase.which()}, {"certified", pc.which()}});
        json sols = json::array();
        if (!cc.decided) {
            c.verdict = Verdict::undecided;
            c.evidence["reason"] = "the certified construction is undecided";
        } else {
            bool same = cd.count == cc.c.count, unsure = false;
            for (int n = 0; n < cc.c.count; ++n) {
                const Solution<Interval>& s = cc.c.solution[n];
                // match the double solution by the curve (A coefficients), not by the label
                // the error is relative to the largest coefficient (near o_f = i, lambda and A grow without bound)
                double scale = 1;
                for (int j = 0; j < 3; ++j)
                    for (int k = 0; k < 4; ++k) scale = std::max(scale, std::abs(TrI::to_double(s.A[j][k])));
                int match = -1;
                double best = 1e300, best_lower = 1e300;  // least upper bound (the match) and least lower bound over all
                for (int m = 0; m < cd.count; ++m) {
                    double dist = 0, low = 0;
                    for (int j = 0; j < 3; ++j)
                        for (int k = 0; k < 4; ++k) {
                            const Interval d = TrI::abs(enclose(exact(cd.solution[m].A[j][k])) - s.A[j][k]);
                            dist = std::max(dist, upper(d).convert_to<double>() / scale);
                            // (rounded to double, then shrunk by a relative 1e-12: still a lower bound)
                            low = std::max(low, lower(d).convert_to<double>() / scale * (1 - 1e-12));
                        }
                    best_lower = std::min(best_lower, low);  // a difference is proved only if every double solution is far
                    if (dist < best) {
                        best = dist;
                        match = m;
                    }
                }
                json e = {{"certified_branch", std::string(1, s.label)}, {"certified_k", s.rho.k}};
                if (match >= 0) {
                    e["double_branch"] = std::string(1, cd.solution[match].label);
                    e["double_k"] = cd.solution[match].rho.k;
                    e["max_coefficient_error_bound"] = best;  // relative to max(1, the largest |coefficient|)
                    if (cd.solution[match].label != s.label)
                        diffs.push_back({{"label", "A/B"}, {"double", std::string(1, cd.solution[match].label)},
                                         {"certified", std::string(1, s.label)}});
                    if (cd.solution[match].rho.k != s.rho.k)
                        diffs.push_back({{"degree k of rho", std::string(1, s.label)}, {"double", cd.solution[match].rho.k},
                                         {"certified", s.rho.k}, {"certified_k_is_least", s.k_minimal}});
                    e["max_coefficient_error_lower_bound"] = best_lower;
                    if (cd.solution[match].rho.k != s.rho.k || best_lower > 1e-6) same = false;
                    else if (!(best < 1e-6)) unsure = true;
                } else {
                    same = false;
                }
                sols.push_back(e);
            }
            // refuted only on a proved difference (count, k, or an error certainly above 1e-6); an
            // enclosure too wide to tell leaves the claim undecided
            c.verdict = !same ? Verdict::refuted : (unsure ? Verdict::undecided : Verdict::proved);
            if (same && unsure)
                c.evidence["reason"] = "an enclosure of the certified coefficients is too wide to decide whether the double run's are within 1e-6";
        }
        c.evidence["solutions"] = sols;
        c.evidence["double_count"] = cd.count;
        c.evidence["certified_count"] = cc.decided ? cc.c.count : -1;
        c.evidence["disagreements"] = diffs;
        cert.claims.push_back(c);
    }
    cert.stages = stages;
    return cert;
}

json Certificate::to_json() const {
    json claims_j = json::array();
    for (const Claim& c : claims)
        claims_j.push_back({{"id", c.id}, {"statement", c.statement}, {"verdict", to_string(c.verdict)}, {"method", c.method},
                            {"evidence", c.evidence}});
    json curves_j = json::array();
    for (const Rational_curve& rc : curves) {
        auto q = [](const QR& x) { return json::array({to_string(x.w), to_string(x.x), to_string(x.y), to_string(x.z)}); };
        json rho = json::array();
        for (const Rational& r : rc.rho) rho.push_back(to_string(r));
        curves_j.push_back({{"branch", std::string(1, rc.label)},
                            {"A", {q(rc.A[0]), q(rc.A[1]), q(rc.A[2])}},
                            {"W", {q(rc.W[0]), q(rc.W[1]), q(rc.W[2])}},
                            {"rho", rho},
                            {"rotation_quaternion", q(rc.q)}});
    }
    return {{"verdict", rmdf::to_string(overall())}, {"claims", claims_j},   {"curves", curves_j},
            {"stages", stages},                      {"enclosures", enclosures}, {"double_run", double_run}};
}

}  // namespace rmdf
