// One segment of a certificate, checked (segment.hpp): the witness read and held to what the
// statement implies, then the claims in the order of the format (reports/CERTIFICATE.md) -- data,
// lemma-1, proposition-1, -3, -4, interpolants, then for the emitted curves constraint-12,
// omega-dot-o, r-nonvanishing, rho-positive, interpolation -- each derived in the file named by its id
// (verify/<id>.cpp, beside proofs/<id>.cpp), and the annotations double-agreement and enclosures.
// Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

std::string up(const Lazy& x) { return decimal_text(x, digits, Rounding::up); }
std::string up(const Rational& x) { return decimal_text(x, digits, Rounding::up); }

Jv make_claim(const std::string& id, const std::string& statement, const std::string& verdict, const char* method, Jv evidence) {
    Jv c = jo({{"id", js(id)}, {"statement", js(statement)}, {"verdict", js(verdict)}});
    if (verdict != "undecided") c.set("method", js(method));
    c.set("evidence", std::move(evidence));
    return c;
}

std::string overall(const Jv& claims) {
    bool undecided = false;
    for (const Jv& c : claims.items) {
        const Jv* v = c.find("verdict");
        if (v && v->text == "refuted") return "refuted";
        undecided = undecided || (v && v->text == "undecided");
    }
    return undecided ? "undecided" : "proved";
}

namespace {
void compare_values(Reader& rd, const Jv& rec, const Jv& der, const std::string& path);
}  // namespace

void compare(Reader& rd, const Jv& rec, const Jv& der, const std::string& path) {
    rd.derived(path, der);
    compare_values(rd, rec, der, path);
}

namespace {

void compare_values(Reader& rd, const Jv& rec, const Jv& der, const std::string& path) {
    if (rec.kind != der.kind) {
        rd.fail(path, "is " + std::string(Jv::kind_name(rec.kind)) + " " + brief(rec) + ", the checker derives " + brief(der));
        return;
    }
    if (der.is(Jv::Kind::object)) {
        for (const auto& m : der.members) {
            const Jv* r = rec.find(m.first);
            if (!r) rd.fail(path + "." + m.first, "missing (the checker derives " + brief(m.second) + ")");
            else compare_values(rd, *r, m.second, path + "." + m.first);
        }
        for (const auto& m : rec.members)
            if (!der.find(m.first)) rd.fail(path + "." + utf8_prefix(m.first, 60), "unknown key: the checker derives no such field");
        return;
    }
    if (der.is(Jv::Kind::array)) {
        if (rec.items.size() != der.items.size()) {
            rd.fail(path, "holds " + std::to_string(rec.items.size()) + " elements, the checker derives " + std::to_string(der.items.size()));
            return;
        }
        for (std::size_t k = 0; k < der.items.size(); ++k) {
            // a claim is named by its id, not its position
            const Jv* id = der.items[k].find("id");
            const std::string p = id && id->is(Jv::Kind::string) ? path + "." + id->text : path + "[" + std::to_string(k) + "]";
            compare_values(rd, rec.items[k], der.items[k], p);
        }
        return;
    }
    if (rec.is(Jv::Kind::string) && !(rec == der)) {
        // (two long strings cut at the same point read alike: shown about their first difference, the eleventh
        // run-through's F9 -- a statement with one space appended)
        std::size_t i = 0;
        while (i < rec.text.size() && i < der.text.size() && rec.text[i] == der.text[i]) ++i;
        if (i > 24) {
            std::size_t from = i - 16;
            while (from > 0 && (static_cast<unsigned char>(rec.text[from]) & 0xC0) == 0x80) --from;  // (a character's start)
            const auto around = [&](const std::string& t) { return brief(Jv::string_value("..." + t.substr(std::min(from, t.size()))), 60); };
            rd.fail(path, "differs from what the checker derives at byte " + std::to_string(i) + ": is " + around(rec.text) +
                              ", the checker derives " + around(der.text));
            return;
        }
    }
    if (!(rec == der)) rd.fail(path, "is " + brief(rec) + ", the checker derives " + brief(der));
}

}  // namespace

Curve read_curve(Reader& rd, const Jv& v, const std::string& p) {
    rd.object(v, p, {"branch", "A", "W", "rho", "parametrization", "rotation_quaternion"});
    Curve c;
    c.branch = rd.word(rd.member(v, p, "branch"), p + ".branch", {"A", "B"})[0];
    const Jv& A = rd.array_of(rd.member(v, p, "A"), p + ".A", 3);
    const Jv& W = rd.array_of(rd.member(v, p, "W"), p + ".W", 3);
    for (int j = 0; j < 3; ++j) {
        c.A[j] = rd.quat(A.items[static_cast<std::size_t>(j)], p + ".A[" + std::to_string(j) + "]");
        c.W[j] = rd.quat(W.items[static_cast<std::size_t>(j)], p + ".W[" + std::to_string(j) + "]");
    }
    c.q = rd.quat(rd.member(v, p, "rotation_quaternion"), p + ".rotation_quaternion");
    const Jv& rho = rd.object(rd.member(v, p, "rho"), p + ".rho", {"k", "rho0", "rho1", "rhof"});
    c.k = rd.big_integer(rd.member(rho, p + ".rho", "k"), p + ".rho.k", 2);
    c.rho0 = rd.rational(rd.member(rho, p + ".rho", "rho0"), p + ".rho.rho0");
    c.rho1 = rd.rational(rd.member(rho, p + ".rho", "rho1"), p + ".rho.rho1");
    c.rhof = rd.rational(rd.member(rho, p + ".rho", "rhof"), p + ".rho.rhof");
    const Jv& par = rd.object(rd.member(v, p, "parametrization"), p + ".parametrization", {"name", "a"});
    c.named_balanced = rd.word(rd.member(par, p + ".parametrization", "name"), p + ".parametrization.name", {"paper", "balanced"}) == "balanced";
    c.a = rd.rational(rd.member(par, p + ".parametrization", "a"), p + ".parametrization.a");
    return c;
}

namespace {

/// The witness's refusals ({"branch", "a"}) and curves, held to what the statement implies.
void read_witness(Seg& s, const Jv& witness) {
    Reader& rd = s.rd;
    const std::string& w = s.wpath;
    if (s.st.spline) rd.object(witness, w, {"chosen", "curves", "refused"});
    else rd.object(witness, w, {"curves", "refused"});
    const Jv& refused = rd.array(rd.member(witness, w, "refused"), w + ".refused", 0, 2);
    const Jv& curves = rd.array(rd.member(witness, w, "curves"), w + ".curves", 0, 2);
    // the Moebius factor of each refused branch
    for (std::size_t n = 0; n < refused.items.size(); ++n) {
        const std::string p = w + ".refused[" + std::to_string(n) + "]";
        rd.object(refused.items[n], p, {"branch", "a"});
        const int b = rd.word(rd.member(refused.items[n], p, "branch"), p + ".branch", {"A", "B"})[0] - 'A';
        if (!s.admissible[b] || s.refused[b]) rd.reject(p + ".branch", "branch " + label(b) + " is not admissible, or refused twice");
        s.refused[b] = true;
        s.a[b] = rd.rational(rd.member(refused.items[n], p, "a"), p + ".a");
        if (!s.st.balanced && s.a[b] != 1) rd.reject(p + ".a", "the paper's parametrization has a = 1");
        if (s.st.balanced && (!power_of_two(s.a[b]) || !balances(s.facts.branch[b], s.a[b])))
            rd.reject(p + ".a", "not a power of two that balances the end speeds within 2.1");
    }
    for (std::size_t n = 0; n < curves.items.size(); ++n) {
        const std::string p = w + ".curves[" + std::to_string(n) + "]";
        s.curves.push_back(read_curve(rd, curves.items[n], p));
        s.a[s.curves.back().branch - 'A'] = s.curves.back().a;
    }
    // k of each admissible branch, for its factor; which are refused
    for (int b = 0; b < 2; ++b) {
        if (!s.admissible[b]) continue;
        s.k[b] = least_degree_above(s.facts.branch[b].q * Lazy(s.a[b]));
        const bool must_refuse = s.st.max_degree > 0 && s.k[b] > static_cast<long>(s.st.max_degree);
        if (must_refuse != s.refused[b])
            rd.reject(w + ".refused", "branch " + label(b) + (must_refuse ? " needs" : " does not need") + " a degree k = " + s.k[b].get_str() +
                                          " above max_degree " + std::to_string(s.st.max_degree) +
                                          (must_refuse ? ": it must be refused" : ": it is refused"));
        if (s.refused[b] && s.st.balanced)
            if (const mpz_class k2 = emitted_at_half(s.facts.branch[b], s.a[b], static_cast<long>(s.st.max_degree)); k2 != 0)
                rd.reject(w + ".refused", "branch " + label(b) + " is refused at a = " + to_string(s.a[b]) +
                                              ", but a/2 balances the end speeds too and needs k = " + k2.get_str() +
                                              " within max_degree: a refusal must hold for every balancing a (emit it with a/2)");
        if (!s.refused[b]) s.emitted.push_back(b);
    }
    std::string want, have;
    for (int b : s.emitted) want += label(b);
    for (const Curve& c : s.curves) have += c.branch;
    if (want != have)
        rd.reject(w + ".curves", "holds the interpolants [" + have + "], the data admit [" + want + "] (A before B, none refused but by max_degree)");
}

/// The curve of branch b is the interpolant of that branch: its standard-frame vect(A2) lies
/// nearer to w (22) of b than of the other branch (by angle), A0 = i, W = W(A), the
/// parametrization the statement names, and the least degree of rho.
void check_curve(Seg& s, std::size_t n) {
    Reader& rd = s.rd;
    Curve& c = s.curves[n];
    const int b = c.branch - 'A';
    const std::string p = s.wpath + ".curves[" + std::to_string(n) + "]";
    if (!(c.A[0] == QR(0, 1, 0, 0))) rd.reject(p + ".A[0]", "is not i (the standard frame's A0 with phi0 = 0, (18))");
    QR W[3];
    if (norm2(c.A[2]) == 0 || !W_of_A(c.A, W)) rd.reject(p + ".A", "A2 = 0 or (A0* A1)_{1,i} = 0: W of (14) is undefined");
    rd.derived_by(p + ".W", [&] {
        Jv wj = Jv::array();
        for (const QR& x : W) wj.push(Jv::array({js(text(x.w)), js(text(x.x)), js(text(x.y)), js(text(x.z))}));
        return wj;
    });
    rd.derived_by(p + ".parametrization.a", [&] { return js(text(c.A[1].x)); });
    rd.derived_by(p + ".rho.k", [&] { return js(s.k[b].get_str()); });
    for (int j = 0; j < 3; ++j)
        for (int q = 0; q < 4; ++q)
            if (c.W[j][q] != W[j][q])
                rd.reject(p + ".W[" + std::to_string(j) + "][" + std::to_string(q) + "]", "is not the W of A (14): " + text(W[j][q]).substr(0, 40));
    Ends ends;
    const std::string why = curve_defined(c, ends);
    if (!why.empty()) rd.reject(p, why);
    if (c.named_balanced != s.st.balanced) rd.reject(p + ".parametrization.name", "is not the statement's (statement.options.parametrization)");
    if (c.A[1].x != c.a) rd.reject(p + ".parametrization.a", "is not vect(A1) . i (28)");
    if (!s.st.balanced && c.a != 1) rd.reject(p + ".parametrization.a", "the paper's parametrization has a = 1");
    // (43): o'(0) = mu f_i with mu > 0; o'(1) = 0 would need A1 = A2 z with z complex, and then (12)
    // puts w (22) along o_f, which is not in the span of n2 and n2 x i when o_f != i
    if (speed2(c, 0) == 0)
        rd.reject(p + ".A[1]", "o'(0) = 0: the polar indicatrix stands still at t = 0 (an interpolant has o'(0) = mu f_i, mu > 0, (43))");
    if (speed2(c, 1) == 0) rd.reject(p + ".A[1]", "o'(1) = 0: the polar indicatrix stands still at t = 1 (an interpolant's does not when o_f != i)");
    if (s.st.balanced) {
        const Rational r = speed2(c, 1) / speed2(c, 0);
        if (!power_of_two(c.a) || r > balance_limit2() || r * balance_limit2() < 1)
            rd.reject(p + ".parametrization", "balanced, but a is not a power of two or the end speeds differ by more than a factor 2.1");
    }
    if (c.k != s.k[b]) rd.reject(p + ".rho.k", "is not the least degree k of (46): the checker derives " + s.k[b].get_str());
    // the branch: vect(A2) = sqrt(lambda) w of its beta (21), up to the emission's rounding
    const LV v2(Lazy(c.A[2].x), Lazy(c.A[2].y), Lazy(c.A[2].z));
    auto cosine = [&](int br) {
        const LV& w = s.facts.branch[br].w;
        return dot(v2, w) / norm(w);
    };
    if ((cosine(b) - cosine(1 - b)).sign() <= 0)
        rd.reject(p + ".branch", "the curve is branch " + label(1 - b) + "'s interpolant, not " + label(b) + "'s");
    s.ends.push_back(ends);
}

}  // namespace

Turn turn_to_data(const Data_facts& facts, const VR& u0, const VR& v0) {
    return turn_toward(facts.u_i, LV(Lazy(u0.x), Lazy(u0.y), Lazy(u0.z)), LV(Lazy(v0.x), Lazy(v0.y), Lazy(v0.z)));
}

void curve_claims(const std::vector<Curve>& curves, const std::vector<Ends>& ends, const Data_facts& facts, bool audit, Jv& claims, bool only_rho,
                  std::vector<std::string>* faults, const Turn* turn, std::vector<std::string>* open) {
    if (faults) faults->assign(curves.size(), "");
    if (open) open->assign(curves.size(), "");
    const Curve_notes notes{faults, open};  // (each curve's first fault and first open claim, in the claims' order)
    if (only_rho) {
        claims.push(rho_positive_claim(curves, audit, notes));
        return;
    }
    claims.push(constraint_12_claim(curves, audit, notes));
    claims.push(omega_dot_o_claim(curves, audit, notes));
    claims.push(r_nonvanishing_claim(curves, audit, notes));
    claims.push(rho_positive_claim(curves, audit, notes));
    claims.push(interpolation_claim(curves, ends, facts, turn, audit, notes));
}

Segment_result check_segment(Reader& rd, const Segment_statement& st, const Pin& pin, const Jv& witness, const Jv& ann, const std::string& wpath,
                             const std::string& apath, std::vector<std::string>& checked) {
    Seg s{rd, st, pin, wpath, apath, checked, timed("verify: data facts", [&] { return derive_data_facts(st.in, st.tolerance); })};
    if (!s.facts.invalid.empty()) rd.reject(st.field, s.facts.invalid);
    Segment_result r;
    r.claims = Jv::array();
    r.claims.push(data_claim(s));
    const Jv& double_run = rd.member(ann, apath, "double_run");
    const Jv& agreement = rd.member(ann, apath, "double_agreement");
    const Jv& enclosures = rd.member(ann, apath, "enclosures");
    if (r.claims.items.back().find("verdict")->text != "proved") {
        if (st.spline) rd.object(witness, wpath, {"chosen", "curves", "refused"});
        else rd.object(witness, wpath, {"curves", "refused"});
        rd.array_of(rd.member(witness, wpath, "curves"), wpath + ".curves", 0);
        rd.array_of(rd.member(witness, wpath, "refused"), wpath + ".refused", 0);
        read_double_run(s, double_run);
        compare(rd, agreement, Jv(), apath + ".double_agreement");
        if (!enclosures.is(Jv::Kind::null)) rd.array_of(enclosures, apath + ".enclosures", 0);
        r.verdict = overall(r.claims);
        return r;
    }
    for (int b = 0; b < 2; ++b) s.admissible[b] = s.facts.branch[b].admissible > 0;
    timed("verify: witness (read, W, k, branch)", [&] {
        read_witness(s, witness);
        for (std::size_t n = 0; n < s.curves.size(); ++n) check_curve(s, n);
    });
    timed("verify: claims lemma-1, propositions, interpolants", [&] {
        r.claims.push(lemma_1_claim(s));
        for (int prop : {1, 3, 4}) r.claims.push(proposition_claim(s, prop));
        r.claims.push(interpolants_claim(s));
    });
    if (!s.curves.empty()) {
        // A verdict is a fact about the statement: the scheme's interpolants satisfy every curve claim
        // (Proposition 2, (12), the RMDF (13), (45)-(47), (1)-(2)), so a witness curve that refutes one is
        // not the interpolant of its branch -- a fault of the witness, never a "refuted" of the data.
        std::vector<std::string> faults, open;
        timed("verify: curve claims", [&] { curve_claims(s.curves, s.ends, s.facts, false, r.claims, false, &faults, nullptr, &open); });
        for (std::size_t n = 0; n < faults.size(); ++n)
            if (!faults[n].empty())
                rd.fail(wpath + ".curves[" + std::to_string(n) + "]",
                        "is not the interpolant of branch " + std::string(1, s.curves[n].branch) + " that the data admit: " + faults[n]);
        if (rd.failed()) throw Rejected{};
        // the scheme's interpolant satisfies every curve claim, so one the checker cannot decide for the
        // witness's curve is left open by the witness's numbers (a curve within the tolerance, written with
        // thousands of bits), not by the statement: never a verdict "undecided", but "cannot verify"
        for (std::size_t n = 0; n < open.size(); ++n)
            if (!open[n].empty())
                throw Lazy_undecidable(wpath + ".curves[" + std::to_string(n) + "]: " + open[n] +
                                       " is beyond the exact stage for the witness's numbers; the interpolant of branch " +
                                       std::string(1, s.curves[n].branch) +
                                       " satisfies it, so an undecided verdict would rest on the witness, not on the statement");
    }
    const Stage_scope t_annotations("verify: annotations (double run, agreement, enclosures)");
    const Double_record d = timed("verify: annotation double run", [&] { return read_double_run(s, double_run); });
    const Jv da = timed("verify: annotation double agreement", [&] { return double_agreement(s, d); });
    compare(rd, agreement, da, apath + ".double_agreement");
    r.double_agrees = da.find("agrees")->boolean;
    // the enclosures of the true interpolants: there are some when there are curves (the
    // construction was decided); none, or an empty list, otherwise
    if (!s.curves.empty() || !enclosures.is(Jv::Kind::null)) timed("verify: annotation enclosures", [&] { check_enclosures(s, enclosures); });
    r.curves = s.curves;
    r.ends = s.ends;
    r.has_interpolant = !s.curves.empty();
    r.verdict = overall(r.claims);
    return r;
}

}  // namespace rmdf::verify_detail
