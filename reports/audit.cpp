// `rmdf audit`: certified verdicts on a curve computed elsewhere.
#include <cmath>

#include "rmdf/certificate.hpp"
#include "rmdf/certify.hpp"
#include "rmdf/exact_input.hpp"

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

/// The monic square root of a monic polynomial p of even degree, when p is a square in Q[t]
/// (a monic real square root of a monic rational polynomial is rational).
bool monic_sqrt(const Poly& p, Poly& m) {
    const int d = p.degree();
    if (d < 0 || d % 2) return false;
    const int h = d / 2;
    std::vector<Rational> c(static_cast<std::size_t>(h) + 1);
    c[static_cast<std::size_t>(h)] = 1;
    // match the coefficients of t^(d-1) .. t^h of m^2 to those of p
    for (int k = h - 1; k >= 0; --k) {
        Rational s = 0;
        for (int i = k + 1; i <= h; ++i) {
            const int j = h + k - i;  // c_i c_j contributes to t^(h + k)
            if (j >= k + 1 && j <= h) s += c[static_cast<std::size_t>(i)] * c[static_cast<std::size_t>(j)];
        }
        c[static_cast<std::size_t>(k)] = (p.coefficient(h + k) - s) / 2;
    }
    m = Poly(c);
    return (m * m - p).is_zero();
}

}  // namespace

json audit_control_points(const std::string& data_text, const json& curve) {
    read_segment(parse_json_keeping_numbers(data_text));  // the data must be valid
    const json& cp = curve.at("control_points");
    if (!cp.is_array() || cp.size() != 5) throw Input_error("curve.control_points", "expected 5 control points [x, y, z] of the quartic (10)");
    Vec3<Poly> r;
    const Poly t = Poly::t(), s = Poly(1) - t;
    const int binom[5] = {1, 4, 6, 4, 1};
    for (int k = 0; k < 5; ++k) {
        const std::string f = "curve.control_points[" + std::to_string(k) + "]";
        if (!cp[static_cast<std::size_t>(k)].is_array() || cp[static_cast<std::size_t>(k)].size() != 3) throw Input_error(f, "expected [x, y, z]");
        Poly b = Poly(binom[k]);
        for (int a = 0; a < 4 - k; ++a) b = b * s;
        for (int a = 0; a < k; ++a) b = b * t;
        for (int c = 0; c < 3; ++c) r[c] += b * Poly(exact_number(cp[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)], f + "[" + std::to_string(c) + "]"));
    }
    const Poly N = norm2(r);
    Claim pq{"pythagorean", "the control points are those of a P quartic r = A i A* (|r(t)|^2 is the square of a polynomial)",
             Verdict::refuted, "exact-rational", json::object()};
    Poly m;
    const Rational lead = N.coefficient(N.degree());
    if (N.degree() >= 0 && lead > 0 && monic_sqrt(N / Poly(lead), m)) {
        pq.verdict = Verdict::proved;
        pq.evidence = {{"sigma", "|r(t)| = sqrt(" + to_string(lead) + ") m(t)"}, {"m_degree", m.degree()}};
    } else {
        pq.evidence = {{"reason", "|r(t)|^2 (degree " + std::to_string(N.degree()) + ") is not the square of a polynomial, so no quadratic A gives r = A i A*"}};
    }
    Claim rn{"r-nonvanishing", "|r(t)| > 0 on [0, 1]", Verdict::proved, "exact-rational", json::object()};
    const Positivity pn = positive_on_unit_interval(N);
    rn.verdict = pn.positive ? Verdict::proved : Verdict::refuted;
    rn.evidence = {{"method", pn.method}, {"evidence", pn.evidence}};
    std::vector<Claim> claims{pq, rn};
    if (curve.contains("rho")) {
        std::vector<Rational> rho;
        for (std::size_t j = 0; j < curve["rho"].size(); ++j) rho.push_back(exact_number(curve["rho"][j], "curve.rho[" + std::to_string(j) + "]"));
        if (rho.size() < 2) throw Input_error("curve.rho", "at least 2 coefficients");
        const Positivity pr = positive_bernstein(rho);
        claims.push_back({"rho-positive", "rho(t) > 0 on [0, 1]", pr.positive ? Verdict::proved : Verdict::refuted, "exact-rational",
                          {{"method", pr.method}, {"evidence", pr.evidence}}});
    }
    for (const char* id : {"constraint-12", "omega-dot-o", "interpolation"})
        claims.push_back({id, "needs A", Verdict::undecided, "exact-rational",
                          {{"reason", "recovering A from control points needs square roots (algebraic numbers); this version audits "
                                      "such claims only from quaternion coefficients"}}});
    bool refuted = false, undecided = false;
    json cj = json::array();
    for (const Claim& c : claims) {
        refuted = refuted || c.verdict == Verdict::refuted;
        undecided = undecided || c.verdict == Verdict::undecided;
        cj.push_back({{"id", c.id}, {"statement", c.statement}, {"verdict", to_string(c.verdict)}, {"method", c.method}, {"evidence", c.evidence}});
    }
    return {{"format", "rmdf-audit-control-points"}, {"version", 1}, {"claims", cj},
            {"verdict", refuted ? "refuted" : (undecided ? "undecided" : "proved")}, {"audited_curve", curve}};
}

json audit_curve(const std::string& data_text, const json& curve, const Certify_options& opt) {
    const Segment_input in = read_segment(parse_json_keeping_numbers(data_text));
    // ---- the given curve, as exact rationals
    Rational_curve c;
    c.label = 'X';
    bool w_given = false;
    if (!curve.is_object()) throw Input_error("curve", "expected an object with A, rho and frame");
    if (curve.contains("control_points")) return audit_control_points(data_text, curve);
    for (auto it = curve.begin(); it != curve.end(); ++it) {
        static const char* known[] = {"A", "W", "rho", "rotation_quaternion", "frame"};
        bool ok = false;
        for (const char* k : known) ok = ok || it.key() == k;
        if (!ok) throw Input_error("curve." + it.key(), "unknown field (expected A, W, rho, rotation_quaternion, frame)");
    }
    if (!curve.contains("A")) throw Input_error("curve.A", "missing field (the quaternion coefficients A0, A1, A2 of (9))");
    for (int j = 0; j < 3; ++j) c.A[j] = quat(curve["A"].at(static_cast<std::size_t>(j)), "curve.A[" + std::to_string(j) + "]");
    if (curve.contains("W")) {
        w_given = true;
        for (int j = 0; j < 3; ++j) c.W[j] = quat(curve["W"].at(static_cast<std::size_t>(j)), "curve.W[" + std::to_string(j) + "]");
    } else {
        if (norm2(c.A[0]) == 0) throw Input_error("curve.A[0]", "zero quaternion");
        rmdf_W(c.A, c.W);
    }
    if (!curve.contains("rho") || !curve["rho"].is_array() || curve["rho"].size() < 2 || curve["rho"].size() > 100001)
        throw Input_error("curve.rho", "expected the Bernstein coefficients of rho(t) (at least 2)");
    for (std::size_t j = 0; j < curve["rho"].size(); ++j) c.rho.push_back(exact_number(curve["rho"][j], "curve.rho[" + std::to_string(j) + "]"));
    if (c.rho.size() == 2) c.rho.insert(c.rho.begin() + 1, (c.rho[0] + c.rho[1]) / 2);  // degree elevation: rho stays the same
    const std::string frame = curve.contains("frame") ? curve["frame"].get<std::string>() : "standard";
    if (frame == "user") c.q = QR(1, 0, 0, 0);
    else if (frame == "standard") {
        if (!curve.contains("rotation_quaternion"))
            throw Input_error("curve.rotation_quaternion", "missing: a curve in the standard frame needs the rotation q to the user's (x -> q x q*/|q|^2)");
        c.q = quat(curve["rotation_quaternion"], "curve.rotation_quaternion");
        if (norm2(c.q) == 0) throw Input_error("curve.rotation_quaternion", "zero quaternion");
    } else throw Input_error("curve.frame", "expected \"standard\" or \"user\"");
    if (norm2(c.A[0]) == 0 || norm2(c.A[2]) == 0) throw Input_error("curve.A", "A0 and A2 must be nonzero");

    // ---- the certified interpolants of the data, to compare with
    const Certificate ref = certify(in, opt);
    // ---- claims on the given curve, through the same exact checks as certify
    Certificate cert;
    cert.curves = {c};
    Claim c12 = check_constraint12(cert.curves);
    Claim rm = check_rotation_minimizing(cert.curves);
    c12.statement = "the given curve satisfies (12) exactly over Q";
    rm.statement = "the frame (13) of the given coefficients is rotation-minimizing: U' . V == 0 in Q[t]";
    Claim rn{"r-nonvanishing", "|A(t)|^2 > 0 on [0, 1] for the given curve", Verdict::proved, "exact-rational", json::object()};
    const Positivity pa = positive_on_unit_interval(A_norm2(c.A));
    rn.verdict = pa.positive ? Verdict::proved : Verdict::refuted;
    rn.evidence = {{"branches", {{{"branch", "X"}, {"method", pa.method}, {"evidence", pa.evidence}}}}};
    Claim rp{"rho-positive", "rho(t) > 0 on [0, 1] for the given curve", Verdict::proved, "exact-rational", json::object()};
    const Positivity pr = positive_bernstein(c.rho);
    rp.verdict = pr.positive ? Verdict::proved : Verdict::refuted;
    rp.evidence = {{"branches", {{{"branch", "X"}, {"method", pr.method}, {"evidence", pr.evidence}, {"k", c.k()}}}}};
    // sup |omega . o| always reported, zero exactly when the identity holds
    {
        const Poly P = rm_polynomial(c.A, c.W);
        const Rational b = P.is_zero() ? Rational(0) : bernstein_ratio_bound(P, B_norm2(c.A, c.W));
        rm.evidence["branches"][0]["sup_abs_omega_dot_o_bound"] = b < 0 ? json("unbounded (|B|^2 has a nonpositive Bernstein coefficient)") : json(upper_decimal(Rational(2 * b)));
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
        // distance to each certified interpolant, at equal t (65 samples, exact evaluation)
        for (const Rational_curve& r : ref.curves) {
            Rational dp = 0, df = 0;
            for (int j = 0; j <= 64; ++j) {
                const Rational_jet a = evaluate(c, Rational(j, 64)), b = evaluate(r, Rational(j, 64));
                auto mx = [](const VR& v) { return std::max({Rational(abs(v.x)), Rational(abs(v.y)), Rational(abs(v.z))}); };
                dp = std::max(dp, mx(a.position - b.position));
                df = std::max({df, mx(a.u - b.u), mx(a.v - b.v)});
            }
            const double rel = dp.get_d() / TrI::to_double(scale);
            match.push_back({{"certified_branch", std::string(1, r.label)},
                             {"max_position_difference", upper_decimal(dp)},
                             {"max_frame_difference", upper_decimal(df)},
                             {"matches", rel < 1e-6 && df.get_d() < 1e-6}});
        }
    }
    Claim mt{"matches-interpolant", "the given curve is one of the certified interpolants of the data (to 1e-6 at 65 equal-t samples)",
             Verdict::refuted, "exact-rational", {{"comparisons", match}, {"certified_verdict", to_string(ref.overall())}}};
    for (const json& m : match)
        if (m["matches"] == true) mt.verdict = Verdict::proved;
    if (ref.curves.empty()) {
        mt.verdict = Verdict::refuted;
        mt.evidence["reason"] = "the data admit no certified interpolant";
    }
    cert.claims = {c12, rm, rn, rp, ip, mt};
    json out = certificate_v1(cert, data_text, in, opt);
    out["curves"][0]["W_given"] = w_given;
    out["audited_curve"] = curve;
    out.erase("digests");
    out["digests"] = section_digests(out);
    return out;
}

}  // namespace rmdf
