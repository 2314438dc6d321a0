// The certificate's canonical input text and the SHA-256 digests of its sections (written by the
// certifier, re-computed by the checker).
#include <functional>

#include "rmdf/verify/verify.hpp"
#include "rmdf/input/exact_input.hpp"
#include "rmdf/exact/polynomial.hpp"
#include "rmdf/verify/signature.hpp"

namespace rmdf {

using json = nlohmann::json;

std::string canonical(const Expr& e) {
    if (e.is_rational()) return to_string(evaluate_rational(e, "x"));
    const auto& nodes = e.nodes();
    std::function<std::string(int)> rec = [&](int n) -> std::string {
        const Expr_node& x = nodes[static_cast<std::size_t>(n)];
        switch (x.kind) {
            case Expr_node::number: return to_string(evaluate_rational(Expr::parse(x.digits + "e" + std::to_string(x.exp10), "x"), "x"));
            case Expr_node::neg: return "(-" + rec(x.a) + ")";
            case Expr_node::sqrt: return "sqrt(" + rec(x.a) + ")";
            case Expr_node::add: return "(" + rec(x.a) + " + " + rec(x.b) + ")";
            case Expr_node::sub: return "(" + rec(x.a) + " - " + rec(x.b) + ")";
            case Expr_node::mul: return "(" + rec(x.a) + " * " + rec(x.b) + ")";
            default: return "(" + rec(x.a) + " / " + rec(x.b) + ")";
        }
    };
    return rec(e.root());
}

json section_digests(const json& cert) {
    // Every section but the digests themselves; each claim on its own, so that an
    // edit is reported with the claim it touched.
    json d = json::object();
    for (auto it = cert.begin(); it != cert.end(); ++it)
        if (it.key() != "digests" && it.key() != "claims" && it.key() != "signature") d[it.key()] = sha256_hex(it.value().dump());
    if (cert.contains("claims") && cert["claims"].is_array())
        for (const json& c : cert["claims"])
            if (c.is_object() && c.contains("id") && c["id"].is_string())
                d["claims/" + c["id"].get<std::string>()] = sha256_hex(c.dump());
    return d;
}

}  // namespace rmdf
