// Serialization of a certification: the certificate's JSON (version 2; reports/CERTIFICATE.md).
#include "rmdf/proofs/certificate.hpp"

#include "rmdf/proofs/certify.hpp"

#ifndef RMDF_VERSION
#define RMDF_VERSION "unknown"
#endif

namespace rmdf {

using json = nlohmann::json;

json double_run_json(const Double_run& d) {
    const Construction<double>& cd = d.c;
    json sols = json::array();
    for (int n = 0; n < cd.count; ++n) {
        const Solution<double>& s = cd.solution[n];
        json A = json::array(), W = json::array();
        for (int j = 0; j < 3; ++j) {
            A.push_back({s.A[j].w, s.A[j].x, s.A[j].y, s.A[j].z});
            W.push_back({s.W[j].w, s.W[j].x, s.W[j].y, s.W[j].z});
        }
        const json rho = {{"k", integer_json(s.rho.k)}, {"rho0", s.rho.rho0}, {"rho1", s.rho.rho1}, {"rhof", s.rho.rhof}};
        sols.push_back({{"branch", std::string(1, s.label)}, {"cos_beta", s.cos_beta}, {"sin_beta", s.sin_beta},
                        {"lambda", s.lambda}, {"mu", s.mu}, {"k", integer_json(s.rho.k)}, {"rho", rho}, {"A", A}, {"W", W},
                        {"parametrization", to_string(s.parametrization)}, {"a_exponent", s.a_exponent}});
    }
    json dec = json::object();
    for (int b = 0; b < static_cast<int>(Branch::count); ++b)
        if (cd.log.has(static_cast<Branch>(b))) dec[branch_name(static_cast<Branch>(b))] = cd.log.get(static_cast<Branch>(b));
    const Data_predicates<double>& p = d.predicates;
    if (!d.failure.empty()) return {{"count", 0}, {"solutions", json::array()}, {"decisions", json::object()}, {"predicates", json::object()}, {"failure", d.failure}};
    return {{"count", cd.count},
            {"solutions", sols},
            {"decisions", dec},
            {"predicates", {{"o_f . f_i", p.of_dot_f}, {"o_f . g_i", p.of_dot_g}, {"j2 . v_f", p.j2_dot_vf},
                            {"k2 . v_f - cos 2eta^", p.k2vf_minus_cos}}}};
}

json enclosures_json(const Certified_construction& cc) {
    if (!cc.decided) return nullptr;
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
                       {"mu", enclosure_text(s.mu)}, {"k", integer_json(s.rho.k)}, {"rho1", enclosure_text(s.rho.rho1)},
                       {"a_exponent", s.a_exponent}, {"A", A}, {"W", W}});
    }
    return enc;
}

json rho_json(const Exact_rho& r) {
    if (!r.compact()) {
        json b = json::array();
        for (const Rational& x : r.general) b.push_back(to_string(x));
        return {{"bernstein", b}};
    }
    return {{"k", r.k.get_str()}, {"rho0", to_string(r.rho0)}, {"rho1", to_string(r.rho1)}, {"rhof", to_string(r.rhof)}};
}

json curve_json(const Rational_curve& rc) {
    auto q = [](const QR& x) { return json::array({to_string(x.w), to_string(x.x), to_string(x.y), to_string(x.z)}); };
    return {{"branch", std::string(1, rc.label)},
            {"A", {q(rc.A[0]), q(rc.A[1]), q(rc.A[2])}},
            {"W", {q(rc.W[0]), q(rc.W[1]), q(rc.W[2])}},
            {"rho", rho_json(rc.rho)},
            {"parametrization", rc.given ? json{{"name", "given"}} : json{{"name", to_string(rc.parametrization)}, {"a", to_string(rc.a)}}},
            {"rotation_quaternion", q(rc.q)}};
}

json certificate_json(const Certificate& c) {
    json claims = json::array();
    for (const Claim& cl : c.claims)
        claims.push_back({{"id", cl.id}, {"statement", cl.statement}, {"verdict", to_string(cl.verdict)}, {"method", cl.method},
                          {"evidence", cl.evidence}});
    json curves = json::array();
    for (const Rational_curve& rc : c.curves) curves.push_back(curve_json(rc));
    return {{"verdict", to_string(c.overall())},
            {"claims", claims},
            {"curves", curves},
            {"stages", c.stages},
            {"enclosures", c.construction ? enclosures_json(*c.construction) : json()},
            {"double_run", c.double_run ? double_run_json(*c.double_run) : json()}};
}

json certificate_file(const Certificate& c, const std::string& given_text, const Segment_input& in, const Certify_options& opt) {
    json parsed = json::object();
    for (int n = 0; n < 7; ++n) {
        json v = json::array();
        for (const Expr& e : in.field(n)) v.push_back(canonical(e));
        parsed[Segment_input::field_names[n]] = v;
    }
    json cert = certificate_json(c);
    cert["format"] = "rmdf-certificate";
    cert["version"] = 2;
    cert["toolkit"] = {{"name", "rmdf"}, {"version", RMDF_VERSION}};
    cert["input"] = {{"given_text", given_text}, {"parsed", parsed}};
    char thr[32];
    std::snprintf(thr, sizeof thr, "%.17g", opt.interpolation_threshold);
    cert["options"] = {{"tolerance", opt.tolerance}, {"max_degree", opt.max_degree}, {"interpolation_threshold", thr},
                       {"parametrization", to_string(opt.parametrization)}};
    cert["digests"] = section_digests(cert);
    return cert;
}

}  // namespace rmdf
