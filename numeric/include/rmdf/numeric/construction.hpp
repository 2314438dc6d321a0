// The interpolation scheme of Farouki, Giannelli, Sestini (2011), sections 4-6,
// in the standard frame (o_i, u_i, v_i) = (i, -j, -k), written once over a scalar T.
//
// Equation numbers are the paper's.  No trigonometric function is used: beta
// comes from a closed form of (51) (select_beta()), and every angle is carried as
// its (cos, sin) pair.  Every branch goes through Context::sign().
#pragma once

#include "rmdf/numeric/bernstein.hpp"
#include "rmdf/numeric/decisions.hpp"
#include "rmdf/numeric/errors.hpp"
#include "rmdf/numeric/parametrization.hpp"

#include <cmath>
#include <string>

namespace rmdf {

/// The data of one segment after step 1 of the Algorithm: the initial frame is
/// (i, -j, -k) and o_i = i.
template <class T> struct Standard_data {
    Vec3<T> o_f, u_f, v_f;  ///< final frame, orthonormal and right-handed, o_f != i
    Vec3<T> t_i;            ///< initial direction, nonzero, not parallel to i (any length)
    T d_i{1}, d_f{1};       ///< polar distances, > 0
};

struct Construct_options {
    Parametrization parametrization = Parametrization::paper;
    /// Refuse an interpolant whose rho needs a degree k above this (0: no limit).  A refused
    /// branch is marked (Beta_branch::refused), never silently dropped.
    long max_degree = 0;
};

/// One of the two values of beta = phi2 - phi0 (Appendix) and the test (35).
template <class T> struct Beta_branch {
    char label = 'A';
    T cos_eta{1}, sin_eta{0};    ///< eta of (49): eta_A in [0, pi), eta_B = eta_A - pi
    T cos_beta{1}, sin_beta{0};  ///< beta_A in [0, pi), beta_B in [-pi, 0), solving (51)
    Vec3<T> w;                   ///< (22)
    T w_dot_f{0};                ///< w . f_i: (35) holds iff it is > 0 (a positive multiple of (35))
    bool admissible = false;
    bool refused = false;   ///< admissible, but its rho needs a degree above Construct_options::max_degree
    std::string refused_k;  ///< that degree (decimal), when refused
    bool overflow = false;  ///< admissible, but a floating-point run overflowed before giving k
};

/// One interpolant: the quartic P curve (8)-(11), its RMDF (13)-(14) and rho (44).
template <class T> struct Solution {
    char label = 'A';
    T cos_beta{1}, sin_beta{0};  ///< phi2 = beta (phi0 = 0)
    Vec3<T> n1, w1, w2;          ///< (24), (26)
    T lambda{1};                 ///< (33)
    T lambda_quarter{1};         ///< lambda^(1/4)
    T cos_phi1{1}, sin_phi1{0};  ///< (32)
    T mu{0};                     ///< o'(0) = mu f_i (43): (34), times a when balanced
    Quat<T> A[3];                ///< (18), (23) (times a^j when balanced)
    Quat<T> W[3];                ///< (14) with W0 = 1 (times a^j when balanced)
    Vec3<T> P[5];                ///< control points (11) of r(t)
    Rho<T> rho;                  ///< (44)-(47)
    bool k_minimal = true;       ///< k is the least degree with rho_1 > 0 (decided)
    Parametrization parametrization = Parametrization::paper;
    int a_exponent = 0;  ///< the Moebius factor a = 2^a_exponent (0 for the paper's parametrization)
    T a{1};
};

/// Everything the construction computes, including the inadmissible branch.
template <class T> struct Construction {
    // step 2: the decomposition (3) and (15)
    T s_i{0}, c_i{1};
    Vec3<T> f_i, g_i;
    // (19), (38), (39)
    bool of_is_minus_i = false;
    Vec3<T> n2, j2, k2;
    T delta{0}, delta2{0};
    T one_minus_delta2{1};  ///< 1 - delta^2 = (o_y^2 + o_z^2) / |o_f + i|^2, without cancellation near o_f = i
    // (49)
    T C{1}, S{0};
    Beta_branch<T> branch[2];  ///< A then B
    int count = 0;             ///< number of solutions (admissible and not refused)
    Solution<T> solution[2];   ///< the admissible ones, A before B
    Decision_log log;
};

// ---- The Algorithm's steps (sections 4-7), each a function named after what it computes.

/// Step 2 of the Algorithm: the decomposition (3) t_i = c_i f_i + s_i o_i with o_i = i,
/// c_i > 0, and g_i = i x f_i (15).  \pre t_i is not parallel to i.
template <class T> void decompose_tangent(const Vec3<T>& t_i, Construction<T>& c) {
    const T zero(0);
    const Vec3<T> i = Vec3<T>::i();
    const T tn = norm(t_i);
    c.s_i = t_i.x / tn;
    const Vec3<T> perp(zero, t_i.y / tn, t_i.z / tn);
    c.c_i = norm(perp);
    // perp / c_i, whose first coordinate is 0 (no division for it)
    c.f_i = Vec3<T>(zero, perp.y / c.c_i, perp.z / c.c_i);
    c.g_i = cross(i, c.f_i);  // (15)
}

/// o_f = i is excluded by the paper (o_f != o_i).  \throws No_interpolant when o_f = i.
template <class T> void require_of_not_oi(const Standard_data<T>& d, Context<T>& ctx) {
    const T ofx2 = d.o_f.y * d.o_f.y + d.o_f.z * d.o_f.z;
    if (ctx.sign(Branch::of_is_plus_i, ofx2) == 0 && ctx.sign(Branch::of_dot_i, d.o_f.x) > 0)
        throw No_interpolant("o_f = o_i: the paper requires o_f != o_i");
}

/// Step 3.1 (section 5, step 1): the unit bisector n2 of i and o_f (19), the reflections
/// j2, k2 of j, k in n2 (38) and delta = n0 . n2 (39), with 1 - delta^2 kept free of
/// cancellation near o_f = i.
template <class T> void bisector_and_reflections(const Standard_data<T>& d, Context<T>& ctx, Construction<T>& c) {
    using Tr = Scalar_traits<T>;
    using V = Vec3<T>;
    const T zero(0), one(1), two(2);
    const T ofx2 = d.o_f.y * d.o_f.y + d.o_f.z * d.o_f.z;
    // (19): n2 = m/|m| with m = o_f + i, or j when o_f = -i.  The reflections (38)
    // j2, k2 need no square root: n2 n2^T = m m^T / |m|^2.  Near o_f = -i, 1 + o_x
    // cancels; with |o_f| = 1 it equals (o_y^2 + o_z^2) / (1 - o_x), which does not
    // (a choice between equal formulas, not a branch; see docs/campaigns.md).
    const T one_plus_ox = Tr::to_double(d.o_f.x) < 0 ? ofx2 / (one - d.o_f.x) : one + d.o_f.x;
    const V m(one_plus_ox, d.o_f.y, d.o_f.z);
    const T m2 = norm2(m);
    c.of_is_minus_i = ctx.sign(Branch::of_is_minus_i, m2) == 0;
    if (c.of_is_minus_i) {
        c.n2 = V::j();
        c.j2 = V::j();
        c.k2 = -V::k();
        c.delta = zero;
        c.delta2 = zero;
        c.one_minus_delta2 = one;
        return;
    }
    c.n2 = m / Tr::sqrt(m2);
    c.j2 = (two * m.y / m2) * m - V::j();
    c.k2 = (two * m.z / m2) * m - V::k();
    c.delta2 = m.x * m.x / m2;  // (39): delta = n0 . n2 = n2 . i >= 0
    c.delta = c.n2.x;
    // Near o_f = i, delta -> 1 and 1 - delta^2 computed as such cancels (relative error
    // ~ u / eps^2 at angular distance eps); m2 - m.x^2 = o_y^2 + o_z^2 exactly, so this form
    // does not (an equal formula, not a branch; see docs/campaigns.md, conditioning).
    c.one_minus_delta2 = ofx2 / m2;
}

/// The angle eta of (49), (sin 2eta, cos 2eta) = (-j2 . v_f, k2 . v_f): eta_A in [0, pi) as
/// (cos, sin); eta_B = eta_A - pi.  Returns the decided sign of S = sin 2eta.
template <class T> int end_frame_angle(const Standard_data<T>& d, Context<T>& ctx, Construction<T>& c, T& cos_eta_A, T& sin_eta_A) {
    using Tr = Scalar_traits<T>;
    const T two(2);
    c.C = dot(c.k2, d.v_f);
    c.S = -dot(c.j2, d.v_f);
    // eta_A in [0, pi): sin eta_A = |k2 - v_f|/2 >= 0, cos eta_A = sign(S) |k2 + v_f|/2,
    // with cos eta_A >= 0 when S = 0 (eta_A = 0 or pi/2).  eta_B = eta_A - pi.
    // Where |cos eta| >= 1/2, sin eta = |S| / (2 |cos eta|) (sin 2eta = 2 sin eta cos eta) is the
    // more accurate: |k2 - v_f| of two nearly equal unit vectors is all rounding when eta ~ 0,
    // and near o_f = i with v_f ~ k2 beta hangs on it (an equal formula, not a branch).
    cos_eta_A = norm(c.k2 + d.v_f) / two;
    const int sign_S = ctx.sign(Branch::eta_S, c.S);
    if (sign_S == 0) c.S = T(0);  // decided exactly zero: use the exact value from here on
    sin_eta_A = Tr::to_double(cos_eta_A) >= 0.5 ? Tr::abs(c.S) / (two * cos_eta_A) : norm(c.k2 - d.v_f) / two;
    if (sign_S < 0) cos_eta_A = -cos_eta_A;
    return sign_S;
}

/// Step 3.2 (Appendix): for eta_A (br = 0) or eta_B = eta_A - pi (br = 1), the beta that solves
/// (51), then w of (22) and the test (35) (and its footnote for o_f = -i).
///
/// (51) has the closed form  beta = arg(e^{i eta} - delta)  (beyond the paper; checked here):
/// with e^{i eta} = delta + r e^{i beta}, r = |e^{i eta} - delta| > 0 (delta < 1), |e^{i eta}| = 1
/// gives r = Q - delta cos beta, Q = sqrt(1 - delta^2 sin^2 beta), and then
///     z(beta) (Q - delta cos beta) = (1 - delta^2) e^{i eta}
/// for the z(beta) = delta Q + cos beta + i (1 - delta^2) sin beta of (51), so arg z(beta) = eta;
/// the solution is unique (Appendix).  beta_A lies in [0, pi] and beta_B in [-pi, 0] since
/// sin beta has the sign of sin eta.  No root of the squared equation need be told from a
/// spurious one, and near o_f = i (delta -> 1, eta -> 0, where the squared equation's two roots
/// nearly coincide) cos eta - delta is formed without cancellation:
///     cos eta - delta = (1 - delta^2) / (1 + delta) - sin^2 eta / (1 + cos eta)   (cos eta >= 0).
template <class T> void select_beta(int br, const T& cos_eta_A, const T& sin_eta_A, Context<T>& ctx, Construction<T>& c) {
    using Tr = Scalar_traits<T>;
    Beta_branch<T>& B = c.branch[br];
    B.label = br == 0 ? 'A' : 'B';
    B.cos_eta = br == 0 ? cos_eta_A : -cos_eta_A;
    B.sin_eta = br == 0 ? sin_eta_A : -sin_eta_A;
    const T one(1);
    // a choice between equal formulas (no branch of the mathematics): the first cancels near eta = 0
    const T x =
        Tr::to_double(B.cos_eta) >= 0 ? c.one_minus_delta2 / (one + c.delta) - B.sin_eta * B.sin_eta / (one + B.cos_eta) : B.cos_eta - c.delta;
    const T r = Tr::sqrt(x * x + B.sin_eta * B.sin_eta);
    B.cos_beta = x / r;
    B.sin_beta = B.sin_eta / r;
    B.w = B.cos_beta * c.n2 + B.sin_beta * cross(c.n2, Vec3<T>::i());  // (22)
    B.w_dot_f = dot(B.w, c.f_i);
    // (35) (and its footnote for o_f = -i): w . f_i > 0.
    B.admissible = ctx.sign(br == 0 ? Branch::admissible_A : Branch::admissible_B, B.w_dot_f) > 0;
}

/// Step 3 (a), (b), (d)-(g) and step 4 for an admissible beta: n1, w1, w2 (24), (26),
/// lambda (33), phi1 (32), the quaternion coefficients A0, A1, A2 (18), (23), and mu (34).
template <class T> void quartic_coefficients(const Beta_branch<T>& B, const Construction<T>& c, Solution<T>& sol) {
    using Tr = Scalar_traits<T>;
    using V = Vec3<T>;
    using Q = Quat<T>;
    const T one(1), four(4);
    const V i = V::i();
    sol.label = B.label;
    sol.cos_beta = B.cos_beta;
    sol.sin_beta = B.sin_beta;
    // (24), (26)
    const T wn = norm(B.w);
    // m1 = w + |w| i.  Near o_f = i, n2 -> i and w -> cos beta i, so when w . i < 0 its
    // first coordinate |w| + w_x cancels; it equals (w_y^2 + w_z^2) / (|w| - w_x), which
    // does not (an equal formula, as for 1 + o_x in (19)).
    const T m1x = Tr::to_double(B.w.x) < 0 ? (B.w.y * B.w.y + B.w.z * B.w.z) / (wn - B.w.x) : B.w.x + wn;
    const V m1(m1x, B.w.y, B.w.z);
    sol.n1 = m1 / norm(m1);
    const T sw = Tr::sqrt(wn);
    sol.w1 = sw * sol.n1;
    sol.w2 = sw * cross(sol.n1, i);
    const T w1i = sol.w1.x;
    const T w1g = dot(sol.w1, c.g_i);
    const T w2g = dot(sol.w2, c.g_i);
    // (33): lambda = X^2, so sqrt(lambda) = X and lambda^(1/4) = sqrt(X).
    const T X = (w1g * w1g + w2g * w2g) / (w1i * w1i * w2g * w2g);
    sol.lambda = X * X;
    sol.lambda_quarter = Tr::sqrt(X);
    // (32) with phi0 = 0 (upper signs)
    sol.cos_phi1 = one / (sol.lambda_quarter * w1i);
    sol.sin_phi1 = -w1g / (sol.lambda_quarter * w2g * w1i);
    // (18), (23)
    sol.A[0] = Q::pure(i);
    sol.A[2] = X * pure_times_complex(c.n2, B.cos_beta, B.sin_beta);
    sol.A[1] = sol.lambda_quarter * pure_times_complex(sol.w1, sol.cos_phi1, sol.sin_phi1);
    // (34)
    // (w1 x w2) . i = w1.y w2.z - w1.z w2.y, nonzero by Lemma 1 (w1 x w2 = |w| (n1 (n1 . i) - i) and
    // w x i != 0), so equal to dot(cross(w1, w2), i) to the last bit
    sol.mu = four * (sol.w1.y * sol.w2.z - sol.w1.z * sol.w2.y) / (w1i * w2g);
}

/// Step 3 (h): the Bezier control points (11) of r(t) = A(t) i A*(t).
/// \pre A0 = i (18) and A1 . i > 0 (vect(A1) . i = 1 by (28), times a > 0 when balanced).
template <class T> void control_points(Solution<T>& sol) {
    // (11), each sandwich in closed form: A i A* = sandwich_i(A), (A i B* + B i A*) / 2 = sandwich_i_bilinear(A, B)
    const T zero(0), two(2), four(4);
    const Quat<T>* A = sol.A;
    // A0 = i: i i i* = i, and (i i A1* + A1 i i*) / 2 = vect(A1).  (+ 0 gives a zero coordinate the
    // sign sandwich_i_bilinear(A0, A1) gives it, its terms 0 * A1.x being +0 when A1 . i > 0.)
    sol.P[0] = Vec3<T>::i();
    sol.P[1] = Vec3<T>(A[1].x, A[1].y + zero, A[1].z + zero);
    sol.P[2] = (two * A[2].vect() + four * sandwich_i(A[1])) / T(6);  // (i i A2* + A2 i i*) / 2 = vect(A2)
    sol.P[3] = sandwich_i_bilinear(A[1], A[2]);
    sol.P[4] = sandwich_i(A[2]);
}

/// (A B)_{1,i}: the 1, i parts of the Hamilton product alone, by the product's own expressions
/// (the same operations, so the same rounding, as part_1i(a * b)).
template <class T> Quat<T> part_1i_of_product(const Quat<T>& a, const Quat<T>& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, T(0), T(0)};
}

/// Step 3 (i): the coefficients of W (14) that make (13) the RMDF: W0 = 1,
/// W1 = (A0* A1)_{1,i}/|A0|^2, W2 = (A0* A1)_{1,i} (A1* A2)_{1,i} / |(A0* A1)_{1,i}|^2.
/// \pre A0 = i (18), so that |A0|^2 = 1 and W1 = (A0* A1)_{1,i} = A1 . i - (A1)_1 i; and A1 . i > 0 (28).
template <class T> void rmdf_coefficients(Solution<T>& sol) {
    using Q = Quat<T>;
    const Q* A = sol.A;
    // (A0* A1)_{1,i} with A0* = -i: (A1.x, 0 - A1.w), the 0 - giving a zero the sign the product
    // (-i) A1 gives it (its terms 0 * A1.x being +0 when A1 . i > 0)
    const Q a01 = Q::complex(A[1].x, T(0) - A[1].w);
    const Q a12 = part_1i_of_product(A[1].conj(), A[2]);
    sol.W[0] = Q::complex(T(1), T(0));
    sol.W[1] = a01;  // / |A0|^2 = 1
    // a product of two complex numbers (1, i parts) is complex: only its 1, i parts are divided
    const Q p = a01 * a12;
    const T n01 = norm2(a01);
    sol.W[2] = Q(p.w / n01, p.x / n01, p.y, p.z);
}

/// Beyond the paper (docs/derivations.md, 5): the Moebius reparametrization t -> a t / ((1 - t) + a t)
/// multiplies the j-th Bernstein coefficient of A (9) and of W (14) by a^j.  The curve o(t), its
/// RMDF (13) and the end frames are those of the paper's at s(t); (12) scales by a^2 on both
/// sides; o'(0) is multiplied by a and o'(1) by 1/a.  With
///     |o'(0)| = 4 |vect(A0* A1) x i| / |A0|^2,   |o'(1)| = 4 |vect(A2* A1) x i| / |A2|^2,
/// a = 2^e with e = floor(log2(|o'(1)| / |o'(0)|) / 2 + 1/2 + 1/64) balances the end speeds to
/// within a factor 2^(1 + 1/32) ~ 2.04; a power of two scales every coefficient exactly in any
/// arithmetic.  (The thresholds sit 1/64 off the half-integers: data whose end speeds are in a
/// ratio of exactly 4^j / 2, as symmetric configurations produce, are not on a threshold, where
/// an estimate's rounding would decide.)  The choice of e is a choice between valid
/// parametrizations, not a branch of the mathematics: it is made on an estimate and handed on
/// through the decision log.  (The control points (11) of the scaled A are computed after it.)
template <class T> void balance(int bi, Context<T>& ctx, Solution<T>& sol) {
    using Tr = Scalar_traits<T>;
    int e = 0;
    if (ctx.known && ctx.known->get_exponent(bi) != Decision_log::no_exponent) {
        e = ctx.known->get_exponent(bi);
    } else {
        const Quat<T> q0 = sol.A[0].conj() * sol.A[1], q1 = sol.A[2].conj() * sol.A[1];
        const T n0 = norm2(sol.A[0]), n1 = norm2(sol.A[2]);
        // 16 |o'(t)|^2 at t = 0, 1 (the factor 16 cancels)
        const T s0 = (q0.y * q0.y + q0.z * q0.z) / (n0 * n0), s1 = (q1.y * q1.y + q1.z * q1.z) / (n1 * n1);
        // an enclosure makes the choice only when it is narrow (a wide one would choose at random)
        if constexpr (Tr::is_enclosure)
            if (!(Tr::relative_width(s0) < 1.0 / 16) || !(Tr::relative_width(s1) < 1.0 / 16))
                throw Undecided(std::string("the Moebius factor a (the end speeds' enclosures are too wide), branch ") + char('A' + bi),
                                Undecided_reason::moebius_factor);
        const double l = Tr::log2_estimate(s1) - Tr::log2_estimate(s0);  // log2 of the squared speed ratio
        if (std::isfinite(l)) e = static_cast<int>(std::floor(l / 4 + 0.5 + 1.0 / 64));
    }
    ctx.log.set_exponent(bi, e);
    T a(1);
    for (int j = 0; j < (e < 0 ? -e : e); ++j) a = e > 0 ? a * T(2) : a / T(2);
    const T a2 = a * a;
    sol.parametrization = Parametrization::balanced;
    sol.a_exponent = e;
    sol.a = a;
    sol.A[1] = a * sol.A[1];
    sol.A[2] = a2 * sol.A[2];
    sol.W[1] = a * sol.W[1];
    sol.W[2] = a2 * sol.W[2];
    sol.mu = a * sol.mu;
}

/// Step 5: rho (44) with (45)-(47).  By (46), rho_1 > 0 iff k c_i + mu s_i > 0 iff k > q with
/// q = -mu s_i / c_i, so the least k >= 2 is k = max(2, floor(q) + 1) (docs/derivations.md, 3), an integer
/// of any size.  An enclosure takes floor(q) from the floors of its ends; when they differ by one,
/// it decides the sign of n - q for the integer n between them (branch point "rho_1 > 0 at k"),
/// and otherwise it is undecided (escalate).  An exact T takes floor(q) exactly.  Returns false,
/// and marks the branch, when k exceeds opt.max_degree (refused) or a floating-point run
/// overflowed (overflow).
template <class T>
bool polar_distance(const Standard_data<T>& d, const Construction<T>& c, Context<T>& ctx, const Construct_options& opt, Beta_branch<T>& B,
                    Solution<T>& sol) {
    using Tr = Scalar_traits<T>;
    using Integer = typename Tr::Integer;
    const bool is_A = B.label == 'A';
    const int bi = is_A ? 0 : 1;
    const T q = -sol.mu * c.s_i / c.c_i;
    if (!Tr::is_finite(q)) {
        if (Tr::is_enclosure)
            throw Undecided(std::string("the degree bound of rho (46) is not finite, branch ") + B.label, Undecided_reason::degree_bound);
        B.overflow = true;  // (a floating-point run that overflowed cannot give k)
        return false;
    }
    Integer k;
    if (ctx.known && !ctx.known->get_k(bi).empty()) {
        k = Tr::integer_from_text(ctx.known->get_k(bi));  // decided by an exact run
        if (Tr::sign(Tr::from_integer(k) - q).hi() <= 0) throw std::logic_error("an enclosure contradicts the exact degree k of rho");
    } else {
        Integer lo, hi;
        Tr::floor_bounds(q, lo, hi);
        if (hi < 2) {
            k = 2;  // q < 2
        } else if (lo == hi) {
            k = Tr::successor(lo);  // floor(q) >= 2
        } else {
            // the enclosure of q holds an integer: which side q lies on is for more bits, or an exact decision
            if (hi - lo == 1) ctx.log.set_degree_candidate(bi, Tr::integer_text(hi));
            throw Undecided(std::string("the least degree k of rho (46) for branch ") + B.label, Undecided_reason::least_degree);
        }
    }
    // k - q > 0 and, when k > 2, k - 1 - q <= 0 (the least such k): recorded where decided
    auto record = [&](Branch b, const T& x) {
        const Uncertain_sign sg = Tr::sign(x);
        if (sg.is_certain()) {
            ctx.log.set(b, sg.value());
        } else if (ctx.known && ctx.known->has(b)) {
            ctx.log.set(b, ctx.known->get(b));
        }
    };
    record(is_A ? Branch::rho_k_A : Branch::rho_k_B, Tr::from_integer(k) - q);
    if (k > 2) record(is_A ? Branch::rho_km1_A : Branch::rho_km1_B, Tr::from_integer(Integer(k - 1)) - q);
    sol.k_minimal = true;
    if (opt.max_degree > 0 && k > Integer(opt.max_degree)) {
        B.refused = true;
        B.refused_k = Tr::integer_text(k);
        return false;
    }
    if constexpr (Tr::is_exact || Tr::is_enclosure) ctx.log.set_k(bi, Tr::integer_text(k));
    const T K = Tr::from_integer(k);
    sol.rho.k = k;
    sol.rho.rho0 = d.d_i;                // (45)
    sol.rho.rhof = d.d_f;                // (45), (47)
    sol.rho.rho1 = d.d_i * (K - q) / K;  // (46): d_i (1 + mu s_i / (k c_i))
    return true;
}

/// Steps 2-5 of the Algorithm (section 7) in the standard frame: the paper's summary, step by step.
/// \pre d is valid (see Standard_data); \throws No_interpolant when o_f = i,
///      Undecided when T cannot decide a sign and ctx knows no decision for it.
template <class T> void construct(const Standard_data<T>& d, Context<T>& ctx, Construction<T>& out, const Construct_options& opt = {}) {
    Construction<T>& c = out;
    decompose_tangent(d.t_i, c);          // step 2: (3), (15)
    require_of_not_oi(d, ctx);            // o_f != o_i
    bisector_and_reflections(d, ctx, c);  // section 5, step 1: (19), (38), (39)
    T cos_eta_A, sin_eta_A;
    end_frame_angle(d, ctx, c, cos_eta_A, sin_eta_A);                              // (49)
    for (int br = 0; br < 2; ++br) select_beta(br, cos_eta_A, sin_eta_A, ctx, c);  // section 5, step 2: (51), (22), (35)
    c.count = 0;
    for (int br = 0; br < 2; ++br) {  // section 5, step 3, for each admissible beta (c)
        Beta_branch<T>& B = c.branch[br];
        B.refused = B.overflow = false;
        if (!B.admissible) continue;
        Solution<T>& sol = c.solution[c.count];
        sol.parametrization = Parametrization::paper;
        sol.a_exponent = 0;
        sol.a = T(1);
        quartic_coefficients(B, c, sol);                                              // (a), (b), (d)-(g) and step 4: (24)-(34)
        rmdf_coefficients(sol);                                                       // (i): (13), (14)
        if (opt.parametrization == Parametrization::balanced) balance(br, ctx, sol);  // beyond the paper
        // step 5 before (h): k hangs on mu alone, and the control points of the final A need no
        // decision (so the chain mu -> q -> k -> rho_1 starts as soon as mu is known)
        const bool accepted = polar_distance(d, c, ctx, opt, B, sol);  // step 5: (44)-(47)
        control_points(sol);                                           // (h): (11)
        if (accepted) ++c.count;
    }
    c.log = ctx.log;
}

/// Position, frame and their derivatives at t, in the standard frame.
template <class T> struct Frame_jet {
    Vec3<T> position, velocity;  ///< rho(t) and rho'(t)
    Vec3<T> o, u, v;             ///< (13)
    Vec3<T> do_, du, dv;         ///< their derivatives
    T r_norm{1};                 ///< |r(t)| = |A(t)|^2
};

/// The frame (13) of a quaternion B: the columns of the rotation x -> B x B* / |B|^2.
template <class T> void frame_of(const Quat<T>& B, Vec3<T>& o, Vec3<T>& u, Vec3<T>& v) {
    const T w = B.w, x = B.x, y = B.y, z = B.z;
    const T ww = w * w, xx = x * x, yy = y * y, zz = z * z;
    const T inv = T(1) / (ww + xx + yy + zz), two = T(2);
    const T xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
    o = Vec3<T>((ww + xx - yy - zz) * inv, two * (xy + wz) * inv, two * (xz - wy) * inv);
    u = Vec3<T>(two * (xy - wz) * inv, (ww - xx + yy - zz) * inv, two * (yz + wx) * inv);
    v = Vec3<T>(two * (xz + wy) * inv, two * (yz - wx) * inv, (ww - xx - yy + zz) * inv);
}

/// The frame (13) alone at t (no derivatives), in the standard frame.
template <class T> void frame_at(const Solution<T>& s, const T& t, Vec3<T>& o, Vec3<T>& u, Vec3<T>& v) {
    frame_of(Quat<T>(bernstein2(s.A, t) * bernstein2(s.W, t).conj()), o, u, v);
}

/// The position rho(t) o(t) and the velocity at t alone, in the standard frame, without the frame
/// (13): o = A i A* / |A|^2 (W is complex, so B i B* = |W|^2 A i A*), o' from (A i A*)' = 2
/// vect(A' i A* + A i A'*) / 2.  What a search over motions measures (length, height) at many t.
template <class T> void position_velocity(const Solution<T>& s, const T& t, Vec3<T>& position, Vec3<T>& velocity) {
    const Quat<T> A = bernstein2(s.A, t), dA = bernstein2_derivative(s.A, t);
    const Vec3<T> X = sandwich_i(A), dX = T(2) * sandwich_i_bilinear(dA, A);
    const T N = norm2(A), dN = T(2) * dot(A, dA);
    const Vec3<T> o = X / N, d_o = dX / N - X * (dN / (N * N));
    const T rho = s.rho.value(t), drho = s.rho.derivative(t);
    position = rho * o;
    velocity = drho * o + rho * d_o;
}

/// Evaluates (13) with B = A W*, and rho(t) = rho(t) o(t).
template <class T> Frame_jet<T> evaluate(const Solution<T>& s, const T& t) {
    using V = Vec3<T>;
    using Q = Quat<T>;
    const Q A = bernstein2(s.A, t), dA = bernstein2_derivative(s.A, t);
    const Q W = bernstein2(s.W, t), dW = bernstein2_derivative(s.W, t);
    const Q B = A * W.conj();
    const Q dB = dA * W.conj() + A * dW.conj();
    const T N = norm2(B);
    const T dN = T(2) * dot(B, dB);
    auto frame = [&](const V& e, V& x, V& dx) {
        const V X = sandwich(B, e);
        const V dX = sandwich2(dB, e, B);
        x = X / N;
        dx = dX / N - X * (dN / (N * N));
    };
    Frame_jet<T> j;
    frame(V::i(), j.o, j.do_);
    frame(V::j(), j.u, j.du);
    frame(V::k(), j.v, j.dv);
    j.r_norm = norm2(A);
    const T rho = s.rho.value(t), drho = s.rho.derivative(t);
    j.position = rho * j.o;
    j.velocity = drho * j.o + rho * j.do_;
    return j;
}

}  // namespace rmdf
