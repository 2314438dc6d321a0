// A segment in the user's coordinates: validation, completion of the frames,
// and steps 1 and 7 of the Algorithm (the rotation to and from the standard
// frame (i, -j, -k)).
#pragma once

#include <cstdio>
#include <string>

#include "rmdf/numeric/construction.hpp"
#include "rmdf/numeric/data.hpp"

namespace rmdf {

/// A short decimal for messages.
inline std::string short_decimal(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return buf;
}

/// How far a given frame (p/|p|, u, v) is from orthonormal and right-handed, and
/// how much its completion moved it.
template <class T> struct Frame_defect {
    T unit_u{0}, unit_v{0};  ///< |u|^2 - 1, |v|^2 - 1
    T u_dot_v{0}, u_dot_o{0}, v_dot_o{0};
    T handedness{0};                     ///< (u x v) . o - 1
    T completion_u{0}, completion_v{0};  ///< |u' - u|, |v' - v| for the completed frame (o, u', v')
};

template <class T> struct Completed_frame {
    Vec3<T> o, u, v;
    T d{1};
    Frame_defect<T> defect;
};

/// The tolerance as an exact rational: the shortest decimal that reads back as the double (as a
/// certificate writes it, statement.options.tolerance), so that every exact type decides the frame
/// checks exactly as the checker does.
inline mpq_class tolerance_rational(double tolerance) {
    char buf[40];
    for (int p = 1; p <= 17; ++p) {
        std::snprintf(buf, sizeof buf, "%.*e", p - 1, tolerance);
        if (std::strtod(buf, nullptr) == tolerance) break;
    }
    // buf = d.ddde[+-]XX
    const std::string s(buf);
    const std::size_t e = s.find('e');
    std::string digits;
    for (char c : s.substr(0, e))
        if (c >= '0' && c <= '9') digits += c;
    const long exp10 = std::strtol(s.c_str() + e + 1, nullptr, 10) - static_cast<long>(digits.size()) + 1;
    mpz_class m(digits, 10), p10;
    mpz_ui_pow_ui(p10.get_mpz_t(), 10, static_cast<unsigned long>(exp10 < 0 ? -exp10 : exp10));
    mpq_class q = exp10 < 0 ? mpq_class(m, p10) : mpq_class(m * p10);
    q.canonicalize();
    return q;
}

/// |x| > tolerance, decided as T can: exactly for an exact T (against tolerance_rational), only
/// when certain for an enclosure (an enclosure that cannot tell leaves it to the exact stage, which
/// the certifier also runs on the data), on the value for a floating T.
template <class T> bool exceeds_tolerance(const T& x, double tolerance) {
    using Tr = Scalar_traits<T>;
    if constexpr (Tr::is_exact) {
        // x > t or -x > t (not |x| > t: the sign of x itself may be an exact zero, for the tower)
        const T t = Tr::from_rational(tolerance_rational(tolerance));
        return Tr::sign(x - t).value() > 0 || Tr::sign(-x - t).value() > 0;
    } else if constexpr (Tr::is_enclosure) return Tr::sign(Tr::abs(x) - T(tolerance)).certainly_positive();
    else return !(std::abs(Tr::to_double(x)) <= tolerance);
}

/// Completes (p/|p|, u, v) to an orthonormal right-handed frame: o = p/|p|,
/// u' = the unit part of u orthogonal to o, v' = o x u'.
/// \throws Input_error naming the field when a vector is zero or the frame is
///         not orthonormal and right-handed within `tolerance`.
template <class T> Completed_frame<T> complete_frame(const Vec3<T>& p, const Vec3<T>& u, const Vec3<T>& v, const std::string& end, double tolerance) {
    using Tr = Scalar_traits<T>;
    const std::string fp = "p_" + end, fu = "u_" + end, fv = "v_" + end;
    if (certainly_zero_vector(p)) throw Input_error(fp, "zero vector (the distance |p| must be positive)");
    if (certainly_zero_vector(u)) throw Input_error(fu, "zero vector");
    if (certainly_zero_vector(v)) throw Input_error(fv, "zero vector");
    Completed_frame<T> f;
    f.d = norm(p);
    f.o = p / f.d;
    Frame_defect<T>& e = f.defect;
    e.unit_u = norm2(u) - T(1);
    e.unit_v = norm2(v) - T(1);
    e.u_dot_v = dot(u, v);
    e.u_dot_o = dot(u, f.o);
    e.v_dot_o = dot(v, f.o);
    e.handedness = dot(cross(u, v), f.o) - T(1);
    auto too_big = [&](const T& x) { return exceeds_tolerance(x, tolerance); };
    auto tol = [&] { return " exceeds the tolerance " + short_decimal(tolerance) + " (option --tolerance)"; };
    if (Tr::to_double(dot(cross(u, v), f.o)) < 0)
        throw Input_error(fu + ", " + fv, "the frame (p/|p|, u, v) is left-handed: u x v must equal o = p/|p|");
    if (too_big(e.unit_u)) throw Input_error(fu, "not a unit vector: |u|^2 - 1 = " + short_decimal(Tr::to_double(e.unit_u)) + tol());
    if (too_big(e.unit_v)) throw Input_error(fv, "not a unit vector: |v|^2 - 1 = " + short_decimal(Tr::to_double(e.unit_v)) + tol());
    if (too_big(e.u_dot_o)) throw Input_error(fu, "not orthogonal to o = p/|p|: u . o = " + short_decimal(Tr::to_double(e.u_dot_o)) + tol());
    if (too_big(e.v_dot_o)) throw Input_error(fv, "not orthogonal to o = p/|p|: v . o = " + short_decimal(Tr::to_double(e.v_dot_o)) + tol());
    if (too_big(e.u_dot_v)) throw Input_error(fu + ", " + fv, "not orthogonal: u . v = " + short_decimal(Tr::to_double(e.u_dot_v)) + tol());
    if (too_big(e.handedness)) throw Input_error(fu + ", " + fv, "(u x v) . o - 1 = " + short_decimal(Tr::to_double(e.handedness)) + tol());
    const Vec3<T> up = u - e.u_dot_o * f.o;
    f.u = up / norm(up);
    f.v = cross(f.o, f.u);
    e.completion_u = norm(f.u - u);
    e.completion_v = norm(f.v - v);
    return f;
}

/// A segment ready for construct(): the data in the standard frame and the
/// rotation R (columns o_i, -u_i, -v_i) taking standard coordinates to the user's.
template <class T> struct Prepared {
    Mat3<T> R;
    Standard_data<T> data;
    Completed_frame<T> initial, final_;
};

/// Whether prepare() refuses o_f = o_i as T sees it: `exactly_later`, where the caller decides it exactly
/// (the certified paths: in double two directions 1e-300 apart are one).
enum class Distinct_check { here, exactly_later };

/// t_i is a direction of motion from p_i: nonzero, and c_i of (3), the sine of its angle with o_i, at least the
/// tolerance.  Returns c_i.
template <class T> T check_initial_tangent(const Vec3<T>& t_i, const Vec3<T>& o_i, double tolerance) {
    using Tr = Scalar_traits<T>;
    if (certainly_zero_vector(t_i)) throw Input_error("t_i", "zero vector");
    const T ci = norm(cross(t_i, o_i)) / norm(t_i);
    if (!(Tr::to_double(ci) >= tolerance))
        throw Input_error("t_i", "parallel to o_i (c_i = " + short_decimal(Tr::to_double(ci)) + " in (3) must be positive; at least the tolerance " +
                                     short_decimal(tolerance) + ")");
    return ci;
}

/// Step 1 of the Algorithm, after validating the data.
template <class T> Prepared<T> prepare(const Segment<T>& s, double tolerance, Distinct_check distinct = Distinct_check::here) {
    using Tr = Scalar_traits<T>;
    Prepared<T> p;
    p.initial = complete_frame(s.p_i, s.u_i, s.v_i, "i", tolerance);
    p.final_ = complete_frame(s.p_f, s.u_f, s.v_f, "f", tolerance);
    if (distinct == Distinct_check::here && Tr::sign(norm2(p.initial.o - p.final_.o)).certainly_zero())
        throw Input_error("p_f", "o_f = p_f/|p_f| equals o_i = p_i/|p_i| (the scheme needs o_f != o_i)");
    check_initial_tangent(s.t_i, p.initial.o, tolerance);  // (c_i of (3))
    p.R = Mat3<T>::from_columns(p.initial.o, -p.initial.u, -p.initial.v);
    p.data.o_f = p.R.transpose_times(p.final_.o);
    p.data.u_f = p.R.transpose_times(p.final_.u);
    p.data.v_f = p.R.transpose_times(p.final_.v);
    p.data.t_i = p.R.transpose_times(s.t_i);
    p.data.d_i = p.initial.d;
    p.data.d_f = p.final_.d;
    return p;
}

}  // namespace rmdf
