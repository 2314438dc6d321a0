// Claim `data` (the checker's side of proofs/data.cpp): o_f != o_i and c_i > 0 in (3), and the given
// frames' defects, from the statement's facts.  Part of the checker's trusted base.
#include "seg.hpp"

namespace rmdf::verify_detail {

using namespace format;

Jv data_claim(const Seg& s) {
    const Data_facts& f = s.facts;
    Jv defect = Jv::object();
    const char* ends[2] = {"initial", "final"};
    for (int e = 0; e < 2; ++e) {
        Jv d = Jv::object();
        for (int k = 0; k < 8; ++k) d.set(Data_facts::defect_names[k], js(decimal_text(f.defect[e][k], digits, Rounding::away)));
        defect.set(ends[e], d);
    }
    const bool holds = !f.o_f_equals_o_i && f.c_i_sign > 0;
    return make_claim("data", data_statement(), holds ? "proved" : "refuted", f.rational_input ? exact_rational : exact_algebraic,
                      jo({{"o_f_equals_o_i", jb(f.o_f_equals_o_i)},
                          {"o_f_equals_minus_o_i", jb(f.o_f_equals_minus_o_i)},
                          {"c_i_positive", jb(f.c_i_sign > 0)},
                          {"frame_defect", defect}}));
}

}  // namespace rmdf::verify_detail
