// The data-level re-derivation of `rmdf verify` (reports/rmdf/rederive.hpp).  Part of the
// trusted base: it is written from the paper's definitions, not from the certifier's forms.
#include "rmdf/verify/rederive.hpp"

#include "rmdf/input/exact_input.hpp"
#include "rmdf/exact/quadratic_tower.hpp"

#include <cmath>

namespace rmdf {

bool Rederived::hypotheses() const {
    switch (proposition()) {
        case 1: return of_dot_f * of_dot_g * j2_dot_vf <= 0 && k2vf_minus_cos >= 0;  // (41)
        case 3: return k2vf_minus_cos > 0;                                         // (52)
        default: return !v_f_equals_k2;                                            // Proposition 4
    }
}

namespace {

using V = Vec3<Tnum>;
Tnum dotp(const V& a, const V& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V crossp(const V& a, const V& b) { return V(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
V scaled(const Tnum& s, const V& a) { return V(s * a.x, s * a.y, s * a.z); }
V plus(const V& a, const V& b) { return V(a.x + b.x, a.y + b.y, a.z + b.z); }
V minus(const V& a, const V& b) { return V(a.x - b.x, a.y - b.y, a.z - b.z); }
V unit(const V& a) { return scaled(Tnum(1) / dotp(a, a).sqrt(), a); }

/// The frames completed as `rmdf` documents it (o = p/|p|, u' the unit part of u orthogonal to
/// o, v' = o x u'), the data in the standard frame, and the paper's quantities.
struct Standard {
    V o_f, v_f, f, g, n2, j2, k2;
    Tnum delta, s_over_c;
};

/// Lemma 1's five vectors for beta with (cos, sin) proportional to (x, s), in intervals.
bool lemma_1_holds(const Standard& st, const Tnum& x, const Tnum& s) {
    const Interval_precision prec(40);
    using Tr = Scalar_traits<Interval>;
    auto enc = [](const Tnum& t) { return t.enclosure(); };
    const Vec3<Interval> n2(enc(st.n2.x), enc(st.n2.y), enc(st.n2.z)), i(Interval(1), Interval(0), Interval(0));
    const Vec3<Interval> g(enc(st.g.x), enc(st.g.y), enc(st.g.z));
    const Interval X = enc(x), S = enc(s);
    const Interval r = Tr::sqrt(X * X + S * S);
    const Vec3<Interval> w = (X / r) * n2 + (S / r) * cross(n2, i);  // (22)
    const Interval wn = norm(w);
    const Vec3<Interval> m1 = w + wn * i;
    const Vec3<Interval> n1 = m1 / norm(m1);  // (24)
    const Interval sw = Tr::sqrt(wn);
    const Vec3<Interval> w1 = sw * n1, w2 = sw * cross(n1, i);  // (26)
    for (const Interval& q : {norm2(w), norm2(cross(w, i)), norm2(w1), norm2(w2), norm2(cross(g, cross(w1, w2)))})
        if (!Tr::sign(q).certainly_positive()) return false;
    return true;
}

/// max(2, floor(q) + 1), exactly: a bracket lo <= q < hi from an enclosure, then bisection by exact signs.
mpz_class least_integer_above(const Tnum& q) {
    auto above = [&](const mpz_class& n) { return (Tnum(Rational(n)) - q).sign() > 0; };  // n > q
    if (above(2)) return 2;
    const Interval_precision prec(60);
    const Interval e = q.enclosure();
    mpz_class lo, hi;
    mpfr_get_z(lo.get_mpz_t(), &e.backend().data()->left, MPFR_RNDD);
    mpfr_get_z(hi.get_mpz_t(), &e.backend().data()->right, MPFR_RNDU);
    hi += 1;
    while (above(lo)) lo -= (hi - lo);   // (the enclosure is rigorous: these never run; kept as a guard)
    while (!above(hi)) hi += (hi - lo);
    while (hi - lo > 1) {  // lo <= q < hi
        const mpz_class mid = (lo + hi) / 2;
        (above(mid) ? hi : lo) = mid;
    }
    return hi;
}

}  // namespace

Rederived rederive(const Segment_input& in, const mpq_class (&a)[2]) {
    Rederived r;
    try {
        Tower tower;
        const Tower::Scope scope(tower);
        const Segment<Tnum> s = evaluate_tower(in);
        const V P = s.p_i, Q = s.p_f, t = s.t_i;
        // the data claim: o_f = +-o_i iff p_i x p_f = 0; c_i > 0 iff t_i x p_i != 0
        const V pq = crossp(P, Q);
        const bool parallel = dotp(pq, pq).sign() == 0;
        r.o_f_equals_o_i = parallel && dotp(P, Q).sign() > 0;
        r.o_f_equals_minus_o_i = parallel && dotp(P, Q).sign() < 0;
        const V tp = crossp(t, P);
        r.c_i_sign = dotp(tp, tp).sign();
        if (r.o_f_equals_o_i || r.c_i_sign <= 0) {
            r.decided = true;
            return r;
        }
        // step 1: the completed frames, and the data in the standard frame x -> (x.o_i, -x.u_i, -x.v_i)
        const V oi = unit(P), ui = unit(minus(s.u_i, scaled(dotp(s.u_i, oi), oi))), vi = crossp(oi, ui);
        const V of = unit(Q), uf = unit(minus(s.u_f, scaled(dotp(s.u_f, of), of))), vf = crossp(of, uf);
        auto std_frame = [&](const V& x) { return V(dotp(x, oi), -dotp(x, ui), -dotp(x, vi)); };
        Standard st;
        st.o_f = std_frame(of);
        st.v_f = std_frame(vf);
        const V ts = std_frame(t);
        const V i(Tnum(1), Tnum(0), Tnum(0)), j(Tnum(0), Tnum(1), Tnum(0)), k(Tnum(0), Tnum(0), Tnum(1));
        // (3), (15)
        st.f = unit(V(Tnum(0), ts.y, ts.z));
        st.g = crossp(i, st.f);
        st.s_over_c = ts.x / dotp(V(Tnum(0), ts.y, ts.z), V(Tnum(0), ts.y, ts.z)).sqrt();
        // (19) (o_f = -i: n2 = j), (38), (39), (40)
        st.n2 = r.o_f_equals_minus_o_i ? j : unit(plus(st.o_f, i));
        st.j2 = minus(scaled(Tnum(2) * dotp(j, st.n2), st.n2), j);
        st.k2 = minus(scaled(Tnum(2) * dotp(k, st.n2), st.n2), k);
        st.delta = dotp(st.n2, i);
        const Tnum cos_2eta_hat = Tnum(2) * st.delta * st.delta - Tnum(1);
        r.of_dot_f = dotp(st.o_f, st.f).sign();
        r.of_dot_g = dotp(st.o_f, st.g).sign();
        const Tnum S = -dotp(st.j2, st.v_f), C = dotp(st.k2, st.v_f);  // (49): (sin 2eta, cos 2eta)
        r.j2_dot_vf = (-S).sign();
        r.k2vf_minus_cos = (C - cos_2eta_hat).sign();
        const V d = minus(st.v_f, st.k2);
        r.v_f_equals_k2 = dotp(d, d).sign() == 0;
        // eta_A in [0, pi): cos eta_A = sign(S) sqrt((1 + C)/2), sin eta_A = sqrt((1 - C)/2)
        Tnum ce = ((Tnum(1) + C) / Tnum(2)).sqrt();
        const Tnum se = ((Tnum(1) - C) / Tnum(2)).sqrt();
        if (S.sign() < 0) ce = -ce;
        for (int b = 0; b < 2; ++b) {
            const Tnum c_eta = b == 0 ? ce : -ce, s_eta = b == 0 ? se : -se;
            // beta = arg(e^{i eta} - delta): (cos, sin) proportional to (x, s_eta)
            const Tnum x = c_eta - st.delta;
            const V w = plus(scaled(x, st.n2), scaled(s_eta, crossp(st.n2, i)));  // (22), times |e^{i eta} - delta|
            const Tnum wf = dotp(w, st.f);
            r.admissible[b] = wf.sign();  // (35) (and its footnote for o_f = -i)
            if (r.admissible[b] <= 0) continue;
            r.lemma_1[b] = lemma_1_holds(st, x, s_eta);
            // the least k >= 2 with k > q = -mu s_i / c_i, mu = 4 (|w| - w . i) / (w . f_i) (times a)
            const Tnum q = -Tnum(4) * (dotp(w, w).sqrt() - w.x) / wf * st.s_over_c * Tnum(a[b]);
            r.k[b] = least_integer_above(q);
        }
        r.decided = true;
    } catch (const Tower_limit& e) {
        r.why = std::string("the data need ") + e.what() + " (the checker's exact tower holds " +
                std::to_string(Tower::max_generators) + ")";
    }
    return r;
}

}  // namespace rmdf
