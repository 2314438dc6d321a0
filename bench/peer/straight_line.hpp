// The benchmark peer of the target "double construction <= 1.25x a straight-line peer": the
// straight-line construction of the scheme from the shared performance prototype
// (shared/perf-prototype/src/rmdf.hpp, construct_fast), vendored here unchanged but for its namespace
// (rmdf -> rmdf_peer), so that a clean clone builds it.  Not part of rmdf: bench/ only measures
// rmdf's construct() beside it in the same run (bench_construct.cpp, BM_construct_peer).
// Rational RMDF construction (Farouki-Giannelli-Sestini 2011), standard initial frame (i,-j,-k).
// beta from the closed form of MATH-NOTES section 2 (no root finding, no trig).
// Two versions, both templated on the scalar type T (double, or a counting type for flop counts):
//   construct_port<T> : straightforward port of rmdf_ref.py::construct (generic quaternion products)
//   construct_fast<T> : same outputs, algebraically simplified (|w| = R, A1, mu, p1, p2 in closed form)
#pragma once
#include <cmath>
#include <cstdint>
#include <climits>

namespace rmdf_peer {

template <class T> struct V3 { T x, y, z; };
template <class T> struct Q { T s, x, y, z; };

template <class T> inline V3<T> operator+(const V3<T>& a, const V3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> inline V3<T> operator-(const V3<T>& a, const V3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> inline V3<T> operator*(const T& c, const V3<T>& a) { return {c * a.x, c * a.y, c * a.z}; }
template <class T> inline T dot(const V3<T>& a, const V3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> inline V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T> inline T norm(const V3<T>& a) { using std::sqrt; return sqrt(dot(a, a)); }
template <class T> inline V3<T> unit(const V3<T>& a) { T r = T(1) / norm(a); return r * a; }

template <class T> inline Q<T> qmul(const Q<T>& a, const Q<T>& b) {
  return {a.s * b.s - a.x * b.x - a.y * b.y - a.z * b.z, a.s * b.x + a.x * b.s + a.y * b.z - a.z * b.y,
          a.s * b.y - a.x * b.z + a.y * b.s + a.z * b.x, a.s * b.z + a.x * b.y - a.y * b.x + a.z * b.s};
}
template <class T> inline Q<T> qconj(const Q<T>& a) { return {a.s, -a.x, -a.y, -a.z}; }
template <class T> inline Q<T> qadd(const Q<T>& a, const Q<T>& b) { return {a.s + b.s, a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> inline Q<T> qscale(const T& c, const Q<T>& a) { return {c * a.s, c * a.x, c * a.y, c * a.z}; }
template <class T> inline Q<T> qvec(const V3<T>& v) { return {T(0), v.x, v.y, v.z}; }
template <class T> inline V3<T> vpart(const Q<T>& q) { return {q.x, q.y, q.z}; }
template <class T> inline T qnorm2(const Q<T>& a) { return a.s * a.s + a.x * a.x + a.y * a.y + a.z * a.z; }
// vect(A e B*)
template <class T> inline V3<T> sandwich(const Q<T>& A, const Q<T>& e, const Q<T>& B) { return vpart(qmul(qmul(A, e), qconj(B))); }
template <class T> inline Q<T> cplx_part(const Q<T>& q) { return {q.s, q.x, T(0), T(0)}; }

template <class T> struct Input { V3<T> ti, of, uf, vf; T di, df; };

template <class T> struct Branch {
  bool valid;          // cond (35) > 0
  T cb, sb;            // cos beta, sin beta (beta = phi2 - phi0, phi0 = 0)
  T c1, s1;            // cos phi1, sin phi1 from (32)
  T cond35, lam, mu, rho1;
  int k;               // degree of rho
  Q<T> A1, A2;         // A0 = i
  T W1r, W1i, W2r, W2i;  // W0 = 1, W1, W2 complex (1, i components)
  V3<T> p[5];          // control points (11)
};
template <class T> struct Result {
  T si, ci;             // decomposition (3) of t_i
  V3<T> fi, gi, n2;
  T delta, C, S;        // C = cos 2eta = k2.vf, S = sin 2eta = -j2.vf
  T cetaA, setaA;       // e^{i eta_A}, eta_A in [0, pi)
  Branch<T> br[2];      // [0] = branch A (eta_A, beta in [0,pi)), [1] = branch B (eta_B = eta_A - pi, beta in [-pi,0))
};

// ---------------------------------------------------------------------------------------------------
// Closed-form beta: solve (d2 - C) cos2b - S sin2b = d2 - 1 on the unit circle, half angles, select
// with the unsquared (51):  z = delta*R + cos b + i(1-delta^2) sin b, R = sqrt(1 - delta^2 sin^2 b),
// branch A: z e^{-i etaA} real positive, branch B: real negative.  Outputs (cb,sb) and R for each.
template <class T>
inline void solve_beta(const T& delta, const T& C, const T& S, const T& ceta, const T& seta, T cb[2], T sb[2], T R[2]) {
  using std::sqrt; using std::fabs;
  const T d2 = delta * delta;
  const T a = d2 - C, b = -S, c = d2 - T(1);
  const T r2 = a * a + b * b;
  // r2 - c^2 = 2 d2 (1 - C) (uses C^2 + S^2 = 1); sqrt = 2 delta sin(etaA) >= 0, no cancellation
  const T sq = T(2) * delta * seta;
  const T ir2 = T(1) / r2;
  T cx[2], sx[2];
  cx[0] = (a * c + b * sq) * ir2; sx[0] = (b * c - a * sq) * ir2;
  cx[1] = (a * c - b * sq) * ir2; sx[1] = (b * c + a * sq) * ir2;
  T bestA = T(-1), bestB = T(-1);  // score = |Im| / |Re| (tan of the residual angle); -1 = none yet
  T cand_c[4], cand_s[4], cand_R[4];
  int n = 0;
  for (int m = 0; m < 2; ++m) {
    T hc, hs;  // half angle of x, the branch with hc >= 0
    if (cx[m] >= T(0)) { hc = sqrt((T(1) + cx[m]) * T(0.5)); hs = sx[m] / (T(2) * hc); }
    else { hs = sqrt((T(1) - cx[m]) * T(0.5)); if (sx[m] < T(0)) hs = -hs; hc = sx[m] / (T(2) * hs); }
    const T Rm = sqrt(T(1) - d2 * hs * hs);  // same R for beta and beta + pi
    cand_c[n] = hc; cand_s[n] = hs; cand_R[n] = Rm; ++n;
    cand_c[n] = -hc; cand_s[n] = -hs; cand_R[n] = Rm; ++n;
  }
  const T omd2 = T(1) - d2;
  for (int q = 0; q < 4; ++q) {
    const T zr = delta * cand_R[q] + cand_c[q], zi = omd2 * cand_s[q];
    const T wre = zr * ceta + zi * seta, wim = zi * ceta - zr * seta;  // z e^{-i etaA}
    if (wre > T(0)) {
      const T sc = fabs(wim) / wre;
      if (bestA < T(0) || sc < bestA) { bestA = sc; cb[0] = cand_c[q]; sb[0] = cand_s[q]; R[0] = cand_R[q]; }
    } else {
      const T sc = fabs(wim) / (-wre);
      if (bestB < T(0) || sc < bestB) { bestB = sc; cb[1] = cand_c[q]; sb[1] = cand_s[q]; R[1] = cand_R[q]; }
    }
  }
}

template <class T> inline int rho_degree(const T& mu, const T& si, const T& ci) {
  // least k >= 2 with rho1 = di (1 + mu si / (k ci)) > 0  <=>  k ci + mu si > 0
  using std::floor;
  if (T(2) * ci + mu * si > T(0)) return 2;
  T x = -(mu * si) / ci;  // need k > x
  double xd = (double)x;
  if (!(xd < 1e9)) return INT_MAX;
  int k = (int)floor(xd) + 1;
  // guard against rounding: make the defining inequality hold
  while (!(T(k) * ci + mu * si > T(0))) ++k;
  return k < 2 ? 2 : k;
}

template <class T> inline void data_prep(const Input<T>& in, Result<T>& r, V3<T>& ref) {
  using std::sqrt; using std::fabs;
  V3<T> ti = unit(in.ti);
  r.si = ti.x;
  V3<T> fperp{T(0), ti.y, ti.z};
  r.ci = norm(fperp);
  r.fi = (T(1) / r.ci) * fperp;
  r.gi = V3<T>{T(0), -r.fi.z, r.fi.y};  // i x fi
  V3<T> opi{in.of.x + T(1), in.of.y, in.of.z};
  T nopi = norm(opi);
  bool antipodal = !(nopi >= T(1e-14));
  r.n2 = antipodal ? V3<T>{T(0), T(1), T(0)} : (T(1) / nopi) * opi;
  ref = antipodal ? V3<T>{T(0), T(1), T(0)} : in.of;
  const V3<T>& n2 = r.n2;
  r.delta = n2.x;
  // j2 = 2 n2y n2 - j, k2 = 2 n2z n2 - k
  V3<T> j2{T(2) * n2.y * n2.x, T(2) * n2.y * n2.y - T(1), T(2) * n2.y * n2.z};
  V3<T> k2{T(2) * n2.z * n2.x, T(2) * n2.z * n2.y, T(2) * n2.z * n2.z - T(1)};
  r.C = dot(k2, in.vf);
  r.S = -dot(j2, in.vf);
  {  // (C,S) = (cos 2eta, sin 2eta): normalize (as atan2 in the reference does) so that data that are
     // only approximately orthonormal (e.g. the paper's 6-decimal Example 3) give the same eta
    T h = T(1) / sqrt(r.C * r.C + r.S * r.S);
    r.C = r.C * h; r.S = r.S * h;
  }
  // e^{i etaA}, etaA = atan2(S, C)/2 mod pi, in [0, pi): sin >= 0
  if (r.C <= T(0)) { r.setaA = sqrt((T(1) - r.C) * T(0.5)); r.cetaA = r.S / (T(2) * r.setaA); }
  else { T c = sqrt((T(1) + r.C) * T(0.5)); if (r.S < T(0)) c = -c; r.cetaA = c; r.setaA = r.S / (T(2) * c); }
}

// ---------------------------------------------------------------------------------------------------
// Straightforward port of the reference (vector/quaternion building blocks as in rmdf_ref.py).
template <class T> void construct_port(const Input<T>& in, Result<T>& r) {
  using std::sqrt;
  V3<T> ref;
  data_prep(in, r, ref);
  T cb[2], sb[2], Rr[2];
  solve_beta(r.delta, r.C, r.S, r.cetaA, r.setaA, cb, sb, Rr);
  const V3<T> I{T(1), T(0), T(0)};
  const Q<T> QI{T(0), T(1), T(0), T(0)};
  const V3<T> n2 = r.n2, fi = r.fi, gi = r.gi;
  for (int b = 0; b < 2; ++b) {
    Branch<T>& o = r.br[b];
    o.cb = cb[b]; o.sb = sb[b];
    o.cond35 = dot(ref, fi) * cb[b] + dot(ref, gi) * sb[b];
    o.valid = o.cond35 > T(0);
    V3<T> w = cb[b] * n2 + sb[b] * cross(n2, I);
    T nw = norm(w);
    V3<T> n1 = unit(w + nw * I);
    T snw = sqrt(nw);
    V3<T> w1 = snw * n1, w2 = snw * cross(n1, I);
    T w1g = dot(w1, gi), w2g = dot(w2, gi), w1i = dot(w1, I);
    T bracket = (w1g * w1g + w2g * w2g) / (w1i * w1i * w2g * w2g);
    o.lam = bracket * bracket;
    T l4 = sqrt(bracket);  // lambda^(1/4)
    o.c1 = T(1) / (l4 * w1i);
    o.s1 = -w1g / (l4 * w2g * w1i);
    const Q<T> A0 = QI;
    o.A2 = qmul(qscale(bracket, qvec(n2)), Q<T>{cb[b], sb[b], T(0), T(0)});
    o.A1 = qmul(qscale(l4 * snw, qvec(n1)), Q<T>{o.c1, o.s1, T(0), T(0)});
    o.mu = T(4) * dot(cross(w1, w2), I) / (w1i * w2g);
    const Q<T>&A1 = o.A1, &A2 = o.A2;
    o.p[0] = sandwich(A0, QI, A0);
    o.p[1] = T(0.5) * (sandwich(A0, QI, A1) + sandwich(A1, QI, A0));
    o.p[2] = (T(1) / T(6)) * (sandwich(A0, QI, A2) + T(4) * sandwich(A1, QI, A1) + sandwich(A2, QI, A0));
    o.p[3] = T(0.5) * (sandwich(A1, QI, A2) + sandwich(A2, QI, A1));
    o.p[4] = sandwich(A2, QI, A2);
    Q<T> C01 = cplx_part(qmul(qconj(A0), A1)), C12 = cplx_part(qmul(qconj(A1), A2));
    T nA0 = qnorm2(A0);
    Q<T> W1 = qscale(T(1) / nA0, C01);
    Q<T> W2 = qscale(T(1) / qnorm2(C01), qmul(C01, C12));
    o.W1r = W1.s; o.W1i = W1.x; o.W2r = W2.s; o.W2i = W2.x;
    o.k = rho_degree(o.mu, r.si, r.ci);
    o.rho1 = in.di * (T(1) + o.mu * r.si / (T(o.k) * r.ci));
  }
}

// ---------------------------------------------------------------------------------------------------
// Simplified version. With A0 = i and w = cb n2 + sb n2 x i:
//   |w| = R (from solve_beta), w.i = cb*delta, e := R + cb*delta > 0,
//   w1 = (w + R i)/sqrt(2e), w2 = (w x i)/sqrt(2e),  P := w.g_i, Qv := (w x i).g_i,
//   sqrt(lambda) = 2 (P^2 + Qv^2) / (e Qv^2),   mu = -4 (R - cb delta) / Qv,
//   A1 = (P/Qv, 1, (wy - (P/Qv) wz)/e, (wz + (P/Qv) wy)/e),   W1 = (1, -P/Qv),
//   e^{i phi1}: c1 = 1/(lambda^(1/4) w1.i), s1 = -(P/Qv) c1,  w1.i = sqrt(e/2),
//   p0 = i, p1 = vect(A1), p2 = vect(A2) (= A1 i A1*), p3 = vect(A1 i A2*), p4 = A2 i A2*.
template <class T> void construct_fast(const Input<T>& in, Result<T>& r) {
  using std::sqrt;
  V3<T> ref;
  data_prep(in, r, ref);
  T cb[2], sb[2], Rr[2];
  solve_beta(r.delta, r.C, r.S, r.cetaA, r.setaA, cb, sb, Rr);
  const V3<T> n2 = r.n2, gi = r.gi, fi = r.fi;
  const T rf = dot(ref, fi), rg = dot(ref, gi);
  for (int b = 0; b < 2; ++b) {
    Branch<T>& o = r.br[b];
    const T c = cb[b], s = sb[b], R = Rr[b];
    o.cb = c; o.sb = s;
    o.cond35 = rf * c + rg * s;
    o.valid = o.cond35 > T(0);
    // w = c n2 + s (n2 x i),  n2 x i = (0, n2z, -n2y)
    const V3<T> w{c * n2.x, c * n2.y + s * n2.z, c * n2.z - s * n2.y};
    const T e = R + w.x;
    const T P = w.y * gi.y + w.z * gi.z;    // gi.x = 0
    const T Qv = w.z * gi.y - w.y * gi.z;   // (w x i) = (0, wz, -wy)
    const T iQ = T(1) / Qv, ie = T(1) / e;
    const T t = P * iQ;                     // P/Qv = -tan(phi1)
    const T sl = T(2) * (P * P + Qv * Qv) * iQ * iQ * ie;  // sqrt(lambda)
    o.lam = sl * sl;
    o.mu = T(-4) * (R - w.x) * iQ;
    o.A1 = Q<T>{t, T(1), (w.y - t * w.z) * ie, (w.z + t * w.y) * ie};
    // A2 = sl * (0,n2) (c + s i) = sl * (-s n2x, c n2x, c n2y + s n2z, c n2z - s n2y) = sl * (-s n2x, w)
    o.A2 = Q<T>{-sl * s * n2.x, sl * w.x, sl * w.y, sl * w.z};
    // e^{i phi1}: lambda^(1/4) w1.i = sqrt(sl) sqrt(e/2) = sqrt(sl e / 2)
    o.c1 = T(1) / sqrt(sl * e * T(0.5));
    o.s1 = -t * o.c1;
    const Q<T>&A1 = o.A1, &A2 = o.A2;
    // W1 = (A1.x, -A1.s) = (1, -t);  C12 = (A1* A2)_{1,i};  W2 = C01 C12 / |C01|^2
    const T c12r = A1.s * A2.s + A1.x * A2.x + A1.y * A2.y + A1.z * A2.z;
    const T c12i = A1.s * A2.x - A1.x * A2.s - (A1.y * A2.z - A1.z * A2.y);
    o.W1r = T(1); o.W1i = -t;
    const T in01 = T(1) / (T(1) + t * t);
    o.W2r = (c12r + t * c12i) * in01;
    o.W2i = (c12i - t * c12r) * in01;
    o.p[0] = V3<T>{T(1), T(0), T(0)};
    o.p[1] = V3<T>{A1.x, A1.y, A1.z};
    o.p[2] = V3<T>{A2.x, A2.y, A2.z};
    // p3 = vect((A1 i) A2*), A1 i = (-A1.x, A1.s, A1.z, -A1.y)
    {
      const Q<T> a{-A1.x, A1.s, A1.z, -A1.y};
      const T bs = A2.s, bx = -A2.x, by = -A2.y, bz = -A2.z;  // A2*
      o.p[3] = V3<T>{a.s * bx + a.x * bs + a.y * bz - a.z * by, a.s * by - a.x * bz + a.y * bs + a.z * bx,
                     a.s * bz + a.x * by - a.y * bx + a.z * bs};
    }
    {  // p4 = A2 i A2* (first column of the unnormalized rotation matrix)
      const T a0 = A2.s, a1 = A2.x, a2 = A2.y, a3 = A2.z;
      o.p[4] = V3<T>{a0 * a0 + a1 * a1 - a2 * a2 - a3 * a3, T(2) * (a1 * a2 + a0 * a3), T(2) * (a1 * a3 - a0 * a2)};
    }
    o.k = rho_degree(o.mu, r.si, r.ci);
    o.rho1 = in.di * (T(1) + o.mu * r.si / (T(o.k) * r.ci));
  }
}

}  // namespace rmdf_peer
