// Step 4 of the pipeline: the emitted exact curve of each certified interpolant (docs/derivations.md, 7),
// rounded so that it interpolates.
//
// For a rounding of b bits:
//  - the rotation q to the user's frame: rational, from the enclosure of R (Shepperd), or pinned
//    to the end of the previous curve (splines);
//  - A0 = i; A1 rounded, its i-component set to a exactly ((28): vect(A1) . i = 1 for the paper's
//    parametrization, a for the balanced one) and its (j, k) part projected on the direction
//    (0, t_y, t_z) of the initial tangent t in the curve's own standard frame (R(q)^-1 t_i), so
//    that o'(0) = 4 (0, y, z) (43) is exactly parallel to f_i and (27)-(28) hold exactly;
//    vect(A2) := A1 i A1* (12) with scal(A2) rounded; W by the formulas after (14), exactly
//    (t itself is rounded to b bits, so that the numbers stay short);
//  - rho (44)-(47): rho_0 = d_i, rho_f = d_f rounded (or rho_0 pinned), k the certified least
//    degree, and rho_1 from (46) with the curve's own mu s_i / c_i = 4 lambda t_x (lambda the
//    factor of the projection), so that rho'(0) = 4 rho_0 lambda t is exactly parallel to t_i.
// The misses of the end data are then bounded (intervals); while one exceeds the threshold, or
// rho_1 is not positive, the rounding is refined (b doubles) from a construction at higher
// precision.  A curve that still misses is returned as it is (its interpolation claim says so).
#include <cmath>
#include <optional>

#include "rmdf/exact/precision.hpp"
#include "rmdf/exact/decimal.hpp"
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

namespace {

/// x rounded to a rational of `bits` significant bits (the midpoint of the enclosure).
Rational round_bits(const Interval& x, int bits) {
    const Mpfr mid(boost::multiprecision::median(x));
    mpfr_t m;
    mpfr_init2(m, bits);
    mpfr_set(m, mid.backend().data(), MPFR_RNDN);
    Rational q;
    mpfr_get_q(q.get_mpq_t(), m);
    mpfr_clear(m);
    return q;
}

/// The rotation to the user's frame from the enclosure of R (Shepperd's table).
QR rotation_of(const Mat3<Interval>& R, int bits) {
    using Tr = Scalar_traits<Interval>;
    if (bits <= 53) {
        double M[3][3];
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) M[r][c] = Tr::to_double(R.row[r][c]);
        return rotation_quaternion(M);
    }
    Rational M[3][3];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) M[r][c] = round_bits(R.row[r][c], bits);
    return rotation_quaternion(M);
}

/// The initial tangent in the frame of q, rounded to `bits` (so that the emitted numbers stay
/// short however long the input's are, e.g. a spline segment's exact initial direction).
VR tangent_in_frame(const Prepared<Interval>& p, const QR& q, int bits) {
    const Vec3<Interval> t = p.R * p.data.t_i;  // the user's t_i
    // R(q)^-1 t = R(q*) t in intervals, the columns of R(q*) exact (formed over Z)
    VR col[3];
    rotation_columns(q.conj(), col);
    Vec3<Interval> out;
    for (int c = 0; c < 3; ++c) out = out + Vec3<Interval>(enclose(col[c].x), enclose(col[c].y), enclose(col[c].z)) * t[c];
    return VR(round_bits(out.x, bits), round_bits(out.y, bits), round_bits(out.z, bits));
}

/// The emitted curve of solution s at `bits`; false when the rounding leaves rho_1 <= 0 or
/// o'(0) against t_i (the rounding is then too coarse).
bool round_curve(const Solution<Interval>& s, const Prepared<Interval>& p, int bits, const Rational_curve* pin, Rational_curve& c) {
    c = Rational_curve();
    c.label = s.label;
    c.parametrization = s.parametrization;
    c.a = s.a_exponent >= 0 ? Rational(mpz_class(1) << s.a_exponent) : Rational(1, mpz_class(1) << -s.a_exponent);
    if (pin) {
        pin_to_end_of(c, *pin);
    } else {
        c.q = rotation_of(p.R, bits);
        c.rho.rho0 = round_bits(p.data.d_i, bits);
    }
    const VR t = tangent_in_frame(p, c.q, bits);
    c.A[0] = QR(0, 1, 0, 0);
    QR A1(round_bits(s.A[1].w, bits), c.a, round_bits(s.A[1].y, bits), round_bits(s.A[1].z, bits));
    const Rational t2 = t.y * t.y + t.z * t.z;
    if (t2 == 0) return false;
    // (0, y, z) projected on (0, t_y, t_z), the factor rounded to `bits` as well: A1's (j, k) part is then
    // a product of two short dyadic numbers (no denominator t_y^2 + t_z^2 to carry through every
    // exact check), still exactly parallel to the rounded t (the projection's error is of the rounding's size)
    const Rational lambda = round_to_bits(Rational((A1.y * t.y + A1.z * t.z) / t2), bits);
    if (lambda <= 0) return false;
    A1.y = lambda * t.y;
    A1.z = lambda * t.z;
    c.A[1] = A1;
    // (12) with A0 = i: A1 i A1* = vect(A2 i A0*) = vect(A2)  (docs/derivations.md, 1)
    const VR v = sandwich_i(A1);
    c.A[2] = QR(round_bits(s.A[2].w, bits), v.x, v.y, v.z);
    rmdf_W(c.A, c.W);
    c.rho.k = s.rho.k;
    c.rho.rhof = round_bits(p.data.d_f, bits);
    // (46) with the curve's own o'(0) = 4 lambda (0, t_y, t_z): rho'(0) = 4 rho_0 lambda t
    c.rho.rho1 = c.rho.rho0 * (1 + 4 * lambda * t.x / Rational(c.rho.k));
    return c.rho.rho1 > 0;
}

/// How many correct bits the enclosures of what is rounded carry: -log2 of the largest width of
/// A1, scal(A2), d_i, d_f and R relative to the size of the quantity (A1 and A2 by their norms).
double enclosure_bits(const Solution<Interval>& s, const Prepared<Interval>& p) {
    using Tr = Scalar_traits<Interval>;
    double rel = 0;
    auto widen = [&](const Interval& x, double scale) { rel = std::max(rel, width(x) / std::max(scale, 1e-300)); };
    const double a1 = std::sqrt(Tr::to_double(norm2(s.A[1]))), a2 = std::sqrt(Tr::to_double(norm2(s.A[2])));
    for (int k = 0; k < 4; ++k) widen(s.A[1][k], a1);
    widen(s.A[2].w, a2);
    widen(p.data.d_i, Tr::to_double(p.data.d_i));
    widen(p.data.d_f, Tr::to_double(p.data.d_f));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) widen(p.R.row[r][c], 1);
    return rel > 0 ? -std::log2(rel) : 1e9;
}

}  // namespace

std::vector<Rational_curve> emit_curves(const Certified_construction& cc, const Segment_input& in, const Certify_options& opt, nlohmann::json* stages,
                                        std::vector<End_jets>* ends) {
    std::vector<Rational_curve> out;
    if (ends) ends->clear();
    bool all_jets = true;  // (a curve whose rounding failed has none: then the caller evaluates them)
    for (int n = 0; n < cc.c.count; ++n) {
        const Interval_precision prec0(cc.digits10);
        std::optional<Certified_construction> finer;  // a construction at higher precision, when the rounding needs it
                                                      // (made only then: an empty one costs a tenth of the emission)
        const Certified_construction* src = &cc;
        Rational_curve c;
        End_jets jets;
        bool have_jets = false;
        for (int bits = 40;; bits *= 2) {  // (40 bits: misses near 1e-12, well inside 1e-9; shorter numbers for every exact check)
            // the enclosures must carry 8 bits beyond the rounding, so that the emitted curve is a faithful rounding
            // of the true interpolant (near o_f = -i an enclosure loses many digits to the bisector n2)
            unsigned digits = src->digits10;
            while (enclosure_bits(src->c.solution[n], src->p) < bits + 8 && digits < precision::minimum_last) {
                digits = std::max(precision::next(digits), static_cast<unsigned>(bits / 3.3) + 6);
                finer = certified_construction_at(in, opt, cc.c.log, digits);
                if (!finer->decided || finer->c.count != cc.c.count) break;  // (cannot happen: every decision is known)
                src = &*finer;
            }
            const Interval_precision prec(src->digits10);
            const bool ok = round_curve(src->c.solution[n], src->p, bits, opt.pin_start, c);
            bool within = ok;
            have_jets = ok;
            if (ok) {
                jets = end_jets(c);
                jets.misses = interpolation_misses(jets, src->p);
                jets.enclosed = true;
                // (the interval misses scale by the larger distance as their doubles compare it, the exact ones by its
                // exact sign: the same distance only where the two agree)
                using TrI = Scalar_traits<Interval>;
                const Uncertain_sign larger = TrI::sign(src->p.initial.d - src->p.final_.d);
                const bool by_double = TrI::to_double(src->p.initial.d) > TrI::to_double(src->p.final_.d);
                jets.scale_decided = larger.is_certain() && larger.value() != 0 && (larger.value() > 0) == by_double;
                for (const Interval& m : jets.misses) within = within && upper(m).convert_to<double>() <= format::interpolation_threshold().get_d();
            }
            if (stages && bits > 53)
                stages->push_back({{"stage", "emission"},
                                   {"branch", std::string(1, c.label)},
                                   {"bits", bits},
                                   {"digits", src->digits10},
                                   {"result", within ? "interpolates" : "refined"}});
            if (within || bits >= 4096) break;
        }
        all_jets = all_jets && have_jets;
        if (ends) ends->push_back(std::move(jets));
        out.push_back(c);
    }
    if (ends && !all_jets) ends->clear();
    return out;
}

void pin_to_end_of(Rational_curve& c, const Rational_curve& prev) {
    // the frame of prev at t = 1 is R(q B(1)) applied to (i, j, k); the frame of c at t = 0
    // is R(q' B'(0)) = R(q' i): so q' = q B(1) i^-1 = -q B(1) i (any nonzero multiple will do)
    const QR B1 = prev.A[2] * prev.W[2].conj();
    QR q = -(prev.q * B1 * QR(0, 1, 0, 0));
    // scale to a primitive integer quaternion (the same rotation, smaller numbers)
    mpz_class l = 1, g = 0;
    for (int k = 0; k < 4; ++k) l = lcm(l, mpz_class(q[k].get_den()));
    for (int k = 0; k < 4; ++k) g = gcd(g, mpz_class(Rational(q[k] * l).get_num()));
    for (int k = 0; k < 4; ++k) q[k] = q[k] * l / g;
    c.q = q;
    c.rho.rho0 = prev.rho.value1();
}

}  // namespace rmdf
