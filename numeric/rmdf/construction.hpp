// The interpolation scheme of Farouki, Giannelli, Sestini (2011), sections 4-6,
// in the standard frame (o_i, u_i, v_i) = (i, -j, -k), written once over a scalar T.
//
// Equation numbers are the paper's.  No trigonometric function is used: beta
// comes from the closed form of MATH-NOTES (2), and every angle is carried as
// its (cos, sin) pair.  Every branch goes through Context::sign().
#pragma once

#include "rmdf/bernstein.hpp"
#include "rmdf/decisions.hpp"
#include "rmdf/errors.hpp"

namespace rmdf {

/// The data of one segment after step 1 of the Algorithm: the initial frame is
/// (i, -j, -k) and o_i = i.
template <class T>
struct Standard_data {
    Vec3<T> o_f, u_f, v_f;  ///< final frame, orthonormal and right-handed, o_f != i
    Vec3<T> t_i;            ///< initial direction, nonzero, not parallel to i (any length)
    T d_i{1}, d_f{1};       ///< polar distances, > 0
};

/// One of the two values of beta = phi2 - phi0 (Appendix) and the test (35).
template <class T>
struct Beta_branch {
    char label = 'A';
    T cos_eta{1}, sin_eta{0};    ///< eta of (49): eta_A in [0, pi), eta_B = eta_A - pi
    T cos_beta{1}, sin_beta{0};  ///< beta_A in [0, pi), beta_B in [-pi, 0), solving (51)
    int root = 0;                ///< which root of MATH-NOTES (2): 0 for +D, 1 for -D
    T residual_51{0};            ///< Im(z(beta) e^{-i eta}) of (51): zero for the true root
    Vec3<T> w;                   ///< (22)
    T w_dot_f{0};                ///< w . f_i: (35) holds iff it is > 0 (a positive multiple of (35))
    bool admissible = false;
    bool degree_limited = false; ///< admissible, but rho would need a degree k above the limit
};

/// One interpolant: the quartic P curve (8)-(11), its RMDF (13)-(14) and rho (44).
template <class T>
struct Solution {
    char label = 'A';
    T cos_beta{1}, sin_beta{0};  ///< phi2 = beta (phi0 = 0)
    Vec3<T> n1, w1, w2;          ///< (24), (26)
    T lambda{1};                 ///< (33)
    T lambda_quarter{1};         ///< lambda^(1/4)
    T cos_phi1{1}, sin_phi1{0};  ///< (32)
    T mu{0};                     ///< (34)
    Quat<T> A[3];                ///< (18), (23)
    Quat<T> W[3];                ///< (14) with W0 = 1
    Vec3<T> P[5];                ///< control points (11) of r(t)
    Rho<T> rho;                  ///< (44)-(47)
    bool k_minimal = true;       ///< k is proved least (false: an enclosure could not rule out k - 1)
};

/// Everything the construction computes, including the inadmissible branch.
template <class T>
struct Construction {
    // step 2: the decomposition (3) and (15)
    T s_i{0}, c_i{1};
    Vec3<T> f_i, g_i;
    // (19), (38), (39)
    bool of_is_minus_i = false;
    Vec3<T> n2, j2, k2;
    T delta{0}, delta2{0};
    T one_minus_delta2{1};  ///< 1 - delta^2 = (o_y^2 + o_z^2) / |o_f + i|^2, without cancellation near o_f = i
    // (49) and MATH-NOTES (2)
    T C{1}, S{0};
    bool double_root = false;
    T cos_2beta[2], sin_2beta[2];
    Beta_branch<T> branch[2];  ///< A then B
    int count = 0;             ///< number of admissible solutions
    Solution<T> solution[2];   ///< the admissible ones, A before B
    Decision_log log;
};

namespace detail {

/// (cos y, sin y) of y = x/2 taken in [0, pi), from (cos x, sin x).
/// The sign of sin x decides; the formula is chosen for stability only.
template <class T>
void half_angle_upper(Context<T>& ctx, Branch id, const T& cx, const T& sx, T& cy, T& sy) {
    using Tr = Scalar_traits<T>;
    const T two(2);
    if (Tr::to_double(cx) >= 0) {  // choice of equivalent formula, not a branch of the math
        cy = Tr::sqrt_nonneg((T(1) + cx) / two);
        sy = Tr::abs(sx) / (two * cy);
    } else {
        sy = Tr::sqrt_nonneg((T(1) - cx) / two);
        cy = Tr::abs(sx) / (two * sy);
    }
    // For an enclosure with cos x certainly < 0, y lies near pi/2 and cos y is small:
    // the hull of both signs encloses it without deciding the sign of sin x.
    if constexpr (Tr::is_enclosure) {
        if (Tr::sign(cx).certainly_negative() && !Tr::sign(sx).is_certain()) {
            cy = Tr::hull(-cy, cy);
            return;
        }
    }
    if (ctx.sign(id, sx) < 0) cy = -cy;  // sin x = 0: y = 0 or pi/2, cos y >= 0
}

}  // namespace detail

// ---- The Algorithm's steps (sections 4-7), each a function named after what it computes.

/// Step 2 of the Algorithm: the decomposition (3) t_i = c_i f_i + s_i o_i with o_i = i,
/// c_i > 0, and g_i = i x f_i (15).  \pre t_i is not parallel to i.
template <class T>
void decompose_tangent(const Vec3<T>& t_i, Construction<T>& c) {
    const T zero(0);
    const Vec3<T> i = Vec3<T>::i();
    const T tn = norm(t_i);
    c.s_i = t_i.x / tn;
    const Vec3<T> perp(zero, t_i.y / tn, t_i.z / tn);
    c.c_i = norm(perp);
    c.f_i = perp / c.c_i;
    c.g_i = cross(i, c.f_i);  // (15)
}

/// o_f = i is excluded by the paper (o_f != o_i).  \throws No_interpolant when o_f = i.
template <class T>
void require_of_not_oi(const Standard_data<T>& d, Context<T>& ctx) {
    const T ofx2 = d.o_f.y * d.o_f.y + d.o_f.z * d.o_f.z;
    if (ctx.sign(Branch::of_is_plus_i, ofx2) == 0 && ctx.sign(Branch::of_dot_i, d.o_f.x) > 0)
        throw No_interpolant("o_f = o_i: the paper requires o_f != o_i");
}

/// Step 3.1 (section 5, step 1): the unit bisector n2 of i and o_f (19), the reflections
/// j2, k2 of j, k in n2 (38) and delta = n0 . n2 (39), with 1 - delta^2 kept free of
/// cancellation near o_f = i.
template <class T>
void bisector_and_reflections(const Standard_data<T>& d, Context<T>& ctx, Construction<T>& c) {
    using Tr = Scalar_traits<T>;
    using V = Vec3<T>;
    const T zero(0), one(1), two(2);
    const T ofx2 = d.o_f.y * d.o_f.y + d.o_f.z * d.o_f.z;
    // (19): n2 = m/|m| with m = o_f + i, or j when o_f = -i.  The reflections (38)
    // j2, k2 need no square root: n2 n2^T = m m^T / |m|^2.  Near o_f = -i, 1 + o_x
    // cancels; with |o_f| = 1 it equals (o_y^2 + o_z^2) / (1 - o_x), which does not
    // (a choice between equal formulas, not a branch; see README, "Fuzzing").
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
    // does not (an equal formula, not a branch; see README, "Fuzzing", conditioning).
    c.one_minus_delta2 = ofx2 / m2;
}

/// The angle eta of (49), (sin 2eta, cos 2eta) = (-j2 . v_f, k2 . v_f): eta_A in [0, pi) as
/// (cos, sin); eta_B = eta_A - pi.  Returns the decided sign of S = sin 2eta.
template <class T>
int end_frame_angle(const Standard_data<T>& d, Context<T>& ctx, Construction<T>& c, T& cos_eta_A, T& sin_eta_A) {
    const T two(2);
    c.C = dot(c.k2, d.v_f);
    c.S = -dot(c.j2, d.v_f);
    // eta_A in [0, pi): sin eta_A = |k2 - v_f|/2 >= 0, cos eta_A = sign(S) |k2 + v_f|/2,
    // with cos eta_A >= 0 when S = 0 (eta_A = 0 or pi/2).  eta_B = eta_A - pi.
    cos_eta_A = norm(c.k2 + d.v_f) / two;
    sin_eta_A = norm(c.k2 - d.v_f) / two;
    const int sign_S = ctx.sign(Branch::eta_S, c.S);
    if (sign_S < 0) cos_eta_A = -cos_eta_A;
    if (sign_S == 0) c.S = T(0);  // decided exactly zero: use the exact value from here on
    return sign_S;
}

/// The two roots of MATH-NOTES (2), the squared (51): (delta^2 - C) cos 2beta - S sin 2beta =
/// delta^2 - 1, and their halves beta in [0, pi) as (cb, sb).  Returns the number of distinct
/// roots (1 at the double root D = 0).
template <class T>
int beta_candidates(const Standard_data<T>& d, int sign_S, Context<T>& ctx, Construction<T>& c, T (&cb)[2], T (&sb)[2]) {
    const T zero(0), one(1);
    // a cos x + b sin x = e with x = 2beta.  Its two roots are
    //   cos x = (a e + s b D)/R^2, sin x = (b e - s a D)/R^2, s = +-1,
    // with R^2 = a^2 + b^2 and D = sqrt(R^2 - e^2) = delta sqrt(2 (1 - C)) = delta |k2 - v_f|
    // (C^2 + S^2 = 1 since v_f is a unit vector orthogonal to o_f = reflection of i in n2).
    const T a = c.delta2 - c.C;
    const T b = sign_S == 0 ? zero : -c.S;
    const T e = -c.one_minus_delta2;
    const T R2 = a * a + b * b;
    const T D2 = c.delta2 * norm2(c.k2 - d.v_f);
    c.double_root = ctx.sign(Branch::double_root, D2) == 0;
    const T D = c.double_root ? zero : c.delta * norm(c.k2 - d.v_f);
    const int nroots = c.double_root ? 1 : 2;
    for (int r = 0; r < nroots; ++r) {
        const T s = r == 0 ? one : -one;
        c.cos_2beta[r] = c.double_root ? a * e / R2 : (a * e + s * b * D) / R2;
        c.sin_2beta[r] = c.double_root ? b * e / R2 : (b * e - s * a * D) / R2;
        detail::half_angle_upper(ctx, r == 0 ? Branch::half_angle_plus : Branch::half_angle_minus, c.cos_2beta[r],
                                 c.sin_2beta[r], cb[r], sb[r]);
    }
    if (c.double_root) {
        c.cos_2beta[1] = c.cos_2beta[0];
        c.sin_2beta[1] = c.sin_2beta[0];
    }
    return nroots;
}

/// Step 3.2 (Appendix): for eta_A (br = 0) or eta_B (br = 1), the candidate beta that solves
/// the unsquared (51), then w of (22) and the test (35) (and its footnote for o_f = -i).
template <class T>
void select_beta(int br, int nroots, const T& cos_eta_A, const T& sin_eta_A, const T (&cb)[2], const T (&sb)[2],
                 Context<T>& ctx, Construction<T>& c) {
    using Tr = Scalar_traits<T>;
    // z(beta) = delta sqrt(1 - delta^2 sin^2 beta) + cos beta + i (1 - delta^2) sin beta
    // must be a positive multiple of e^{i eta}; squaring added one spurious root.
    // With z e^{-i eta} = G + i F, the true root has F = 0 and G = |z| > 0.  A
    // root with G <= 0 is spurious; when both have G > 0 the true one has the
    // smaller F^2 / |z|^2 (the spurious one has F != 0 unless D = 0).
    Beta_branch<T>& B = c.branch[br];
    B.label = br == 0 ? 'A' : 'B';
    B.cos_eta = br == 0 ? cos_eta_A : -cos_eta_A;
    B.sin_eta = br == 0 ? sin_eta_A : -sin_eta_A;
    T res[2], G[2], z2[2];
    T cbb[2], sbb[2];
    for (int r = 0; r < nroots; ++r) {
        cbb[r] = br == 0 ? cb[r] : -cb[r];  // beta_B = beta_A - pi lies in [-pi, 0)
        sbb[r] = br == 0 ? sb[r] : -sb[r];
        // 1 - delta^2 sin^2 beta = cos^2 beta + (1 - delta^2) sin^2 beta (no cancellation as delta -> 1)
        const T sq = Tr::sqrt_nonneg(cbb[r] * cbb[r] + c.one_minus_delta2 * sbb[r] * sbb[r]);
        const T zr = c.delta * sq + cbb[r];
        const T zi = c.one_minus_delta2 * sbb[r];
        res[r] = zi * B.cos_eta - zr * B.sin_eta;
        G[r] = zr * B.cos_eta + zi * B.sin_eta;
        z2[r] = zr * zr + zi * zi;
    }
    int pick = 0;
    bool picked = false;
    if constexpr (Tr::is_enclosure) {
        // The true root has F = 0 exactly: a root whose F is certainly nonzero is the
        // spurious one.  (An exact T decides by G below: its F-test would be a deep zero test.)
        if (nroots == 2) {
            const bool f0 = !Tr::sign(res[0]).possibly_zero(), f1 = !Tr::sign(res[1]).possibly_zero();
            if (f0 != f1) {
                pick = f0 ? 1 : 0;
                picked = true;
            }
        }
    }
    if (nroots == 2 && !picked) {
        const bool g0 = ctx.sign(br == 0 ? Branch::root_A_G0 : Branch::root_B_G0, G[0]) > 0;
        const bool g1 = ctx.sign(br == 0 ? Branch::root_A_G1 : Branch::root_B_G1, G[1]) > 0;
        if (g0 != g1) {
            pick = g1 ? 1 : 0;
        } else {
            // compare F0^2/|z0|^2 with F1^2/|z1|^2
            const T diff = res[1] * res[1] * z2[0] - res[0] * res[0] * z2[1];
            pick = ctx.sign(br == 0 ? Branch::root_A : Branch::root_B, diff) < 0 ? 1 : 0;
        }
    }
    B.root = pick;
    B.residual_51 = res[pick];
    B.cos_beta = cbb[pick];
    B.sin_beta = sbb[pick];
    B.w = B.cos_beta * c.n2 + B.sin_beta * cross(c.n2, Vec3<T>::i());  // (22)
    B.w_dot_f = dot(B.w, c.f_i);
    // (35) (and its footnote for o_f = -i): w . f_i > 0.
    B.admissible = ctx.sign(br == 0 ? Branch::admissible_A : Branch::admissible_B, B.w_dot_f) > 0;
}

/// Step 3 (a), (b), (d)-(g) and step 4 for an admissible beta: n1, w1, w2 (24), (26),
/// lambda (33), phi1 (32), the quaternion coefficients A0, A1, A2 (18), (23), and mu (34).
template <class T>
void quartic_coefficients(const Beta_branch<T>& B, const Construction<T>& c, Solution<T>& sol) {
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
    sol.A[2] = X * (Q::pure(c.n2) * Q::complex(B.cos_beta, B.sin_beta));
    sol.A[1] = sol.lambda_quarter * (Q::pure(sol.w1) * Q::complex(sol.cos_phi1, sol.sin_phi1));
    // (34)
    sol.mu = four * dot(cross(sol.w1, sol.w2), i) / (w1i * w2g);
}

/// Step 3 (h): the Bezier control points (11) of r(t) = A(t) i A*(t).
template <class T>
void control_points(Solution<T>& sol) {
    const T two(2), four(4);
    const Vec3<T> i = Vec3<T>::i();
    const Quat<T>* A = sol.A;
    sol.P[0] = sandwich(A[0], i);
    sol.P[1] = sandwich2(A[0], i, A[1]) / two;
    sol.P[2] = (sandwich2(A[0], i, A[2]) + four * sandwich(A[1], i)) / T(6);
    sol.P[3] = sandwich2(A[1], i, A[2]) / two;
    sol.P[4] = sandwich(A[2], i);
}

/// Step 3 (i): the coefficients of W (14) that make (13) the RMDF: W0 = 1,
/// W1 = (A0* A1)_{1,i}/|A0|^2, W2 = (A0* A1)_{1,i} (A1* A2)_{1,i} / |(A0* A1)_{1,i}|^2.
template <class T>
void rmdf_coefficients(Solution<T>& sol) {
    using Q = Quat<T>;
    const Q* A = sol.A;
    const Q a01 = part_1i(A[0].conj() * A[1]);
    const Q a12 = part_1i(A[1].conj() * A[2]);
    sol.W[0] = Q::complex(T(1), T(0));
    sol.W[1] = a01 / norm2(A[0]);
    sol.W[2] = (a01 * a12) / norm2(a01);
}

/// Step 5: rho (44) with (45)-(47), k >= 2 the least integer with rho_1 = d_i (1 + mu s_i /
/// (k c_i)) > 0 (46), i.e. k c_i + mu s_i > 0.  Returns false (and marks the branch
/// degree_limited) when k would exceed max_degree.
template <class T>
bool polar_distance(const Standard_data<T>& d, const Construction<T>& c, Context<T>& ctx, int max_degree,
                    Beta_branch<T>& B, Solution<T>& sol) {
    using Tr = Scalar_traits<T>;
    const T one(1);
    const bool is_A = B.label == 'A';
    // A branch whose k would exceed max_degree is dropped (degree_limited).
    const T q = -sol.mu * c.s_i / c.c_i;
    const double qd = Tr::to_double(q);
    {
        // k > q is needed: k <= max_degree is impossible when q >= max_degree (decided sign)
        const Uncertain_sign over = Tr::sign(q - T(max_degree));
        if (Tr::is_enclosure && (!over.is_certain() || !Tr::is_finite(q)))
            throw Undecided(std::string("the degree k of rho (46) against the limit, branch ") + B.label);
        if (over.lo() >= 0 || !Tr::is_finite(q)) {  // (a floating-point run that overflowed cannot give k)
            B.degree_limited = true;
            return false;
        }
    }
    // The least k >= 2 with kc := k c_i + mu s_i > 0: start from the estimate, settle it
    // by the signs T can decide (or the k an exact run chose), then decide the two
    // signs that prove it minimal through ctx (each branch point met once).
    const int bi = is_A ? 0 : 1;
    auto kc = [&](int kk) { return T(kk) * c.c_i + sol.mu * c.s_i; };
    int k = qd >= 2 ? static_cast<int>(qd) + 1 : 2;
    bool minimal_undecided = false;
    if (ctx.known && ctx.known->get_k(bi) > 0) {
        k = ctx.known->get_k(bi);
    } else {
        for (int iter = 0; iter < 64; ++iter) {
            const Uncertain_sign sk = Tr::sign(kc(k));
            if (sk.hi() <= 0) {  // certainly rho_1 <= 0
                ++k;
                continue;
            }
            if (!sk.is_certain()) {
                // An enclosure cannot tell whether rho_1 > 0 at this k: the next k is safe,
                // its minimality is left undecided (rho_1 may be exactly 0 here).
                ++k;
                minimal_undecided = true;
                continue;
            }
            if (k > 2) {
                const Uncertain_sign sm = Tr::sign(kc(k - 1));
                if (sm.certainly_positive() && !minimal_undecided) {
                    --k;
                    continue;
                }
                if (!sm.is_certain()) minimal_undecided = true;
            }
            break;
        }
    }
    if (k > max_degree) {
        B.degree_limited = true;
        return false;
    }
    const bool km1_known = ctx.known && ctx.known->has(is_A ? Branch::rho_km1_A : Branch::rho_km1_B);
    if (ctx.sign(is_A ? Branch::rho_k_A : Branch::rho_k_B, kc(k)) <= 0 ||
        (k > 2 && (!minimal_undecided || km1_known) &&
         ctx.sign(is_A ? Branch::rho_km1_A : Branch::rho_km1_B, kc(k - 1)) > 0))
        throw Undecided(std::string("the least degree k of rho (46) for branch ") + B.label);
    sol.k_minimal = !minimal_undecided || km1_known;
    ctx.log.set_k(bi, k);
    sol.rho.k = k;
    sol.rho.rho0 = d.d_i;  // (45)
    sol.rho.rhof = d.d_f;  // (45), (47)
    sol.rho.rho1 = d.d_i * (one + sol.mu * c.s_i / (T(k) * c.c_i));  // (46)
    return true;
}

/// Steps 2-5 of the Algorithm (section 7) in the standard frame: the paper's summary, step by step.
/// \pre d is valid (see Standard_data); \throws No_interpolant when o_f = i,
///      Undecided when T cannot decide a sign and ctx knows no decision for it.
/// \param max_degree  the largest degree k of rho accepted (guards memory); an
///        admissible branch that needs more is dropped and marked degree_limited.
template <class T>
void construct(const Standard_data<T>& d, Context<T>& ctx, Construction<T>& out, int max_degree = 1000) {
    Construction<T>& c = out;
    decompose_tangent(d.t_i, c);          // step 2: (3), (15)
    require_of_not_oi(d, ctx);            // o_f != o_i
    bisector_and_reflections(d, ctx, c);  // section 5, step 1: (19), (38), (39)
    T cos_eta_A, sin_eta_A, cb[2], sb[2];
    const int sign_S = end_frame_angle(d, ctx, c, cos_eta_A, sin_eta_A);  // (49)
    const int nroots = beta_candidates(d, sign_S, ctx, c, cb, sb);         // MATH-NOTES (2)
    for (int br = 0; br < 2; ++br)                                         // section 5, step 2: (51), (22), (35)
        select_beta(br, nroots, cos_eta_A, sin_eta_A, cb, sb, ctx, c);
    c.count = 0;
    for (int br = 0; br < 2; ++br) {  // section 5, step 3, for each admissible beta (c)
        Beta_branch<T>& B = c.branch[br];
        if (!B.admissible) continue;
        Solution<T>& sol = c.solution[c.count];
        quartic_coefficients(B, c, sol);  // (a), (b), (d)-(g) and step 4: (24)-(34)
        control_points(sol);              // (h): (11)
        rmdf_coefficients(sol);           // (i): (13), (14)
        if (polar_distance(d, c, ctx, max_degree, B, sol)) ++c.count;  // step 5: (44)-(47)
    }
    c.log = ctx.log;
}

/// Position, frame and their derivatives at t, in the standard frame.
template <class T>
struct Frame_jet {
    Vec3<T> position, velocity;  ///< rho(t) and rho'(t)
    Vec3<T> o, u, v;             ///< (13)
    Vec3<T> do_, du, dv;         ///< their derivatives
    T r_norm{1};                 ///< |r(t)| = |A(t)|^2
};

/// Evaluates (13) with B = A W*, and rho(t) = rho(t) o(t).
template <class T>
Frame_jet<T> evaluate(const Solution<T>& s, const T& t) {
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
