// Step 4 of the pipeline: the emitted exact curve of each certified interpolant (MATH-NOTES 4).
#include "rmdf/certify.hpp"

namespace rmdf {

std::vector<Rational_curve> emit_curves(const Certified_construction& cc, const Rational_curve* pin_start) {
    using Tr = Scalar_traits<Interval>;
    double M[3][3];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) M[r][c] = Tr::to_double(cc.p.R.row[r][c]);
    const QR q = rotation_quaternion(M);
    std::vector<Rational_curve> out;
    for (int n = 0; n < cc.c.count; ++n) {
        const Solution<Interval>& s = cc.c.solution[n];
        const double A1[4] = {Tr::to_double(s.A[1].w), Tr::to_double(s.A[1].x), Tr::to_double(s.A[1].y), Tr::to_double(s.A[1].z)};
        std::vector<double> rho;
        for (int j = 0; j <= s.rho.k; ++j) rho.push_back(Tr::to_double(s.rho.coefficient(j)));
        out.push_back(make_rational_curve(s.label, A1, Tr::to_double(s.A[2].w), rho, q));
        if (pin_start) pin_to_end_of(out.back(), *pin_start);
    }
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
    c.rho[0] = prev.rho.back();
}

}  // namespace rmdf
