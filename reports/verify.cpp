// The independent checker of certificates: one check per claim (check_<claim id>, in the
// order of proofs/pipeline.cpp), each re-deriving the claim from the recorded input and curves.
//
// Trusted base: this file; the input reader (exact/expr, exact/input, exact/exact_input);
// exact rationals (GMP) and polynomials over Q with exact positivity (exact/polynomial);
// the recovery of A from control points for audits (exact/recover); MPFI intervals; SHA-256
// (reports/sha256.hpp).  Nothing of numeric/construction.hpp or proofs/ is used: W, (12), the
// RM identity, the end data of the curve and the frame completion are re-derived here.
#include <map>

#include "rmdf/certificate.hpp"
#include "rmdf/exact_input.hpp"
#include "rmdf/polynomial.hpp"
#include "rmdf/recover.hpp"
#include "sha256.hpp"

namespace rmdf {

using json = nlohmann::json;

std::string canonical(const Expr& e) {
    if (e.is_rational()) return to_string(evaluate_rational(e, "x"));
    const auto& nodes = e.nodes();
    std::function<std::string(int)> rec = [&](int n) -> std::string {
        const Expr_node& x = nodes[static_cast<std::size_t>(n)];
        switch (x.kind) {
            case Expr_node::number: return to_string(evaluate_rational(Expr::parse(x.digits + "e" + std::to_string(x.exp10), "x"), "x"));
            case Expr_node::neg: return "(-" + rec(x.a) + ")";
            case Expr_node::sqrt: return "sqrt(" + rec(x.a) + ")";
            case Expr_node::add: return "(" + rec(x.a) + " + " + rec(x.b) + ")";
            case Expr_node::sub: return "(" + rec(x.a) + " - " + rec(x.b) + ")";
            case Expr_node::mul: return "(" + rec(x.a) + " * " + rec(x.b) + ")";
            default: return "(" + rec(x.a) + " / " + rec(x.b) + ")";
        }
    };
    return rec(e.root());
}

json section_digests(const json& cert) {
    // Every section but the digests themselves; each claim on its own, so that an
    // edit is reported with the claim it touched.
    json d = json::object();
    for (auto it = cert.begin(); it != cert.end(); ++it)
        if (it.key() != "digests" && it.key() != "claims") d[it.key()] = sha256_hex(it.value().dump());
    if (cert.contains("claims") && cert["claims"].is_array())
        for (const json& c : cert["claims"])
            if (c.is_object() && c.contains("id") && c["id"].is_string())
                d["claims/" + c["id"].get<std::string>()] = sha256_hex(c.dump());
    return d;
}

namespace {

using QR = Quat<Rational>;
using VR = Vec3<Rational>;

struct Failed {};  // a structural failure already recorded

class Checker {
public:
    explicit Checker(Verification& v) : v_(v) {}

    void fail(const std::string& field, const std::string& what) { v_.failures.push_back(field + ": " + what); }
    void ok(const std::string& what) { v_.checked.push_back(what); }

    const json& at(const json& j, const std::string& key, const std::string& field) {
        if (!j.is_object() || !j.contains(key)) {
            fail(field + "." + key, "missing");
            throw Failed{};
        }
        return j[key];
    }
    Rational rational(const json& j, const std::string& field) {
        if (!j.is_string() || j.get<std::string>().size() > 100000) {
            fail(field, "expected a rational \"p/q\" string");
            throw Failed{};
        }
        Rational q;
        if (q.set_str(j.get<std::string>(), 10) != 0 || q.get_den() == 0) {
            fail(field, "not a rational: " + j.get<std::string>().substr(0, 40));
            throw Failed{};
        }
        q.canonicalize();
        if (to_string(q) != j.get<std::string>()) {
            fail(field, "not in lowest terms");
            throw Failed{};
        }
        return q;
    }
    QR quat(const json& j, const std::string& field) {
        if (!j.is_array() || j.size() != 4) {
            fail(field, "expected [w, x, y, z]");
            throw Failed{};
        }
        return {rational(j[0], field + "[0]"), rational(j[1], field + "[1]"), rational(j[2], field + "[2]"), rational(j[3], field + "[3]")};
    }
    /// A decimal upper bound as printed by the certifier ("1.2e-17", "0").
    Rational decimal(const json& j, const std::string& field) {
        if (!j.is_string()) {
            fail(field, "expected a decimal string");
            throw Failed{};
        }
        try {
            const Expr e = Expr::parse(j.get<std::string>(), field);
            if (!e.is_rational()) throw Input_error(field, "not a decimal");
            return evaluate_rational(e, field);
        } catch (const Input_error&) {
            fail(field, "not a decimal: " + j.get<std::string>().substr(0, 40));
            throw Failed{};
        }
    }

private:
    Verification& v_;
};

QPoly qpoly(const QR (&A)[3]) { return bernstein_quadratic(A); }
QPoly deriv(const QPoly& p) { return {p.w.derivative(), p.x.derivative(), p.y.derivative(), p.z.derivative()}; }
QR part(const QR& a) { return {a.w, a.x, 0, 0}; }

/// rho (44) as a certificate records it: version 1 and audited curves list its Bernstein
/// coefficients; version 2 writes the compact form (45)-(47), {k, rho0, rho1, rhof}, whose
/// coefficients rho_2 = ... = rho_k all equal rho_f, whatever k.
struct Checked_rho {
    mpz_class k;
    std::vector<Rational> list;         ///< the Bernstein coefficients, when listed
    Rational rho0, rho1, rhof;          ///< the compact form, when not
    bool compact() const { return list.empty(); }
    Rational first() const { return compact() ? rho0 : list.front(); }
    Rational second() const { return compact() ? rho1 : list[1]; }
    Rational last() const { return compact() ? rhof : list.back(); }
    Rational second_to_last() const { return compact() ? (k == 2 ? rho1 : rhof) : list[list.size() - 2]; }
};

/// The end data of a curve, re-derived: B = A W*, frame B e B*/|B|^2 rotated by R(q).
struct Ends {
    VR p0, p1, o0, u0, v0, o1, u1, v1, t0, t1;
};
Ends ends(const QR (&A)[3], const QR (&W)[3], const Checked_rho& rho, const QR& q) {
    const Rational q2 = norm2(q);
    auto rot = [&](const VR& x) { return (q * QR::pure(x) * q.conj()).vect() / q2; };
    auto frame = [&](const QR& B, const VR& e) { return rot((B * QR::pure(e) * B.conj()).vect() / norm2(B)); };
    const VR i(1, 0, 0), j(0, 1, 0), k(0, 0, 1);
    const QR B0 = A[0] * W[0].conj(), B1 = A[2] * W[2].conj();
    Ends e;
    const Rational K(rho.k);
    e.p0 = rho.first() * rot((A[0] * QR::pure(i) * A[0].conj()).vect() / norm2(A[0]));
    e.p1 = rho.last() * rot((A[2] * QR::pure(i) * A[2].conj()).vect() / norm2(A[2]));
    e.o0 = frame(B0, i);
    e.u0 = frame(B0, j);
    e.v0 = frame(B0, k);
    e.o1 = frame(B1, i);
    e.u1 = frame(B1, j);
    e.v1 = frame(B1, k);
    // rho'(0) = rho'(0) o(0) + rho(0) o'(0); o = r / |A|^2, r = A i A*, A'(0) = 2 (A1 - A0)
    const QR dA = Rational(2) * (A[1] - A[0]);
    const VR r = (A[0] * QR::pure(i) * A[0].conj()).vect();
    const VR dr = (dA * QR::pure(i) * A[0].conj() + A[0] * QR::pure(i) * dA.conj()).vect();
    const Rational a2 = norm2(A[0]), da2 = Rational(2) * dot(A[0], dA);
    const VR o = r / a2, dO = dr / a2 - r * Rational(da2 / (a2 * a2));
    const Rational drho = K * (rho.second() - rho.first());
    e.t0 = rot(drho * o + rho.first() * dO);
    // rho'(1) likewise, with A'(1) = 2 (A2 - A1)
    const QR dA1 = Rational(2) * (A[2] - A[1]);
    const VR r1 = (A[2] * QR::pure(i) * A[2].conj()).vect();
    const VR dr1 = (dA1 * QR::pure(i) * A[2].conj() + A[2] * QR::pure(i) * dA1.conj()).vect();
    const Rational b2 = norm2(A[2]), db2 = Rational(2) * dot(A[2], dA1);
    const VR o1v = r1 / b2, dO1 = dr1 / b2 - r1 * Rational(db2 / (b2 * b2));
    const Rational drho1 = K * (rho.last() - rho.second_to_last());
    e.t1 = rot(drho1 * o1v + rho.last() * dO1);
    return e;
}

/// rho of a curve: a list of Bernstein coefficients (version 1, audits: {"bernstein": [...]} in
/// version 2) or the compact form {"k", "rho0", "rho1", "rhof"}.
Checked_rho read_rho(Checker& ck, const json& rj, const std::string& f) {
    Checked_rho r;
    const json* list = rj.is_array() ? &rj : (rj.is_object() && rj.contains("bernstein") ? &rj["bernstein"] : nullptr);
    if (list) {
        if (!list->is_array() || list->size() < 3 || list->size() > 100001) {
            ck.fail(f, "expected k + 1 >= 3 coefficients");
            throw Failed{};
        }
        for (std::size_t j = 0; j < list->size(); ++j) r.list.push_back(ck.rational((*list)[j], f + "[" + std::to_string(j) + "]"));
        r.k = static_cast<unsigned long>(r.list.size() - 1);
        return r;
    }
    const json& kj = ck.at(rj, "k", f);
    const std::string kt = kj.is_string() ? kj.get<std::string>() : "";
    if (kt.empty() || kt.size() > 1000 || kt.find_first_not_of("0123456789") != std::string::npos || kt[0] == '0' ||
        mpz_class(kt) < 2) {
        ck.fail(f + ".k", "expected the degree k >= 2 as decimal text");
        throw Failed{};
    }
    r.k = mpz_class(kt);
    r.rho0 = ck.rational(ck.at(rj, "rho0", f), f + ".rho0");
    r.rho1 = ck.rational(ck.at(rj, "rho1", f), f + ".rho1");
    r.rhof = ck.rational(ck.at(rj, "rhof", f), f + ".rhof");
    return r;
}

/// The ends of curve n of a certificate (json), or false.
bool curve_ends(Checker& ck, const json& cj, const std::string& f, Ends& out) {
    QR A[3], W[3];
    for (int j = 0; j < 3; ++j) {
        A[j] = ck.quat(ck.at(cj, "A", f)[j], f + ".A[" + std::to_string(j) + "]");
        W[j] = ck.quat(ck.at(cj, "W", f)[j], f + ".W[" + std::to_string(j) + "]");
    }
    const QR q = ck.quat(ck.at(cj, "rotation_quaternion", f), f + ".rotation_quaternion");
    const Checked_rho rho = read_rho(ck, ck.at(cj, "rho", f), f + ".rho");
    if (norm2(q) == 0 || norm2(A[0]) == 0 || norm2(A[2]) == 0) return false;
    out = ends(A, W, rho, q);
    return true;
}

Vec3<Interval> enc(const VR& v) { return {enclose(v.x), enclose(v.y), enclose(v.z)}; }
Interval dist(const Vec3<Interval>& a, const Vec3<Interval>& b) { return Scalar_traits<Interval>::sqrt_nonneg(norm2(a - b)); }

}  // namespace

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
    Certificate_checker(Verification& v, const json& cert) : ck_(v), cert_(cert) {}

    void run() {
        if (ck_.at(cert_, "format", "certificate") != "rmdf-certificate") ck_.fail("format", "not an rmdf certificate");
        const json& version = ck_.at(cert_, "version", "certificate");
        if (version != 1 && version != 2) ck_.fail("version", "unsupported version (this checker reads versions 1 and 2)");
        if (!check_input()) return;
        check_digests();
        check_verdicts();
        read_curves();
        if (!curves_.empty()) {
            check_parametrization();
            check_constraint_12();
            check_omega_dot_o();
            check_r_nonvanishing();
            check_rho_positive();
        }
        if (cert_.contains("audited_curve") && cert_["audited_curve"].is_object()) {
            const json& ac = cert_["audited_curve"];
            if (ac.contains("control_points")) check_pythagorean(ac["control_points"]);
            if (ac.contains("rotation_matrix")) check_rotation_from_matrix(ac["rotation_matrix"]);
        }
        if (!curves_.empty() && by_id_.count("interpolation")) check_interpolation();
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

    /// The recorded verdict of `id` is "proved" exactly when the re-derived property holds.
    void expect(const std::string& id, bool holds, const std::string& what) {
        const std::string vd = verdict_of(id);
        if (vd.empty()) ck_.fail("claims." + id, "missing");
        else if ((vd == "proved") != holds) ck_.fail("claims." + id + ".verdict", "is " + vd + " but " + what + (holds ? " holds" : " fails"));
        else ck_.ok(id + ": " + what + (holds ? " holds" : " fails") + ", as claimed");
    }

    /// The curves, read exactly; W re-derived from A by the formulas after (14) unless given.
    void read_curves() {
        const json& curves = ck_.at(cert_, "curves", "certificate");
        for (std::size_t n = 0; n < curves.size(); ++n) {
            const std::string f = "curves[" + std::to_string(n) + "]";
            const json& cj = curves[n];
            Checked_curve c;
            for (int j = 0; j < 3; ++j) {
                c.A[j] = ck_.quat(ck_.at(cj, "A", f)[j], f + ".A[" + std::to_string(j) + "]");
                c.W[j] = ck_.quat(ck_.at(cj, "W", f)[j], f + ".W[" + std::to_string(j) + "]");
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
        for (const Checked_curve& c : curves_) all = all && positive_on_unit_interval(norm2(qpoly(c.A))).positive;
        expect("r-nonvanishing", all, "|A(t)|^2 > 0 on [0, 1]");
    }

    /// rho-positive: rho(t) = sum rho_j C(k, j) (1-t)^(k-j) t^j > 0 on [0, 1]: at once when every
    /// rho_j > 0 (a nonnegative partition of unity; in the compact form rho_0, rho_1 and rho_f),
    /// else in the monomial basis (a listed rho).
    void check_rho_positive() {
        bool all = true;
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
                all_pos = positive_on_unit_interval(r).positive;
            }
            all = all && all_pos;
        }
        expect("rho-positive", all, "rho(t) > 0 on [0, 1]");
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
        bool all_below = true;
        for (std::size_t n = 0; n < curves_.size(); ++n) {
            const Ends& e = curves_[n].ends;
            const std::string f = "claims.interpolation.evidence.branches[" + std::to_string(n) + "].upper_bounds";
            const json& ub = ck_.at(ck_.at(ck_.at(claim, "evidence", "claims.interpolation"), "branches", "claims.interpolation.evidence")[n],
                                    "upper_bounds", "claims.interpolation.evidence.branches");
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
        if (claim["verdict"] == "proved" && !all_below) ck_.fail("claims.interpolation.verdict", "proved, but a bound exceeds the threshold");
        else ck_.ok("interpolation: every claimed bound holds against the exact data");
    }

    Checker ck_;
    const json& cert_;
    Segment_input in_;
    std::map<std::string, const json*> by_id_;
    std::vector<Checked_curve> curves_;
};

}  // namespace

Verification verify_certificate(const std::string& text) {
    Verification v;
    json cert;
    try {
        cert = json::parse(text);
    } catch (const std::exception&) {
        Checker(v).fail("json", "not valid JSON");
        return v;
    }
    try {
        Certificate_checker(v, cert).run();
    } catch (const Failed&) {
    } catch (const std::exception& e) {
        Checker(v).fail("certificate", std::string("malformed: ") + e.what());
    }
    return v;
}

Verification verify_spline_certificate(const json& cert) {
    Verification v;
    Checker ck(v);
    try {
        if (ck.at(cert, "format", "certificate") != "rmdf-spline-certificate") ck.fail("format", "not an rmdf spline certificate");
        const json& segs = ck.at(cert, "segments", "certificate");
        const json& chosen = ck.at(cert, "chosen", "certificate");
        const json& joints = ck.at(cert, "joints", "certificate");
        if (!segs.is_array() || !chosen.is_array() || chosen.size() != segs.size()) {
            ck.fail("chosen", "one index per segment expected");
            return v;
        }
        bool refuted = false, undecided = false;
        Ends prev;
        for (std::size_t j = 0; j < segs.size(); ++j) {
            const std::string f = "segments[" + std::to_string(j) + "]";
            const Verification sv = verify_certificate(segs[j].dump());
            for (const std::string& x : sv.failures) v.failures.push_back(f + "." + x);
            refuted = refuted || segs[j]["verdict"] == "refuted";
            undecided = undecided || segs[j]["verdict"] == "undecided";
            const json& curves = ck.at(segs[j], "curves", f);
            const std::size_t c = chosen[j].get<std::size_t>();
            if (c >= curves.size()) {
                ck.fail("chosen[" + std::to_string(j) + "]", "no such curve");
                return v;
            }
            Ends e;
            if (!curve_ends(ck, curves[c], f + ".curves[" + std::to_string(c) + "]", e)) return v;
            if (j > 0) {
                // the joint: exact continuity of position and frame, and the initial tangent taken from the previous end
                const std::string jf = "joints[" + std::to_string(j - 1) + "]";
                const bool cont = prev.p1.x == e.p0.x && prev.p1.y == e.p0.y && prev.p1.z == e.p0.z && prev.u1.x == e.u0.x &&
                                  prev.u1.y == e.u0.y && prev.u1.z == e.u0.z && prev.v1.x == e.v0.x && prev.v1.y == e.v0.y &&
                                  prev.v1.z == e.v0.z && prev.o1.x == e.o0.x && prev.o1.y == e.o0.y && prev.o1.z == e.o0.z;
                const json& jc = joints[j - 1];
                if ((ck.at(jc, "verdict", jf) == "proved") != cont) ck.fail(jf + ".verdict", "position/frame continuity does not agree");
                // t_i of this segment is the previous final tangent (rounded to 64 bits a component)
                const Segment_input si = read_segment(parse_json_keeping_numbers(ck.at(ck.at(segs[j], "input", f), "given_text", f).get<std::string>()));
                VR t;
                for (int k = 0; k < 3; ++k) t[k] = evaluate_rational(si.t_i[static_cast<std::size_t>(k)], f + ".t_i");
                {
                    const Interval_precision prec(40);
                    const Vec3<Interval> a = enc(prev.t1), b = enc(t);
                    if (!(dot(t, prev.t1) > 0) || !(upper(dist(a / norm(a), b / norm(b))).convert_to<double>() <= 1e-15))
                        ck.fail(f + ".input.t_i", "is not the final tangent of the previous segment's curve");
                }
                // the tangent continuity bound
                const Interval_precision prec(40);
                const Vec3<Interval> a = enc(prev.t1), b = enc(e.t0);
                const Interval miss = dist(a / norm(a), b / norm(b));
                const Rational claimed = ck.decimal(ck.at(ck.at(jc, "evidence", jf), "tangent_gap_bound", jf + ".evidence"), jf + ".evidence.tangent_gap_bound");
                if (claimed < to_rational(upper(miss))) ck.fail(jf + ".evidence.tangent_gap_bound", "does not hold");
                refuted = refuted || jc["verdict"] == "refuted";
                undecided = undecided || jc["verdict"] == "undecided";
            }
            prev = e;
        }
        const std::string overall = refuted ? "refuted" : (undecided ? "undecided" : "proved");
        if (ck.at(cert, "verdict", "certificate") != overall) ck.fail("verdict", "does not follow from the segments and joints");
        if (v.failures.empty()) v.checked.push_back("spline: every segment certificate and every joint re-derived");
    } catch (const Failed&) {
    } catch (const std::exception& e) {
        ck.fail("certificate", std::string("malformed: ") + e.what());
    }
    return v;
}

}  // namespace rmdf
