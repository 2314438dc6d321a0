// The claims of one segment, derived from its statement and witness (segment.hpp), in the order of
// the format (reports/CERTIFICATE.md): data, lemma-1, proposition-1, -3, -4, interpolants, then for
// the emitted curves constraint-12, omega-dot-o, r-nonvanishing, rho-positive, interpolation, and
// double-agreement.  Part of the checker's trusted base.
#include "segment.hpp"

#include "rmdf/exact/decimal.hpp"
#include "rmdf/exact/precision.hpp"
#include "rmdf/numeric/stage_clock.hpp"
#include "rmdf/exact/quaternion_poly.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf::verify_detail {

using namespace format;

std::string up(const Lazy& x) { return decimal_text(x, digits, Rounding::up); }
std::string up(const Rational& x) { return decimal_text(x, digits, Rounding::up); }

namespace {

Jv js(std::string s) { return Jv::string_value(std::move(s)); }
Jv jb(bool b) { return Jv::of(b); }
Jv ji(long long v) { return Jv::integer(v); }
Jv jo(std::vector<std::pair<std::string, Jv>> m) { return Jv::object(std::move(m)); }
std::string label(int b) { return std::string(1, char('A' + b)); }

}  // namespace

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

/// Everything one segment's derivation shares.
struct Seg {
    Seg(Reader& rd_, const Segment_statement& st_, const Pin& pin_, const std::string& wpath_, const std::string& apath_,
        std::vector<std::string>& checked_, Data_facts facts_)
        : rd(rd_), st(st_), pin(pin_), wpath(wpath_), apath(apath_), checked(checked_), facts(std::move(facts_)) {}
    Reader& rd;
    const Segment_statement& st;
    const Pin& pin;
    const std::string& wpath;
    const std::string& apath;
    std::vector<std::string>& checked;
    Data_facts facts;
    bool admissible[2] = {false, false};
    Rational a[2] = {Rational(1), Rational(1)};  ///< each admissible branch's Moebius factor
    mpz_class k[2];                              ///< its least degree of rho (46) for that factor
    bool refused[2] = {false, false};
    std::vector<int> emitted;                    ///< the branches with a curve, A before B
    std::vector<Curve> curves;
    std::vector<Ends> ends;
};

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
                                          " above max_degree " + std::to_string(s.st.max_degree) + (must_refuse ? ": it must be refused" : ": it is refused"));
        if (s.refused[b] && s.st.balanced)
            if (const mpz_class k2 = emitted_at_half(s.facts.branch[b], s.a[b], static_cast<long>(s.st.max_degree)); k2 != 0)
                rd.reject(w + ".refused", "branch " + label(b) + " is refused at a = " + to_string(s.a[b]) + ", but a/2 balances the end speeds too and needs k = " +
                                              k2.get_str() + " within max_degree: a refusal must hold for every balancing a (emit it with a/2)");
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
            if (c.W[j][q] != W[j][q]) rd.reject(p + ".W[" + std::to_string(j) + "][" + std::to_string(q) + "]", "is not the W of A (14): " + text(W[j][q]).substr(0, 40));
    Ends ends;
    const std::string why = curve_defined(c, ends);
    if (!why.empty()) rd.reject(p, why);
    if (c.named_balanced != s.st.balanced) rd.reject(p + ".parametrization.name", "is not the statement's (statement.options.parametrization)");
    if (c.A[1].x != c.a) rd.reject(p + ".parametrization.a", "is not vect(A1) . i (28)");
    if (!s.st.balanced && c.a != 1) rd.reject(p + ".parametrization.a", "the paper's parametrization has a = 1");
    // (43): o'(0) = mu f_i with mu > 0; o'(1) = 0 would need A1 = A2 z with z complex, and then (12)
    // puts w (22) along o_f, which is not in the span of n2 and n2 x i when o_f != i
    if (speed2(c, 0) == 0) rd.reject(p + ".A[1]", "o'(0) = 0: the polar indicatrix stands still at t = 0 (an interpolant has o'(0) = mu f_i, mu > 0, (43))");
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
    if ((cosine(b) - cosine(1 - b)).sign() <= 0) rd.reject(p + ".branch", "the curve is branch " + label(1 - b) + "'s interpolant, not " + label(b) + "'s");
    s.ends.push_back(ends);
}


// ---- the claims

Jv data_claim(const Seg& s) {
    const Data_facts& f = s.facts;
    Jv defect = Jv::object();
    const char* ends[2] = {"initial", "final"};
    for (int e = 0; e < 2; ++e) {
        Jv d = Jv::object();
        for (int k = 0; k < 8; ++k) d.set(Data_facts::defect_names[k], js(decimal_text(f.defect[e][k], digits, Rounding::away)));
        defect.set(ends[e], d);
    }
    const bool holds = !f.o_f_equals_o_i && f.c_i_sign > 0;
    return make_claim("data", data_statement(), holds ? "proved" : "refuted", f.rational_input ? exact_rational : exact_algebraic,
                      jo({{"o_f_equals_o_i", jb(f.o_f_equals_o_i)},
                          {"o_f_equals_minus_o_i", jb(f.o_f_equals_minus_o_i)},
                          {"c_i_positive", jb(f.c_i_sign > 0)},
                          {"frame_defect", defect}}));
}

Jv lemma_1_claim(const Seg& s) {
    static const char* names[5] = {"|w|^2 > 0", "|w x i|^2 > 0", "|w1|^2 > 0", "|w2|^2 > 0", "|g_i x (w1 x w2)|^2 > 0"};
    Jv branches = Jv::array();
    bool all = true;
    for (int b = 0; b < 2; ++b) {
        if (!s.admissible[b]) continue;
        Jv e = jo({{"branch", js(label(b))}});
        for (int k = 0; k < 5; ++k) {
            const bool pos = s.facts.branch[b].lemma_1[static_cast<std::size_t>(k)] > 0;
            e.set(names[k], jb(pos));
            all = all && pos;
        }
        branches.push(e);
    }
    return make_claim("lemma-1", lemma_1_statement(), all ? "proved" : "refuted", interval, jo({{"branches", branches}}));
}

Jv proposition_claim(const Seg& s, int prop) {
    const Data_facts& f = s.facts;
    const bool applies = f.proposition() == prop, hyp = f.hypotheses();
    const int n = f.admissible_count();
    Jv ev = jo({{"signs", jo({{"j2 . v_f", ji(f.j2_dot_vf)},
                              {"k2 . v_f - cos 2eta^", ji(f.k2vf_minus_cos)},
                              {"o_f . f_i", ji(f.of_dot_f)},
                              {"o_f . g_i", ji(f.of_dot_g)},
                              {"v_f != k2", jb(!f.v_f_equals_k2)}})},
                {"applies", jb(applies)},
                {"admissible_betas", ji(n)}});
    if (applies) ev.set("hypotheses", jb(hyp));
    const std::string verdict = !applies || !hyp || n == 1 ? "proved" : "refuted";
    return make_claim("proposition-" + std::to_string(prop),
                      proposition_statement(prop, applies, hyp, proposition_not_applying(prop, f.of_dot_f, f.of_dot_g)), verdict,
                      exact_algebraic, ev);
}

Jv interpolants_claim(const Seg& s) {
    Jv admissible = Jv::array(), emitted = Jv::array(), refused = Jv::array();
    int n = 0;
    for (int b = 0; b < 2; ++b) {
        if (!s.admissible[b]) continue;
        ++n;
        admissible.push(js(label(b)));
        if (s.refused[b]) refused.push(jo({{"branch", js(label(b))}, {"k", js(s.k[b].get_str())}, {"a", js(text(s.a[b]))}}));
    }
    for (int b : s.emitted) emitted.push(js(label(b)));
    Jv ev = jo({{"admissible", admissible}, {"emitted", emitted}, {"refused", refused}});
    std::string verdict = "proved";
    if (n == 0) {
        verdict = "refuted";
        ev.set("reason", js("(35) fails for both beta_A and beta_B"));
    } else if (!refused.items.empty()) {
        verdict = "undecided";
        ev.set("reason", js("an admissible interpolant is left out: its rho needs a degree k above max_degree " + std::to_string(s.st.max_degree)));
    }
    return make_claim("interpolants", interpolants_statement(n), verdict, exact_algebraic, ev);
}

/// Each emitted curve's misses of the end data (docs/certificates.md): |rho(0) - p_i| and
/// |rho(1) - p_f| relative to max(d_i, d_f), the frames against the completed ones, the unit
/// tangent against t_i / |t_i|.
std::array<Lazy, 8> misses(const Data_facts& f, const Ends& e, const Turn* turn) {
    auto L = [](const VR& v) { return LV(Lazy(v.x), Lazy(v.y), Lazy(v.z)); };
    const Lazy scale = (f.d_i - f.d_f).sign() >= 0 ? f.d_i : f.d_f;
    const LV t0 = L(e.t0);
    LV u0 = L(e.u0), v0 = L(e.v0), u1 = L(e.u1), v1 = L(e.v1);
    if (turn && turn->on) {
        const LV a0 = turn->c * u0 + turn->s * v0, b0 = turn->c * v0 - turn->s * u0;
        const LV a1 = turn->c * u1 + turn->s * v1, b1 = turn->c * v1 - turn->s * u1;
        u0 = a0, v0 = b0, u1 = a1, v1 = b1;
    }
    return {norm(L(e.p0) - f.p_i) / scale, norm(L(e.p1) - f.p_f) / scale, norm(u0 - f.u_i), norm(v0 - f.v_i),
            norm(L(e.o1) - f.o_f),         norm(u1 - f.u_f),         norm(v1 - f.v_f), norm(t0 / norm(t0) - f.t_unit)};
}

}  // namespace

Turn turn_to_data(const Data_facts& facts, const VR& u0, const VR& v0) {
    Turn t;
    const Lazy zr = dot(facts.u_i, LV(Lazy(u0.x), Lazy(u0.y), Lazy(u0.z))), zi = dot(facts.u_i, LV(Lazy(v0.x), Lazy(v0.y), Lazy(v0.z)));
    const Lazy z2 = zr * zr + zi * zi;
    if (z2.sign() == 0) return t;
    const Lazy z = z2.sqrt();
    t.on = true;
    t.c = zr / z;
    t.s = zi / z;
    return t;
}

void curve_claims(const std::vector<Curve>& curves, const std::vector<Ends>& ends, const Data_facts& facts, bool audit, Jv& claims, bool only_rho,
                  std::vector<std::string>* faults, const Turn* turn, std::vector<std::string>* open) {
    Jv c12 = Jv::array(), rm = Jv::array(), rn = Jv::array(), rp = Jv::array(), ip = Jv::array();
    bool c12_ok = true, rm_ok = true, ip_ok = true;
    std::string rn_v = "proved", rp_v = "proved";
    auto positivity = [](const Positivity& p, std::string& v) {
        if (!p.decided && v == "proved") v = "undecided";
        else if (p.decided && !p.positive) v = "refuted";
    };
    if (faults) faults->assign(curves.size(), "");
    if (open) open->assign(curves.size(), "");
    // the first claim curve n refutes, with what the checker found
    auto fault = [&](std::size_t n, const std::string& why) {
        if (faults && (*faults)[n].empty()) (*faults)[n] = why;
    };
    auto undecided = [&](std::size_t n, const std::string& why) {
        if (open && (*open)[n].empty()) (*open)[n] = why;
    };
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const Curve& c = curves[n];
        const Jv br = js(std::string(1, c.branch));
        if (only_rho) {
            const Positivity pr = rho_positive(c);
            positivity(pr, rp_v);
            rp.push(jo({{"branch", br}, {"method", js(pr.method)}, {"evidence", js(pr.evidence)}, {"k", js(c.k.get_str())}}));
            continue;
        }
        const VR res = residual_12(c.A);
        Rational m = 0;
        for (int k = 0; k < 3; ++k) m = std::max(m, Rational(abs(res[k])));
        c12_ok = c12_ok && m == 0;
        if (m != 0) fault(n, "constraint-12 fails: the residual of (12) is " + up(m) + " in absolute value, not 0");
        c12.push(jo({{"branch", br}, {"residual_zero", jb(m == 0)}, {"residual_max_abs", js(text(m))}}));
        const bool rm_zero = rm_identity_holds(c.A, c.W);
        rm_ok = rm_ok && rm_zero;
        if (!rm_zero) fault(n, "omega-dot-o fails: (B* B')_i is not the zero polynomial, the frame (13) turns about o");
        Jv e = jo({{"branch", br}, {"identity_holds", jb(rm_zero)}});
        if (!rm_zero) {
            // sup |u' . v| = sup 2 |(B* B')_i| / |B|^2 (docs/derivations.md, 6), by the Bernstein subdivision of exact/
            const Sup_bound b = sup_rm_ratio(c.A, c.W);
            if (b.unbounded) e.set("sup_abs_u_prime_dot_v", js("unbounded: |B(t)|^2 is not positive on [0, 1]"));
            else e.set("sup_abs_u_prime_dot_v", jo({{"upper_bound", js(up(Rational(2 * b.upper)))},
                                                     {"attained_lower_bound", js(decimal_text(Rational(2 * b.lower), digits, Rounding::down))}}));
        }
        rm.push(e);
        const Positivity pa = positive_on_unit_interval(A_norm2(c));
        positivity(pa, rn_v);
        if (pa.decided && !pa.positive) fault(n, "r-nonvanishing fails: |A(t)|^2 has a zero on [0, 1] (" + pa.evidence + ")");
        if (!pa.decided) undecided(n, "r-nonvanishing: whether |A(t)|^2 > 0 on [0, 1] (" + pa.evidence + ")");
        rn.push(jo({{"branch", br}, {"method", js(pa.method)}, {"evidence", js(pa.evidence)}}));
        const Positivity pr = rho_positive(c);
        positivity(pr, rp_v);
        if (pr.decided && !pr.positive) fault(n, "rho-positive fails: rho(t) has a zero on [0, 1] (" + pr.evidence + ")");
        if (!pr.decided) undecided(n, "rho-positive: whether rho(t) > 0 on [0, 1] (" + pr.evidence + ")");
        rp.push(jo({{"branch", br}, {"method", js(pr.method)}, {"evidence", js(pr.evidence)}, {"k", js(c.k.get_str())}}));
        const std::array<Lazy, 8> miss = misses(facts, ends[n], turn);
        Jv ub = Jv::object();
        for (int k = 0; k < 8; ++k) {
            ub.set(miss_names[k], js(up(miss[static_cast<std::size_t>(k)])));
            const bool within = (miss[static_cast<std::size_t>(k)] - Lazy(interpolation_threshold())).sign() <= 0;
            ip_ok = ip_ok && within;
            if (!within)
                fault(n, std::string("interpolation fails: it misses ") + miss_names[k] + " by " + up(miss[static_cast<std::size_t>(k)]) + " (the threshold is " +
                             interpolation_threshold_text + ")");
        }
        ip.push(jo({{"branch", br}, {"upper_bounds", ub}}));
    }
    auto statement = [&](const char* id, std::string segment) { return audit ? audit_statement(id) : segment; };
    if (only_rho) {
        claims.push(make_claim("rho-positive", statement("rho-positive", rho_positive_statement()), rp_v, exact_rational, jo({{"branches", rp}})));
        return;
    }
    claims.push(make_claim("constraint-12", statement("constraint-12", constraint_12_statement()), c12_ok ? "proved" : "refuted", exact_rational, jo({{"branches", c12}})));
    claims.push(make_claim("omega-dot-o", statement("omega-dot-o", omega_dot_o_statement()), rm_ok ? "proved" : "refuted", exact_rational, jo({{"branches", rm}})));
    claims.push(make_claim("r-nonvanishing", statement("r-nonvanishing", r_nonvanishing_statement()), rn_v, exact_rational, jo({{"branches", rn}})));
    claims.push(make_claim("rho-positive", statement("rho-positive", rho_positive_statement()), rp_v, exact_rational, jo({{"branches", rp}})));
    claims.push(make_claim("interpolation", statement("interpolation", interpolation_statement()), ip_ok ? "proved" : "refuted", interval, jo({{"branches", ip}})));
}

namespace {




// ---- the double run (an annotation) and double-agreement

struct Double_solution {
    char branch = 'A';
    mpz_class k;
    long long a_exponent = 0;
    QR A[3], W[3];
};

struct Double_record {
    bool failed = false;
    std::string failure;
    std::vector<Double_solution> solutions;
    std::vector<std::pair<std::string, int>> decisions;
    std::array<std::pair<std::string, Rational>, 4> predicates;
};

const char* const decision_names[] = {"o_f = i", "o_f = -i", "o_f . i", "sign of -j2 . v_f (eta_A)", "(35) for beta_A", "(35) for beta_B",
                                      "rho_1 > 0 at k (A)", "rho_1 > 0 at k-1 (A)", "rho_1 > 0 at k (B)", "rho_1 > 0 at k-1 (B)"};
const char* const predicate_names[4] = {"o_f . f_i", "o_f . g_i", "j2 . v_f", "k2 . v_f - cos 2eta^"};

/// What the double run recorded: read strictly; the quantities derived from its values (the
/// residual of (12), the bound of sup |u' . v|) must be what they are.
Double_record read_double_run(Seg& s, const Jv& v) {
    Reader& rd = s.rd;
    const std::string p = s.apath + ".double_run";
    rd.object(v, p, {"failure", "solutions", "decisions", "predicates"});
    Double_record d;
    const Jv& f = rd.member(v, p, "failure");
    d.failed = !f.is(Jv::Kind::null);
    if (d.failed) d.failure = rd.string(f, p + ".failure", 1000);
    const Jv& sols = rd.array(rd.member(v, p, "solutions"), p + ".solutions", 0, d.failed ? 0 : 2);
    const Jv& dec = rd.object(rd.member(v, p, "decisions"), p + ".decisions", {}, {decision_names[0], decision_names[1], decision_names[2], decision_names[3],
                                                                                  decision_names[4], decision_names[5], decision_names[6], decision_names[7],
                                                                                  decision_names[8], decision_names[9]});
    for (const char* name : decision_names)
        if (const Jv* x = dec.find(name)) d.decisions.emplace_back(name, static_cast<int>(rd.integer(*x, p + ".decisions." + name, -1, 1)));
    const Jv& pr = d.failed ? rd.object(rd.member(v, p, "predicates"), p + ".predicates", {})
                            : rd.object(rd.member(v, p, "predicates"), p + ".predicates", {predicate_names[0], predicate_names[1], predicate_names[2], predicate_names[3]});
    for (int k = 0; k < 4 && !d.failed; ++k)
        d.predicates[static_cast<std::size_t>(k)] = {predicate_names[k], rd.double_number(rd.member(pr, p + ".predicates", predicate_names[k]), p + ".predicates." + predicate_names[k])};
    for (std::size_t n = 0; n < sols.items.size(); ++n) {
        const std::string q = p + ".solutions[" + std::to_string(n) + "]";
        const Jv& x = rd.object(sols.items[n], q, {"branch", "k", "a_exponent", "A", "W", "residual_12_max_abs", "sup_abs_u_prime_dot_v_bound"});
        Double_solution ds;
        ds.branch = rd.word(rd.member(x, q, "branch"), q + ".branch", {"A", "B"})[0];
        ds.k = rd.big_integer(rd.member(x, q, "k"), q + ".k", 2);
        ds.a_exponent = rd.integer(rd.member(x, q, "a_exponent"), q + ".a_exponent", s.st.balanced ? -4096 : 0, s.st.balanced ? 4096 : 0);
        const Jv& A = rd.array_of(rd.member(x, q, "A"), q + ".A", 3);
        const Jv& W = rd.array_of(rd.member(x, q, "W"), q + ".W", 3);
        for (int j = 0; j < 3; ++j)
            for (int c = 0; c < 4; ++c) {
                const std::string jc = "[" + std::to_string(j) + "][" + std::to_string(c) + "]";
                ds.A[j][c] = rd.double_number(rd.array_of(A.items[static_cast<std::size_t>(j)], q + ".A[" + std::to_string(j) + "]", 4).items[static_cast<std::size_t>(c)], q + ".A" + jc);
                ds.W[j][c] = rd.double_number(rd.array_of(W.items[static_cast<std::size_t>(j)], q + ".W[" + std::to_string(j) + "]", 4).items[static_cast<std::size_t>(c)], q + ".W" + jc);
            }
        // derived from the recorded values: they must be what they are
        const VR res = residual_12(ds.A);
        Rational m = 0;
        for (int c = 0; c < 3; ++c) m = std::max(m, Rational(abs(res[c])));
        compare(rd, rd.member(x, q, "residual_12_max_abs"), js(up(m)), q + ".residual_12_max_abs");
        const Sup_bound b = sup_rm_ratio(ds.A, ds.W);
        compare(rd, rd.member(x, q, "sup_abs_u_prime_dot_v_bound"), js(b.unbounded ? "unbounded" : up(Rational(2 * b.upper))), q + ".sup_abs_u_prime_dot_v_bound");
        d.solutions.push_back(ds);
    }
    return d;
}

/// The sign the certified construction takes at a named branch point, where it has one.
bool certified_decision(const Seg& s, const std::string& name, int& sign) {
    const Data_facts& f = s.facts;
    const bool parallel = f.o_f_equals_minus_o_i;  // (the data claim holds: not o_f = o_i)
    if (name == "o_f = i") sign = parallel ? 0 : 1;
    else if (name == "o_f . i") {
        if (!parallel) return false;
        sign = -1;
    } else if (name == "o_f = -i") sign = parallel ? 0 : 1;
    else if (name == "sign of -j2 . v_f (eta_A)") sign = f.S_sign;
    else if (name == "(35) for beta_A") sign = f.branch[0].admissible;
    else if (name == "(35) for beta_B") sign = f.branch[1].admissible;
    else return false;
    return true;
}

/// annotations.double_agreement: {"statement", "agrees", "evidence"}, derived from the recorded
/// double run and the witness.
Jv double_agreement(const Seg& s, const Double_record& d) {
    Jv diffs = Jv::array(), sols = Jv::array();
    Jv ev = jo({{"certified_count", ji(static_cast<long long>(s.curves.size()))}, {"double_count", ji(static_cast<long long>(d.solutions.size()))}});
    if (d.failed) {
        ev.set("double_failure", js(d.failure));
        ev.set("solutions", sols);
        ev.set("disagreements", diffs);
        return jo({{"statement", js(double_agreement_statement())}, {"agrees", jb(s.curves.empty())}, {"evidence", ev}});
    }
    for (const auto& dec : d.decisions) {
        int c = 0;
        bool compared = false;
        for (const char* name : compared_decisions) compared = compared || dec.first == name;
        if (compared && certified_decision(s, dec.first, c) && c != dec.second)
            diffs.push(jo({{"decision", js(dec.first)}, {"double", ji(dec.second)}, {"certified", ji(c)}}));
    }
    const int cert_signs[4] = {s.facts.of_dot_f, s.facts.of_dot_g, s.facts.j2_dot_vf, s.facts.k2vf_minus_cos};
    int dsign[4];
    for (int k = 0; k < 4; ++k) {
        dsign[k] = sgn(d.predicates[static_cast<std::size_t>(k)].second);
        if (dsign[k] != cert_signs[k])
            diffs.push(jo({{"predicate", js(predicate_names[k])}, {"double_sign", ji(dsign[k])}, {"certified_sign", ji(cert_signs[k])}}));
    }
    const int dprop = dsign[1] == 0 ? 3 : (dsign[0] == 0 ? 4 : 1);
    if (dprop != s.facts.proposition()) diffs.push(jo({{"proposition", js("which applies")}, {"double", ji(dprop)}, {"certified", ji(s.facts.proposition())}}));
    bool same = d.solutions.size() == s.curves.size();
    for (const Curve& c : s.curves) {
        Rational scale = 1;  // relative to max(1, the largest |coefficient|)
        for (int j = 0; j < 3; ++j)
            for (int q = 0; q < 4; ++q) scale = std::max(scale, Rational(abs(c.A[j][q])));
        Jv e = jo({{"certified_branch", js(std::string(1, c.branch))}, {"certified_k", js(c.k.get_str())}});
        int best = -1;
        Rational best_err;
        for (std::size_t m = 0; m < d.solutions.size(); ++m) {
            Rational err = 0;
            for (int j = 0; j < 3; ++j)
                for (int q = 0; q < 4; ++q) err = std::max(err, Rational(abs(d.solutions[m].A[j][q] - c.A[j][q])));
            err /= scale;
            if (best < 0 || err < best_err) best = static_cast<int>(m), best_err = err;
        }
        if (best < 0) {
            same = false;
            sols.push(e);
            continue;
        }
        const Double_solution& ds = d.solutions[static_cast<std::size_t>(best)];
        e.set("double_branch", js(std::string(1, ds.branch)));
        e.set("double_k", js(ds.k.get_str()));
        e.set("max_coefficient_error", js(up(best_err)));
        const std::string bl(1, c.branch);
        if (ds.branch != c.branch) diffs.push(jo({{"label", js("A/B")}, {"double", js(std::string(1, ds.branch))}, {"certified", js(bl)}}));
        if (ds.k != c.k) diffs.push(jo({{"degree k of rho", js(bl)}, {"double", js(ds.k.get_str())}, {"certified", js(c.k.get_str())}}));
        long long e2 = 0;
        for (Rational a = c.a; a > 1; a /= 2) ++e2;
        for (Rational a = c.a; a < 1; a *= 2) --e2;
        if (ds.a_exponent != e2) diffs.push(jo({{"parametrization a = 2^e", js(bl)}, {"double", ji(ds.a_exponent)}, {"certified", ji(e2)}}));
        same = same && ds.k == c.k && best_err <= agreement_threshold();
        sols.push(e);
    }
    ev.set("solutions", sols);
    ev.set("disagreements", diffs);
    return jo({{"statement", js(double_agreement_statement())}, {"agrees", jb(same)}, {"evidence", ev}});
}

/// The enclosures of the true interpolants (an annotation): each must meet the checker's own
/// enclosure of the value it names (a disjoint one is certainly wrong).
void check_enclosures(Seg& s, const Jv& v) {
    Reader& rd = s.rd;
    const std::string p = s.apath + ".enclosures";
    const Jv& arr = rd.array_of(v, p, s.curves.size());
    for (std::size_t n = 0; n < s.curves.size(); ++n) {
        const std::string q = p + "[" + std::to_string(n) + "]";
        const Jv& e = rd.object(arr.items[n], q, {"branch", "cos_beta", "sin_beta", "cos_phi1", "sin_phi1", "lambda", "mu", "rho1", "A", "W"});
        const int b = s.curves[n].branch - 'A';
        compare(rd, rd.member(e, q, "branch"), js(label(b)), q + ".branch");
        const Branch_facts& f = s.facts.branch[b];
        const Lazy a(s.curves[n].a);
        const Lazy K(Rational(s.k[b]));
        // the claimed [lo, hi] must hold the true value: proved when the checker's own enclosure lies
        // inside it, refuted when outside, at rising precision; where neither is decided (an end of the
        // claim within every enclosure, or no enclosure finite: a divisor below the precision), by the
        // exact signs of value - lo and hi - value (beyond the exact stage: cannot verify)
        auto meets = [&](const Jv& x, const Lazy& value, const std::string& field) {
            Rational lo, hi;
            rd.enclosure(x, field, lo, hi);
            if (lo == hi) {  // a point: the value is exactly lo (one exact zero test, no enclosure can show it)
                const Interval c = value.enclosure(precision::filter[1]);
                if ((Scalar_traits<Interval>::is_finite(c) && (hi < to_rational(lower(c)) || lo > to_rational(upper(c)))) ||
                    (lo == 0 ? value.sign() : (value - Lazy(lo)).sign()) != 0)  // (0: the node's own sign, often decided already)
                    rd.fail(field, "excludes the true value (a point; the checker encloses it in " + enclosure_text(c, 10) + ")");
                return;
            }
            for (std::size_t k = 1; k < std::size(precision::filter); ++k) {
                const Interval c = value.enclosure(precision::filter[k]);
                if (!Scalar_traits<Interval>::is_finite(c)) continue;
                const Rational cl = to_rational(lower(c)), cu = to_rational(upper(c));
                if (hi < cl || lo > cu) {
                    rd.fail(field, "excludes the true value (the checker encloses it in " + enclosure_text(c, 10) + ")");
                    return;
                }
                if (lo <= cl && cu <= hi) return;
            }
            if ((value - Lazy(lo)).sign() < 0 || (Lazy(hi) - value).sign() < 0) rd.fail(field, "excludes the true value (decided by exact signs)");
        };
        meets(rd.member(e, q, "cos_beta"), f.cos_beta, q + ".cos_beta");
        meets(rd.member(e, q, "sin_beta"), f.sin_beta, q + ".sin_beta");
        meets(rd.member(e, q, "cos_phi1"), f.cos_phi1, q + ".cos_phi1");
        meets(rd.member(e, q, "sin_phi1"), f.sin_phi1, q + ".sin_phi1");
        meets(rd.member(e, q, "lambda"), f.lambda, q + ".lambda");
        meets(rd.member(e, q, "mu"), f.mu * a, q + ".mu");
        meets(rd.member(e, q, "rho1"), s.facts.d_i * (K - f.q * a) / K, q + ".rho1");
        // A_j and W_j of the true interpolant times a^j (the balanced parametrization, docs/derivations.md, 5)
        const LQ a01(f.A[0].conj() * f.A[1]), a12(f.A[1].conj() * f.A[2]);
        const LQ p01 = LQ::complex(a01.w, a01.x), p12 = LQ::complex(a12.w, a12.x);
        const LQ W[3] = {LQ::complex(Lazy(1), Lazy()), p01 / norm2(f.A[0]), (p01 * p12) / norm2(p01)};
        const Jv& EA = rd.array_of(rd.member(e, q, "A"), q + ".A", 3);
        const Jv& EW = rd.array_of(rd.member(e, q, "W"), q + ".W", 3);
        Lazy aj(1);
        for (int j = 0; j < 3; ++j, aj = aj * a)
            for (int c = 0; c < 4; ++c) {
                const std::string jc = "[" + std::to_string(j) + "][" + std::to_string(c) + "]";
                meets(rd.array_of(EA.items[static_cast<std::size_t>(j)], q + ".A[" + std::to_string(j) + "]", 4).items[static_cast<std::size_t>(c)], aj * f.A[j][c], q + ".A" + jc);
                meets(rd.array_of(EW.items[static_cast<std::size_t>(j)], q + ".W[" + std::to_string(j) + "]", 4).items[static_cast<std::size_t>(c)], aj * W[j][c], q + ".W" + jc);
            }
    }
}

}  // namespace

Segment_result check_segment(Reader& rd, const Segment_statement& st, const Pin& pin, const Jv& witness, const Jv& ann,
                             const std::string& wpath, const std::string& apath, std::vector<std::string>& checked) {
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
                rd.fail(wpath + ".curves[" + std::to_string(n) + "]", "is not the interpolant of branch " + std::string(1, s.curves[n].branch) +
                                                                       " that the data admit: " + faults[n]);
        if (rd.failed()) throw Rejected{};
        // the scheme's interpolant satisfies every curve claim, so one the checker cannot decide for the
        // witness's curve is left open by the witness's numbers (a curve within the tolerance, written with
        // thousands of bits), not by the statement: never a verdict "undecided", but "cannot verify"
        for (std::size_t n = 0; n < open.size(); ++n)
            if (!open[n].empty())
                throw Lazy_undecidable(wpath + ".curves[" + std::to_string(n) + "]: " + open[n] +
                                       " is beyond the exact stage for the witness's numbers; the interpolant of branch " + std::string(1, s.curves[n].branch) +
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
