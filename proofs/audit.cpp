// `rmdf audit`: certified verdicts on a curve computed elsewhere.
#include <algorithm>
#include <cmath>

#include "rmdf/numeric/bernstein.hpp"

#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/claims.hpp"
#include "rmdf/input/exact_input.hpp"
#include "rmdf/exact/recover.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

Rational exact_number(const json& j, const std::string& field) {
    if (!j.is_string()) throw Input_error(field, "expected a number or an exact expression string");
    const Expr e = Expr::parse(j.get<std::string>(), field);
    if (!e.is_rational()) throw Input_error(field, "must be rational (no sqrt): the audit treats the numbers as exact");
    return evaluate_rational(e, field);
}

QR quat(const json& j, const std::string& f) {
    if (!j.is_array() || j.size() != 4) throw Input_error(f, "expected [w, x, y, z]");
    return {exact_number(j[0], f + "[0]"), exact_number(j[1], f + "[1]"), exact_number(j[2], f + "[2]"), exact_number(j[3], f + "[3]")};
}


VR vector3(const json& j, const std::string& f) {
    if (!j.is_array() || j.size() != 3) throw Input_error(f, "expected [x, y, z]");
    return {exact_number(j[0], f + "[0]"), exact_number(j[1], f + "[1]"), exact_number(j[2], f + "[2]")};
}

/// A rational quaternion q with R(q) = M for an exact rotation matrix M (rows), by Shepperd's
/// table (rotation_quaternion).  A matrix that is orthogonal only to within
/// `tolerance` is accepted; R(q) is then the rotation audited and its distance to M is recorded.
QR rotation_from_matrix(const json& m, const std::string& f, double tolerance, json& evidence) {
    if (!m.is_array() || m.size() != 3) throw Input_error(f, "expected 3 rows [[..], [..], [..]]");
    Rational M[3][3];
    for (int r = 0; r < 3; ++r) {
        const VR row = vector3(m[static_cast<std::size_t>(r)], f + "[" + std::to_string(r) + "]");
        M[r][0] = row.x, M[r][1] = row.y, M[r][2] = row.z;
    }
    Rational defect = 0;  // max |M M^T - I|
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            Rational d = M[a][0] * M[b][0] + M[a][1] * M[b][1] + M[a][2] * M[b][2] - (a == b ? 1 : 0);
            defect = std::max(defect, Rational(abs(d)));
        }
    const Rational det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                         M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    if (!(defect.get_d() <= tolerance))
        throw Input_error(f, "not a rotation: max |M M^T - I| = " + upper_decimal(defect) + " exceeds the tolerance " + short_decimal(tolerance) +
                                 " (option --tolerance)");
    if (det < 0) throw Input_error(f, "a reflection (det M < 0), not a rotation");
    const QR q = rotation_quaternion(M);
    if (norm2(q) == 0) throw Input_error(f, "not a rotation");
    Rational off = 0;  // max |R(q) - M|
    const VR e[3] = {VR(1, 0, 0), VR(0, 1, 0), VR(0, 0, 1)};
    for (int col = 0; col < 3; ++col) {
        const VR c = rotate(q, e[col]);
        off = std::max({off, Rational(abs(c.x - M[0][col])), Rational(abs(c.y - M[1][col])), Rational(abs(c.z - M[2][col]))});
    }
    evidence = {{"rotation_quaternion", {to_string(q.w), to_string(q.x), to_string(q.y), to_string(q.z)}},
                {"orthogonality_defect", upper_decimal(defect)},
                {"max_abs_R_q_minus_M", upper_decimal(off)},
                {"note", off == 0 ? "R(q) == M exactly" : "M is not exactly a rotation: the audit uses R(q), within the recorded distance of M"}};
    return q;
}

/// rho as the list of its Bernstein coefficients (44), or in the compact form of (45)-(47):
/// {"k": K, "rho0": .., "rho1": .., "rhof": ..} (any K >= 2; K as a number or a decimal string).
Exact_rho read_rho(const json& curve) {
    Exact_rho r;
    if (!curve.contains("rho")) throw Input_error("curve.rho", "missing: the Bernstein coefficients of rho(t), or {k, rho0, rho1, rhof}");
    const json& j = curve["rho"];
    if (j.is_object()) {
        for (auto it = j.begin(); it != j.end(); ++it)
            if (it.key() != "k" && it.key() != "rho0" && it.key() != "rho1" && it.key() != "rhof")
                throw Input_error("curve.rho." + it.key(), "unknown field (expected k, rho0, rho1, rhof)");
        for (const char* f : {"k", "rho0", "rho1", "rhof"})
            if (!j.contains(f)) throw Input_error(std::string("curve.rho.") + f, "missing");
        const std::string kt = j["k"].is_string() ? j["k"].get<std::string>() : "";
        if (kt.empty() || kt.size() > 1000 || kt.find_first_not_of("0123456789") != std::string::npos || (kt.size() > 1 && kt[0] == '0'))
            throw Input_error("curve.rho.k", "expected the degree k as a whole number (at most 1000 digits)");
        r.k = mpz_class(kt);
        if (r.k < 2) throw Input_error("curve.rho.k", "the degree k of rho must be at least 2");
        r.rho0 = exact_number(j["rho0"], "curve.rho.rho0");
        r.rho1 = exact_number(j["rho1"], "curve.rho.rho1");
        r.rhof = exact_number(j["rhof"], "curve.rho.rhof");
        return r;
    }
    if (!j.is_array() || j.size() < 2 || j.size() > 100001)
        throw Input_error("curve.rho", "expected the Bernstein coefficients of rho(t) (2 to 100001), or {k, rho0, rho1, rhof}");
    for (std::size_t n = 0; n < j.size(); ++n) r.general.push_back(exact_number(j[n], "curve.rho[" + std::to_string(n) + "]"));
    if (r.general.size() == 2) r.general.insert(r.general.begin() + 1, (r.general[0] + r.general[1]) / 2);  // degree elevation: rho stays the same
    return r;
}

Rational to_rational(const Mpfr& x) {
    mpq_class q;
    mpfr_get_q(q.get_mpq_t(), x.backend().data());
    return q;
}

/// A rational complex w (as the quaternion w + 0 j) that turns the frame (13) of A about o(0),
/// through A -> A w, so that u(0) = u_i: B = A W* w and w j w* = w^2 j, so the frame turns by
/// 2 arg w, and w = |z| + z with z = (u_i . u0) + (u_i . v0) i has arg w = arg z / 2.  Exact when
/// u_i is rational and |z| is rational; otherwise |z| and u_i are rounded at 200 digits (the
/// remaining miss at t = 0 is part of the certified interpolation bounds).
QR alignment(const QR& A0, const Segment_input& in, bool& exact) {
    const Rational n = norm2(A0);
    if (n == 0) {
        exact = false;
        return QR(1, 0, 0, 0);
    }
    const VR u0 = sandwich(A0, VR(0, 1, 0)) / n, v0 = sandwich(A0, VR(0, 0, 1)) / n;
    VR ui;
    exact = in.u_i[0].is_rational() && in.u_i[1].is_rational() && in.u_i[2].is_rational();
    const Interval_precision prec(200);
    if (exact) ui = VR(evaluate_rational(in.u_i[0], "u_i[0]"), evaluate_rational(in.u_i[1], "u_i[1]"), evaluate_rational(in.u_i[2], "u_i[2]"));
    else {
        const Segment<Mpfr> s = evaluate_mpfr(in);
        ui = VR(to_rational(s.u_i.x), to_rational(s.u_i.y), to_rational(s.u_i.z));
    }
    const Rational zr = dot(ui, u0), zi = dot(ui, v0), z2 = zr * zr + zi * zi;
    if (z2 == 0) {
        exact = false;
        return QR(1, 0, 0, 0);
    }
    Rational mod;
    if (!rational_sqrt(z2, mod)) {
        exact = false;
        mod = to_rational(sqrt(Mpfr(z2.get_str())));
    }
    QR w(mod + zr, zi, 0, 0);
    if (norm2(w) == 0) w = QR(0, 1, 0, 0);  // z = -|z|: a half turn, w = i
    return w;
}

json audit_rational_curve(const std::string& data_text, const Segment_input& in, const Rational_curve& c, bool w_given,
                          const json& curve, const Certify_options& opt, std::vector<Claim> leading);

}  // namespace

json audit_control_points(const std::string& data_text, const json& curve, const Certify_options& opt) {
    const Segment_input in = read_segment(parse_json_keeping_numbers(data_text));  // the data must be valid
    for (auto it = curve.begin(); it != curve.end(); ++it)
        if (it.key() != "control_points" && it.key() != "rho")
            throw Input_error("curve." + it.key(), "unknown field (a curve by control points has control_points and rho)");
    const json& cp = curve.at("control_points");
    if (!cp.is_array() || cp.size() != 5) throw Input_error("curve.control_points", "expected 5 control points [x, y, z] of the quartic (10)");
    VR P[5];
    for (int k = 0; k < 5; ++k) P[k] = vector3(cp[static_cast<std::size_t>(k)], "curve.control_points[" + std::to_string(k) + "]");
    const Exact_rho rho = read_rho(curve);
    const Vec3<Poly> r = quartic_from_control_points(P);
    if (r.x.is_zero() && r.y.is_zero() && r.z.is_zero()) throw Input_error("curve.control_points", "all zero");
    const Preimage pre = recover_preimage(r);
    Claim pq{"pythagorean", "the control points are those of a P quartic r = A i A* (8), with A recovered exactly", Verdict::refuted,
             "exact-rational", json::object()};
    if (pre.status == Preimage::Status::found) {
        Rational_curve c;
        c.label = 'X';
        c.given = true;
        c.q = QR(1, 0, 0, 0);  // the control points are in the user's coordinates
        bool exact_alignment = false;
        const QR w = alignment(pre.A[0], in, exact_alignment);
        for (int k = 0; k < 3; ++k) c.A[k] = pre.A[k] * w;
        rmdf_W(c.A, c.W);
        c.rho = rho;
        const Rational scale = pre.scale * norm2(w);
        pq.verdict = Verdict::proved;
        json A = json::array();
        for (const QR& a : c.A) A.push_back({to_string(a.w), to_string(a.x), to_string(a.y), to_string(a.z)});
        pq.evidence = {{"sigma", "|r(t)| = sigma(t), a polynomial of degree " + std::to_string(pre.sigma.degree()) + " in Q[t]"},
                       {"method", "A = a + b j with a = c gcd(a b, |a|^2) over Q(i) (reports/audit.cpp, exact/recover.cpp)"},
                       {"A", A},
                       {"check", "A i A* == " + to_string(scale) + " r(t) exactly in Q[t] (a positive constant factor leaves o, the frame (13) and rho o unchanged)"},
                       {"frame_turn", exact_alignment ? "exact: A right-multiplied by a rational complex w so that u(0) = u_i"
                                                      : "rounded: A right-multiplied by a rational complex w so that u(0) = u_i up to the bound in the interpolation claim"}};
        return audit_rational_curve(data_text, in, c, false, curve, opt, {pq});
    }
    if (pre.status == Preimage::Status::undecided) pq.verdict = Verdict::undecided;
    pq.evidence = {{"reason", pre.reason}};
    Claim rn{"r-nonvanishing", "|r(t)| > 0 on [0, 1]", Verdict::proved, "exact-rational", json::object()};
    const Positivity pn = positive_on_unit_interval(norm2(r));
    rn.verdict = !pn.decided ? Verdict::undecided : pn.positive ? Verdict::proved : Verdict::refuted;
    rn.evidence = {{"method", pn.method}, {"evidence", pn.evidence}};
    const Positivity pr = rho.positive();
    Claim rp{"rho-positive", "rho(t) > 0 on [0, 1]", !pr.decided ? Verdict::undecided : pr.positive ? Verdict::proved : Verdict::refuted, "exact-rational",
             {{"method", pr.method}, {"evidence", pr.evidence}}};
    const std::string why = pre.status == Preimage::Status::not_p_curve
                                ? "no quaternion polynomial A gives these control points (see the claim pythagorean)"
                                : "A was not recovered with rational coefficients: " + pre.reason;
    Certificate cert;  // no curve: the claims that need A are undecided
    cert.claims = {pq, rn, rp};
    for (const char* id : {"constraint-12", "omega-dot-o", "interpolation"})
        cert.claims.push_back({id, "needs A", Verdict::undecided, "exact-rational", {{"reason", why}}});
    json out = certificate_file(cert, data_text, in, opt);
    out["audited_curve"] = curve;
    out.erase("digests");
    out["digests"] = section_digests(out);
    return out;
}

json audit_curve(const std::string& data_text, const json& curve, const Certify_options& opt) {
    const Segment_input in = read_segment(parse_json_keeping_numbers(data_text));
    // ---- the given curve, as exact rationals
    Rational_curve c;
    c.label = 'X';
    c.given = true;
    bool w_given = false;
    json rotation_evidence;
    if (!curve.is_object()) throw Input_error("curve", "expected an object with A, rho and frame");
    if (curve.contains("control_points")) return audit_control_points(data_text, curve, opt);
    for (auto it = curve.begin(); it != curve.end(); ++it) {
        static const char* known[] = {"A", "W", "rho", "rotation_quaternion", "rotation_matrix", "frame"};
        bool ok = false;
        for (const char* k : known) ok = ok || it.key() == k;
        if (!ok) throw Input_error("curve." + it.key(), "unknown field (expected A, W, rho, rotation_quaternion or rotation_matrix, frame)");
    }
    if (!curve.contains("A")) throw Input_error("curve.A", "missing field (the quaternion coefficients A0, A1, A2 of (9))");
    if (!curve["A"].is_array() || curve["A"].size() != 3) throw Input_error("curve.A", "expected the three quaternions [A0, A1, A2] of (9)");
    for (int j = 0; j < 3; ++j) c.A[j] = quat(curve["A"].at(static_cast<std::size_t>(j)), "curve.A[" + std::to_string(j) + "]");
    if (curve.contains("W")) {
        w_given = true;
        if (!curve["W"].is_array() || curve["W"].size() != 3) throw Input_error("curve.W", "expected the three quaternions [W0, W1, W2] of (14)");
        for (int j = 0; j < 3; ++j) c.W[j] = quat(curve["W"].at(static_cast<std::size_t>(j)), "curve.W[" + std::to_string(j) + "]");
    } else {
        if (norm2(c.A[0]) == 0) throw Input_error("curve.A[0]", "zero quaternion");
        rmdf_W(c.A, c.W);
    }
    c.rho = read_rho(curve);
    if (curve.contains("frame") && !curve["frame"].is_string()) throw Input_error("curve.frame", "expected \"standard\" or \"user\"");
    const std::string frame = curve.contains("frame") ? curve["frame"].get<std::string>() : "standard";
    if (frame == "user") c.q = QR(1, 0, 0, 0);
    else if (frame == "standard") {
        if (curve.contains("rotation_quaternion") && curve.contains("rotation_matrix"))
            throw Input_error("curve.rotation_matrix", "give the rotation once: rotation_quaternion or rotation_matrix");
        if (curve.contains("rotation_matrix")) c.q = rotation_from_matrix(curve["rotation_matrix"], "curve.rotation_matrix", opt.tolerance, rotation_evidence);
        else if (!curve.contains("rotation_quaternion"))
            throw Input_error("curve.rotation_quaternion",
                              "missing: a curve in the standard frame needs the rotation to the user's (rotation_quaternion q, x -> q x q*/|q|^2, "
                              "or rotation_matrix, rows)");
        else {
            c.q = quat(curve["rotation_quaternion"], "curve.rotation_quaternion");
            if (norm2(c.q) == 0) throw Input_error("curve.rotation_quaternion", "zero quaternion");
        }
    } else throw Input_error("curve.frame", "expected \"standard\" or \"user\"");
    if (norm2(c.A[0]) == 0 || norm2(c.A[2]) == 0) throw Input_error("curve.A", "A0 and A2 must be nonzero");
    json out = audit_rational_curve(data_text, in, c, w_given, curve, opt, {});
    if (!rotation_evidence.is_null()) {
        out["rotation_from_matrix"] = rotation_evidence;
        out.erase("digests");
        out["digests"] = section_digests(out);
    }
    return out;
}

namespace {

/// The speed |o'(0)| of a curve's polar indicatrix (13), in double: o = r/|r|, r = A i A*.
double start_speed(const Rational_curve& c) {
    const VR i(1, 0, 0);
    const QR dA = Rational(2) * (c.A[1] - c.A[0]);
    const VR r = sandwich(c.A[0], i), dr = sandwich2(dA, i, c.A[0]);
    const Rational n = norm2(c.A[0]);
    const VR o = r / n, perp = dr - o * dot(o, dr);
    return std::sqrt(norm2(perp).get_d()) / n.get_d();
}

/// The given curve g against a certified interpolant r, up to the Moebius reparametrization
/// s = a t / ((1 - t) + a t) that maps the one onto the other (MATH-NOTES 7; a = |o_g'(0)| / |o_r'(0)|,
/// rounded to 24 bits): frames g(t) against r(s(t)), positions g(t) against rho~(t) o_r(s(t)) with rho~
/// the rho of (45)-(47) for the reparametrized curve (mu~ = a mu, its least k).
json compare_to_interpolant(const Rational_curve& g, const Rational_curve& r, double scale) {
    const double a_est = start_speed(g) / start_speed(r);
    Rational a = 1;
    if (std::isfinite(a_est) && a_est > 0) {
        mpfr_t m;
        mpfr_init2(m, 24);
        mpfr_set_d(m, a_est, MPFR_RNDN);
        mpfr_get_q(a.get_mpq_t(), m);
        mpfr_clear(m);
    }
    // rho of the reparametrized interpolant: (46) with X = mu s_i / c_i = k (rho_1 / rho_0 - 1), times a
    Rho<double> rt;
    const double X = r.rho.degree().get_d() * Rational(r.rho.coefficient(1) / r.rho.coefficient(0) - 1).get_d() * a.get_d();
    rt.k = std::max(2.0, std::floor(-X) + 1);
    rt.rho0 = r.rho.value0().get_d();
    rt.rhof = r.rho.value1().get_d();
    rt.rho1 = rt.rho0 * (1 + X / rt.k);
    double dp = 0, df = 0;
    const Interval_precision prec(30);
    for (int j = 0; j <= 64; ++j) {
        const Rational t(j, 64), s = a * t / ((1 - t) + a * t);
        const Rational_jet x = evaluate(g, t), y = evaluate(r, s);
        auto d = [](const VR& u, const VR& v) { return std::sqrt(norm2(VR(u - v)).get_d()); };
        df = std::max({df, d(x.o, y.o), d(x.u, y.u), d(x.v, y.v)});
        Vec3<Interval> pg, vg;
        enclose_position(g, t, pg, vg);
        const double rho = rt.value(t.get_d());
        const Vec3<double> p(Scalar_traits<Interval>::to_double(pg.x), Scalar_traits<Interval>::to_double(pg.y), Scalar_traits<Interval>::to_double(pg.z));
        dp = std::max(dp, norm(p - Vec3<double>(rho * y.o.x.get_d(), rho * y.o.y.get_d(), rho * y.o.z.get_d())));
    }
    const bool frames = df < 1e-6, path = dp / scale < 1e-6;
    return {{"certified_branch", std::string(1, r.label)},
            {"moebius_a", to_string(a)},
            {"max_frame_difference", df},
            {"max_position_difference", dp},
            {"frames_match", frames},
            {"matches", frames && path}};
}

json audit_rational_curve(const std::string& data_text, const Segment_input& in, const Rational_curve& c, bool w_given,
                          const json& curve, const Certify_options& opt, std::vector<Claim> leading) {

    // ---- the certified interpolants of the data, to compare with
    const Certificate ref = certify(in, opt);
    // ---- claims on the given curve, through the same exact checks as certify
    Certificate cert;
    cert.curves = {c};
    Claim c12 = prove_constraint_12(cert.curves);
    Claim rm = prove_omega_dot_o(cert.curves);
    c12.statement = "the given curve satisfies (12) exactly over Q";
    rm.statement = "the frame (13) of the given coefficients is rotation-minimizing: U' . V == 0 in Q[t]";
    Claim rn{"r-nonvanishing", "|A(t)|^2 > 0 on [0, 1] for the given curve", Verdict::proved, "exact-rational", json::object()};
    const Positivity pa = positive_on_unit_interval(A_norm2(c.A));
    rn.verdict = !pa.decided ? Verdict::undecided : pa.positive ? Verdict::proved : Verdict::refuted;
    rn.evidence = {{"branches", {{{"branch", "X"}, {"method", pa.method}, {"evidence", pa.evidence}}}}};
    Claim rp{"rho-positive", "rho(t) > 0 on [0, 1] for the given curve", Verdict::proved, "exact-rational", json::object()};
    const Positivity pr = c.rho.positive();
    rp.verdict = !pr.decided ? Verdict::undecided : pr.positive ? Verdict::proved : Verdict::refuted;
    rp.evidence = {{"branches", {{{"branch", "X"}, {"method", pr.method}, {"evidence", pr.evidence}, {"k", integer_json(c.k())}}}}};
    // sup |omega . o| always reported, zero exactly when the identity holds
    {
        // sup |u' . v| = sup 2 |(B* B')_i| / |B|^2, refined by Bernstein subdivision to within 2x of a value attained
        const Poly P = rm_polynomial(c.A, c.W);
        const Sup_bound b = sup_ratio(P, B_norm2(c.A, c.W));
        json& e = rm.evidence["branches"][0];
        if (b.unbounded) {
            e["sup_abs_omega_dot_o_bound"] = "unbounded: |B(t)|^2 is not proved positive on [0, 1] (the frame (13) is not defined everywhere)";
        } else {
            e["sup_abs_omega_dot_o_bound"] = upper_decimal(Rational(2 * b.upper));
            e["sup_abs_omega_dot_o_attained"] = upper_decimal(Rational(2 * b.lower));
            e["bernstein_pieces"] = b.pieces;
        }
        if (w_given) rm.evidence["W"] = "given with the curve";
    }
    // interpolation misses against the exact data
    Claim ip{"interpolation", "the given curve meets the end points, end frames and initial tangent to within " + short_decimal(opt.interpolation_threshold),
             Verdict::proved, "interval", json::object()};
    json match = json::array();
    {
        const Interval_precision prec(40);
        using TrI = Scalar_traits<Interval>;
        const Rational_jet j0 = evaluate(c, Rational(0)), j1 = evaluate(c, Rational(1));
        const std::array<Interval, 8> miss = end_data_misses(in, {j0.position, j1.position, j0.u, j0.v, j1.o, j1.u, j1.v, j0.velocity});
        const Segment<Interval> s = evaluate_interval(in);
        const Interval scale = TrI::to_double(norm(s.p_i)) > TrI::to_double(norm(s.p_f)) ? norm(s.p_i) : norm(s.p_f);
        const char* const* names = end_data_names;
        json e = json::object();
        for (int k = 0; k < 8; ++k) {
            e[names[k]] = upper_decimal(miss[k]);
            if (lower(miss[k]).convert_to<double>() > opt.interpolation_threshold) ip.verdict = Verdict::refuted;
            else if (!(upper(miss[k]).convert_to<double>() <= opt.interpolation_threshold) && ip.verdict == Verdict::proved)
                ip.verdict = Verdict::undecided;
        }
        ip.evidence = {{"branches", {{{"branch", "X"}, {"upper_bounds", e}}}}};
        // distance to each certified interpolant, up to a Moebius reparametrization (65 samples)
        for (const Rational_curve& r : ref.curves) match.push_back(compare_to_interpolant(c, r, TrI::to_double(scale)));
    }
    Claim mt{"matches-interpolant",
             "the given curve is one of the certified interpolants of the data, up to a Moebius reparametrization t -> a t / ((1 - t) + a t): "
             "its frames match at 65 samples to 1e-6, and its path matches the interpolant's with the rho of (45)-(47) for that a",
             Verdict::refuted, "exact-rational", {{"comparisons", match}, {"certified_verdict", to_string(ref.overall())}}};
    for (const json& m : match)
        if (m["matches"] == true) mt.verdict = Verdict::proved;
    if (ref.curves.empty()) {
        mt.verdict = Verdict::refuted;
        mt.evidence["reason"] = "the data admit no certified interpolant";
    }
    cert.claims = leading;
    for (const Claim& k : {c12, rm, rn, rp, ip, mt}) cert.claims.push_back(k);
    json out = certificate_file(cert, data_text, in, opt);
    out["curves"][0]["W_given"] = w_given;
    out["audited_curve"] = curve;
    out.erase("digests");
    out["digests"] = section_digests(out);
    return out;
}

}  // namespace

}  // namespace rmdf
