// The checker's entry point (rmdf/verify/verify.hpp): the certificate read once, strictly; its
// kind dispatched (segment here, spline.cpp, audit.cpp); the digests and the signature derived.
//
// Trusted base (docs/certificates.md; the build lists it and tests/verify_links.sh checks it):
// verify/ (this file, json, reader, data_facts, segment, curve, spline, audit, digests,
// signature), the input reader (input/: expressions, JSON, evaluation), exact/ (rationals,
// polynomials and Sturm, quaternion polynomials, the tower of quadratic extensions, Lazy
// numbers, decimals), numeric/'s vectors, quaternions and MPFI intervals; GMP, MPFR, MPFI,
// nlohmann-json, Nettle (SHA-256) and OpenSSL's libcrypto (Ed25519).  Nothing of the construction or of the certifier.
#include "rmdf/verify/verify.hpp"

#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "check.hpp"
#include "rmdf/exact/decimal.hpp"
#include "rmdf/exact/quadratic_tower.hpp"
#include "rmdf/verify/format.hpp"
#include "rmdf/verify/signature.hpp"
#include "rmdf/numeric/stage_clock.hpp"

namespace rmdf {

using namespace verify_detail;

namespace verify_detail {

/// The recorded digests against the sections' own: a section whose SHA-256 differs is named as an
/// edited section (its digest and the field the edit is in are named next, by the checks of that
/// section); missing or extra digests as any derived field.
void compare_digests(Reader& rd, const Jv& recorded, const Jv& derived) {
    Jv rec = recorded;
    if (rec.is(Jv::Kind::object))
        for (auto& m : rec.members) {
            const Jv* d = derived.find(m.first);
            if (!d || !m.second.is(Jv::Kind::string) || m.second == *d) continue;
            rd.fail("digests." + utf8_prefix(m.first, 40), "the section " + m.first + " hashes to " + d->text.substr(0, 16) +
                                                               "..., the certificate records " + utf8_prefix(m.second.text, 16) + "...: `" + m.first +
                                                               "` (or its digest) was edited after the certificate was written");
            m.second = *d;
        }
    compare(rd, rec, derived, "digests");
}

Segment_statement read_options(Reader& rd, const Jv& statement, const std::string& p) {
    const Jv& o = rd.object(rd.member(statement, p, "options"), p + ".options", {"tolerance", "max_degree", "parametrization"});
    Segment_statement st;
    const std::string tol = rd.string(rd.member(o, p + ".options", "tolerance"), p + ".options.tolerance", 64);
    // one text per value: the shortest decimal that reads back as its double (as the writer prints it)
    if (!decimal_value(tol, st.tolerance) || st.tolerance < 0 || st.tolerance > format::max_tolerance() ||
        nlohmann::json(std::strtod(tol.c_str(), nullptr)).dump() != tol) {
        // (name the one spelling: "0.001" for 1e-3, "0.0" for 0, as certify writes them)
        const double v = std::strtod(tol.c_str(), nullptr);
        const std::string hint =
            std::isfinite(v) && v >= 0 && v <= format::max_tolerance_double ? " (write it \"" + nlohmann::json(v).dump() + "\")" : "";
        rd.reject(p + ".options.tolerance",
                  "expected the shortest decimal of a double in [0, 0.001], as certify writes it, found \"" + tol + "\"" + hint);
    }
    st.max_degree = rd.integer(rd.member(o, p + ".options", "max_degree"), p + ".options.max_degree", 0, format::max_degree_option);
    if (st.max_degree == 1) rd.reject(p + ".options.max_degree", "1 is no limit certify can be given (0: no limit, else at least 2)");
    st.balanced = rd.word(rd.member(o, p + ".options", "parametrization"), p + ".options.parametrization", {"paper", "balanced"}) == "balanced";
    return st;
}

std::string read_input_text(Reader& rd, const Jv& statement, const std::string& p, const char* key) {
    return rd.string(rd.member(statement, p, key), p + "." + key, std::size_t(1) << 22);
}

Jv parsed_of(const Segment_input& in) {
    Jv p = Jv::object();
    for (int n = 0; n < 7; ++n) {
        Jv v = Jv::array();
        for (const Expr& e : in.field(n)) v.push(Jv::string_value(canonical(e)));
        p.set(Segment_input::field_names[n], v);
    }
    return p;
}

void check_toolkit(Reader& rd, const Jv& v, const std::string& p) {
    rd.object(v, p, {"name", "version"});
    rd.string(rd.member(v, p, "name"), p + ".name", 100);
    rd.string(rd.member(v, p, "version"), p + ".version", 100);
}

void check_stages(Reader& rd, const Jv& v, const std::string& p) {
    rd.object(v, p, {"data_predicates"}, {"construction", "core_diagnostics"});
    rd.string(rd.member(v, p, "data_predicates"), p + ".data_predicates", 100);
    if (const Jv* d = v.find("core_diagnostics")) rd.string(*d, p + ".core_diagnostics", 4096);
    const Jv* cj = v.find("construction");
    if (!cj) return;
    const Jv& c = rd.array(*cj, p + ".construction", 0, 64);
    for (std::size_t n = 0; n < c.items.size(); ++n) {
        const std::string q = p + ".construction[" + std::to_string(n) + "]";
        const Jv& s = rd.object(c.items[n], q, {"stage", "result"}, {"digits", "bits", "at", "why", "core_diagnostics", "branch", "k_A", "k_B"});
        for (const auto& m : s.members) {
            if (m.second.is(Jv::Kind::number)) rd.integer(m.second, q + "." + m.first, 0, 1000000);
            else rd.string(m.second, q + "." + m.first, 4096);
        }
    }
}

}  // namespace verify_detail

namespace {

void check_segment_certificate(Reader& rd, Verification& v, const Jv& root) {
    rd.object(root, "certificate", {"format", "version", "kind", "statement", "parsed", "witness", "claims", "verdict", "annotations", "digests"},
              {"signature"});
    const Jv& stj = rd.object(rd.member(root, "certificate", "statement"), "statement", {"input", "options"});
    Segment_statement st = read_options(rd, stj, "statement");
    const std::string text = read_input_text(rd, stj, "statement", "input");
    try {
        st.in = read_segment(parse_json_keeping_numbers(text));
    } catch (const Input_error& e) {
        rd.reject("statement.input", std::string("does not read as a segment: ") + e.what());
    }
    compare(rd, rd.member(root, "certificate", "parsed"), parsed_of(st.in), "parsed");
    const Jv& ann = rd.object(rd.member(root, "certificate", "annotations"), "annotations",
                              {"toolkit", "double_run", "double_agreement", "enclosures", "stages"});
    check_toolkit(rd, rd.member(ann, "annotations", "toolkit"), "annotations.toolkit");
    check_stages(rd, rd.member(ann, "annotations", "stages"), "annotations.stages");
    Lazy_arena arena;
    const Lazy_arena::Scope scope(arena);
    const Segment_result r = check_segment(rd, st, Pin{}, rd.member(root, "certificate", "witness"), ann, "witness", "annotations", v.checked);
    compare(rd, rd.member(root, "certificate", "claims"), r.claims, "claims");
    compare(rd, rd.member(root, "certificate", "verdict"), Jv::string_value(r.verdict), "verdict");
    v.verdict = r.verdict;
    v.checked.push_back("statement: the input reads as a segment and passes the tool's checks; parsed exactly");
    v.checked.push_back("witness: " + std::to_string(r.curves.size()) +
                        " curve(s), each the interpolant of its branch (A0 = i, W of A, the parametrization, the least degree k)");
    v.checked.push_back("claims: " + std::to_string(r.claims.items.size()) + ", each derived from the statement and the witness, field for field (" +
                        exact_signs_text(arena.exact_signs()) + ")");
    v.annotations.push_back("double_run: what a double run computed (a record, not proved); its derived quantities checked");
    v.annotations.push_back("double_agreement: derived from the recorded double run and the witness -- " +
                            std::string(r.double_agrees ? "the double run agrees" : "the double run disagrees") + " (no part of the verdict)");
    v.annotations.push_back("enclosures: each meets the checker's own enclosure of the true value");
    v.annotations.push_back("stages, toolkit: how the certifier decided, and what wrote it (read, not used)");
}

}  // namespace

Verification verify_certificate(const std::string& text, const std::string& trusted_key_pem, bool record_derived) {
    Verification v;
    Reader rd(v.failures, record_derived ? &v.derived : nullptr);
    // the tower work of this check, statement and witness together (a spline's segments each their
    // own: verify/spline.cpp)
    Tower_budget budget(Tower::max_run_work);
    const Tower_budget::Scope budget_scope(budget);
    Jv root;
    std::string error;
    const std::string trusted = trusted_key_pem.empty() ? "" : public_key_hex(trusted_key_pem);
    if (!timed("verify: read the JSON", [&] { return parse_json_strict(text, root, error); })) {
        rd.fail("json", error);
        return v;
    }
    try {
        if (!root.is(Jv::Kind::object)) rd.reject("certificate", "expected an object");
        compare(rd, rd.member(root, "certificate", "format"), Jv::string_value(format::name), "format");
        if (rd.failed()) throw Rejected{};
        const Jv& ver = rd.member(root, "certificate", "version");
        if (!(ver == Jv::integer(format::version)))
            rd.reject("version", brief(ver) + ": this checker reads version " + std::to_string(format::version) + " (re-certify older certificates)");
        v.kind = rd.word(rd.member(root, "certificate", "kind"), "kind", {"segment", "spline", "audit"});
        if (root.find("signature")) {
            if (!signature_valid(root, error, v.signer)) rd.fail("signature", error);
            else v.checked.push_back("signature: Ed25519 by " + utf8_prefix(v.signer, 16) + "..., over the whole certificate");
        }
        v.signer_trusted = !trusted.empty() && !v.signer.empty() && v.signer == trusted;
        if (!trusted.empty() && v.signer != trusted)
            rd.reject("signature", v.signer.empty() ? "missing or not valid: the certificate must be signed by " + trusted_key_pem
                                                    : "signed by another key than " + trusted_key_pem);
        timed("verify: digests", [&] { compare_digests(rd, rd.member(root, "certificate", "digests"), section_digests(root)); });
        if (v.kind == "segment") check_segment_certificate(rd, v, root);
        else if (v.kind == "spline") check_spline_certificate(rd, v, root);
        else check_audit_certificate(rd, v, root);
    } catch (const Rejected&) {
    } catch (const Lazy_undecidable& e) {
        if (v.failures.empty()) {
            v.status = Verification::Status::cannot_verify;
            v.undecidable = utf8_clean(e.what());
            return v;
        }
    } catch (const std::domain_error& e) {
        rd.fail("witness", std::string("a value the checker divides by or takes the root of is degenerate (") + e.what() + ")");
    } catch (const Input_error& e) {
        // an input the statement holds that reads but cannot be evaluated exactly (a division by
        // zero, a number beyond the limits): the certificate states a problem that has none
        rd.fail("statement.input", std::string("cannot be evaluated: ") + e.what());
    } catch (const Double_limit& e) {
        // (a value beyond double where the checker measures in double: the shape of a spline's keys)
        rd.fail("statement.input", std::string("cannot be measured in double: ") + e.what());
    }
    v.status = v.failures.empty() ? Verification::Status::valid : Verification::Status::invalid;
    if (!v.ok()) v.checked.clear();
    return v;
}

}  // namespace rmdf
