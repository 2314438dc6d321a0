// Claim `r-nonvanishing` (the checker's side of proofs/r-nonvanishing.cpp): |A(t)|^2 = |r(t)| > 0 on
// [0, 1] for each curve (Proposition 2), exactly.  Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

Jv r_nonvanishing_claim(const std::vector<Curve>& curves, bool audit, const Curve_notes& notes) {
    Jv rn = Jv::array();
    std::string rn_v = "proved";
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const Positivity pa = positive_on_unit_interval(A_norm2(curves[n]));
        add_positivity(pa, rn_v);
        if (pa.decided && !pa.positive) notes.fault(n, "r-nonvanishing fails: |A(t)|^2 has a zero on [0, 1] (" + pa.evidence + ")");
        if (!pa.decided) notes.undecided(n, "r-nonvanishing: whether |A(t)|^2 > 0 on [0, 1] (" + pa.evidence + ")");
        rn.push(jo({{"branch", js(std::string(1, curves[n].branch))}, {"method", js(pa.method)}, {"evidence", js(pa.evidence)}}));
    }
    return make_claim("r-nonvanishing", curve_statement(audit, "r-nonvanishing", r_nonvanishing_statement()), rn_v, exact_rational,
                      jo({{"branches", rn}}));
}

}  // namespace rmdf::verify_detail
