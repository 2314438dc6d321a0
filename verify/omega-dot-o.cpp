// Claim `omega-dot-o` (the checker's side of proofs/omega-dot-o.cpp): the frame (13) of each curve is
// rotation-minimizing, (B* B')_i the zero polynomial; else a certified bound of sup |u' . v|.
// Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

Jv omega_dot_o_claim(const std::vector<Curve>& curves, bool audit, const Curve_notes& notes) {
    Jv rm = Jv::array();
    bool rm_ok = true;
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const Curve& c = curves[n];
        const bool rm_zero = rm_identity_holds(c.A, c.W);
        rm_ok = rm_ok && rm_zero;
        if (!rm_zero) notes.fault(n, "omega-dot-o fails: (B* B')_i is not the zero polynomial, the frame (13) turns about o");
        Jv e = jo({{"branch", js(std::string(1, c.branch))}, {"identity_holds", jb(rm_zero)}});
        if (!rm_zero) {
            // sup |u' . v| = sup 2 |(B* B')_i| / |B|^2 (docs/derivations.md, 6), by the Bernstein subdivision of exact/
            const Sup_bound b = sup_rm_ratio(c.A, c.W);
            if (b.unbounded) e.set("sup_abs_u_prime_dot_v", js("unbounded: |B(t)|^2 is not positive on [0, 1]"));
            else
                e.set("sup_abs_u_prime_dot_v", jo({{"upper_bound", js(up(Rational(2 * b.upper)))},
                                                   {"attained_lower_bound", js(decimal_text(Rational(2 * b.lower), digits, Rounding::down))}}));
        }
        rm.push(e);
    }
    return make_claim("omega-dot-o", curve_statement(audit, "omega-dot-o", omega_dot_o_statement()), rm_ok ? "proved" : "refuted", exact_rational,
                      jo({{"branches", rm}}));
}

}  // namespace rmdf::verify_detail
