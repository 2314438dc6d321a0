// Annotation `double_agreement` (the checker's side of proofs/double-agreement.cpp): the double run
// as recorded, read strictly, and where it agrees with the certified interpolants (no part of the
// verdict).  Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

namespace {

const auto& decision_names = branch_names;  // (rmdf/numeric/branch_points.hpp: the construction's own names)
const char* const predicate_names[4] = {"o_f . f_i", "o_f . g_i", "j2 . v_f", "k2 . v_f - cos 2eta^"};

}  // namespace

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
    const Jv& dec = rd.object(rd.member(v, p, "decisions"), p + ".decisions", {},
                              {decision_names[0], decision_names[1], decision_names[2], decision_names[3], decision_names[4], decision_names[5],
                               decision_names[6], decision_names[7], decision_names[8], decision_names[9]});
    for (const char* name : decision_names)
        if (const Jv* x = dec.find(name)) d.decisions.emplace_back(name, static_cast<int>(rd.integer(*x, p + ".decisions." + name, -1, 1)));
    const Jv& pr = d.failed ? rd.object(rd.member(v, p, "predicates"), p + ".predicates", {})
                            : rd.object(rd.member(v, p, "predicates"), p + ".predicates",
                                        {predicate_names[0], predicate_names[1], predicate_names[2], predicate_names[3]});
    for (int k = 0; k < 4 && !d.failed; ++k)
        d.predicates[static_cast<std::size_t>(k)] = {
            predicate_names[k], rd.double_number(rd.member(pr, p + ".predicates", predicate_names[k]), p + ".predicates." + predicate_names[k])};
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
                ds.A[j][c] = rd.double_number(
                    rd.array_of(A.items[static_cast<std::size_t>(j)], q + ".A[" + std::to_string(j) + "]", 4).items[static_cast<std::size_t>(c)],
                    q + ".A" + jc);
                ds.W[j][c] = rd.double_number(
                    rd.array_of(W.items[static_cast<std::size_t>(j)], q + ".W[" + std::to_string(j) + "]", 4).items[static_cast<std::size_t>(c)],
                    q + ".W" + jc);
            }
        // derived from the recorded values: they must be what they are
        const VR res = residual_12(ds.A);
        Rational m = 0;
        for (int c = 0; c < 3; ++c) m = std::max(m, Rational(abs(res[c])));
        compare(rd, rd.member(x, q, "residual_12_max_abs"), js(up(m)), q + ".residual_12_max_abs");
        const Sup_bound b = sup_rm_ratio(ds.A, ds.W);
        compare(rd, rd.member(x, q, "sup_abs_u_prime_dot_v_bound"), js(b.unbounded ? "unbounded" : up(Rational(2 * b.upper))),
                q + ".sup_abs_u_prime_dot_v_bound");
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
    const int dprop = Proposition_case{dsign[0], dsign[1]}.which();
    if (dprop != s.facts.proposition())
        diffs.push(jo({{"proposition", js("which applies")}, {"double", ji(dprop)}, {"certified", ji(s.facts.proposition())}}));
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
        // W (14) too, relative to max(1, its largest |coefficient|): named where A agrees
        Rational wscale = 1, werr = 0;
        for (int j = 0; j < 3; ++j)
            for (int q = 0; q < 4; ++q) {
                wscale = std::max(wscale, Rational(abs(c.W[j][q])));
                werr = std::max(werr, Rational(abs(ds.W[j][q] - c.W[j][q])));
            }
        werr /= wscale;
        if (best_err <= agreement_threshold() && werr > agreement_threshold())
            diffs.push(jo({{"W of (14)", js(bl)}, {"relative_error", js(up(werr))}}));
        same = same && ds.k == c.k && best_err <= agreement_threshold() && werr <= agreement_threshold();
        sols.push(e);
    }
    ev.set("solutions", sols);
    ev.set("disagreements", diffs);
    return jo({{"statement", js(double_agreement_statement())}, {"agrees", jb(same)}, {"evidence", ev}});
}

}  // namespace rmdf::verify_detail
