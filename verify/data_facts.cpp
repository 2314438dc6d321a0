// The data-level facts of a segment, derived from the paper's definitions (data_facts.hpp).
// Part of the checker's trusted base.
#include "rmdf/verify/data_facts.hpp"

#include "rmdf/exact/decimal.hpp"
#include "rmdf/input/exact_input.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

bool Data_facts::hypotheses() const { return cases().hypotheses(); }

LV Data_facts::to_standard(const LV& x) const { return LV(dot(x, o_i), -dot(x, u_i), -dot(x, v_i)); }
LV Data_facts::to_user(const LV& x) const { return x.x * o_i - x.y * u_i - x.z * v_i; }

namespace {

LV unit(const LV& a) { return a / norm(a); }

/// The tool's own checks of one frame (p, u, v) against the tolerance (docs/commands.md); "" when
/// it passes.  The defects are recorded either way.
std::string check_frame(const LV& p, const LV& u, const LV& v, const std::string& end, const Rational& tol, std::array<Lazy, 8>& d, LV& o, LV& uc,
                        LV& vc) {
    const std::string fp = "p_" + end, fu = "u_" + end, fv = "v_" + end;
    if (norm2(p).sign() == 0) return fp + ": zero vector (the distance |p| must be positive)";
    if (norm2(u).sign() == 0) return fu + ": zero vector";
    if (norm2(v).sign() == 0) return fv + ": zero vector";
    o = unit(p);
    const Lazy h = dot(cross(u, v), o);
    d = {norm2(u) - Lazy(1), norm2(v) - Lazy(1), dot(u, v), dot(u, o), dot(v, o), h - Lazy(1), Lazy(), Lazy()};
    const LV up = u - dot(u, o) * o;
    if (norm2(up).sign() == 0) return fu + ": parallel to o = p/|p|";
    uc = unit(up);
    vc = cross(o, uc);
    d[6] = norm(uc - u);
    d[7] = norm(vc - v);
    if (h.sign() < 0) return fu + ", " + fv + ": the frame (p/|p|, u, v) is left-handed: u x v must equal o = p/|p|";
    const Lazy t(tol);
    const char* what[6] = {"not a unit vector: |u|^2 - 1",       "not a unit vector: |v|^2 - 1",       "not orthogonal: u . v",
                           "not orthogonal to o = p/|p|: u . o", "not orthogonal to o = p/|p|: v . o", "(u x v) . o - 1"};
    const std::string field[6] = {fu, fv, fu + ", " + fv, fu, fv, fu + ", " + fv};
    for (int k = 0; k < 6; ++k)
        if ((Scalar_traits<Lazy>::abs(d[static_cast<std::size_t>(k)]) - t).sign() > 0)
            return field[k] + ": " + what[k] + " = " + decimal_text(d[static_cast<std::size_t>(k)], 3, Rounding::away) + " exceeds the tolerance " +
                   decimal_text(tol, 3, Rounding::up);
    return "";
}

/// The true interpolant of an admissible branch (section 4): n1, w1, w2 (24), (26), lambda (33),
/// phi1 (32), A (18), (23) and mu (34), in the paper's parametrization.
void true_interpolant(const Data_facts& s, const LV& w, Branch_facts& b) {
    const LV i = LV::i();
    const Lazy wn = norm(w);
    const LV n1 = unit(w + wn * i);  // (24)
    const Lazy sw = wn.sqrt();
    const LV w1 = sw * n1, w2 = sw * cross(n1, i);  // (26)
    const Lazy w1i = w1.x, w1g = dot(w1, s.g), w2g = dot(w2, s.g);
    const Lazy X = (w1g * w1g + w2g * w2g) / (w1i * w1i * w2g * w2g);  // sqrt(lambda), (33)
    b.lambda = X * X;
    const Lazy lq = X.sqrt();           // lambda^(1/4)
    b.cos_phi1 = Lazy(1) / (lq * w1i);  // (32), phi0 = 0
    b.sin_phi1 = -w1g / (lq * w2g * w1i);
    b.A[0] = LQ::pure(i);  // (18)
    b.A[2] = X * (LQ::pure(s.n2) * LQ::complex(b.cos_beta, b.sin_beta));
    b.A[1] = lq * (LQ::pure(w1) * LQ::complex(b.cos_phi1, b.sin_phi1));  // (23)
    b.mu = Lazy(4) * dot(cross(w1, w2), i) / (w1i * w2g);                // (34)
    const LV gw = cross(s.g, cross(w1, w2));
    b.lemma_1 = {norm2(w).sign(), norm2(cross(w, i)).sign(), norm2(w1).sign(), norm2(w2).sign(), norm2(gw).sign()};
}

/// eta (49), beta (51) in closed form, w (22), (35), and for an admissible beta the rest.
void branches(Data_facts& s, const LV& v_f_std) {
    const LV i = LV::i(), j = LV::j(), k = LV::k();
    const LV j2 = Lazy(2) * dot(j, s.n2) * s.n2 - j, k2 = Lazy(2) * dot(k, s.n2) * s.n2 - k;  // (38)
    const Lazy delta = s.n2.x;                                                                // (39): n0 = i
    const Lazy cos_2eta_hat = Lazy(2) * delta * delta - Lazy(1);                              // (40)
    const Lazy S = -dot(j2, v_f_std), C = dot(k2, v_f_std);                                   // (49): (sin 2eta, cos 2eta)
    s.j2_dot_vf = (-S).sign();
    s.S_sign = S.sign();
    s.k2vf_minus_cos = (C - cos_2eta_hat).sign();
    s.v_f_equals_k2 = norm2(v_f_std - k2).sign() == 0;
    // eta_A in [0, pi): cos eta_A = sign(S) sqrt((1 + C)/2) (>= 0 when S = 0), sin eta_A = sqrt((1 - C)/2)
    Lazy ce = ((Lazy(1) + C) / Lazy(2)).sqrt();
    const Lazy se = ((Lazy(1) - C) / Lazy(2)).sqrt();
    if (s.S_sign < 0) ce = -ce;
    for (int b = 0; b < 2; ++b) {
        Branch_facts& B = s.branch[b];
        const Lazy c_eta = b == 0 ? ce : -ce, s_eta = b == 0 ? se : -se;  // eta_B = eta_A - pi
        // beta = arg(e^{i eta} - delta) (the closed form of (51)): (cos, sin) proportional to (x, s_eta)
        const Lazy x = c_eta - delta, r = (x * x + s_eta * s_eta).sqrt();
        B.cos_beta = x / r;
        B.sin_beta = s_eta / r;
        B.w = B.cos_beta * s.n2 + B.sin_beta * cross(s.n2, i);  // (22)
        const LV& w = B.w;
        B.admissible = dot(w, s.f).sign();  // (35) (and its footnote at o_f = -i)
        if (B.admissible <= 0) continue;
        true_interpolant(s, w, B);
        // (46): rho_1 > 0 iff k > q with q = -mu s_i / c_i, mu = 4 (|w| - w . i) / (w . f_i) (docs/derivations.md)
        B.q = -Lazy(4) * (norm(w) - w.x) / dot(w, s.f) * s.s_over_c;
    }
}

}  // namespace

Data_facts derive_data_facts(const Segment_input& in, const Rational& tolerance) {
    Data_facts s;
    for (int n = 0; n < 7; ++n)
        for (const Expr& e : in.field(n)) s.rational_input = s.rational_input && e.is_rational();
    const Segment<Lazy> x = evaluate_lazy(in);
    s.p_i = x.p_i;
    s.p_f = x.p_f;
    // the tool's checks of the input (docs/commands.md): the frames, then t_i
    s.invalid = check_frame(x.p_i, x.u_i, x.v_i, "i", tolerance, s.defect[0], s.o_i, s.u_i, s.v_i);
    if (s.invalid.empty()) s.invalid = check_frame(x.p_f, x.u_f, x.v_f, "f", tolerance, s.defect[1], s.o_f, s.u_f, s.v_f);
    if (!s.invalid.empty()) return s;
    if (norm2(x.t_i).sign() == 0) {
        s.invalid = "t_i: zero vector";
        return s;
    }
    // the data claim: o_f = +-o_i iff p_i x p_f = 0; c_i > 0 iff t_i x p_i != 0
    const LV pq = cross(x.p_i, x.p_f);
    const bool parallel = norm2(pq).sign() == 0;
    const int side = dot(x.p_i, x.p_f).sign();
    s.o_f_equals_o_i = parallel && side > 0;
    s.o_f_equals_minus_o_i = parallel && side < 0;
    s.c_i_sign = norm2(cross(x.t_i, x.p_i)).sign();
    // c_i = |t x o_i| / |t| must be at least the tolerance (the reader's check "parallel to o_i")
    if ((norm(cross(x.t_i, s.o_i)) / norm(x.t_i) - Lazy(tolerance)).sign() < 0) {
        s.invalid = "t_i: parallel to o_i (c_i in (3) must be at least the tolerance " + decimal_text(tolerance, 3, Rounding::up) + ")";
        return s;
    }
    s.d_i = norm(x.p_i);
    s.d_f = norm(x.p_f);
    s.t_unit = unit(x.t_i);
    if (s.o_f_equals_o_i || s.c_i_sign <= 0) return s;
    // step 1: the standard frame; (3), (15)
    const LV of = s.to_standard(s.o_f), vf = s.to_standard(s.v_f), ts = s.to_standard(x.t_i);
    const LV tp(Lazy(), ts.y, ts.z);
    s.f = unit(tp);
    s.g = cross(LV::i(), s.f);
    s.s_over_c = ts.x / norm(tp);
    s.of_dot_f = dot(of, s.f).sign();
    s.of_dot_g = dot(of, s.g).sign();
    // (19): n2 = (o_f + i)/|o_f + i|, or j at o_f = -i
    s.n2 = s.o_f_equals_minus_o_i ? LV::j() : unit(of + LV::i());
    branches(s, vf);
    return s;
}

bool power_of_two(const Rational& a) {
    if (a <= 0) return false;
    const mpz_class& n = a.get_num();
    const mpz_class& d = a.get_den();
    auto pow2 = [](const mpz_class& x) { return x > 0 && mpz_popcount(x.get_mpz_t()) == 1 && mpz_sizeinbase(x.get_mpz_t(), 2) <= 4097; };
    return (d == 1 && pow2(n)) || (n == 1 && pow2(d));
}

bool balances(const Branch_facts& b, const Rational& a) {
    const Lazy s0 = end_speed2(b.A, 0), s1 = end_speed2(b.A, 1);
    const Lazy a4 = Lazy(a * a * a * a), lim = Lazy(format::balance_limit2());
    // speeds under t -> a t / ((1 - t) + a t): |o'(0)| a, |o'(1)| / a; ratio^2 = s1 / (s0 a^4)
    const Lazy r = s1 / (s0 * a4);
    return (r - lim).sign() <= 0 && (Lazy(1) - r * lim).sign() <= 0;
}

mpz_class emitted_at_half(const Branch_facts& b, const Rational& a, long max_degree) {
    const Rational half = a / 2;
    if (max_degree <= 0 || !power_of_two(half) || !balances(b, half)) return 0;
    const mpz_class k = least_degree_above(b.q * Lazy(half));
    return k <= max_degree ? k : mpz_class(0);
}

True_match match_true_interpolant(const Data_facts& facts, int b, const Rational& g_speed2_0, const std::vector<std::array<LV, 3>>& g_frames,
                                  const mpz_class& g_k, const std::vector<Rational>& g_rho, const Rational& threshold) {
    True_match m;
    const Branch_facts& B = facts.branch[b];
    const LQ(&A)[3] = B.A;
    // W of the true A, by the formulas after (14): W0 = 1, W1 = (A0* A1)_{1,i} / |A0|^2, W2 = (A0* A1)_{1,i} (A1* A2)_{1,i} / |(A0* A1)_{1,i}|^2
    const LQ a01 = part_1i(A[0].conj() * A[1]), a12 = part_1i(A[1].conj() * A[2]);
    const LQ W[3] = {LQ(Lazy(1), Lazy(0), Lazy(0), Lazy(0)), a01 / norm2(A[0]), (a01 * a12) / norm2(a01)};
    m.a2 = g_speed2_0 == 0 ? Lazy(0) : Lazy(g_speed2_0) / end_speed2(A, 0);
    if (g_speed2_0 == 0) return m;
    const Lazy big(Rational(mpz_class(1) << max_moebius_log2));
    if ((m.a2 - big).sign() > 0 || (m.a2 * big - Lazy(1)).sign() < 0) {
        m.beyond = true;
        return m;
    }
    const Lazy a = m.a2.sqrt(), thr2(threshold * threshold);
    const LV e[3] = {LV::i(), LV::j(), LV::k()};
    m.frames = g_frames.size() == 65;
    for (int j = 0; j <= 64 && m.frames; ++j) {
        const Lazy t(Rational(j, 64)), s = a * t / ((Lazy(1) - t) + a * t), u = Lazy(1) - s;
        auto at = [&](const LQ(&C)[3]) {
            LQ x;
            for (int c = 0; c < 4; ++c) x[c] = u * u * C[0][c] + Lazy(2) * u * s * C[1][c] + s * s * C[2][c];
            return x;
        };
        const LQ Bs = at(A) * at(W).conj();
        const Lazy n = norm2(Bs);
        for (int k = 0; k < 3 && m.frames; ++k) {
            const LV f = facts.to_user(sandwich(Bs, e[k]) / n);
            m.frames = (norm2(g_frames[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)] - f) - thr2).sign() <= 0;
        }
    }
    const mpz_class k = least_degree_above(a * B.q);
    const Lazy K{Rational(k)}, rho1 = facts.d_i * (Lazy(1) - a * B.q / K);
    // (each coefficient within threshold of its own size, at least the nearer key's distance)
    const Lazy near = (facts.d_i - facts.d_f).sign() <= 0 ? facts.d_i : facts.d_f, near2 = near * near;
    auto within = [&](const Lazy& d, const Lazy& c) {
        const Lazy c2 = c * c;
        return (d * d - thr2 * ((c2 - near2).sign() >= 0 ? c2 : near2)).sign() <= 0;
    };
    if (g_rho.empty() || g_k < 2) {
        m.rho = false;
    } else if (g_k == k) {
        m.rho = true;
        for (std::size_t j = 0; j < g_rho.size() && m.rho; ++j) {
            const Lazy c = j == 0 ? facts.d_i : j == 1 ? rho1 : facts.d_f;
            m.rho = within(Lazy(g_rho[j]) - c, c);
        }
    } else if (m.frames) {
        // rho as a function, not as a list: g's rho of another degree (a Bernstein list written in a higher
        // degree, as an exporter of uniform degree writes it, is the same polynomial) is compared with the
        // true rho in the degree n = max(k, g's), each elevated to it: the true rho = d_f + (d_i - d_f) B_0^k +
        // (rho_1 - d_f) B_1^k, whose coefficients in degree n are d_f + (d_i - d_f) C(n-k, j)/C(n, j) +
        // (rho_1 - d_f) k C(n-k, j-1)/C(n, j); g's by B_i^m = sum_j C(m, i) C(n-m, j-i)/C(n, j) B_j^n
        const mpz_class n = std::max(k, g_k);
        if (n > max_rho_elevation_degree || (g_k < n && (n + 1) * (g_k + 1) > max_rho_elevation_work)) {
            m.beyond = true;  // (not compared: the claim is undecided)
            return m;
        }
        const unsigned long N = n.get_ui(), kt = k.get_ui(), kg = g_k.get_ui();
        // g's coefficients in its own degree (the compact form: rho_0, rho_1, then rho_f)
        std::vector<Rational> G = g_rho;
        if (G.size() != kg + 1) {
            G.assign(kg + 1, g_rho.back());
            G[0] = g_rho[0], G[1] = g_rho[1];
        }
        auto bin = [](unsigned long a_, unsigned long b_) {
            mpz_class c;
            mpz_bin_uiui(c.get_mpz_t(), a_, b_);
            return c;
        };
        m.rho = true;
        for (unsigned long j = 0; j <= N && m.rho; ++j) {
            const mpz_class cnj = bin(N, j);
            Rational gj = 0;
            for (unsigned long i = (j + kg > N ? j + kg - N : 0); i <= std::min(j, kg); ++i)
                gj += G[i] * Rational(bin(kg, i) * bin(N - kg, j - i), cnj);
            gj.canonicalize();
            Rational b0 = j <= N - kt ? Rational(bin(N - kt, j), cnj) : Rational(0);
            Rational b1 = j >= 1 && j - 1 <= N - kt ? Rational(bin(N - kt, j - 1) * kt, cnj) : Rational(0);
            b0.canonicalize();
            b1.canonicalize();
            const Lazy c = facts.d_f + (facts.d_i - facts.d_f) * Lazy(b0) + (rho1 - facts.d_f) * Lazy(b1);
            m.rho = within(Lazy(gj) - c, c);
        }
    }
    m.matches = m.frames && m.rho;
    return m;
}

Frame_turn turn_toward(const LV& u_i, const LV& u0, const LV& v0) {
    Frame_turn t;
    const Lazy zr = dot(u_i, u0), zi = dot(u_i, v0), z2 = zr * zr + zi * zi;
    if (z2.sign() == 0) return t;
    const Lazy z = z2.sqrt();
    t.on = true;
    t.c = zr / z;
    t.s = zi / z;
    return t;
}

}  // namespace rmdf
