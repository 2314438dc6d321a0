// Quaternions over a scalar T, coefficient order (w, x, y, z) = w + x i + y j + z k.
#pragma once

#include "rmdf/numeric/vec3.hpp"

namespace rmdf {

template <class T> struct Quat {
    T w{0}, x{0}, y{0}, z{0};

    Quat() = default;
    Quat(T w_, T x_, T y_, T z_) : w(std::move(w_)), x(std::move(x_)), y(std::move(y_)), z(std::move(z_)) {}
    /// The pure quaternion of a vector.
    static Quat pure(const Vec3<T>& v) { return {T(0), v.x, v.y, v.z}; }
    /// The "complex number" a + b i (the form of W and of the phase factors (18), (23)).
    static Quat complex(T a, T b) { return {std::move(a), std::move(b), T(0), T(0)}; }

    Vec3<T> vect() const { return {x, y, z}; }
    const T& scal() const { return w; }
    Quat conj() const { return {w, -x, -y, -z}; }
    Quat operator-() const { return {-w, -x, -y, -z}; }
    const T& operator[](int n) const { return n == 0 ? w : (n == 1 ? x : (n == 2 ? y : z)); }
    T& operator[](int n) { return n == 0 ? w : (n == 1 ? x : (n == 2 ? y : z)); }
};

template <class T> Quat<T> operator+(const Quat<T>& a, const Quat<T>& b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> Quat<T> operator-(const Quat<T>& a, const Quat<T>& b) { return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> Quat<T> operator*(const T& s, const Quat<T>& a) { return {s * a.w, s * a.x, s * a.y, s * a.z}; }
template <class T> Quat<T> operator/(const Quat<T>& a, const T& s) { return {a.w / s, a.x / s, a.y / s, a.z / s}; }

/// Hamilton product.
template <class T> Quat<T> operator*(const Quat<T>& a, const Quat<T>& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

template <class T> bool operator==(const Quat<T>& a, const Quat<T>& b) { return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z; }

template <class T> T norm2(const Quat<T>& a) { return a.w * a.w + a.x * a.x + a.y * a.y + a.z * a.z; }
template <class T> T dot(const Quat<T>& a, const Quat<T>& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

/// (A)_{1,i} = (A - i A i) / 2: A with its j, k components deleted (section 3).
template <class T> Quat<T> part_1i(const Quat<T>& a) { return {a.w, a.x, T(0), T(0)}; }

/// vect(A e A*) for a pure unit e given as a vector: the map x -> A x A* (not normalised).
template <class T> Vec3<T> sandwich(const Quat<T>& a, const Vec3<T>& e) { return (a * Quat<T>::pure(e) * a.conj()).vect(); }
/// vect(A i A*) in closed form: the first column of the unnormalised rotation matrix of A
/// (12 products instead of two quaternion products).
template <class T> Vec3<T> sandwich_i(const Quat<T>& a) {
    const T two(2);
    return {a.w * a.w + a.x * a.x - a.y * a.y - a.z * a.z, two * (a.x * a.y + a.w * a.z), two * (a.x * a.z - a.w * a.y)};
}
/// vect(A i B* + B i A*) / 2 in closed form: the symmetric bilinear form of sandwich_i, so that
/// sandwich_i(A) = sandwich_i_bilinear(A, A).
template <class T> Vec3<T> sandwich_i_bilinear(const Quat<T>& a, const Quat<T>& b) {
    return {a.w * b.w + a.x * b.x - a.y * b.y - a.z * b.z, a.x * b.y + a.y * b.x + a.w * b.z + a.z * b.w,
            a.x * b.z + a.z * b.x - a.w * b.y - a.y * b.w};
}
/// The pure quaternion of v times the complex number c + s i: (0, v)(c + s i).
template <class T> Quat<T> pure_times_complex(const Vec3<T>& v, const T& c, const T& s) {
    return {-s * v.x, c * v.x, c * v.y + s * v.z, c * v.z - s * v.y};
}

/// vect(A e B* + B e A*) / 1: the symmetric sandwich used by (11).
template <class T> Vec3<T> sandwich2(const Quat<T>& a, const Vec3<T>& e, const Quat<T>& b) {
    const Quat<T> pe = Quat<T>::pure(e);
    return (a * pe * b.conj() + b * pe * a.conj()).vect();
}

}  // namespace rmdf
