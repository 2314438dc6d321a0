// Annotation `enclosures` (the checker's side of the enclosures proofs/certificate.cpp writes): each
// must meet the checker's own enclosure of the true interpolant's value.  Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

/// The enclosures of the true interpolants (an annotation): each must meet the checker's own
/// enclosure of the value it names (a disjoint one is certainly wrong).
void check_enclosures(Seg& s, const Jv& v) {
    Reader& rd = s.rd;
    const std::string p = s.apath + ".enclosures";
    const Jv& arr = rd.array_of(v, p, s.curves.size());
    for (std::size_t n = 0; n < s.curves.size(); ++n) {
        const std::string q = p + "[" + std::to_string(n) + "]";
        const Jv& e = rd.object(arr.items[n], q, {"branch", "cos_beta", "sin_beta", "cos_phi1", "sin_phi1", "lambda", "mu", "rho1", "A", "W"});
        const int b = s.curves[n].branch - 'A';
        compare(rd, rd.member(e, q, "branch"), js(label(b)), q + ".branch");
        const Branch_facts& f = s.facts.branch[b];
        const Lazy a(s.curves[n].a);
        const Lazy K(Rational(s.k[b]));
        // the claimed [lo, hi] must hold the true value: proved when the checker's own enclosure lies
        // inside it, refuted when outside, at rising precision; where neither is decided (an end of the
        // claim within every enclosure, or no enclosure finite: a divisor below the precision), by the
        // exact signs of value - lo and hi - value (beyond the exact stage: cannot verify)
        auto meets = [&](const Jv& x, const Lazy& value, const std::string& field) {
            Rational lo, hi;
            rd.enclosure(x, field, lo, hi);
            if (lo == hi) {  // a point: the value is exactly lo (one exact zero test, no enclosure can show it)
                const Interval c = value.enclosure(precision::filter[1]);
                if ((Scalar_traits<Interval>::is_finite(c) && (hi < to_rational(lower(c)) || lo > to_rational(upper(c)))) ||
                    (lo == 0 ? value.sign() : (value - Lazy(lo)).sign()) != 0)  // (0: the node's own sign, often decided already)
                    rd.fail(field, "excludes the true value (a point; the checker encloses it in " + enclosure_text(c, 10) + ")");
                return;
            }
            for (std::size_t k = 1; k < std::size(precision::filter); ++k) {
                const Interval c = value.enclosure(precision::filter[k]);
                if (!Scalar_traits<Interval>::is_finite(c)) continue;
                const Rational cl = to_rational(lower(c)), cu = to_rational(upper(c));
                if (hi < cl || lo > cu) {
                    rd.fail(field, "excludes the true value (the checker encloses it in " + enclosure_text(c, 10) + ")");
                    return;
                }
                if (lo <= cl && cu <= hi) return;
            }
            if ((value - Lazy(lo)).sign() < 0 || (Lazy(hi) - value).sign() < 0) rd.fail(field, "excludes the true value (decided by exact signs)");
        };
        meets(rd.member(e, q, "cos_beta"), f.cos_beta, q + ".cos_beta");
        meets(rd.member(e, q, "sin_beta"), f.sin_beta, q + ".sin_beta");
        meets(rd.member(e, q, "cos_phi1"), f.cos_phi1, q + ".cos_phi1");
        meets(rd.member(e, q, "sin_phi1"), f.sin_phi1, q + ".sin_phi1");
        meets(rd.member(e, q, "lambda"), f.lambda, q + ".lambda");
        meets(rd.member(e, q, "mu"), f.mu * a, q + ".mu");
        meets(rd.member(e, q, "rho1"), s.facts.d_i * (K - f.q * a) / K, q + ".rho1");
        // A_j and W_j of the true interpolant times a^j (the balanced parametrization, docs/derivations.md, 5)
        const LQ a01(f.A[0].conj() * f.A[1]), a12(f.A[1].conj() * f.A[2]);
        const LQ p01 = LQ::complex(a01.w, a01.x), p12 = LQ::complex(a12.w, a12.x);
        const LQ W[3] = {LQ::complex(Lazy(1), Lazy()), p01 / norm2(f.A[0]), (p01 * p12) / norm2(p01)};
        const Jv& EA = rd.array_of(rd.member(e, q, "A"), q + ".A", 3);
        const Jv& EW = rd.array_of(rd.member(e, q, "W"), q + ".W", 3);
        Lazy aj(1);
        for (int j = 0; j < 3; ++j, aj = aj * a)
            for (int c = 0; c < 4; ++c) {
                const std::string jc = "[" + std::to_string(j) + "][" + std::to_string(c) + "]";
                meets(rd.array_of(EA.items[static_cast<std::size_t>(j)], q + ".A[" + std::to_string(j) + "]", 4).items[static_cast<std::size_t>(c)],
                      aj * f.A[j][c], q + ".A" + jc);
                meets(rd.array_of(EW.items[static_cast<std::size_t>(j)], q + ".W[" + std::to_string(j) + "]", 4).items[static_cast<std::size_t>(c)],
                      aj * W[j][c], q + ".W" + jc);
            }
    }
}

}  // namespace rmdf::verify_detail
