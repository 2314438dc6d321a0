// Reading the audited curve (rmdf/verify/audit_curve.hpp).  Part of the checker's trusted base.
#include "rmdf/verify/audit_curve.hpp"
#include "rmdf/verify/format.hpp"

#include "rmdf/exact/decimal.hpp"
#include "rmdf/input/exact_input.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

Rational exact_number(const json& j, const std::string& field) {
    if (!j.is_string()) throw Input_error(field, "expected a number or an exact expression string");
    const Expr e = Expr::parse(j.get<std::string>(), field);
    if (!e.is_rational()) throw Input_error(field, "must be rational (no sqrt): the audit treats the numbers as exact");
    const Rational q = evaluate_rational(e, field);
    const std::size_t bits = mpz_sizeinbase(q.get_num_mpz_t(), 2) + mpz_sizeinbase(q.get_den_mpz_t(), 2);
    if (bits > Audited_curve::max_number_bits)
        throw Input_error(field, "a number of " + std::to_string(bits) + " bits: an audited curve's numbers hold at most " +
                                     std::to_string(Audited_curve::max_number_bits) + " bits (numerator and denominator; a double is at most 1,100)");
    return q;
}

QR quat(const json& j, const std::string& f) {
    if (!j.is_array() || j.size() != 4) throw Input_error(f, "expected [w, x, y, z]");
    return {exact_number(j[0], f + "[0]"), exact_number(j[1], f + "[1]"), exact_number(j[2], f + "[2]"), exact_number(j[3], f + "[3]")};
}

VR vector3(const json& j, const std::string& f) {
    if (!j.is_array() || j.size() != 3) throw Input_error(f, "expected [x, y, z]");
    return {exact_number(j[0], f + "[0]"), exact_number(j[1], f + "[1]"), exact_number(j[2], f + "[2]")};
}

void only(const json& j, const std::string& f, std::initializer_list<const char*> keys) {
    for (auto it = j.begin(); it != j.end(); ++it) {
        bool ok = false;
        for (const char* k : keys) ok = ok || it.key() == k;
        if (!ok) throw Input_error(f + "." + utf8_prefix(it.key(), 60), "unknown field");
    }
}

/// A rational quaternion q with R(q) = M for an exact rotation matrix M (rows), by Shepperd's
/// table; a matrix orthogonal only to within the tolerance is accepted (the audit is of R(q)).
void rotation_from_matrix(const json& m, const std::string& f, double tolerance, Audited_curve& c) {
    if (!m.is_array() || m.size() != 3) throw Input_error(f, "expected 3 rows [[..], [..], [..]]");
    Rational M[3][3];
    for (int r = 0; r < 3; ++r) {
        const VR row = vector3(m[static_cast<std::size_t>(r)], f + "[" + std::to_string(r) + "]");
        M[r][0] = row.x, M[r][1] = row.y, M[r][2] = row.z;
    }
    Rational defect = 0;  // max |M M^T - I|
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            defect = std::max(defect, Rational(abs(M[a][0] * M[b][0] + M[a][1] * M[b][1] + M[a][2] * M[b][2] - (a == b ? 1 : 0))));
    const Rational det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                         M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    if (defect > Rational(tolerance))
        throw Input_error(
            f, "not a rotation: max |M M^T - I| = " + decimal_text(defect, 3, Rounding::up) + " exceeds the tolerance (option --tolerance)");
    if (det < 0) throw Input_error(f, "a reflection (det M < 0), not a rotation");
    c.q = rotation_quaternion(M);
    if (norm2(c.q) == 0) throw Input_error(f, "not a rotation");
    Rational off = 0;  // max |R(q) - M|
    const VR e[3] = {VR(1, 0, 0), VR(0, 1, 0), VR(0, 0, 1)};
    for (int col = 0; col < 3; ++col) {
        const VR x = rotate(c.q, e[col]);
        off = std::max({off, Rational(abs(x.x - M[0][col])), Rational(abs(x.y - M[1][col])), Rational(abs(x.z - M[2][col]))});
    }
    c.from_matrix = true;
    c.matrix_defect = defect;
    c.matrix_distance = off;
}

void read_rho(const json& curve, Audited_curve& c) {
    if (!curve.contains("rho")) throw Input_error("curve.rho", "missing: the Bernstein coefficients of rho(t), or {k, rho0, rho1, rhof}");
    const json& j = curve["rho"];
    if (j.is_object()) {
        only(j, "curve.rho", {"k", "rho0", "rho1", "rhof"});
        for (const char* f : {"k", "rho0", "rho1", "rhof"})
            if (!j.contains(f)) throw Input_error(std::string("curve.rho.") + f, "missing");
        const std::string kt = j["k"].is_string() ? j["k"].get<std::string>() : "";
        if (kt.empty() || kt.size() > format::max_degree_digits || kt.find_first_not_of("0123456789") != std::string::npos ||
            (kt.size() > 1 && kt[0] == '0'))
            throw Input_error("curve.rho.k",
                              "expected the degree k as a whole number (at most " + std::to_string(format::max_degree_digits) + " digits)");
        c.k = mpz_class(kt, 10);
        if (c.k < 2) throw Input_error("curve.rho.k", "the degree k of rho must be at least 2");
        c.rho0 = exact_number(j["rho0"], "curve.rho.rho0");
        c.rho1 = exact_number(j["rho1"], "curve.rho.rho1");
        c.rhof = exact_number(j["rhof"], "curve.rho.rhof");
        return;
    }
    if (!j.is_array() || j.size() < 2 || j.size() > Audited_curve::max_listed + 1)
        throw Input_error("curve.rho", "expected 2 to " + std::to_string(Audited_curve::max_listed + 1) +
                                           " Bernstein coefficients of rho(t) (a higher degree: the compact form {k, rho0, rho1, rhof})");
    std::size_t bits = 0;
    for (std::size_t n = 0; n < j.size(); ++n) {
        c.rho_list.push_back(exact_number(j[n], "curve.rho[" + std::to_string(n) + "]"));
        bits += mpz_sizeinbase(c.rho_list.back().get_num_mpz_t(), 2) + mpz_sizeinbase(c.rho_list.back().get_den_mpz_t(), 2);
    }
    // (65 coefficients of 4,000 bits beside A at its budget took rmdf audit 6.8 s: the eighteenth red team's R2d)
    if (bits > Audited_curve::max_total_bits)
        throw Input_error("curve.rho",
                          "its " + std::to_string(j.size()) + " coefficients hold " + std::to_string(bits) + " bits in all: at most " +
                              std::to_string(Audited_curve::max_total_bits) +
                              " (65 doubles between 1e-3 and 1e3 hold at most 8,000; the positivity and interpolation checks grow with them)");
    if (c.rho_list.size() == 2) c.rho_list.insert(c.rho_list.begin() + 1, (c.rho_list[0] + c.rho_list[1]) / 2);  // degree elevation: the same rho
    c.k = static_cast<unsigned long>(c.rho_list.size() - 1);
}

/// The bits of the largest integer of the quaternions scaled to integers by the lcm of their denominators.
std::size_t integer_bits(const QR* q, std::size_t count) {
    mpz_class l = 1;
    for (std::size_t j = 0; j < count; ++j)
        for (int k = 0; k < 4; ++k) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q[j][k].get_den_mpz_t());
    std::size_t bits = mpz_sizeinbase(l.get_mpz_t(), 2);
    for (std::size_t j = 0; j < count; ++j)
        for (int k = 0; k < 4; ++k) {
            mpz_class z;
            mpz_divexact(z.get_mpz_t(), l.get_mpz_t(), q[j][k].get_den_mpz_t());
            z *= q[j][k].get_num();
            bits = std::max(bits, mpz_sizeinbase(z.get_mpz_t(), 2));
        }
    return bits;
}

std::size_t bits_of(const Rational& x) { return mpz_sizeinbase(x.get_num_mpz_t(), 2) + mpz_sizeinbase(x.get_den_mpz_t(), 2); }
std::size_t bits_of(const QR& q) { return bits_of(q.w) + bits_of(q.x) + bits_of(q.y) + bits_of(q.z); }

/// The budgets of Audited_curve::max_integer_bits and max_total_bits, on A, W (when given) and q as read.
void check_integer_bits(const Audited_curve& c) {
    std::size_t total = bits_of(c.q);
    for (int j = 0; j < 3; ++j) total += bits_of(c.A[j]) + (c.W_given ? bits_of(c.W[j]) : 0);
    if (total > Audited_curve::max_total_bits)
        throw Input_error("curve", std::string("the numbers of A, W and the rotation") +
                                       (c.from_matrix ? " quaternion derived from the matrix" : "") + " hold " + std::to_string(total) +
                                       " bits in all: at most " + std::to_string(Audited_curve::max_total_bits) +
                                       " (twelve doubles hold at most 13,000; the exact checks grow with them)");
    const std::size_t a = integer_bits(c.A, 3), w = c.W_given ? integer_bits(c.W, 3) : 0, q = integer_bits(&c.q, 1);
    if (a + w + q > Audited_curve::max_integer_bits)
        throw Input_error(a >= w && a >= q ? "curve.A"
                          : w >= q         ? "curve.W"
                          : c.from_matrix  ? "curve.rotation_matrix"
                                           : "curve.rotation_quaternion",
                          "the curve's numbers over one denominator each are integers of " + std::to_string(a) + " (A), " + std::to_string(w) +
                              " (W) and " + std::to_string(q) +
                              (c.from_matrix ? " (the rotation quaternion derived from the matrix)" : " (the rotation)") + " bits: at most " +
                              std::to_string(Audited_curve::max_integer_bits) +
                              " in all (the exact checks grow with them; write each quaternion over one common denominator)");
}
}  // namespace

Audited_curve read_audited_curve(const json& curve, double tolerance) {
    Audited_curve c;
    if (!curve.is_object()) throw Input_error("curve", "expected an object with A, rho and frame (or control_points and rho)");
    if (curve.contains("control_points")) {
        only(curve, "curve", {"control_points", "rho"});
        const json& cp = curve["control_points"];
        if (!cp.is_array() || cp.size() != 5) throw Input_error("curve.control_points", "expected 5 control points [x, y, z] of the quartic (10)");
        bool all_zero = true;
        for (int k = 0; k < 5; ++k) {
            c.control_points[k] = vector3(cp[static_cast<std::size_t>(k)], "curve.control_points[" + std::to_string(k) + "]");
            all_zero = all_zero && norm2(c.control_points[k]) == 0;
        }
        if (all_zero) throw Input_error("curve.control_points", "all zero");
        c.by_control_points = true;
        read_rho(curve, c);
        return c;
    }
    only(curve, "curve", {"A", "W", "rho", "rotation_quaternion", "rotation_matrix", "frame"});
    if (!curve.contains("A")) throw Input_error("curve.A", "missing field (the quaternion coefficients A0, A1, A2 of (9))");
    if (!curve["A"].is_array() || curve["A"].size() != 3) throw Input_error("curve.A", "expected the three quaternions [A0, A1, A2] of (9)");
    for (int j = 0; j < 3; ++j) c.A[j] = quat(curve["A"][static_cast<std::size_t>(j)], "curve.A[" + std::to_string(j) + "]");
    if (norm2(c.A[0]) == 0 || norm2(c.A[2]) == 0) throw Input_error("curve.A", "A0 and A2 must be nonzero");
    if (curve.contains("W")) {
        c.W_given = true;
        if (!curve["W"].is_array() || curve["W"].size() != 3) throw Input_error("curve.W", "expected the three quaternions [W0, W1, W2] of (14)");
        for (int j = 0; j < 3; ++j) c.W[j] = quat(curve["W"][static_cast<std::size_t>(j)], "curve.W[" + std::to_string(j) + "]");
        if (norm2(c.W[0]) == 0 || norm2(c.W[2]) == 0)
            throw Input_error("curve.W", "W0 and W2 must be nonzero (the frame (13) is undefined at an end)");
    } else {
        if (norm2(part_1i(c.A[0].conj() * c.A[1])) == 0) throw Input_error("curve.A", "(A0* A1)_{1,i} = 0: W2 of (14) is undefined");
        rmdf_W(c.A, c.W);
        if (norm2(c.W[2]) == 0) throw Input_error("curve.A", "W2 of (14) is zero: the frame (13) is undefined at t = 1");
    }
    read_rho(curve, c);
    if (curve.contains("frame") && !curve["frame"].is_string()) throw Input_error("curve.frame", "expected \"standard\" or \"user\"");
    const std::string frame = curve.contains("frame") ? curve["frame"].get<std::string>() : "standard";
    if (frame == "user") {
        if (curve.contains("rotation_quaternion") || curve.contains("rotation_matrix"))
            throw Input_error("curve.frame", "a curve in the user's frame has no rotation");
    } else if (frame == "standard") {
        if (curve.contains("rotation_quaternion") && curve.contains("rotation_matrix"))
            throw Input_error("curve.rotation_matrix", "give the rotation once: rotation_quaternion or rotation_matrix");
        if (curve.contains("rotation_matrix")) rotation_from_matrix(curve["rotation_matrix"], "curve.rotation_matrix", tolerance, c);
        else if (!curve.contains("rotation_quaternion"))
            throw Input_error("curve.rotation_quaternion",
                              "missing: a curve in the standard frame needs the rotation to the user's (rotation_quaternion q, x -> q x q*/|q|^2, "
                              "or rotation_matrix, rows)");
        else {
            c.q = quat(curve["rotation_quaternion"], "curve.rotation_quaternion");
            if (norm2(c.q) == 0) throw Input_error("curve.rotation_quaternion", "zero quaternion");
        }
    } else {
        throw Input_error("curve.frame", "expected \"standard\" or \"user\"");
    }
    check_integer_bits(c);
    return c;
}

json parsed_json(const Audited_curve& c) {
    auto q = [](const QR& x) { return json::array({x.w.get_str(), x.x.get_str(), x.y.get_str(), x.z.get_str()}); };
    auto v = [](const VR& x) { return json::array({x.x.get_str(), x.y.get_str(), x.z.get_str()}); };
    json rho;
    if (c.rho_list.empty()) {
        rho = {{"k", c.k.get_str()}, {"rho0", c.rho0.get_str()}, {"rho1", c.rho1.get_str()}, {"rhof", c.rhof.get_str()}};
    } else {
        rho = json::array();
        for (const Rational& x : c.rho_list) rho.push_back(x.get_str());
    }
    if (c.by_control_points) {
        json p = json::array();
        for (const VR& x : c.control_points) p.push_back(v(x));
        return {{"control_points", p}, {"rho", rho}};
    }
    json out = {{"A", {q(c.A[0]), q(c.A[1]), q(c.A[2])}},
                {"W", {q(c.W[0]), q(c.W[1]), q(c.W[2])}},
                {"W_given", c.W_given},
                {"rotation_quaternion", q(c.q)},
                {"rho", rho},
                {"rotation_from_matrix", nullptr}};
    if (c.from_matrix)
        out["rotation_from_matrix"] = {{"orthogonality_defect", c.matrix_defect.get_str()}, {"max_abs_R_q_minus_M", c.matrix_distance.get_str()}};
    return out;
}

Audited_curve read_audited_curve(const std::string& curve_text, double tolerance) {
    return read_audited_curve(parse_json_keeping_numbers(curve_text), tolerance);
}

}  // namespace rmdf
