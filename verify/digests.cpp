// The canonical text of an input expression and the SHA-256 digests of a certificate's sections
// (written by the certifier, derived by the checker).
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

Jv section_digests(const Jv& cert) {
    Jv d = Jv::object();
    for (const auto& m : cert.members)
        if (m.first != "digests" && m.first != "signature") d.set(m.first, Jv::string_value(sha256_hex(canonical(m.second))));
    return d;
}

Jv to_jv(const json& j) {
    Jv v;
    std::string error;
    if (!parse_json_strict(j.dump(), v, error)) throw std::logic_error("a certificate being written does not read back: " + error);
    return v;
}

}  // namespace rmdf
