// What the parts of the independent checker share (reports/verify.cpp, reports/verify_spline.cpp):
// reading a certificate's numbers exactly, and the end data of a curve re-derived from its
// coefficients.  Part of the trusted base.
#pragma once

#include <map>

#include "rmdf/verify/verify.hpp"
#include "rmdf/input/exact_input.hpp"
#include "rmdf/exact/polynomial.hpp"
#include "rmdf/exact/recover.hpp"

namespace rmdf::verify_detail {

using json = nlohmann::json;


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
    /// Element i of an array (nlohmann's operator[] does not check bounds).
    const json& idx(const json& j, std::size_t i, const std::string& field) {
        if (!j.is_array() || i >= j.size()) {
            fail(field, "expected an array of at least " + std::to_string(i + 1) + " elements");
            throw Failed{};
        }
        return j[i];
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

inline QPoly qpoly(const QR (&A)[3]) { return bernstein_quadratic(A); }
inline QPoly deriv(const QPoly& p) { return {p.w.derivative(), p.x.derivative(), p.y.derivative(), p.z.derivative()}; }
inline QR part(const QR& a) { return {a.w, a.x, 0, 0}; }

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
inline Ends ends(const QR (&A)[3], const QR (&W)[3], const Checked_rho& rho, const QR& q) {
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
    // the tangent rho'(t) = rho'(t) o(t) + rho(t) o'(t) at an end E = A(t) with E' = A'(t):
    // o = r / |E|^2, r = E i E*; A'(0) = 2 (A1 - A0), A'(1) = 2 (A2 - A1)
    auto end_tangent = [&](const QR& E, const QR& dE, const Rational& rho_end, const Rational& drho_end) {
        const VR r = (E * QR::pure(i) * E.conj()).vect();
        const VR dr = (dE * QR::pure(i) * E.conj() + E * QR::pure(i) * dE.conj()).vect();
        const Rational n2 = norm2(E), dn2 = Rational(2) * dot(E, dE);
        const VR o = r / n2, dO = dr / n2 - r * Rational(dn2 / (n2 * n2));
        return rot(drho_end * o + rho_end * dO);
    };
    e.t0 = end_tangent(A[0], QR(Rational(2) * (A[1] - A[0])), rho.first(), K * (rho.second() - rho.first()));
    e.t1 = end_tangent(A[2], QR(Rational(2) * (A[2] - A[1])), rho.last(), K * (rho.last() - rho.second_to_last()));
    return e;
}

/// rho of a curve: a list of Bernstein coefficients (version 1, audits: {"bernstein": [...]} in
/// version 2) or the compact form {"k", "rho0", "rho1", "rhof"}.
inline Checked_rho read_rho(Checker& ck, const json& rj, const std::string& f) {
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
inline bool curve_ends(Checker& ck, const json& cj, const std::string& f, Ends& out) {
    QR A[3], W[3];
    for (int j = 0; j < 3; ++j) {
        A[j] = ck.quat(ck.idx(ck.at(cj, "A", f), static_cast<std::size_t>(j), f + ".A"), f + ".A[" + std::to_string(j) + "]");
        W[j] = ck.quat(ck.idx(ck.at(cj, "W", f), static_cast<std::size_t>(j), f + ".W"), f + ".W[" + std::to_string(j) + "]");
    }
    const QR q = ck.quat(ck.at(cj, "rotation_quaternion", f), f + ".rotation_quaternion");
    const Checked_rho rho = read_rho(ck, ck.at(cj, "rho", f), f + ".rho");
    if (norm2(q) == 0 || norm2(A[0]) == 0 || norm2(A[2]) == 0) return false;
    out = ends(A, W, rho, q);
    return true;
}

inline Vec3<Interval> enc(const VR& v) { return {enclose(v.x), enclose(v.y), enclose(v.z)}; }
inline Interval dist(const Vec3<Interval>& a, const Vec3<Interval>& b) { return Scalar_traits<Interval>::sqrt_nonneg(norm2(a - b)); }


}  // namespace rmdf::verify_detail
