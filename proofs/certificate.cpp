// The certificate writer (format version 4, reports/CERTIFICATE.md): the statement, the parsed
// input, the witness, the claims, the annotations, the digests.
#include "rmdf/proofs/certificate.hpp"

#include <cmath>

#include "rmdf/exact/decimal.hpp"
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"

#ifndef RMDF_VERSION
#define RMDF_VERSION "unknown"
#endif

namespace rmdf {

using json = nlohmann::json;

namespace {

json quat_json(const QR& x) { return json::array({to_string(x.w), to_string(x.x), to_string(x.y), to_string(x.z)}); }

/// The double run's solution as the annotation records it -- its curve (branch, k, the Moebius
/// exponent, A, W), what a checker can compare with the certified one -- with what those values imply
/// exactly (the residual of (12), the bound of sup |u' . v|); false when a value is not finite.  (Its
/// intermediate values, mu, lambda, beta, rho, are not recorded: nothing could check them.)
/// Whether every value of a double solution is finite (no overflow).
bool finite(const Solution<double>& s) {
    for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite(s.A[j][k]) || !std::isfinite(s.W[j][k])) return false;
    for (double x : {s.rho.rho0, s.rho.rho1, s.rho.rhof, s.cos_beta, s.sin_beta, s.lambda, s.mu, s.rho.k})
        if (!std::isfinite(x)) return false;
    return true;
}

bool solution_json(const Solution<double>& s, json& out) {
    if (!finite(s)) return false;
    json A = json::array(), W = json::array();
    QR Ae[3], We[3];
    for (int j = 0; j < 3; ++j) {
        A.push_back({s.A[j].w, s.A[j].x, s.A[j].y, s.A[j].z});
        W.push_back({s.W[j].w, s.W[j].x, s.W[j].y, s.W[j].z});
        Ae[j] = QR(exact(s.A[j].w), exact(s.A[j].x), exact(s.A[j].y), exact(s.A[j].z));
        We[j] = QR(exact(s.W[j].w), exact(s.W[j].x), exact(s.W[j].y), exact(s.W[j].z));
    }
    const Sup_bound b = sup_rm_ratio(Ae, We);
    out = {
        {"branch", std::string(1, s.label)},
        {"k", mpz_class(s.rho.k).get_str()},
        {"a_exponent", s.a_exponent},
        {"A", A},
        {"W", W},
        {"residual_12_max_abs", decimal_text(max_abs(constraint12_residual(Ae)), format::digits, Rounding::up)},
        {"sup_abs_u_prime_dot_v_bound", b.unbounded ? std::string("unbounded") : decimal_text(Rational(2 * b.upper), format::digits, Rounding::up)}};
    return true;
}

}  // namespace

std::string double_run_overflow(const Double_run& d) {
    for (int n = 0; n < d.c.count; ++n)
        if (!finite(d.c.solution[n])) return "the double run's values are not finite (overflow)";
    const Data_predicates<double>& p = d.predicates;
    for (double x : {p.of_dot_f, p.of_dot_g, p.j2_dot_vf, p.k2vf_minus_cos})
        if (!std::isfinite(x)) return "the double run's data predicates are not finite";
    return "";
}

json double_run_json(const Double_run& d) {
    const Construction<double>& cd = d.c;
    auto failed = [](const std::string& why) {
        return json{{"failure", why}, {"solutions", json::array()}, {"decisions", json::object()}, {"predicates", json::object()}};
    };
    if (!d.failure.empty()) return failed(d.failure);
    const std::string overflow = double_run_overflow(d);
    if (!overflow.empty()) return failed(overflow);
    json sols = json::array();
    for (int n = 0; n < cd.count; ++n) {
        json s;
        solution_json(cd.solution[n], s);
        sols.push_back(s);
    }
    json dec = json::object();
    for (int b = 0; b < static_cast<int>(Branch::count); ++b)
        if (cd.log.has(static_cast<Branch>(b))) dec[branch_name(static_cast<Branch>(b))] = cd.log.get(static_cast<Branch>(b));
    const Data_predicates<double>& p = d.predicates;
    return {{"failure", nullptr},
            {"solutions", sols},
            {"decisions", dec},
            {"predicates",
             {{"o_f . f_i", p.of_dot_f}, {"o_f . g_i", p.of_dot_g}, {"j2 . v_f", p.j2_dot_vf}, {"k2 . v_f - cos 2eta^", p.k2vf_minus_cos}}}};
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
        enc.push_back({{"branch", std::string(1, s.label)},
                       {"cos_beta", enclosure_text(s.cos_beta)},
                       {"sin_beta", enclosure_text(s.sin_beta)},
                       {"cos_phi1", enclosure_text(s.cos_phi1)},
                       {"sin_phi1", enclosure_text(s.sin_phi1)},
                       {"lambda", enclosure_text(s.lambda)},
                       {"mu", enclosure_text(s.mu)},
                       {"rho1", enclosure_text(s.rho.rho1)},
                       {"A", A},
                       {"W", W}});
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
    return {{"branch", std::string(1, rc.label)},
            {"A", {quat_json(rc.A[0]), quat_json(rc.A[1]), quat_json(rc.A[2])}},
            {"W", {quat_json(rc.W[0]), quat_json(rc.W[1]), quat_json(rc.W[2])}},
            {"rho", rho_json(rc.rho)},
            {"parametrization", {{"name", to_string(rc.parametrization)}, {"a", to_string(rc.a)}}},
            {"rotation_quaternion", quat_json(rc.q)}};
}

json claims_json(const std::vector<Claim>& claims) {
    json out = json::array();
    for (const Claim& cl : claims) {
        json c = {{"id", cl.id}, {"statement", cl.statement}, {"verdict", to_string(cl.verdict)}, {"evidence", cl.evidence}};
        if (cl.verdict != Verdict::undecided) c["method"] = cl.method;
        out.push_back(c);
    }
    return out;
}

json double_agreement_json(const std::optional<Claim>& d) {
    if (!d) return nullptr;
    return {{"statement", d->statement}, {"agrees", d->verdict == Verdict::proved}, {"evidence", d->evidence}};
}

json witness_json(const Certificate& c) {
    json curves = json::array(), refused = json::array();
    for (const Rational_curve& rc : c.curves) curves.push_back(curve_json(rc));
    if (c.construction && c.construction->decided)
        for (int b = 0; b < 2; ++b)
            if (c.construction->c.branch[b].admissible && c.construction->c.branch[b].refused)
                refused.push_back({{"branch", std::string(1, char('A' + b))}, {"a", to_string(refused_factor(*c.construction, b))}});
    return {{"curves", curves}, {"refused", refused}};
}

json options_json(const Certify_options& opt) {
    return {{"tolerance", json(opt.tolerance).dump()}, {"max_degree", opt.max_degree}, {"parametrization", to_string(opt.parametrization)}};
}

json parsed_json(const Segment_input& in) {
    json parsed = json::object();
    for (int n = 0; n < 7; ++n) {
        json v = json::array();
        for (const Expr& e : in.field(n)) v.push_back(canonical(e));
        parsed[Segment_input::field_names[n]] = v;
    }
    return parsed;
}

json toolkit_json() { return {{"name", "rmdf"}, {"version", RMDF_VERSION}}; }

void seal(json& cert) {
    cert.erase("digests");
    cert["digests"] = json::parse(canonical(section_digests(to_jv(cert))));
}

json certificate_file(const Certificate& c, const std::string& given_text, const Segment_input& in, const Certify_options& opt) {
    json cert = {{"format", format::name},
                 {"version", format::version},
                 {"kind", "segment"},
                 {"statement", {{"input", given_text}, {"options", options_json(opt)}}},
                 {"parsed", parsed_json(in)},
                 {"witness", witness_json(c)},
                 {"claims", claims_json(c.claims)},
                 {"verdict", to_string(c.overall())},
                 {"annotations",
                  {{"toolkit", toolkit_json()},
                   {"double_run", c.double_run ? double_run_json(*c.double_run) : json()},
                   {"double_agreement", double_agreement_json(c.double_agreement)},
                   {"enclosures", c.construction ? enclosures_json(*c.construction) : json()},
                   {"stages", c.stages}}}};
    seal(cert);
    return cert;
}

}  // namespace rmdf
