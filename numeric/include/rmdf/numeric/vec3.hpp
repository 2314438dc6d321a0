// Vectors of R^3 over a scalar T.
#pragma once

#include <cmath>

#include "rmdf/numeric/scalar_traits.hpp"

namespace rmdf {

template <class T> struct Vec3 {
    T x{0}, y{0}, z{0};

    Vec3() = default;
    Vec3(T x_, T y_, T z_) : x(std::move(x_)), y(std::move(y_)), z(std::move(z_)) {}

    static Vec3 i() { return {T(1), T(0), T(0)}; }
    static Vec3 j() { return {T(0), T(1), T(0)}; }
    static Vec3 k() { return {T(0), T(0), T(1)}; }

    Vec3 operator-() const { return {-x, -y, -z}; }
    Vec3& operator+=(const Vec3& b) {
        x += b.x;
        y += b.y;
        z += b.z;
        return *this;
    }
    Vec3& operator-=(const Vec3& b) {
        x -= b.x;
        y -= b.y;
        z -= b.z;
        return *this;
    }
    const T& operator[](int n) const { return n == 0 ? x : (n == 1 ? y : z); }
    T& operator[](int n) { return n == 0 ? x : (n == 1 ? y : z); }
};

template <class T> Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> Vec3<T> operator*(const T& s, const Vec3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T> Vec3<T> operator*(const Vec3<T>& a, const T& s) { return {a.x * s, a.y * s, a.z * s}; }
template <class T> Vec3<T> operator/(const Vec3<T>& a, const T& s) { return {a.x / s, a.y / s, a.z / s}; }

template <class T> T dot(const Vec3<T>& a, const Vec3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
template <class T> T norm2(const Vec3<T>& a) { return dot(a, a); }
template <class T> T norm(const Vec3<T>& a) { return Scalar_traits<T>::sqrt(norm2(a)); }
/// In double, |a| without overflow or underflow of |a|^2: p = (3e300, 0, 0) is at distance 3e300,
/// not infinitely far (the frame checks then fail for the wrong cause), and (1e-200, 0, 0) is not a
/// zero vector.  The scaled form (std::hypot) runs only where x^2 + y^2 + z^2 leaves the normal range.
inline double norm(const Vec3<double>& a) {
    const double n2 = norm2(a);
    if (n2 > 0x1p-1000 && n2 < 0x1p1000) return std::sqrt(n2);
    return std::hypot(a.x, a.y, a.z);
}
/// Whether every component of a is certainly zero (for double: is zero; no |a|^2 that underflows).
template <class T> bool certainly_zero_vector(const Vec3<T>& a) {
    using Tr = Scalar_traits<T>;
    return Tr::sign(a.x).certainly_zero() && Tr::sign(a.y).certainly_zero() && Tr::sign(a.z).certainly_zero();
}
/// 3x3 matrix, row-major: m[r][c].
template <class T> struct Mat3 {
    Vec3<T> row[3];
    static Mat3 from_columns(const Vec3<T>& c0, const Vec3<T>& c1, const Vec3<T>& c2) {
        Mat3 m;
        for (int r = 0; r < 3; ++r) m.row[r] = Vec3<T>(c0[r], c1[r], c2[r]);
        return m;
    }
    Vec3<T> operator*(const Vec3<T>& v) const { return {dot(row[0], v), dot(row[1], v), dot(row[2], v)}; }
    /// M^T v
    Vec3<T> transpose_times(const Vec3<T>& v) const { return row[0] * v.x + row[1] * v.y + row[2] * v.z; }
};

}  // namespace rmdf
