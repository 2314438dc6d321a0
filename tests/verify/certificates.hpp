// What the checker's tests make certificates from: the tree's files, a certified segment as
// `rmdf certify` writes it, digests recomputed as anyone can, and the campaign's first case near +i
// with two interpolants in the balanced parametrization (both branches of the scheme in one file).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "../support.hpp"

#include "rmdf/campaign/campaign.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/certify.hpp"
#include "rmdf/verify/verify.hpp"

namespace rmdf::test {

/// A file of the source tree ("examples/example1.json").
inline std::string text_of(const std::string& file) { return read_file_limited(source_dir() + "/" + file); }

/// The certificate `rmdf certify` writes for a segment's input text.
inline nlohmann::json segment_certificate(const std::string& text, const Certify_options& opt = {}) {
    const Segment_input in = read_segment(parse_json_keeping_numbers(text));
    return certificate_file(certify(in, opt), text, in, opt);
}

/// The certificate's digests recomputed (no signature), as a forger would.
inline std::string reseal_plain(Jv c) {
    c.set("digests", section_digests(c));
    return canonical(c);
}

/// The verdicts a certificate states: overall, and of every claim, segment, joint and reference
/// claim ("segments[1].omega-dot-o proved"); a field missing reads as "".
inline std::vector<std::string> verdicts(const nlohmann::json& c) {
    std::vector<std::string> out{c.value("verdict", "")};
    auto claims = [&](const nlohmann::json& list, const std::string& where) {
        for (const nlohmann::json& x : list) out.push_back(where + x.value("id", "") + " " + x.value("verdict", ""));
    };
    if (c.contains("claims")) claims(c["claims"], "");
    if (c.contains("reference")) claims(c["reference"]["claims"], "reference.");
    if (c.contains("segments"))
        for (std::size_t j = 0; j < c["segments"].size(); ++j) claims(c["segments"][j]["claims"], "segments[" + std::to_string(j) + "].");
    if (c.contains("joints")) claims(c["joints"], "joints.");
    return out;
}

/// The input text of the first campaign case near +i (seed 5, eps in [1e-6, 1e-3]) whose balanced
/// certificate holds two interpolants, and that certificate; nothing among the first 100 cases.
struct Two_interpolants {
    std::string text;
    nlohmann::json certificate;
};
inline std::optional<Two_interpolants> balanced_case_with_two_interpolants() {
    Campaign_options o;
    o.near = "+i";
    o.seed = 5;
    o.eps_min = 1e-6;
    o.eps_max = 1e-3;
    Certify_options balanced;
    balanced.parametrization = Parametrization::balanced;
    for (long i = 0; i < 100; ++i) {
        double eps;
        std::string near;
        std::string t = campaign_case_data(o, i, eps, near).dump();
        nlohmann::json c = segment_certificate(t, balanced);
        if (c["witness"]["curves"].size() == 2) return Two_interpolants{std::move(t), std::move(c)};
    }
    return std::nullopt;
}

}  // namespace rmdf::test
