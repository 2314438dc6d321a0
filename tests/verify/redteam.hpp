// The mutation red team of the checker (tests/verify/test_redteam.cpp): every field of a certificate
// deleted, added to, duplicated, retyped, changed in value and renamed with look-alike characters;
// the digests recomputed (and a signed certificate re-signed by the forger's own key), as anyone
// can; the checker must reject each mutation that changes what the certificate says, naming a
// field.  The mutations it may accept are listed (allowed()): they change an annotation (a record,
// shown as such, checked only for consistency) or restate the problem with options the same
// claims hold for.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "rmdf/verify/json.hpp"

namespace rmdf::test {

struct Mutation {
    std::string path;            ///< "claims[3].evidence.signs.o_f . f_i"
    std::string what;            ///< "delete", "retype to a number", "value: proved -> refuted", ...
    std::string text;            ///< the mutated certificate (digests recomputed)
    bool same_rotation = false;  ///< a rotation quaternion's component changed, and the rotation is the same (q scaled)
};

/// Every mutation of every field of `cert` (digests recomputed by `reseal`, which may also re-sign).
/// `stride` > 1 keeps every stride-th (a sample, for the sanitizer builds).
std::vector<Mutation> mutations(const Jv& cert, const std::function<std::string(Jv)>& reseal, std::size_t stride = 1);

/// The mutations the checker may accept: changes of an annotation, of a signature the forger re-makes
/// with their own key (the checker names the signer; --trust refuses it), and of the options to
/// others for which the certificate's claims are as true (the README lists these).
bool allowed(const Mutation& m);

/// A failure names a field: "field: what", the field without spaces before the colon.
bool names_a_field(const std::string& failure);

/// Sets the value at a field path as the checker names fields ("witness.curves[0].W", "claims",
/// "annotations.segments[1].double_agreement"); false when the path is not in `root`.
bool set_at(Jv& root, const std::string& path, const Jv& value);

/// A forgery completed as a forger would complete it: every field the checker says it derives
/// (Verification::derived) written back with the derived value and the digests recomputed, until
/// the checker has nothing more to change (at most 8 rounds).  What is left can only be rejected
/// by the semantics: the checker's own view of the statement.
std::string completed(Jv cert, const std::function<std::string(Jv)>& reseal);

}  // namespace rmdf::test
