// The state of one segment's check and the claims derived from it (private to verify/): segment.cpp
// reads the witness and calls, in the format's order (reports/CERTIFICATE.md), one function per
// claim, each in the file named by the claim id as its certifier is in proofs/<id>.cpp.
#pragma once

#include "segment.hpp"
#include "rmdf/numeric/branch_points.hpp"
#include "rmdf/exact/decimal.hpp"
#include "rmdf/exact/precision.hpp"
#include "rmdf/numeric/stage_clock.hpp"
#include "rmdf/exact/quaternion_poly.hpp"
#include "rmdf/verify/format.hpp"

namespace rmdf::verify_detail {

inline Jv js(std::string s) { return Jv::string_value(std::move(s)); }
inline Jv jb(bool b) { return Jv::of(b); }
inline Jv ji(long long v) { return Jv::integer(v); }
inline Jv jo(std::vector<std::pair<std::string, Jv>> m) { return Jv::object(std::move(m)); }
inline std::string label(int b) { return std::string(1, char('A' + b)); }

/// Everything one segment's derivation shares.
struct Seg {
    Seg(Reader& rd_, const Segment_statement& st_, const Pin& pin_, const std::string& wpath_, const std::string& apath_,
        std::vector<std::string>& checked_, Data_facts facts_)
        : rd(rd_), st(st_), pin(pin_), wpath(wpath_), apath(apath_), checked(checked_), facts(std::move(facts_)) {}
    Reader& rd;
    const Segment_statement& st;
    const Pin& pin;
    const std::string& wpath;
    const std::string& apath;
    std::vector<std::string>& checked;
    Data_facts facts;
    bool admissible[2] = {false, false};
    Rational a[2] = {Rational(1), Rational(1)};  ///< each admissible branch's Moebius factor
    mpz_class k[2];                              ///< its least degree of rho (46) for that factor
    bool refused[2] = {false, false};
    std::vector<int> emitted;  ///< the branches with a curve, A before B
    std::vector<Curve> curves;
    std::vector<Ends> ends;
};

// ---- the claims on the data: data.cpp, lemma-1.cpp, propositions.cpp (1, 3, 4), interpolants.cpp
Jv data_claim(const Seg& s);
Jv lemma_1_claim(const Seg& s);
Jv proposition_claim(const Seg& s, int prop);
Jv interpolants_claim(const Seg& s);

// ---- the claims on the emitted curves, each over every curve (a segment's or an audit's):
// constraint-12.cpp, omega-dot-o.cpp, r-nonvanishing.cpp, rho-positive.cpp, interpolation.cpp.
/// Where a curve claim notes, for each curve, the first claim it refutes and the first it leaves
/// undecided (curve_claims' `faults` and `open`; either may be absent).
struct Curve_notes {
    std::vector<std::string>* faults = nullptr;
    std::vector<std::string>* open = nullptr;
    void fault(std::size_t n, const std::string& why) const {
        if (faults && (*faults)[n].empty()) (*faults)[n] = why;
    }
    void undecided(std::size_t n, const std::string& why) const {
        if (open && (*open)[n].empty()) (*open)[n] = why;
    }
};
/// The claim's statement: the audit's (rmdf/verify/format.hpp audit_statement) or the segment's.
inline std::string curve_statement(bool audit, const char* id, std::string segment) { return audit ? format::audit_statement(id) : segment; }
/// The verdict of a positivity claim so far, with one more curve's result.
inline void add_positivity(const Positivity& p, std::string& v) {
    if (!p.decided && v == "proved") v = "undecided";
    else if (p.decided && !p.positive) v = "refuted";
}
Jv constraint_12_claim(const std::vector<Curve>& curves, bool audit, const Curve_notes& notes);
Jv omega_dot_o_claim(const std::vector<Curve>& curves, bool audit, const Curve_notes& notes);
Jv r_nonvanishing_claim(const std::vector<Curve>& curves, bool audit, const Curve_notes& notes);
Jv rho_positive_claim(const std::vector<Curve>& curves, bool audit, const Curve_notes& notes);
Jv interpolation_claim(const std::vector<Curve>& curves, const std::vector<Ends>& ends, const Data_facts& facts, const Turn* turn, bool audit,
                       const Curve_notes& notes);

// ---- the annotations: double-agreement.cpp (the double run, read strictly, and how it agrees),
// enclosures.cpp (the enclosures of the true interpolants)
struct Double_solution {
    char branch = 'A';
    mpz_class k;
    long long a_exponent = 0;
    QR A[3], W[3];
};

struct Double_record {
    bool failed = false;
    std::string failure;
    std::vector<Double_solution> solutions;
    std::vector<std::pair<std::string, int>> decisions;
    std::array<std::pair<std::string, Rational>, 4> predicates;
};

Double_record read_double_run(Seg& s, const Jv& v);
Jv double_agreement(const Seg& s, const Double_record& d);
void check_enclosures(Seg& s, const Jv& v);

}  // namespace rmdf::verify_detail
