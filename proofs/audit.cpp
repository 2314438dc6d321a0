// `rmdf audit` (kind "audit", reports/CERTIFICATE.md): certified verdicts on a curve computed
// elsewhere, and whether it is one of the certified interpolants of the data (the reference).
#include <algorithm>
#include <cmath>

#include "rmdf/exact/decimal.hpp"
#include "rmdf/exact/quadratic_tower.hpp"
#include "rmdf/exact/recover.hpp"
#include "rmdf/input/exact_input.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/audit_curve.hpp"
#include "rmdf/verify/data_facts.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

/// A rational complex w (as the quaternion w + 0 j) that turns the frame (13) of A about o(0),
/// through A -> A w, so that u(0) = u_i: B = A W* w and w j w* = w^2 j, so the frame turns by
/// 2 arg w, and w = |z| + z with z = (u_i . u0) + (u_i . v0) i has arg w = arg z / 2.  Exact when
/// u_i is rational and |z| is rational; otherwise |z| and u_i are rounded at 200 digits (the
/// remaining miss at t = 0 is part of the certified interpolation bounds).
QR alignment(const QR& A0, const Segment_input& in) {
    const Rational n = norm2(A0);
    const VR u0 = sandwich(A0, VR(0, 1, 0)) / n, v0 = sandwich(A0, VR(0, 0, 1)) / n;
    VR ui;
    const Interval_precision prec(200);
    if (in.u_i[0].is_rational() && in.u_i[1].is_rational() && in.u_i[2].is_rational()) {
        ui = VR(evaluate_rational(in.u_i[0], "u_i[0]"), evaluate_rational(in.u_i[1], "u_i[1]"), evaluate_rational(in.u_i[2], "u_i[2]"));
    } else {
        const Segment<Mpfr> s = evaluate_mpfr(in);
        ui = VR(to_rational(s.u_i.x), to_rational(s.u_i.y), to_rational(s.u_i.z));
    }
    const Rational zr = dot(ui, u0), zi = dot(ui, v0), z2 = zr * zr + zi * zi;
    if (z2 == 0) return QR(1, 0, 0, 0);
    Rational mod;
    // (numerator over denominator: Mpfr reads no "p/q" text -- "5/9" was an internal error for every curve
    // whose frame at t = 0 must turn toward u_i by an irrational angle)
    if (!rational_sqrt(z2, mod)) mod = to_rational(sqrt(Mpfr(z2.get_num().get_str()) / Mpfr(z2.get_den().get_str())));
    QR w(mod + zr, zi, 0, 0);
    if (norm2(w) == 0) w = QR(0, 1, 0, 0);  // z = -|z|: a half turn, w = i
    return w;
}

Rational_curve curve_of(const Audited_curve& g) {
    Rational_curve c;
    c.label = 'X';
    c.given = true;
    for (int j = 0; j < 3; ++j) c.A[j] = g.A[j], c.W[j] = g.W[j];
    c.q = g.q;
    c.rho.k = g.k;
    c.rho.rho0 = g.rho0, c.rho.rho1 = g.rho1, c.rho.rhof = g.rhof;
    c.rho.general = g.rho_list;
    return c;
}

Vec3<Lazy> lazy(const VR& v) { return {Lazy(v.x), Lazy(v.y), Lazy(v.z)}; }

/// Whether the frame (13) of c is defined at t: |B(t)|^2 = |A(t)|^2 |W(t)|^2 != 0 (an audited curve
/// may pass through A = 0, where (13) divides by zero).
bool frame_defined(const Rational_curve& c, const Rational& t) {
    const Rational u = 1 - t;
    auto at = [&](const QR(&C)[3]) {
        QR x;
        for (int k = 0; k < 4; ++k) x[k] = u * u * C[0][k] + 2 * u * t * C[1][k] + t * t * C[2][k];
        return x;
    };
    return norm2(at(c.A)) != 0 && norm2(at(c.W)) != 0;
}

/// The given curve g against the true interpolant of r's branch, as the checker derives it (the
/// data's facts, rmdf/verify/data_facts.hpp: match_true_interpolant), up to the Moebius
/// reparametrization s = a t / ((1 - t) + a t) that maps it onto g; `a` (out) in double for the
/// measured annotation.
json compare_to_interpolant(const Data_facts& facts, const Rational_curve& g, const Rational_curve& r, const Frame_turn& turn, bool& matches,
                            bool& beyond, double& a) {
    std::vector<std::array<Vec3<Lazy>, 3>> frames;  // (up to the first sample where g's frame is undefined)
    for (int j = 0; j <= 64; ++j) {
        const Rational t(j, 64);
        if (!frame_defined(g, t)) break;
        const Rational_jet x = evaluate_frame(g, t);
        std::array<Vec3<Lazy>, 3> mine = {lazy(x.o), lazy(x.u), lazy(x.v)};
        if (turn.on) {
            const Vec3<Lazy> u = turn.c * mine[1] + turn.s * mine[2], v = turn.c * mine[2] - turn.s * mine[1];
            mine[1] = u, mine[2] = v;
        }
        frames.push_back(mine);
    }
    std::vector<Rational> rho;
    for (mpz_class j = 0; j <= g.rho.degree() && (g.rho.compact() ? j < 3 : true); ++j) rho.push_back(g.rho.coefficient(j));
    const True_match t = match_true_interpolant(facts, r.label - 'A', end_speed2(g.A, 0), frames, g.rho.degree(), rho, format::match_threshold());
    matches = t.matches;
    beyond = t.beyond;
    a = std::sqrt(Scalar_traits<Lazy>::to_double(t.a2));
    if (t.beyond)
        return {{"certified_branch", std::string(1, r.label)},
                {"moebius_a_squared", decimal_text(t.a2, format::digits, Rounding::away)},
                {"compared", false}};
    return {{"certified_branch", std::string(1, r.label)},
            {"moebius_a_squared", decimal_text(t.a2, format::digits, Rounding::away)},
            {"frames_match", t.frames},
            {"rho_matches", t.rho},
            {"matches", t.matches}};
}

/// What the certifier measured of the comparison, in double (an annotation): the largest distance
/// of the frames at the 65 matched parameters.
json measured(const Rational_curve& g, const Rational_curve& r, double a) {
    double df = 0;
    for (int j = 0; j <= 64; ++j) {
        const Rational t(j, 64);
        const double s = a * t.get_d() / ((1 - t.get_d()) + a * t.get_d());
        if (!std::isfinite(s)) return {{"certified_branch", std::string(1, r.label)}, {"max_frame_difference", 2.0}};
        if (!frame_defined(g, t) || !frame_defined(r, Rational(s)))
            return {{"certified_branch", std::string(1, r.label)}, {"max_frame_difference", 2.0}};
        const Rational_jet x = evaluate_frame(g, t), y = evaluate_frame(r, Rational(s));
        auto d = [](const VR& u, const VR& v) { return std::sqrt(norm2(VR(u - v)).get_d()); };
        df = std::max({df, d(x.o, y.o), d(x.u, y.u), d(x.v, y.v)});
    }
    return {{"certified_branch", std::string(1, r.label)}, {"max_frame_difference", df}};
}

}  // namespace

json audit_curve(const std::string& data_text, const std::string& curve_text, const Certify_options& opt) {
    const Segment_input in = read_segment(parse_json_keeping_numbers(data_text));
    const Audited_curve given = read_audited_curve(curve_text, opt.tolerance);
    const Certificate ref = certify(in, opt);  // the certified interpolants of the data
    Tower_budget budget(Tower::max_run_work);  // the comparisons their own tower work
    const Tower_budget::Scope budget_scope(budget);
    Lazy_arena arena;
    const Lazy_arena::Scope scope(arena);
    const Lazy_data data = lazy_data(in, opt.tolerance);
    std::vector<Claim> claims;
    json recovered = nullptr;
    Rational_curve g = curve_of(given);
    bool have_A = !given.by_control_points;
    if (given.by_control_points) {
        const Vec3<Poly> r = quartic_from_control_points(given.control_points);
        const Preimage pre = recover_preimage(r);
        Claim pq{"pythagorean", format::audit_statement("pythagorean"), Verdict::refuted, format::exact_rational, {{"reason", pre.reason}}};
        if (pre.status == Preimage::Status::found) {
            // (as for a curve given by A, read_audited_curve: a P quartic whose A has no frame (13) -- A0 or A2
            // zero, (A0* A1)_{1,i} = 0, W2 = 0 -- is no camera motion; it was a division by zero)
            if (norm2(pre.A[0]) == 0 || norm2(pre.A[2]) == 0)
                throw Input_error("curve.control_points", "the A recovered from them has A0 or A2 zero: the frame (13) is undefined at an end");
            if (norm2(part_1i(pre.A[0].conj() * pre.A[1])) == 0)
                throw Input_error("curve.control_points",
                                  "the A recovered from them has (A0* A1)_{1,i} = 0: W of (14), the frame (13), is undefined");
            const QR w = alignment(pre.A[0], in);
            for (int k = 0; k < 3; ++k) g.A[k] = pre.A[k] * w;
            rmdf_W(g.A, g.W);
            if (norm2(g.W[2]) == 0)
                throw Input_error("curve.control_points", "the A recovered from them gives W2 of (14) = 0: the frame (13) is undefined at t = 1");
            g.q = QR(1, 0, 0, 0);  // the control points are in the user's coordinates
            pq.verdict = Verdict::proved;
            pq.evidence = {{"scale", to_string(pre.scale * norm2(w))}};
            recovered = {{"A", curve_json(g)["A"]}};
            have_A = true;
        } else if (pre.status == Preimage::Status::undecided) {
            pq.verdict = Verdict::undecided;
        }
        claims.push_back(pq);
        if (!have_A) {
            const Positivity pn = positive_on_unit_interval(norm2(r));
            claims.push_back({"r-nonvanishing",
                              "|r(t)| > 0 on [0, 1]",
                              !pn.decided   ? Verdict::undecided
                              : pn.positive ? Verdict::proved
                                            : Verdict::refuted,
                              format::exact_rational,
                              {{"method", pn.method}, {"evidence", pn.evidence}}});
            claims.push_back(prove_rho_positive({g}, format::audit_statement("rho-positive")));
            const std::string why = pre.status == Preimage::Status::not_p_curve
                                        ? "no quaternion polynomial A gives these control points (see the claim pythagorean)"
                                        : "A was not recovered with rational coefficients: " + pre.reason;
            for (const char* id : {"constraint-12", "omega-dot-o", "interpolation", "matches-interpolant"})
                claims.push_back({id, format::audit_statement(id), Verdict::undecided, "", {{"reason", why}}});
        }
    }
    json comparisons = json::array(), measures = json::array();
    if (have_A && norm2(evaluate(g, Rational(0)).velocity) == 0) throw Input_error("curve", "rho'(0) = 0: the curve has no direction at t = 0");
    if (have_A && norm2(evaluate(g, Rational(1)).velocity) == 0) throw Input_error("curve", "rho'(1) = 0: the curve has no direction at t = 1");
    if (have_A) {
        claims.push_back(prove_constraint_12({g}, format::audit_statement("constraint-12")));
        claims.push_back(prove_omega_dot_o({g}, format::audit_statement("omega-dot-o")));
        claims.push_back(prove_r_nonvanishing({g}, format::audit_statement("r-nonvanishing")));
        claims.push_back(prove_rho_positive({g}, format::audit_statement("rho-positive")));
        // by control points: the frame claims on the frame turned to the data (A is known up to A e^(i theta))
        const Frame_turn turn = given.by_control_points ? turn_to_data(g, data) : Frame_turn{};
        claims.push_back(prove_interpolation({g}, data, format::audit_statement("interpolation"), turn));
        bool any = false, beyond = false;
        const Data_facts facts = derive_data_facts(in, tolerance_rational(opt.tolerance));
        for (const Rational_curve& r : ref.curves) {
            bool m = false, far = false;
            double a = 0;
            comparisons.push_back(compare_to_interpolant(facts, g, r, turn, m, far, a));
            any = any || m;
            beyond = beyond || far;
            // (a^2 beyond double or beyond the comparison's budget: no measure, as for a = 0)
            if (!far && a > 0 && std::isfinite(a)) measures.push_back(measured(g, r, a));
        }
        const bool refused = !witness_json(ref)["refused"].empty();
        Claim mt{"matches-interpolant",
                 format::audit_statement("matches-interpolant"),
                 any ? Verdict::proved : (refused || beyond ? Verdict::undecided : Verdict::refuted),
                 format::exact_algebraic,
                 {{"comparisons", comparisons}, {"certified_verdict", to_string(ref.overall())}}};
        if (!any && refused) mt.evidence["reason"] = "an interpolant of the data is refused by max_degree: the curve may be that one";
        else if (!any && beyond) mt.evidence["reason"] = format::moebius_beyond_reason();
        else if (ref.curves.empty()) mt.evidence["reason"] = "the data admit no certified interpolant";
        claims.push_back(mt);
    }
    Certificate out;
    out.claims = claims;
    // the audit's verdict includes its reference's (the checker derives it so: verify/audit.cpp)
    out.claims.push_back({"reference", "", ref.overall(), "", json::object()});
    json cert = {{"format", format::name},
                 {"version", format::version},
                 {"kind", "audit"},
                 {"statement", {{"input", data_text}, {"curve", curve_text}, {"options", options_json(opt)}}},
                 {"parsed", {{"data", parsed_json(in)}, {"curve", parsed_json(given)}}},
                 {"witness", {{"recovered", recovered}, {"reference", witness_json(ref)}}},
                 {"claims", claims_json(claims)},
                 {"reference", {{"claims", claims_json(ref.claims)}, {"verdict", to_string(ref.overall())}}},
                 {"verdict", to_string(out.overall())},
                 {"annotations",
                  {{"toolkit", toolkit_json()},
                   {"reference",
                    {{"double_run", ref.double_run ? double_run_json(*ref.double_run) : json()},
                     {"double_agreement", double_agreement_json(ref.double_agreement)},
                     {"enclosures", ref.construction ? enclosures_json(*ref.construction) : json()},
                     {"stages", ref.stages}}},
                   {"comparisons", measures}}}};
    seal(cert);
    return cert;
}

}  // namespace rmdf
