// The checker of certificates (verify/, the program rmdf-verify): it reads a certificate's
// statement (the input and the options that define the problem) and its witness (the emitted
// exact curves), derives the complete list of claims such a certificate must carry -- id,
// verdict, statement, method, every exact piece of evidence -- and requires the certificate to
// say exactly that, field for field; annotations (the double run, the enclosures, the stages,
// the toolkit) are checked for consistency and reported as such.  Nothing in a certificate
// selects a weaker check: the kind is declared once and must agree with the content, and the
// thresholds are constants of the format (rmdf/verify/format.hpp).  reports/CERTIFICATE.md
// documents the format and what is derived.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmdf/input/expr.hpp"
#include "rmdf/verify/json.hpp"

namespace rmdf {

struct Verification {
    enum class Status {
        valid,          ///< every field is what the checker derives
        invalid,        ///< some field is not (failures name each)
        cannot_verify,  ///< a fact is beyond the checker's exact stage (undecidable says which); never "valid"
    };
    Status status = Status::invalid;
    std::vector<std::string> failures;     ///< "claims.interpolation.verdict: is proved, the checker derives refuted", ...
    std::string undecidable;               ///< cannot_verify: why
    std::vector<std::string> checked;      ///< what was derived and found as recorded
    std::vector<std::string> annotations;  ///< what is recorded, not derived, and how it was checked for consistency
    std::string kind;                      ///< segment, spline or audit
    std::string verdict;                   ///< the certificate's overall verdict (when valid)
    std::string signer;                    ///< the hex Ed25519 public key of a valid signature, when signed
    bool signer_trusted = false;           ///< the signer is the key the check was asked to require (--trust)
    /// What the checker derived for each field it compares with the certificate ("claims",
    /// "annotations.double_agreement", "digests", ...), in the order compared: the values a
    /// certificate must hold there.  A forger can read them off the failures too; the red team
    /// (tests/redteam.hpp) writes them back, so that only the semantics can reject a forgery.
    std::vector<std::pair<std::string, Jv>> derived;
    bool ok() const { return status == Status::valid; }
};

/// "valid", "invalid" or "cannot-verify".
const char* to_string(Verification::Status s);

/// Checks a certificate (the text of its file).  With `trusted_key_pem`, it must also carry a
/// valid Ed25519 signature by the key of that PEM file.  `record_derived`: fill
/// Verification::derived (for a red team; it costs time).  Never throws for a bad certificate.
/// \throws Signature_error when the trusted key file cannot be read.
Verification verify_certificate(const std::string& text, const std::string& trusted_key_pem = "", bool record_derived = false);

/// The canonical exact text of an input expression, as the section "parsed" holds it: "p/q" when
/// rational, else the fully parenthesised tree with every number as "p/q".
std::string canonical(const Expr& e);

/// {"<member>": SHA-256 of its canonical text} for every top-level member of a certificate but
/// digests and signature.  (They show an accidental edit; anyone can recompute them.)
Jv section_digests(const Jv& cert);

/// A certificate being written (nlohmann) as the checker reads it.
Jv to_jv(const nlohmann::json& j);

}  // namespace rmdf

namespace rmdf {

/// The exit codes of rmdf-verify and `rmdf verify` (README, "Exit codes").
enum Verify_exit : int {
    verify_valid = 0,
    verify_usage = 2,
    verify_bad_input = 3,
    verify_invalid = 7,
    verify_cannot_verify = 10,
    verify_write_failed = 11
};

/// Prints a verification as both commands do -- valid: what was checked and what is recorded
/// (stdout), then "certificate valid"; invalid: each failure on its own line (stderr, nothing on
/// stdout); cannot verify: why (stderr) -- and returns the exit code.  `json`: one JSON object on
/// stdout instead (the same exit codes).
int print_verification(const Verification& v, bool json);

/// The verification as JSON: {"status", "valid", "kind", "verdict", "failures", "checked",
/// "annotations", "undecidable", "signer"}.
nlohmann::json verification_json(const Verification& v);

/// rmdf-verify CERT.json [--trust PUBLIC.pem] [--json] (CERT "-": standard input).
int verify_main(int argc, const char* const* argv);

}  // namespace rmdf
