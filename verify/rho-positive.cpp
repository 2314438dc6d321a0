// Claim `rho-positive` (the checker's side of proofs/rho-positive.cpp): rho(t) > 0 on [0, 1] for each
// curve, exactly, for any degree.  Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

Jv rho_positive_claim(const std::vector<Curve>& curves, bool audit, const Curve_notes& notes) {
    Jv rp = Jv::array();
    std::string rp_v = "proved";
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const Curve& c = curves[n];
        const Positivity pr = rho_positive(c);
        add_positivity(pr, rp_v);
        if (pr.decided && !pr.positive) notes.fault(n, "rho-positive fails: rho(t) has a zero on [0, 1] (" + pr.evidence + ")");
        if (!pr.decided) notes.undecided(n, "rho-positive: whether rho(t) > 0 on [0, 1] (" + pr.evidence + ")");
        rp.push(jo({{"branch", js(std::string(1, c.branch))}, {"method", js(pr.method)}, {"evidence", js(pr.evidence)}, {"k", js(c.k.get_str())}}));
    }
    return make_claim("rho-positive", curve_statement(audit, "rho-positive", rho_positive_statement()), rp_v, exact_rational, jo({{"branches", rp}}));
}

}  // namespace rmdf::verify_detail
