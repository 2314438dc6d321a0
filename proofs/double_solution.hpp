// The double run's solution of a given label, its coefficients taken as exact rationals
// (shared by the curve claims that report on the double run).
#pragma once

#include "rmdf/proofs/claims.hpp"

namespace rmdf::detail {

/// False when the double run has no solution labelled `label`.
inline bool double_solution(const Curve_sources& src, char label, QR (&A)[3], QR (&W)[3]) {
    if (!src.double_run) return false;
    const Construction<double>& cd = src.double_run->c;
    for (int m = 0; m < cd.count; ++m)
        if (cd.solution[m].label == label) {
            const Solution<double>& s = cd.solution[m];
            for (int j = 0; j < 3; ++j) {
                A[j] = QR(exact(s.A[j].w), exact(s.A[j].x), exact(s.A[j].y), exact(s.A[j].z));
                W[j] = QR(exact(s.W[j].w), exact(s.W[j].x), exact(s.W[j].y), exact(s.W[j].z));
            }
            return true;
        }
    return false;
}

inline Rational max_abs(const VR& v) {
    Rational m = abs(v.x);
    if (abs(v.y) > m) m = abs(v.y);
    if (abs(v.z) > m) m = abs(v.z);
    return m;
}

}  // namespace rmdf::detail
