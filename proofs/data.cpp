// Claim `data`: the scheme's hypotheses on the data, o_f != o_i (section 1) and c_i > 0 in
// (3), decided exactly from the shallow predicates; the frames' defect as evidence.
#include "rmdf/proofs/claims.hpp"

namespace rmdf {

Claim prove_data(const Exact_data& ex, const Double_run& d) {
    Claim c;
    c.id = "data";
    c.statement = "o_f != o_i and c_i > 0 in (3) (the scheme's hypotheses on the data)";
    c.method = ex.method;
    const bool ok = !ex.o_f_equals_o_i && ex.c_i_sign > 0;
    c.verdict = !ex.decided ? Verdict::undecided : ok ? Verdict::proved : Verdict::refuted;
    auto defect = [](const Frame_defect<double>& f) {
        return nlohmann::json{{"unit_u", f.unit_u},         {"unit_v", f.unit_v},
                              {"u_dot_v", f.u_dot_v},       {"u_dot_o", f.u_dot_o},
                              {"v_dot_o", f.v_dot_o},       {"handedness", f.handedness},
                              {"completion_u", f.completion_u}, {"completion_v", f.completion_v}};
    };
    c.evidence = {{"o_f_equals_o_i", ex.o_f_equals_o_i},
                  {"o_f_equals_minus_o_i", ex.o_f_equals_minus_o_i},
                  {"c_i_positive", ex.c_i_sign > 0},
                  {"frame_defect", {{"initial", defect(d.p.initial.defect)}, {"final", defect(d.p.final_.defect)}}},
                  {"decided_by", ex.decided_by},
                  {"note", "the frames are completed to exactly orthonormal ones (o = p/|p|); the defect is that of the given frames (double)"}};
    if (!ex.decided) c.evidence["reason"] = "the data-level predicates: " + ex.undecided_why;
    return c;
}

}  // namespace rmdf
