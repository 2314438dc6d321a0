// The independent checker of certificates: one check per claim (check_<claim id>, in the
// order of proofs/pipeline.cpp), each re-deriving the claim from the recorded input and curves,
// and naming what it takes as recorded, not re-derived.  Splines: reports/verify_spline.cpp.
//
// Trusted base (README, "Certificates and reports"; tests/trusted_base.sh lists it): this file,
// reports/rederive.cpp (the data-level facts, from the paper's definitions), reports/signature.cpp
// and reports/digests.cpp (OpenSSL's libcrypto: SHA-256, Ed25519), reports/verify_common.hpp; the
// input reader (exact/expr, exact/input, exact/exact_input); exact rationals (GMP), polynomials
// over Q with exact positivity (exact/polynomial), the tower of quadratic extensions
// (exact/quadratic_tower), the recovery of A from control points for audits (exact/recover); MPFI
// intervals.  Nothing of numeric/construction.hpp or proofs/ is included (a test checks it): W,
// (12), the RM identity, the data predicates, the admissible betas, the least degree of rho, the
// end data of the curve and the frame completion are re-derived here.
#include "verify_common.hpp"

#include "rmdf/verify/rederive.hpp"
#include "rmdf/verify/signature.hpp"

namespace rmdf {

using namespace verify_detail;

std::array<Interval, 8> end_data_misses(const Segment_input& in, const End_data& e) {
    const Segment<Interval> s = evaluate_interval(in);
    auto complete = [](const Vec3<Interval>& p, const Vec3<Interval>& u, Vec3<Interval>& o, Vec3<Interval>& uu, Vec3<Interval>& vv) {
        o = p / norm(p);
        const Vec3<Interval> up = u - dot(u, o) * o;
        uu = up / norm(up);
        vv = cross(o, uu);
    };
    Vec3<Interval> oi, ui, vi, of, uf, vf;
    complete(s.p_i, s.u_i, oi, ui, vi);
    complete(s.p_f, s.u_f, of, uf, vf);
    const Interval di = norm(s.p_i), df = norm(s.p_f);
    const Interval scale = Scalar_traits<Interval>::to_double(di) > Scalar_traits<Interval>::to_double(df) ? di : df;
    const Vec3<Interval> tu = s.t_i / norm(s.t_i), t0 = enc(e.t0);
    return {dist(enc(e.p0), s.p_i) / scale, dist(enc(e.p1), s.p_f) / scale, dist(enc(e.u0), ui), dist(enc(e.v0), vi),
            dist(enc(e.o1), of),           dist(enc(e.u1), uf),           dist(enc(e.v1), vf), dist(t0 / norm(t0), tu)};
}


namespace {

/// One curve of the certificate, read exactly, with what verify re-derives of it.
struct Checked_curve {
    QR A[3], W[3], q;
    Checked_rho rho;
    std::string parametrization;  ///< "paper", "balanced", "given" (version 2), or "" (version 1)
    Rational a = 1;
    bool w_given = false;
    Ends ends;
};

/// The checks of one certificate, one per claim (check_<claim id>), in the order of the
/// claims; each re-derives what the claim states from the recorded input and curves and
/// compares it with the recorded verdict.
class Certificate_checker {
public:
    Certificate_checker(Verification& v, const json& cert) : ck_(v), v_(v), cert_(cert) {}

    void run() {
        if (ck_.at(cert_, "format", "certificate") != "rmdf-certificate") ck_.fail("format", "not an rmdf certificate");
        const json& version = ck_.at(cert_, "version", "certificate");
        if (version != 1 && version != 2) ck_.fail("version", "unsupported version (this checker reads versions 1 and 2)");
        if (!check_input()) return;
        check_digests();
        check_verdicts();
        read_curves();
        audit_ = cert_.contains("audited_curve") && cert_["audited_curve"].is_object();
        if (!audit_) {
            // the data-level facts, re-derived from the input (reports/rederive.cpp), claim by claim
            Rational a[2] = {Rational(1), Rational(1)};  // each branch's Moebius factor, as its curve records it
            for (std::size_t n = 0; n < curves_.size(); ++n)
                a[cert_["curves"][n].value("branch", "") == "A" ? 0 : 1] = curves_[n].a;
            if (by_id_.count("interpolants"))  // a refused branch records its a with its k
                for (const json& r : (*by_id_["interpolants"])["evidence"].value("refused", json::array()))
                    if (r.contains("a")) a[r.value("branch", "") == "A" ? 0 : 1] = ck_.rational(r["a"], "claims.interpolants.evidence.refused.a");
            data_ = rederive(in_, a);
            if (!data_.decided) v_.recorded.push_back("data, propositions, lemma-1, interpolants: not re-derived (" + data_.why + ")");
            else {
                check_data();
                check_lemma_1();
                for (int prop : {1, 3, 4}) check_proposition(prop);
                check_interpolants();
            }
        }
        if (!curves_.empty()) {
            check_parametrization();
            check_constraint_12();
            check_omega_dot_o();
            check_r_nonvanishing();
            check_rho_positive();
        }
        if (audit_) {
            const json& ac = cert_["audited_curve"];
            if (ac.contains("control_points")) check_pythagorean(ac["control_points"]);
            if (ac.contains("rotation_matrix")) check_rotation_from_matrix(ac["rotation_matrix"]);
            v_.recorded.push_back("matches-interpolant: the comparison with the certified interpolants (it needs the construction)");
        }
        if (!curves_.empty() && by_id_.count("interpolation")) check_interpolation();
        if (!audit_) {
            check_enclosures();
            check_double_agreement();
            v_.recorded.push_back("stages: how the certifier decided (not needed to check the claims)");
        }
    }

private:
    /// The input: re-read as given, the parsed exact values compared.
    bool check_input() {
        const json& input = ck_.at(cert_, "input", "certificate");
        const json& given = ck_.at(input, "given_text", "input");
        if (!given.is_string()) {
            ck_.fail("input.given_text", "expected the input file's text");
            return false;
        }
        try {
            in_ = read_segment(parse_json_keeping_numbers(given.get<std::string>()));
        } catch (const Input_error& e) {
            ck_.fail("input.given_text", std::string("does not read as a segment: ") + e.what());
            return false;
        }
        const json& parsed = ck_.at(input, "parsed", "input");
        bool input_ok = true;
        for (int n = 0; n < 7; ++n)
            for (int c = 0; c < 3; ++c) {
                const std::string f = std::string(Segment_input::field_names[n]);
                const std::string fld = "input.parsed." + f + "[" + std::to_string(c) + "]";
                const std::string want = canonical(in_.field(n)[static_cast<std::size_t>(c)]);
                if (!parsed.contains(f) || !parsed[f].is_array() || parsed[f].size() != 3 || parsed[f][c] != want) {
                    ck_.fail(fld, "differs from the given input (" + want + ")");
                    input_ok = false;
                }
            }
        if (input_ok) ck_.ok("input parsed exactly as recorded");
        return true;
    }

    /// The digests of every section (they show accidental edits; they prove nothing).
    void check_digests() {
        const json& dig = ck_.at(cert_, "digests", "certificate");
        const json want = section_digests(cert_);
        for (auto it = want.begin(); it != want.end(); ++it)
            if (!dig.contains(it.key()) || dig[it.key()] != it.value()) ck_.fail(it.key(), "was edited (its SHA-256 digest differs)");
        for (auto it = dig.begin(); it != dig.end(); ++it)
            if (!want.contains(it.key())) ck_.fail("digests." + it.key(), "names no section of the certificate");
    }

    /// Every verdict is one of the three, and the overall verdict follows from them.
    void check_verdicts() {
        const json& claims = ck_.at(cert_, "claims", "certificate");
        bool refuted = false, undecided = false;
        for (std::size_t n = 0; n < claims.size(); ++n) {
            const json& c = claims[n];
            const std::string f = "claims[" + std::to_string(n) + "]";
            const std::string id = ck_.at(c, "id", f).get<std::string>();
            const json& verdict = ck_.at(c, "verdict", f);
            // the shape every check relies on (nlohmann's const operator[] does not check keys)
            if (!ck_.at(c, "statement", f).is_string() || !ck_.at(c, "method", f).is_string() || !ck_.at(c, "evidence", f).is_object()) {
                ck_.fail(f, "a claim has a string statement and method and an object evidence");
                throw Failed{};
            }
            if (verdict != "proved" && verdict != "refuted" && verdict != "undecided") ck_.fail("claims." + id + ".verdict", "not a verdict");
            refuted = refuted || verdict == "refuted";
            undecided = undecided || verdict == "undecided";
            by_id_[id] = &c;
        }
        const std::string overall = refuted ? "refuted" : (undecided ? "undecided" : "proved");
        if (ck_.at(cert_, "verdict", "certificate") != overall)
            ck_.fail("verdict", "does not follow from the claims' verdicts (" + overall + ")");
    }

    std::string verdict_of(const std::string& id) const {
        auto it = by_id_.find(id);
        return it == by_id_.end() ? std::string() : (*it->second)["verdict"].get<std::string>();
    }

    /// The recorded verdict of `id` against the re-derived one: "proved" when the property holds;
    /// when it fails, "refuted" if the re-derivation decided it (`decided`), else anything but "proved".
    void expect(const std::string& id, bool holds, const std::string& what, bool decided = true) {
        const std::string vd = verdict_of(id);
        const std::string want = holds ? "proved" : (decided ? "refuted" : "undecided");
        if (vd.empty()) ck_.fail("claims." + id, "missing");
        else if (holds ? vd != "proved" : (decided ? vd != "refuted" : vd == "proved"))
            ck_.fail("claims." + id + ".verdict", "is " + vd + " but " + what + (holds ? " holds" : decided ? " fails" : " is not confirmed"));
        else ck_.ok(id + ": " + what + (holds ? " holds" : decided ? " fails" : " is not confirmed") + ", as claimed");
    }

    /// The curves, read exactly; W re-derived from A by the formulas after (14) unless given.
    void read_curves() {
        const json& curves = ck_.at(cert_, "curves", "certificate");
        for (std::size_t n = 0; n < curves.size(); ++n) {
            const std::string f = "curves[" + std::to_string(n) + "]";
            const json& cj = curves[n];
            Checked_curve c;
            for (int j = 0; j < 3; ++j) {
                c.A[j] = ck_.quat(ck_.idx(ck_.at(cj, "A", f), static_cast<std::size_t>(j), f + ".A"), f + ".A[" + std::to_string(j) + "]");
                c.W[j] = ck_.quat(ck_.idx(ck_.at(cj, "W", f), static_cast<std::size_t>(j), f + ".W"), f + ".W[" + std::to_string(j) + "]");
            }
            c.q = ck_.quat(ck_.at(cj, "rotation_quaternion", f), f + ".rotation_quaternion");
            if (norm2(c.q) == 0) ck_.fail(f + ".rotation_quaternion", "zero quaternion");
            c.rho = read_rho(ck_, ck_.at(cj, "rho", f), f + ".rho");
            if (cj.contains("parametrization")) {
                const json& pj = cj["parametrization"];
                c.parametrization = ck_.at(pj, "name", f + ".parametrization").get<std::string>();
                if (c.parametrization != "given") c.a = ck_.rational(ck_.at(pj, "a", f + ".parametrization"), f + ".parametrization.a");
            }
            if (norm2(c.A[0]) == 0) {
                ck_.fail(f + ".A[0]", "zero");
                throw Failed{};
            }
            const QR a01 = part(c.A[0].conj() * c.A[1]), a12 = part(c.A[1].conj() * c.A[2]);
            const QR Wr[3] = {QR(1, 0, 0, 0), a01 / norm2(c.A[0]), norm2(a01) == 0 ? QR() : (a01 * a12) / norm2(a01)};
            // an audited curve may come with its own W ("W_given": true); then the RM identity is checked with it
            c.w_given = cj.contains("W_given") && cj["W_given"] == true;
            for (int j = 0; j < 3 && !c.w_given; ++j)
                for (int k = 0; k < 4; ++k)
                    if (c.W[j][k] != Wr[j][k]) ck_.fail(f + ".W[" + std::to_string(j) + "][" + std::to_string(k) + "]", "is not the W of A (14)");
            c.ends = ends(c.A, c.W, c.rho, c.q);
            curves_.push_back(std::move(c));
        }
    }

    const json& claim_of(const std::string& id) {
        auto it = by_id_.find(id);
        if (it == by_id_.end()) {
            ck_.fail("claims." + id, "missing");
            throw Failed{};
        }
        return *it->second;
    }

    /// A recorded evidence value against the re-derived one.
    void same(const json& recorded, const json& derived, const std::string& field) {
        if (recorded != derived) ck_.fail(field, "is " + recorded.dump() + ", re-derived " + derived.dump());
    }

    /// data: o_f != o_i and c_i > 0 (re-derived exactly), and the evidence that says so.
    void check_data() {
        const json& c = claim_of("data");
        const bool holds = !data_.o_f_equals_o_i && data_.c_i_sign > 0;
        same(c["evidence"].value("o_f_equals_o_i", json()), data_.o_f_equals_o_i, "claims.data.evidence.o_f_equals_o_i");
        same(c["evidence"].value("o_f_equals_minus_o_i", json()), data_.o_f_equals_minus_o_i, "claims.data.evidence.o_f_equals_minus_o_i");
        same(c["evidence"].value("c_i_positive", json()), data_.c_i_sign > 0, "claims.data.evidence.c_i_positive");
        expect("data", holds, "o_f != o_i and c_i > 0 (exactly)");
    }

    /// lemma-1: Lemma 1's five vectors certainly nonzero for each admissible beta.
    void check_lemma_1() {
        if (!by_id_.count("lemma-1") || claim_of("lemma-1")["verdict"] == "undecided") return;
        bool all = true;
        for (int b = 0; b < 2; ++b)
            if (data_.admissible[b] > 0) all = all && data_.lemma_1[b];
        expect("lemma-1", all, "w, w x i, w1, w2, g_i x (w1 x w2) nonzero for each admissible beta", false);
    }

    /// proposition-N: its case (o_f . f_i, o_f . g_i), its hypotheses and its conclusion (the number
    /// of admissible beta), all re-derived; the recorded signs, statement and verdict must agree.
    void check_proposition(int prop) {
        const std::string id = "proposition-" + std::to_string(prop), f = "claims." + id;
        const json& c = claim_of(id);
        const json& ev = c["evidence"];
        const bool applies = data_.proposition() == prop;
        same(ev.value("applies", json()), applies, f + ".evidence.applies");
        const json signs = {{"o_f . f_i", data_.of_dot_f}, {"o_f . g_i", data_.of_dot_g}, {"j2 . v_f", data_.j2_dot_vf},
                            {"k2 . v_f - cos 2eta^", data_.k2vf_minus_cos}, {"v_f != k2", !data_.v_f_equals_k2}};
        same(ev.value("signs", json()), signs, f + ".evidence.signs");
        const std::string st = c["statement"].get<std::string>();
        const int n = data_.admissible_count();
        if (c["verdict"] != "undecided") same(ev.value("admissible_betas", json()), n, f + ".evidence.admissible_betas");
        if (!applies) {
            if (st.find("does not apply") == std::string::npos) ck_.fail(f + ".statement", "says it applies; re-derived: it does not");
            expect(id, true, "Proposition " + std::to_string(prop) + " does not apply");
            return;
        }
        const bool hyp = data_.hypotheses();
        same(ev.value("hypotheses", json()), hyp, f + ".evidence.hypotheses");
        if (st.find(hyp ? "its hypotheses hold" : "its hypotheses fail") == std::string::npos)
            ck_.fail(f + ".statement", std::string("does not say that the hypotheses ") + (hyp ? "hold" : "fail") + " (re-derived)");
        if (c["verdict"] == "undecided") return;
        if (hyp) expect(id, n == 1, "its hypotheses hold and exactly one beta satisfies (35)");
        else expect(id, true, "its hypotheses fail; " + std::to_string(n) + " beta satisfy (35)");
    }

    /// interpolants: the admissible branches (re-derived), and every one of them a curve of the
    /// certificate unless refused by --max-degree with a degree (re-derived) above it.
    void check_interpolants() {
        std::vector<std::string> want;
        for (int b = 0; b < 2; ++b)
            if (data_.admissible[b] > 0) want.push_back(std::string(1, char('A' + b)));
        std::vector<std::string> have;
        for (const json& cj : cert_["curves"]) have.push_back(cj.value("branch", ""));
        json refused = json::array();
        if (by_id_.count("interpolants")) {
            const json& c = claim_of("interpolants");
            const json& ev = c["evidence"];
            if (ev.contains("admissible")) same(ev["admissible"], json(want), "claims.interpolants.evidence.admissible");
            if (ev.contains("refused")) refused = ev["refused"];
            const long max_degree = cert_.value("options", json::object()).value("max_degree", 0L);
            for (const json& r : refused) {
                const int b = r.value("branch", "") == "A" ? 0 : 1;
                const mpz_class k(r.contains("k") ? (r["k"].is_string() ? r["k"].get<std::string>() : std::to_string(r["k"].get<long long>())) : "0");
                if (data_.admissible[b] <= 0 || k != data_.k[b] || !(max_degree > 0 && k > max_degree))
                    ck_.fail("claims.interpolants.evidence.refused", "a refusal that the data and --max-degree do not imply");
            }
            if (want.empty()) expect("interpolants", false, "the data admit an interpolant ((35) for both beta)");
            else if (!refused.empty()) {
                if (c["verdict"] != "undecided") ck_.fail("claims.interpolants.verdict", "an admissible interpolant is refused: it must be undecided");
                else ck_.ok("interpolants: undecided, an admissible interpolant refused by --max-degree (re-derived)");
            } else {
                expect("interpolants", have == want, "the certificate holds every admissible interpolant (" + std::to_string(want.size()) + ")");
            }
        }
        // every admissible branch has its curve, whatever the claims say
        if (claim_of("data")["verdict"] == "proved" && by_id_.count("constraint-12") && claim_of("constraint-12")["verdict"] != "undecided") {
            std::vector<std::string> expected;
            for (const std::string& b : want) {
                bool refused_b = false;
                for (const json& r : refused) refused_b = refused_b || r.value("branch", "") == b;
                if (!refused_b) expected.push_back(b);
            }
            if (have != expected)
                ck_.fail("curves", "holds branches " + json(have).dump() + " but the data admit " + json(expected).dump() + " (re-derived)");
        }
    }

    /// The enclosures must hold the emitted curves (up to their rounding, 1e-12 relative) and their k;
    /// beyond that they are recorded, not re-derived.
    void check_enclosures() {
        const json& enc = cert_.value("enclosures", json());
        if (!enc.is_array()) return;
        if (enc.size() != curves_.size()) {
            ck_.fail("enclosures", "one per curve expected");
            return;
        }
        const Interval_precision prec(40);
        for (std::size_t n = 0; n < curves_.size(); ++n) {
            const std::string f = "enclosures[" + std::to_string(n) + "]";
            const json& e = enc[n];
            const Checked_curve& c = curves_[n];
            // k: the enclosure's, the curve's and the re-derived least degree
            const json& kj = e.value("k", json());
            const mpz_class k(kj.is_string() ? kj.get<std::string>() : (kj.is_number() ? std::to_string(kj.get<long long>()) : "0"));
            if (k != c.rho.k) ck_.fail(f + ".k", "differs from the curve's degree");
            const int b = cert_["curves"][n].value("branch", "") == "A" ? 0 : 1;
            if (data_.decided && data_.admissible[b] > 0 && k != data_.k[b]) ck_.fail(f + ".k", "is not the least degree of (46): re-derived " + data_.k[b].get_str());
            for (int j = 0; j < 3; ++j)
                for (int q = 0; q < 4; ++q) {
                    const json& ea = ck_.idx(ck_.at(e, "A", f), static_cast<std::size_t>(j), f + ".A");
                    const Interval x = enclosure_of(ck_.idx(ea, static_cast<std::size_t>(q), f + ".A[" + std::to_string(j) + "]"), f + ".A");
                    const Rational a = c.A[j][q];
                    const double scale = std::max(1.0, std::sqrt(norm2(c.A[j]).get_d()));  // relative to |A_j|
                    const double off = std::max(lower(x).convert_to<double>() - a.get_d(), a.get_d() - upper(x).convert_to<double>());
                    if (off > 1e-12 * scale) ck_.fail(f + ".A[" + std::to_string(j) + "][" + std::to_string(q) + "]", "does not hold the emitted curve's coefficient");
                }
            // mu: the curve's own o'(0) speed, |o'(0)| = 4 |(A1_y, A1_z)| for A0 = i, within the enclosure (1e-12 relative)
            const Interval mu = enclosure_of(ck_.at(e, "mu", f), f + ".mu");
            const double own = 4 * std::sqrt(Rational(c.A[1].y * c.A[1].y + c.A[1].z * c.A[1].z).get_d());
            const double off = std::max(lower(mu).convert_to<double>() - own, own - upper(mu).convert_to<double>());
            if (off > 1e-12 * std::max(1.0, own)) ck_.fail(f + ".mu", "is not the emitted curve's mu");
        }
        ck_.ok("enclosures: they hold the emitted curves (1e-12 relative) and the least degrees");
        v_.recorded.push_back("enclosures: beyond holding the emitted curves, the true interpolant's enclosures are recorded, not re-derived");
    }

    Interval enclosure_of(const json& j, const std::string& f) {
        const std::string t = j.is_string() ? j.get<std::string>() : "";
        const auto comma = t.find(',');
        if (t.size() < 5 || t.front() != '[' || t.back() != ']' || comma == std::string::npos) {
            ck_.fail(f, "expected an enclosure \"[lo, hi]\"");
            throw Failed{};
        }
        Interval x;
        Mpfr lo(t.substr(1, comma - 1)), hi(t.substr(comma + 1, t.size() - comma - 2));
        mpfi_interv_fr(x.backend().data(), lo.backend().data(), hi.backend().data());
        return x;
    }

    /// double-agreement: the double run's values are recorded (they cannot be re-derived without
    /// running it); its verdict must follow from them: proved only when the recorded double
    /// solutions match the emitted curves (count, k, coefficients within 1e-6 relative, up to the
    /// emission's rounding), refuted only when they certainly do not.
    void check_double_agreement() {
        if (!by_id_.count("double-agreement")) return;
        const json& c = claim_of("double-agreement");
        const json& dr = cert_.value("double_run", json());
        v_.recorded.push_back("double_run: the double run's values (they are what an ordinary implementation computed)");
        if (!dr.is_object() || c["verdict"] == "undecided") return;
        const json& sols = dr.value("solutions", json::array());
        bool same_all = sols.size() == curves_.size(), differ = sols.size() != curves_.size();
        for (std::size_t n = 0; n < curves_.size() && !differ; ++n) {
            const Checked_curve& cv = curves_[n];
            double best = 1e300;
            bool k_match = false;
            double scale = 1;
            for (int j = 0; j < 3; ++j)
                for (int q = 0; q < 4; ++q) scale = std::max(scale, std::abs(cv.A[j][q].get_d()));
            for (const json& s : sols) {
                double dist = 0;
                for (int j = 0; j < 3; ++j)
                    for (int q = 0; q < 4; ++q) {
                        const json& sa = ck_.idx(ck_.at(s, "A", "double_run.solutions"), static_cast<std::size_t>(j), "double_run.solutions.A");
                        dist = std::max(dist, std::abs(ck_.idx(sa, static_cast<std::size_t>(q), "double_run.solutions.A").get<double>() - cv.A[j][q].get_d()) / scale);
                    }
                const json& kj = s.value("k", json());
                const bool km = mpz_class(kj.is_string() ? kj.get<std::string>() : std::to_string(kj.get<long long>())) == cv.rho.k;
                if (dist < best) {
                    best = dist;
                    k_match = km;
                }
            }
            if (!(best < 1e-6 * 0.999) || !k_match) same_all = false;
            if (best > 1e-6 * 1.001 || !k_match) differ = true;
        }
        // (the curves are the emitted rationals, not the enclosures the certifier compared with:
        // within 0.1% of the 1e-6 threshold either verdict is consistent)
        if (c["verdict"] == "proved" && differ) ck_.fail("claims.double-agreement.verdict", "proved, but the recorded double run does not match the curves");
        else if (c["verdict"] == "refuted" && same_all && dr.value("failure", "").empty())
            ck_.fail("claims.double-agreement.verdict", "refuted, but the recorded double run matches the curves");
        else ck_.ok("double-agreement: " + c["verdict"].get<std::string>() + ", consistent with the recorded double run");
    }

    /// The parametrization each curve records: the paper's has A0 = i, W0 = 1 and vect(A1) . i = 1
    /// (28); the balanced one (a Moebius reparametrization, MATH-NOTES 7) has vect(A1) . i = a and end
    /// speeds |o'(0)|, |o'(1)| within a factor 2.1 of each other (exactly: their squares within 4.41).
    void check_parametrization() {
        for (std::size_t n = 0; n < curves_.size(); ++n) {
            const Checked_curve& c = curves_[n];
            const std::string f = "curves[" + std::to_string(n) + "].parametrization";
            if (c.parametrization.empty() || c.parametrization == "given") continue;
            if (c.parametrization != "paper" && c.parametrization != "balanced") {
                ck_.fail(f + ".name", "expected paper, balanced or given");
                continue;
            }
            const bool paper = c.parametrization == "paper";
            if (!(c.A[0] == QR(0, 1, 0, 0)) || !(c.W[0] == QR(1, 0, 0, 0))) ck_.fail(f, "A0 = i and W0 = 1 are required");
            else if (!(c.a > 0) || (paper && c.a != 1)) ck_.fail(f + ".a", paper ? "is not 1" : "is not positive");
            else if (c.A[1].x != c.a) ck_.fail(f + ".a", "is not vect(A1) . i (28)");
            else if (!paper) {
                const Rational r = speed2(c.A, 1) / speed2(c.A, 0), lim(441, 100);
                if (r * lim < 1 || r > lim) ck_.fail(f, "balanced, but the end speeds differ by more than a factor 2.1");
                else ck_.ok("parametrization: balanced, a = " + to_string(c.a) + ", end speeds within a factor 2.1");
            } else {
                ck_.ok("parametrization: the paper's (vect(A1) . i = 1)");
            }
        }
    }

    /// |o'(t)|^2 at t = 0 or 1 for o = r / |r|, r = A i A*: |perp r'|^2 / |r|^2, exactly.
    static Rational speed2(const QR (&A)[3], int end) {
        const VR i(1, 0, 0);
        const QR& E = end == 0 ? A[0] : A[2];
        const QR dA = end == 0 ? QR(Rational(2) * (A[1] - A[0])) : QR(Rational(2) * (A[2] - A[1]));
        const VR r = (E * QR::pure(i) * E.conj()).vect();
        const VR dr = (dA * QR::pure(i) * E.conj() + E * QR::pure(i) * dA.conj()).vect();
        const Rational r2 = norm2(r), rd = dot(r, dr);
        return (norm2(dr) - rd * rd / r2) / r2;
    }

    /// constraint-12: A1 i A1* = vect(A2 i A0*) exactly.
    void check_constraint_12() {
        bool all = true;
        const VR i(1, 0, 0);
        for (const Checked_curve& c : curves_) {
            const VR res = (c.A[1] * QR::pure(i) * c.A[1].conj()).vect() - (c.A[2] * QR::pure(i) * c.A[0].conj()).vect();
            all = all && res.x == 0 && res.y == 0 && res.z == 0;
        }
        expect("constraint-12", all, "(12) over Q");
    }

    /// omega-dot-o: U' . V == 0 in Q[t], in its degree-15 form (the certifier uses (B* B')_i).
    void check_omega_dot_o() {
        bool all = true;
        for (const Checked_curve& c : curves_) {
            const QPoly B = qpoly(c.A) * qpoly(c.W).conj();
            const QPoly U = B * QPoly::pure(Vec3<Poly>(Poly(0), Poly(1), Poly(0))) * B.conj();
            const QPoly V = B * QPoly::pure(Vec3<Poly>(Poly(0), Poly(0), Poly(1))) * B.conj();
            all = all && dot(deriv(U).vect(), V.vect()).is_zero();
        }
        expect("omega-dot-o", all, "U'.V == 0 in Q[t]");
    }

    /// r-nonvanishing: |A(t)|^2 > 0 on [0, 1].
    void check_r_nonvanishing() {
        bool all = true;
        bool decided = true;
        for (const Checked_curve& c : curves_) {
            const Positivity p = positive_on_unit_interval(norm2(qpoly(c.A)));
            all = all && p.positive;
            decided = decided && p.decided;
        }
        expect("r-nonvanishing", all, "|A(t)|^2 > 0 on [0, 1]", decided);
    }

    /// rho-positive: rho(t) = sum rho_j C(k, j) (1-t)^(k-j) t^j > 0 on [0, 1]: at once when every
    /// rho_j > 0 (a nonnegative partition of unity; in the compact form rho_0, rho_1 and rho_f),
    /// else in the monomial basis (a listed rho).
    void check_rho_positive() {
        bool all = true, decided = true;
        for (const Checked_curve& c : curves_) {
            if (c.rho.compact()) {
                all = all && c.rho.rho0 > 0 && c.rho.rho1 > 0 && c.rho.rhof > 0;
                continue;
            }
            bool all_pos = true;
            for (const Rational& x : c.rho.list) all_pos = all_pos && x > 0;
            if (!all_pos) {
                const int k = static_cast<int>(c.rho.list.size()) - 1;
                const Poly t = Poly::t(), s = Poly(1) - t;
                Poly r;
                mpz_class b = 1;
                for (int j = 0; j <= k; ++j) {
                    if (j > 0) b = b * (k - j + 1) / j;
                    Poly term = Poly(Rational(b) * c.rho.list[static_cast<std::size_t>(j)]);
                    for (int a = 0; a < k - j; ++a) term = term * s;
                    for (int a = 0; a < j; ++a) term = term * t;
                    r += term;
                }
                const Positivity p = positive_on_unit_interval(r);
                all_pos = p.positive;
                decided = decided && p.decided;
            }
            all = all && all_pos;
        }
        expect("rho-positive", all, "rho(t) > 0 on [0, 1]", decided);
        // the least degree of (46), re-derived exactly (certify certificates)
        if (!audit_ && data_.decided)
            for (std::size_t n = 0; n < curves_.size(); ++n) {
                const int b = cert_["curves"][n].value("branch", "") == "A" ? 0 : 1;
                if (data_.admissible[b] > 0 && curves_[n].rho.k != data_.k[b])
                    ck_.fail("curves[" + std::to_string(n) + "].rho.k", "is not the least degree k of (46): re-derived " + data_.k[b].get_str());
            }
    }

    VR decimal_vector(const json& j, const std::string& f) {
        if (!j.is_array() || j.size() != 3) {
            ck_.fail(f, "expected [x, y, z]");
            throw Failed{};
        }
        return VR(ck_.decimal(j[0], f + "[0]"), ck_.decimal(j[1], f + "[1]"), ck_.decimal(j[2], f + "[2]"));
    }

    /// pythagorean (audit by control points): a found A must reproduce the control points up to a
    /// positive factor, checked from the certificate's curve by (11); no A exists iff |r|^2 is not
    /// a square in Q[t].
    void check_pythagorean(const json& cp) {
        if (!cp.is_array() || cp.size() != 5) {
            ck_.fail("audited_curve.control_points", "expected 5 points");
            throw Failed{};
        }
        VR P[5];
        for (int k = 0; k < 5; ++k) P[k] = decimal_vector(cp[static_cast<std::size_t>(k)], "audited_curve.control_points[" + std::to_string(k) + "]");
        const Preimage pre = recover_preimage(quartic_from_control_points(P));
        const std::string want = pre.status == Preimage::Status::found ? "proved"
                                 : pre.status == Preimage::Status::not_p_curve ? "refuted" : "undecided";
        if (verdict_of("pythagorean") != want) ck_.fail("claims.pythagorean.verdict", "is not " + want + " (re-derived from the control points)");
        if (pre.status != Preimage::Status::found) {
            if (!curves_.empty()) ck_.fail("curves", "a curve is listed, but the control points have no recovered A");
            else ck_.ok("pythagorean: " + want + ", re-derived from the control points");
            return;
        }
        bool reproduces = curves_.size() == 1;
        if (reproduces) {
            VR Q[5];
            control_points_of(curves_[0].A, Q);
            Rational s = 0;  // Q = s P, s > 0
            for (int k = 0; k < 5; ++k) {
                Q[k] = rotate(curves_[0].q, Q[k]);
                for (int c = 0; c < 3 && s == 0; ++c)
                    if (P[k][c] != 0) s = Q[k][c] / P[k][c];
            }
            reproduces = s > 0;
            for (int k = 0; k < 5 && reproduces; ++k)
                for (int c = 0; c < 3; ++c) reproduces = reproduces && Q[k][c] == s * P[k][c];
        }
        if (!reproduces) ck_.fail("curves[0].A", "does not give the audited control points (11) up to a positive factor");
        else ck_.ok("pythagorean: the curve's A gives the audited control points up to a positive factor");
    }

    /// rotation_from_matrix (audit): R(q) of the curve is within the recorded distance of the given matrix.
    void check_rotation_from_matrix(const json& m) {
        const json& rf = ck_.at(cert_, "rotation_from_matrix", "certificate");
        if (!m.is_array() || m.size() != 3 || curves_.size() != 1) {
            ck_.fail("audited_curve.rotation_matrix", "expected 3 rows and one curve");
            throw Failed{};
        }
        const QR& q = curves_[0].q;
        Rational off = 0;
        const VR e[3] = {VR(1, 0, 0), VR(0, 1, 0), VR(0, 0, 1)};
        VR rows[3];
        for (int r = 0; r < 3; ++r) rows[r] = decimal_vector(m[static_cast<std::size_t>(r)], "audited_curve.rotation_matrix[" + std::to_string(r) + "]");
        for (int c = 0; c < 3; ++c) {
            const VR col = rotate(q, e[c]);
            for (int r = 0; r < 3; ++r) off = std::max(off, Rational(abs(col[r] - rows[r][c])));
        }
        const Rational claimed = ck_.decimal(ck_.at(rf, "max_abs_R_q_minus_M", "rotation_from_matrix"), "rotation_from_matrix.max_abs_R_q_minus_M");
        const json& tj = ck_.at(ck_.at(cert_, "options", "certificate"), "tolerance", "options");
        const double tol = tj.is_number() ? tj.get<double>() : 0.0;
        if (claimed < off) ck_.fail("rotation_from_matrix.max_abs_R_q_minus_M", "below the distance of R(q) to the given matrix");
        else if (!(off.get_d() <= tol)) ck_.fail("curves[0].rotation_quaternion", "R(q) is farther from the given matrix than the tolerance");
        else ck_.ok("rotation: R(q) is within the recorded distance of the given matrix");
    }

    /// interpolation: every recorded bound holds against the exact data (intervals).
    void check_interpolation() {
        const json& claim = *by_id_["interpolation"];
        const json& opts = ck_.at(cert_, "options", "certificate");
        const Rational threshold = ck_.decimal(ck_.at(opts, "interpolation_threshold", "options"), "options.interpolation_threshold");
        bool all_below = true, some_above = false;
        for (std::size_t n = 0; n < curves_.size(); ++n) {
            const Ends& e = curves_[n].ends;
            const std::string f = "claims.interpolation.evidence.branches[" + std::to_string(n) + "].upper_bounds";
            const json& branches = ck_.at(ck_.at(claim, "evidence", "claims.interpolation"), "branches", "claims.interpolation.evidence");
            const json& ub = ck_.at(ck_.idx(branches, n, "claims.interpolation.evidence.branches"), "upper_bounds", "claims.interpolation.evidence.branches");
            Rational bound[8];
            for (int k = 0; k < 8; ++k) {
                bound[k] = ck_.decimal(ck_.at(ub, end_data_names[k], f), f + "." + end_data_names[k]);
                all_below = all_below && bound[k] <= threshold;
            }
            // the misses against the exact data, at more digits while a bound cannot be confirmed (data very close
            // to o_f = o_i need them: their frames are completed from nearly parallel vectors)
            for (unsigned digits = 40;; digits *= 2) {
                const Interval_precision prec(digits);
                const std::array<Interval, 8> miss = end_data_misses(in_, {e.p0, e.p1, e.u0, e.v0, e.o1, e.u1, e.v1, e.t0});
                bool unconfirmed = false, last = digits >= 640;
                for (int k = 0; k < 8; ++k) {
                    const Rational hi = to_rational(upper(miss[k])), lo = to_rational(lower(miss[k]));
                    if (lo > threshold) some_above = true;
                    if (bound[k] < lo) {
                        ck_.fail(f + "." + end_data_names[k], "claims a bound below the miss (" + to_string(lo) + " <= miss)");
                    } else if (bound[k] < hi) {
                        unconfirmed = true;
                        if (last) ck_.fail(f + "." + end_data_names[k], "cannot be confirmed: the miss may exceed the bound");
                    }
                }
                if (!unconfirmed || last) break;
            }
        }
        const std::string want = all_below ? "proved" : (some_above ? "refuted" : "undecided");
        if (claim["verdict"] != want)
            ck_.fail("claims.interpolation.verdict", "is " + claim["verdict"].get<std::string>() + " but the bounds make it " + want);
        else ck_.ok("interpolation: every claimed bound holds against the exact data, and the verdict follows from them");
    }

    Checker ck_;
    Verification& v_;
    const json& cert_;
    Segment_input in_;
    Rederived data_;
    bool audit_ = false;
    std::map<std::string, const json*> by_id_;
    std::vector<Checked_curve> curves_;
};

}  // namespace

Verification verify_certificate(const std::string& text, const std::string& trusted_key_pem) {
    Verification v = verify_certificate(text);
    json cert;
    try {
        cert = json::parse(text);
    } catch (const std::exception&) {
        return v;
    }
    try {
        const std::string trusted = public_key_hex(trusted_key_pem);
        if (v.signer.empty()) v.failures.push_back("signature: " + std::string(cert.contains("signature") ? "not valid" : "missing: the certificate is not signed"));
        else if (v.signer != trusted) v.failures.push_back("signature.public_key: signed by another key than " + trusted_key_pem);
        else v.checked.push_back("signature: Ed25519, by the trusted key " + trusted.substr(0, 16) + "...");
    } catch (const Signature_error& e) {
        v.failures.push_back(std::string("--trust: ") + e.what());
    }
    return v;
}

Verification verify_certificate(const std::string& text) {
    Verification v;
    json cert;
    try {
        cert = json::parse(text);
    } catch (const std::exception&) {
        Checker(v).fail("json", "not valid JSON");
        return v;
    }
    if (cert.is_object() && cert.contains("signature")) {
        std::string why;
        if (signature_valid(cert, why)) v.signer = cert["signature"]["public_key"].get<std::string>();
        else v.failures.push_back("signature: " + why);
    }
    try {
        Certificate_checker(v, cert).run();
    } catch (const Failed&) {
    } catch (const std::exception& e) {
        Checker(v).fail("certificate", std::string("malformed: ") + e.what());
    }
    return v;
}


}  // namespace rmdf
