// Claim `data`: the scheme's hypotheses on the data, o_f != o_i (section 1) and c_i > 0 in
// (3), decided exactly from the shallow predicates; the given frames' defects as evidence.
#include "rmdf/exact/decimal.hpp"
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf {

Claim prove_data(const Exact_data& ex, const Lazy_data& data) {
    Claim c;
    c.id = "data";
    c.statement = format::data_statement();
    c.method = ex.rational_data ? format::exact_rational : format::exact_algebraic;
    const bool ok = !ex.o_f_equals_o_i && ex.c_i_sign > 0;
    c.verdict = !ex.decided ? Verdict::undecided : ok ? Verdict::proved : Verdict::refuted;
    auto defect = [](const Frame_defect<Lazy>& f) {
        auto d = [](const Lazy& x) { return decimal_text(x, format::digits, Rounding::away); };
        return nlohmann::json{
            {"unit_u", d(f.unit_u)},   {"unit_v", d(f.unit_v)},         {"u_dot_v", d(f.u_dot_v)},           {"u_dot_o", d(f.u_dot_o)},
            {"v_dot_o", d(f.v_dot_o)}, {"handedness", d(f.handedness)}, {"completion_u", d(f.completion_u)}, {"completion_v", d(f.completion_v)}};
    };
    c.evidence = {{"o_f_equals_o_i", ex.o_f_equals_o_i},
                  {"o_f_equals_minus_o_i", ex.o_f_equals_minus_o_i},
                  {"c_i_positive", ex.c_i_sign > 0},
                  {"frame_defect", {{"initial", defect(data.initial.defect)}, {"final", defect(data.final_.defect)}}}};
    if (!ex.decided) c.evidence["reason"] = "the data-level predicates: " + ex.undecided_why;
    return c;
}

}  // namespace rmdf
