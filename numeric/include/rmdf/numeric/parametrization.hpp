// How t runs along an interpolant.  The curve o(t), its RMDF and the end data do not depend on it.
#pragma once

namespace rmdf {

enum class Parametrization {
    paper,     ///< the paper's: A0 = i and vect(A1) . i = 1 (28)
    balanced,  ///< beyond the paper: the Moebius reparametrization that balances the end speeds
               ///< (construction.hpp, balance(); docs/derivations.md, 5)
};
inline const char* to_string(Parametrization p) { return p == Parametrization::paper ? "paper" : "balanced"; }

}  // namespace rmdf
