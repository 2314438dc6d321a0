// Claim `constraint-12` (the checker's side of proofs/constraint-12.cpp): A1 i A1* = vect(A2 i A0*)
// exactly over Q for each curve.  Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

Jv constraint_12_claim(const std::vector<Curve>& curves, bool audit, const Curve_notes& notes) {
    Jv c12 = Jv::array();
    bool c12_ok = true;
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const VR res = residual_12(curves[n].A);
        Rational m = 0;
        for (int k = 0; k < 3; ++k) m = std::max(m, Rational(abs(res[k])));
        c12_ok = c12_ok && m == 0;
        if (m != 0) notes.fault(n, "constraint-12 fails: the residual of (12) is " + up(m) + " in absolute value, not 0");
        c12.push(jo({{"branch", js(std::string(1, curves[n].branch))}, {"residual_zero", jb(m == 0)}, {"residual_max_abs", js(text(m))}}));
    }
    return make_claim("constraint-12", curve_statement(audit, "constraint-12", constraint_12_statement()), c12_ok ? "proved" : "refuted",
                      exact_rational, jo({{"branches", c12}}));
}

}  // namespace rmdf::verify_detail
