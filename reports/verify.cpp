// The independent checker of certificates.  Trusted base: the input reader
// (exact/expr, exact/input, exact/exact_input), exact rationals and polynomials
// over Q (exact/polynomial), MPFI intervals, SHA-256.  Nothing of numeric/
// construction.hpp or proofs/ is used: W, (12), the RM identity, the end data
// of the curve and the frame completion are re-derived here.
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

/// The end data of a curve, re-derived: B = A W*, frame B e B*/|B|^2 rotated by R(q).
struct Ends {
    VR p0, p1, o0, u0, v0, o1, u1, v1, t0, t1;
};
Ends ends(const QR (&A)[3], const QR (&W)[3], const std::vector<Rational>& rho, const QR& q) {
    const Rational q2 = norm2(q);
    auto rot = [&](const VR& x) { return (q * QR::pure(x) * q.conj()).vect() / q2; };
    auto frame = [&](const QR& B, const VR& e) { return rot((B * QR::pure(e) * B.conj()).vect() / norm2(B)); };
    const VR i(1, 0, 0), j(0, 1, 0), k(0, 0, 1);
    const QR B0 = A[0] * W[0].conj(), B1 = A[2] * W[2].conj();
    Ends e;
    const std::size_t K = rho.size() - 1;
    e.p0 = rho[0] * rot((A[0] * QR::pure(i) * A[0].conj()).vect() / norm2(A[0]));
    e.p1 = rho[K] * rot((A[2] * QR::pure(i) * A[2].conj()).vect() / norm2(A[2]));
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
    const Rational drho = Rational(static_cast<long>(K)) * (rho[1] - rho[0]);
    e.t0 = rot(drho * o + rho[0] * dO);
    // rho'(1) likewise, with A'(1) = 2 (A2 - A1)
    const QR dA1 = Rational(2) * (A[2] - A[1]);
    const VR r1 = (A[2] * QR::pure(i) * A[2].conj()).vect();
    const VR dr1 = (dA1 * QR::pure(i) * A[2].conj() + A[2] * QR::pure(i) * dA1.conj()).vect();
    const Rational b2 = norm2(A[2]), db2 = Rational(2) * dot(A[2], dA1);
    const VR o1v = r1 / b2, dO1 = dr1 / b2 - r1 * Rational(db2 / (b2 * b2));
    const Rational drho1 = Rational(static_cast<long>(K)) * (rho[K] - rho[K - 1]);
    e.t1 = rot(drho1 * o1v + rho[K] * dO1);
    return e;
}

/// The ends of curve n of a certificate (json), or false.
bool curve_ends(Checker& ck, const json& cj, const std::string& f, Ends& out) {
    QR A[3], W[3];
    for (int j = 0; j < 3; ++j) {
        A[j] = ck.quat(ck.at(cj, "A", f)[j], f + ".A[" + std::to_string(j) + "]");
        W[j] = ck.quat(ck.at(cj, "W", f)[j], f + ".W[" + std::to_string(j) + "]");
    }
    const QR q = ck.quat(ck.at(cj, "rotation_quaternion", f), f + ".rotation_quaternion");
    std::vector<Rational> rho;
    for (std::size_t j = 0; j < ck.at(cj, "rho", f).size(); ++j) rho.push_back(ck.rational(cj["rho"][j], f + ".rho[" + std::to_string(j) + "]"));
    if (rho.size() < 3 || norm2(q) == 0 || norm2(A[0]) == 0 || norm2(A[2]) == 0) return false;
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

Verification verify_certificate(const std::string& text) {
    Verification v;
    Checker ck(v);
    json cert;
    try {
        cert = json::parse(text);
    } catch (const std::exception&) {
        ck.fail("json", "not valid JSON");
        return v;
    }
    try {
        if (ck.at(cert, "format", "certificate") != "rmdf-certificate") ck.fail("format", "not an rmdf certificate");
        if (ck.at(cert, "version", "certificate") != 1) ck.fail("version", "unsupported version");
        // ---- the input: re-read as given, compare the parsed exact values
        const json& input = ck.at(cert, "input", "certificate");
        const json& given = ck.at(input, "given_text", "input");
        if (!given.is_string()) {
            ck.fail("input.given_text", "expected the input file's text");
            return v;
        }
        Segment_input in;
        try {
            in = read_segment(parse_json_keeping_numbers(given.get<std::string>()));
        } catch (const Input_error& e) {
            ck.fail("input.given_text", std::string("does not read as a segment: ") + e.what());
            return v;
        }
        const json& parsed = ck.at(input, "parsed", "input");
        bool input_ok = true;
        for (int n = 0; n < 7; ++n)
            for (int c = 0; c < 3; ++c) {
                const std::string f = std::string(Segment_input::field_names[n]);
                const std::string fld = "input.parsed." + f + "[" + std::to_string(c) + "]";
                const std::string want = canonical(in.field(n)[static_cast<std::size_t>(c)]);
                if (!parsed.contains(f) || !parsed[f].is_array() || parsed[f].size() != 3 || parsed[f][c] != want) {
                    ck.fail(fld, "differs from the given input (" + want + ")");
                    input_ok = false;
                }
            }
        if (input_ok) ck.ok("input parsed exactly as recorded");

        // ---- digests of the sections that cannot be recomputed here
        const json& dig = ck.at(cert, "digests", "certificate");
        const json want = section_digests(cert);
        for (auto it = want.begin(); it != want.end(); ++it)
            if (!dig.contains(it.key()) || dig[it.key()] != it.value()) ck.fail(it.key(), "was edited (its SHA-256 digest differs)");
        for (auto it = dig.begin(); it != dig.end(); ++it)
            if (!want.contains(it.key())) ck.fail("digests." + it.key(), "names no section of the certificate");

        // ---- claims and the overall verdict
        const json& claims = ck.at(cert, "claims", "certificate");
        std::map<std::string, const json*> by_id;
        bool refuted = false, undecided = false;
        for (std::size_t n = 0; n < claims.size(); ++n) {
            const json& c = claims[n];
            const std::string f = "claims[" + std::to_string(n) + "]";
            const std::string id = ck.at(c, "id", f).get<std::string>();
            const json& verdict = ck.at(c, "verdict", f);
            if (verdict != "proved" && verdict != "refuted" && verdict != "undecided") ck.fail("claims." + id + ".verdict", "not a verdict");
            refuted = refuted || verdict == "refuted";
            undecided = undecided || verdict == "undecided";
            by_id[id] = &c;
        }
        const std::string overall = refuted ? "refuted" : (undecided ? "undecided" : "proved");
        if (ck.at(cert, "verdict", "certificate") != overall)
            ck.fail("verdict", "does not follow from the claims' verdicts (" + overall + ")");
        auto verdict_of = [&](const std::string& id) -> std::string {
            auto it = by_id.find(id);
            return it == by_id.end() ? std::string() : (*it->second)["verdict"].get<std::string>();
        };

        // ---- the emitted curves, exactly
        const json& curves = ck.at(cert, "curves", "certificate");
        bool all12 = true, allrm = true, allA = true, allrho = true;
        std::vector<Ends> end_data;
        for (std::size_t n = 0; n < curves.size(); ++n) {
            const std::string f = "curves[" + std::to_string(n) + "]";
            const json& cj = curves[n];
            QR A[3], W[3];
            for (int j = 0; j < 3; ++j) {
                A[j] = ck.quat(ck.at(cj, "A", f)[j], f + ".A[" + std::to_string(j) + "]");
                W[j] = ck.quat(ck.at(cj, "W", f)[j], f + ".W[" + std::to_string(j) + "]");
            }
            const QR q = ck.quat(ck.at(cj, "rotation_quaternion", f), f + ".rotation_quaternion");
            if (norm2(q) == 0) ck.fail(f + ".rotation_quaternion", "zero quaternion");
            std::vector<Rational> rho;
            const json& rj = ck.at(cj, "rho", f);
            if (!rj.is_array() || rj.size() < 3 || rj.size() > 100001) {
                ck.fail(f + ".rho", "expected k + 1 >= 3 coefficients");
                throw Failed{};
            }
            for (std::size_t j = 0; j < rj.size(); ++j) rho.push_back(ck.rational(rj[j], f + ".rho[" + std::to_string(j) + "]"));
            // W from A (formulas after (14)), W0 = 1
            if (norm2(A[0]) == 0) {
                ck.fail(f + ".A[0]", "zero");
                throw Failed{};
            }
            const QR a01 = part(A[0].conj() * A[1]), a12 = part(A[1].conj() * A[2]);
            const QR Wr[3] = {QR(1, 0, 0, 0), a01 / norm2(A[0]), norm2(a01) == 0 ? QR() : (a01 * a12) / norm2(a01)};
            // an audited curve may come with its own W ("W_given": true); then the RM identity below is checked with it
            const bool w_given = cj.contains("W_given") && cj["W_given"] == true;
            for (int j = 0; j < 3 && !w_given; ++j)
                for (int c = 0; c < 4; ++c)
                    if (W[j][c] != Wr[j][c]) ck.fail(f + ".W[" + std::to_string(j) + "][" + std::to_string(c) + "]", "is not the W of A (14)");
            // (12): A1 i A1* = vect(A2 i A0*)
            const VR i(1, 0, 0);
            const VR res = (A[1] * QR::pure(i) * A[1].conj()).vect() - (A[2] * QR::pure(i) * A[0].conj()).vect();
            all12 = all12 && res.x == 0 && res.y == 0 && res.z == 0;
            // U' . V == 0 in Q[t], in its degree-15 form (the certifier uses (B* B')_i)
            const QPoly B = qpoly(A) * qpoly(W).conj();
            const QPoly U = B * QPoly::pure(Vec3<Poly>(Poly(0), Poly(1), Poly(0))) * B.conj();
            const QPoly V = B * QPoly::pure(Vec3<Poly>(Poly(0), Poly(0), Poly(1))) * B.conj();
            allrm = allrm && dot(deriv(U).vect(), V.vect()).is_zero();
            allA = allA && positive_on_unit_interval(norm2(qpoly(A))).positive;
            // rho(t) = sum rho_j C(k, j) (1-t)^(k-j) t^j > 0: at once when every rho_j > 0 (a nonnegative
            // partition of unity), else in the monomial basis
            bool all_pos = true;
            for (const Rational& x : rho) all_pos = all_pos && x > 0;
            if (!all_pos) {
                const int k = static_cast<int>(rho.size()) - 1;
                const Poly t = Poly::t(), s = Poly(1) - t;
                Poly r;
                mpz_class b = 1;
                for (int j = 0; j <= k; ++j) {
                    if (j > 0) b = b * (k - j + 1) / j;
                    Poly term = Poly(Rational(b) * rho[static_cast<std::size_t>(j)]);
                    for (int a = 0; a < k - j; ++a) term = term * s;
                    for (int a = 0; a < j; ++a) term = term * t;
                    r += term;
                }
                all_pos = positive_on_unit_interval(r).positive;
            }
            allrho = allrho && all_pos;
            end_data.push_back(ends(A, W, rho, q));
        }
        auto expect = [&](const std::string& id, bool holds, const std::string& what) {
            const std::string vd = verdict_of(id);
            if (vd.empty()) ck.fail("claims." + id, "missing");
            else if ((vd == "proved") != holds) ck.fail("claims." + id + ".verdict", "is " + vd + " but " + what + (holds ? " holds" : " fails"));
            else ck.ok(id + ": " + what + (holds ? " holds" : " fails") + ", as claimed");
        };
        if (!curves.empty()) {
            expect("constraint-12", all12, "(12) over Q");
            expect("omega-dot-o", allrm, "U'.V == 0 in Q[t]");
            expect("r-nonvanishing", allA, "|A(t)|^2 > 0 on [0, 1]");
            expect("rho-positive", allrho, "rho(t) > 0 on [0, 1]");
        }

        // ---- an audit: what the audited curve was given as, re-derived
        if (cert.contains("audited_curve") && cert["audited_curve"].is_object()) {
            const json& ac = cert["audited_curve"];
            auto vec = [&](const json& j, const std::string& f) {
                if (!j.is_array() || j.size() != 3) {
                    ck.fail(f, "expected [x, y, z]");
                    throw Failed{};
                }
                return VR(ck.decimal(j[0], f + "[0]"), ck.decimal(j[1], f + "[1]"), ck.decimal(j[2], f + "[2]"));
            };
            if (ac.contains("control_points")) {
                // the recovery of A from the control points (10): a found A must reproduce them up to a positive factor,
                // checked here from the certificate's curve by (11); no A exists iff |r|^2 is not a square in Q[t]
                const json& cp = ac["control_points"];
                if (!cp.is_array() || cp.size() != 5) {
                    ck.fail("audited_curve.control_points", "expected 5 points");
                    throw Failed{};
                }
                VR P[5];
                for (int k = 0; k < 5; ++k) P[k] = vec(cp[static_cast<std::size_t>(k)], "audited_curve.control_points[" + std::to_string(k) + "]");
                const Preimage pre = recover_preimage(quartic_from_control_points(P));
                const std::string want = pre.status == Preimage::Status::found ? "proved"
                                         : pre.status == Preimage::Status::not_p_curve ? "refuted" : "undecided";
                if (verdict_of("pythagorean") != want) ck.fail("claims.pythagorean.verdict", "is not " + want + " (re-derived from the control points)");
                if (pre.status == Preimage::Status::found) {
                    bool reproduces = curves.size() == 1;
                    if (reproduces) {
                        QR A[3];
                        for (int j = 0; j < 3; ++j) A[j] = ck.quat(curves[0]["A"][j], "curves[0].A");
                        const QR q = ck.quat(curves[0]["rotation_quaternion"], "curves[0].rotation_quaternion");
                        VR Q[5];
                        control_points_of(A, Q);
                        Rational s = 0;  // Q = s P, s > 0
                        for (int k = 0; k < 5; ++k) {
                            Q[k] = rotate(q, Q[k]);
                            for (int c = 0; c < 3 && s == 0; ++c)
                                if (P[k][c] != 0) s = Q[k][c] / P[k][c];
                        }
                        reproduces = s > 0;
                        for (int k = 0; k < 5 && reproduces; ++k)
                            for (int c = 0; c < 3; ++c) reproduces = reproduces && Q[k][c] == s * P[k][c];
                    }
                    if (!reproduces) ck.fail("curves[0].A", "does not give the audited control points (11) up to a positive factor");
                    else ck.ok("pythagorean: the curve's A gives the audited control points up to a positive factor");
                } else if (!curves.empty()) ck.fail("curves", "a curve is listed, but the control points have no recovered A");
                else ck.ok("pythagorean: " + want + ", re-derived from the control points");
            }
            if (ac.contains("rotation_matrix")) {
                // the rotation audited is R(q) of the curve; its distance to the given matrix must be within the recorded bound
                const json& m = ac["rotation_matrix"];
                const json& rf = ck.at(cert, "rotation_from_matrix", "certificate");
                if (!m.is_array() || m.size() != 3 || curves.size() != 1) {
                    ck.fail("audited_curve.rotation_matrix", "expected 3 rows and one curve");
                    throw Failed{};
                }
                const QR q = ck.quat(curves[0]["rotation_quaternion"], "curves[0].rotation_quaternion");
                Rational off = 0;
                const VR e[3] = {VR(1, 0, 0), VR(0, 1, 0), VR(0, 0, 1)};
                VR rows[3];
                for (int r = 0; r < 3; ++r) rows[r] = vec(m[static_cast<std::size_t>(r)], "audited_curve.rotation_matrix[" + std::to_string(r) + "]");
                for (int c = 0; c < 3; ++c) {
                    const VR col = rotate(q, e[c]);
                    for (int r = 0; r < 3; ++r) off = std::max(off, Rational(abs(col[r] - rows[r][c])));
                }
                const Rational claimed = ck.decimal(ck.at(rf, "max_abs_R_q_minus_M", "rotation_from_matrix"), "rotation_from_matrix.max_abs_R_q_minus_M");
                const json& tj = ck.at(ck.at(cert, "options", "certificate"), "tolerance", "options");
                const double tol = tj.is_number() ? tj.get<double>() : 0.0;
                if (claimed < off) ck.fail("rotation_from_matrix.max_abs_R_q_minus_M", "below the distance of R(q) to the given matrix");
                else if (!(off.get_d() <= tol)) ck.fail("curves[0].rotation_quaternion", "R(q) is farther from the given matrix than the tolerance");
                else ck.ok("rotation: R(q) is within the recorded distance of the given matrix");
            }
        }

        // ---- interpolation bounds against the exact data (intervals)
        if (!curves.empty() && by_id.count("interpolation")) {
            const Interval_precision prec(40);
            const json& claim = *by_id["interpolation"];
            const json& opts = ck.at(cert, "options", "certificate");
            const Rational threshold = ck.decimal(ck.at(opts, "interpolation_threshold", "options"), "options.interpolation_threshold");
            bool all_below = true;
            for (std::size_t n = 0; n < end_data.size(); ++n) {
                const Ends& e = end_data[n];
                const std::array<Interval, 8> miss = end_data_misses(in, {e.p0, e.p1, e.u0, e.v0, e.o1, e.u1, e.v1, e.t0});
                const char* const* names = end_data_names;
                const std::string f = "claims.interpolation.evidence.branches[" + std::to_string(n) + "].upper_bounds";
                const json& ub = ck.at(ck.at(ck.at(claim, "evidence", "claims.interpolation"), "branches", "claims.interpolation.evidence")[n],
                                       "upper_bounds", "claims.interpolation.evidence.branches");
                for (int k = 0; k < 8; ++k) {
                    const Rational c = ck.decimal(ck.at(ub, names[k], f), f + "." + names[k]);
                    const Rational hi = to_rational(upper(miss[k])), lo = to_rational(lower(miss[k]));
                    if (c < lo) ck.fail(f + "." + names[k], "claims a bound below the miss (" + to_string(lo) + " <= miss)");
                    else if (c < hi) ck.fail(f + "." + names[k], "cannot be confirmed: the miss may exceed the bound");
                    all_below = all_below && c <= threshold;
                }
            }
            if (claim["verdict"] == "proved" && !all_below) ck.fail("claims.interpolation.verdict", "proved, but a bound exceeds the threshold");
            else ck.ok("interpolation: every claimed bound holds against the exact data");
        }
    } catch (const Failed&) {
    } catch (const std::exception& e) {
        ck.fail("certificate", std::string("malformed: ") + e.what());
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
                // t_i of this segment is the previous final tangent (a positive multiple)
                const Segment_input si = read_segment(parse_json_keeping_numbers(ck.at(ck.at(segs[j], "input", f), "given_text", f).get<std::string>()));
                VR t;
                for (int k = 0; k < 3; ++k) t[k] = evaluate_rational(si.t_i[static_cast<std::size_t>(k)], f + ".t_i");
                const VR cr = cross(t, prev.t1);
                if (!(cr.x == 0 && cr.y == 0 && cr.z == 0 && dot(t, prev.t1) > 0))
                    ck.fail(f + ".input.t_i", "is not the final tangent of the previous segment's curve");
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
