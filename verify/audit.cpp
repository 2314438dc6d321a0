// Audit certificates: the audited curve read from the statement (rmdf/verify/audit_curve.hpp) or,
// by control points, its A from the witness, checked to give them; the reference (the certified
// interpolants of the data) checked as a segment certificate is; the claims on the curve derived
// as a segment's curve claims are, and whether it matches a reference interpolant up to a
// Moebius reparametrization.  Part of the checker's trusted base.
#include "check.hpp"

#include "rmdf/exact/decimal.hpp"
#include "rmdf/exact/recover.hpp"
#include "rmdf/verify/audit_curve.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf::verify_detail {

using namespace format;

namespace {

Jv js(std::string s) { return Jv::string_value(std::move(s)); }
Jv jb(bool b) { return Jv::of(b); }

Curve curve_of(const Audited_curve& a) {
    Curve c;
    c.branch = 'X';
    for (int j = 0; j < 3; ++j) c.A[j] = a.A[j], c.W[j] = a.W[j];
    c.q = a.q;
    c.k = a.k;
    c.rho0 = a.rho0, c.rho1 = a.rho1, c.rhof = a.rhof;
    c.list = a.rho_list;
    c.a = c.A[1].x;
    return c;
}

/// The frame (13) at t of a curve, in the user's coordinates; false (f untouched) where
/// |B(t)| = 0: the frame is undefined there.
bool frame_at(const Curve& c, const Rational& t, VR (&f)[3]) {
    const Rational u = 1 - t;
    auto at = [&](const QR(&C)[3]) {
        QR x;
        for (int k = 0; k < 4; ++k) x[k] = u * u * C[0][k] + 2 * u * t * C[1][k] + t * t * C[2][k];
        return x;
    };
    const QR B = at(c.A) * at(c.W).conj();
    const Rational n = norm2(B) * norm2(c.q);
    if (n == 0) return false;
    const VR e[3] = {VR::i(), VR::j(), VR::k()};
    for (int k = 0; k < 3; ++k) f[k] = sandwich(c.q * B, e[k]) / n;
    return true;
}

/// g against the true interpolant of r's branch (data_facts.hpp, match_true_interpolant): the
/// witness's reference curve r names the branch, its numbers play no part (a reference moved within
/// the interpolation tolerance cannot move the verdict).
Jv compare(const Data_facts& facts, const Curve& g, const Curve& r, const Turn& turn, bool& matches, bool& beyond) {
    std::vector<std::array<LV, 3>> frames;  // (up to the first sample where g's frame is undefined: then it matches nothing)
    for (int j = 0; j <= 64; ++j) {
        VR fg[3];
        if (!frame_at(g, Rational(j, 64), fg)) break;
        std::array<LV, 3> lg;
        for (int k = 0; k < 3; ++k) lg[static_cast<std::size_t>(k)] = LV(Lazy(fg[k].x), Lazy(fg[k].y), Lazy(fg[k].z));
        if (turn.on) {
            const LV u = turn.c * lg[1] + turn.s * lg[2], v = turn.c * lg[2] - turn.s * lg[1];
            lg[1] = u, lg[2] = v;
        }
        frames.push_back(lg);
    }
    const std::vector<Rational> rho = g.compact() ? std::vector<Rational>{g.rho0, g.rho1, g.rhof} : g.list;
    const mpz_class kg = g.compact() ? g.k : mpz_class(static_cast<unsigned long>(g.list.size() - 1));
    const True_match t = match_true_interpolant(facts, r.branch - 'A', end_speed2(g.A, 0), frames, kg, rho, match_threshold());
    matches = t.matches;
    beyond = t.beyond;
    if (t.beyond)
        return Jv::object({{"certified_branch", js(std::string(1, r.branch))},
                           {"moebius_a_squared", js(decimal_text(t.a2, digits, Rounding::away))},
                           {"compared", jb(false)}});
    return Jv::object({{"certified_branch", js(std::string(1, r.branch))},
                       {"moebius_a_squared", js(decimal_text(t.a2, digits, Rounding::away))},
                       {"frames_match", jb(t.frames)},
                       {"rho_matches", jb(t.rho)},
                       {"matches", jb(t.matches)}});
}

/// The A a certificate recovered from control points: A i A* = s r(t) with s > 0, exactly.  A is
/// determined by the control points up to a real factor (which changes no claim: every one is
/// homogeneous in A) and a unit complex factor A -> A e^(i theta), which keeps r and turns the frame
/// (13) about o by 2 theta: the claims on the frame are made on the frame turned to the data
/// (turn_to_data), the same whatever theta the witness holds -- facts about the control points
/// and the data, not about the witness's choice.
bool recovered_A(Reader& rd, const Jv& w, const Audited_curve& given, Curve& g, Rational& s) {
    rd.object(w, "witness.recovered", {"A"});
    const Jv& A = rd.array_of(rd.member(w, "witness.recovered", "A"), "witness.recovered.A", 3);
    for (int j = 0; j < 3; ++j) g.A[j] = rd.quat(A.items[static_cast<std::size_t>(j)], "witness.recovered.A[" + std::to_string(j) + "]");
    VR P[5];
    control_points_of(g.A, P);
    s = 0;
    for (int k = 0; k < 5; ++k)
        for (int c = 0; c < 3 && s == 0; ++c)
            if (given.control_points[k][c] != 0) s = P[k][c] / given.control_points[k][c];
    bool same = s > 0;
    for (int k = 0; k < 5 && same; ++k)
        for (int c = 0; c < 3; ++c) same = same && P[k][c] == s * given.control_points[k][c];
    if (!same) rd.reject("witness.recovered.A", "does not give the audited control points (11) up to a positive factor");
    if (norm2(g.A[0]) == 0 || norm2(g.A[2]) == 0 || !W_of_A(g.A, g.W))
        rd.reject("witness.recovered.A", "A0 or A2 is zero, or W of (14) is undefined");
    return true;
}

}  // namespace

void check_audit_certificate(Reader& rd, Verification& v, const Jv& root) {
    rd.object(root, "certificate",
              {"format", "version", "kind", "statement", "parsed", "witness", "claims", "reference", "verdict", "annotations", "digests"},
              {"signature"});
    const Jv& stj = rd.object(rd.member(root, "certificate", "statement"), "statement", {"input", "curve", "options"});
    Segment_statement st = read_options(rd, stj, "statement");
    Audited_curve given;
    try {
        st.in = read_segment(parse_json_keeping_numbers(read_input_text(rd, stj, "statement", "input")));
    } catch (const Input_error& e) {
        rd.reject("statement.input", std::string("does not read as a segment: ") + e.what());
    }
    try {
        given = read_audited_curve(read_input_text(rd, stj, "statement", "curve"), st.tolerance.get_d());
    } catch (const Input_error& e) {
        rd.reject("statement.curve", std::string("does not read as a curve: ") + e.what());
    }
    compare(rd, rd.member(root, "certificate", "parsed"),
            to_jv(nlohmann::json{{"data", nlohmann::json::parse(canonical(parsed_of(st.in)))}, {"curve", parsed_json(given)}}), "parsed");
    const Jv& wit = rd.object(rd.member(root, "certificate", "witness"), "witness", {"recovered", "reference"});
    const Jv& ann = rd.object(rd.member(root, "certificate", "annotations"), "annotations", {"toolkit", "reference", "comparisons"});
    check_toolkit(rd, rd.member(ann, "annotations", "toolkit"), "annotations.toolkit");
    const Jv& aref =
        rd.object(rd.member(ann, "annotations", "reference"), "annotations.reference", {"double_run", "double_agreement", "enclosures", "stages"});
    check_stages(rd, rd.member(aref, "annotations.reference", "stages"), "annotations.reference.stages");
    Lazy_arena arena;
    const Lazy_arena::Scope scope(arena);
    // the reference: the certified interpolants of the data, checked as a segment certificate
    const Segment_result ref =
        check_segment(rd, st, Pin{}, rd.member(wit, "witness", "reference"), aref, "witness.reference", "annotations.reference", v.checked);
    compare(rd, rd.member(root, "certificate", "reference"), Jv::object({{"claims", ref.claims}, {"verdict", js(ref.verdict)}}), "reference");
    const Data_facts facts = derive_data_facts(st.in, st.tolerance);
    // the audited curve
    Jv claims = Jv::array();
    Curve g = curve_of(given);
    bool have_A = !given.by_control_points;
    const Jv& rec = rd.member(wit, "witness", "recovered");
    if (given.by_control_points) {
        const Preimage pre = recover_preimage(quartic_from_control_points(given.control_points));
        const std::string verdict = pre.status == Preimage::Status::found         ? "proved"
                                    : pre.status == Preimage::Status::not_p_curve ? "refuted"
                                                                                  : "undecided";
        Jv ev = Jv::object({{"reason", js(pre.reason)}});
        if (pre.status == Preimage::Status::found) {
            Rational s;
            recovered_A(rd, rec, given, g, s);
            g.q = QR(1, 0, 0, 0);
            g.a = g.A[1].x;
            ev = Jv::object({{"scale", js(text(s))}});
            have_A = true;
        } else if (!rec.is(Jv::Kind::null)) {
            rd.reject("witness.recovered", "the control points have no recovered A: expected null");
        }
        claims.push(make_claim("pythagorean", audit_statement("pythagorean"), verdict, exact_rational, ev));
        if (!have_A) {
            const Positivity pn = positive_on_unit_interval(norm2(quartic_from_control_points(given.control_points)));
            claims.push(make_claim("r-nonvanishing", "|r(t)| > 0 on [0, 1]",
                                   !pn.decided   ? "undecided"
                                   : pn.positive ? "proved"
                                                 : "refuted",
                                   exact_rational, Jv::object({{"method", js(pn.method)}, {"evidence", js(pn.evidence)}})));
        }
    } else if (!rec.is(Jv::Kind::null)) {
        rd.reject("witness.recovered", "a curve given by A has no recovered A: expected null");
    }
    Ends g_ends;
    if (have_A) {
        const std::string why = curve_defined(g, g_ends);
        if (!why.empty()) rd.reject("statement.curve", why);
    }
    if (!have_A) {
        curve_claims({g}, {}, facts, true, claims, true);
        const std::string why = given.by_control_points && claims.items[0].find("verdict")->text == "refuted"
                                    ? "no quaternion polynomial A gives these control points (see the claim pythagorean)"
                                    : "A was not recovered with rational coefficients: " + claims.items[0].find("evidence")->find("reason")->text;
        for (const char* id : {"constraint-12", "omega-dot-o", "interpolation", "matches-interpolant"})
            claims.push(make_claim(id, audit_statement(id), "undecided", "", Jv::object({{"reason", js(why)}})));
    } else {
        // by control points: the frame turned to the data (recovered_A); B(0) = A0 W0* = A0 with W0 = 1, and
        // the control points are in the user's coordinates
        Turn turn;
        if (given.by_control_points) {
            const Rational n0 = norm2(g.A[0]);
            turn = turn_to_data(facts, sandwich(g.A[0], VR(0, 1, 0)) / n0, sandwich(g.A[0], VR(0, 0, 1)) / n0);
        }
        curve_claims({g}, {g_ends}, facts, true, claims, false, nullptr, &turn);
        Jv comparisons = Jv::array();
        bool any = false, refused = false, beyond = false;
        for (int b = 0; b < 2; ++b)
            refused = refused || (facts.branch[b].admissible > 0 && (ref.curves.size() < static_cast<std::size_t>(facts.admissible_count())));
        for (const Curve& r : ref.curves) {
            bool m = false, far = false;
            comparisons.push(compare(facts, g, r, turn, m, far));
            any = any || m;
            beyond = beyond || far;
        }
        Jv ev = Jv::object({{"comparisons", comparisons}, {"certified_verdict", js(ref.verdict)}});
        if (!any && refused) ev.set("reason", js("an interpolant of the data is refused by max_degree: the curve may be that one"));
        else if (!any && beyond) ev.set("reason", js(moebius_beyond_reason()));
        else if (ref.curves.empty()) ev.set("reason", js("the data admit no certified interpolant"));
        claims.push(make_claim("matches-interpolant", audit_statement("matches-interpolant"),
                               any ? "proved" : (refused || beyond ? "undecided" : "refuted"), exact_algebraic, ev));
    }
    compare(rd, rd.member(root, "certificate", "claims"), claims, "claims");
    // the audit's verdict includes its reference's: a claim about "the certified interpolants" is only
    // as good as their certificate
    Jv all = claims;
    all.push(Jv::object({{"verdict", js(ref.verdict)}}));
    v.verdict = overall(all);
    compare(rd, rd.member(root, "certificate", "verdict"), js(v.verdict), "verdict");
    const Jv& cmp = rd.array(rd.member(ann, "annotations", "comparisons"), "annotations.comparisons", 0, 2);
    std::size_t next = 0;
    std::string branches;
    for (const Curve& r : ref.curves) branches += (branches.empty() ? "" : ", ") + std::string(1, r.branch);
    if (branches.empty()) branches = "none";
    for (std::size_t n = 0; n < cmp.items.size(); ++n) {
        const std::string p = "annotations.comparisons[" + std::to_string(n) + "]";
        rd.object(cmp.items[n], p, {"certified_branch", "max_frame_difference"});
        const std::string b = rd.word(rd.member(cmp.items[n], p, "certified_branch"), p + ".certified_branch", {"A", "B"});
        // (a measure of a branch the reference does not hold was recorded: the seventeenth red team's A2) in the
        // reference's order, each branch once
        while (next < ref.curves.size() && ref.curves[next].branch != b[0]) ++next;
        if (next == ref.curves.size())
            rd.reject(p + ".certified_branch",
                      "\"" + b + "\" is not a certified interpolant after the ones before it (the reference holds " + branches + ")");
        ++next;
        rd.double_number(rd.member(cmp.items[n], p, "max_frame_difference"), p + ".max_frame_difference");
    }
    v.checked.push_back("statement: the data read as a segment, the curve as an audited curve" +
                        std::string(given.by_control_points ? " by control points" : ""));
    v.checked.push_back("reference: the certified interpolants of the data, checked as a segment certificate (" + std::to_string(ref.curves.size()) +
                        " curve(s))");
    v.checked.push_back("claims: " + std::to_string(claims.items.size()) + " on the audited curve, each derived, field for field (" +
                        exact_signs_text(arena.exact_signs()) + ")");
    v.annotations.push_back("reference's double_run, enclosures, stages; comparisons (the certifier's measured frame distances): recorded");
}

}  // namespace rmdf::verify_detail
