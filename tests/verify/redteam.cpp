#include "redteam.hpp"

#include <cstdio>
#include <cstdlib>
#include <regex>

#include <gmpxx.h>

#include "rmdf/exact/decimal.hpp"
#include "rmdf/verify/verify.hpp"

namespace rmdf::test {

namespace {

/// The node at a locator (member or element indices from the root).
Jv& at(Jv& root, const std::vector<std::size_t>& loc, std::size_t depth) {
    Jv* n = &root;
    for (std::size_t k = 0; k < depth; ++k) n = n->is(Jv::Kind::object) ? &n->members[loc[k]].second : &n->items[loc[k]];
    return *n;
}

/// A look-alike: the first Latin letter that has a Cyrillic twin replaced by it, else a zero-width space appended.
std::string homoglyph(const std::string& s) {
    static const std::pair<char, const char*> twins[] = {{'a', "\xd0\xb0"}, {'e', "\xd0\xb5"}, {'o', "\xd0\xbe"}, {'i', "\xd1\x96"},
                                                         {'c', "\xd1\x81"}, {'p', "\xd1\x80"}, {'x', "\xd1\x85"}, {'y', "\xd1\x83"},
                                                         {'k', "\xd0\xba"}, {'A', "\xd0\x90"}, {'B', "\xd0\x92"}, {'E', "\xd0\x95"}};
    for (std::size_t i = 0; i < s.size(); ++i)
        for (const auto& t : twins)
            if (s[i] == t.first) return s.substr(0, i) + t.second + s.substr(i + 1);
    return s + "\xe2\x80\x8b";
}

/// Other values a leaf might hold: what a forger would write there.
std::vector<std::pair<std::string, Jv>> changes(const Jv& v) {
    std::vector<std::pair<std::string, Jv>> out;
    auto add = [&](const std::string& what, Jv x) { out.emplace_back(what, std::move(x)); };
    static const std::regex rational("-?[0-9]+(/[0-9]+)?"), decimal("-?[0-9]\\.[0-9]+e[+-][0-9]+"), enclosure("\\[.*, .*\\]");
    switch (v.kind) {
        case Jv::Kind::boolean: add("flipped", Jv::of(!v.boolean)); break;
        case Jv::Kind::null: add("set", Jv::string_value("x")); break;
        case Jv::Kind::number: {
            const bool integer = v.text.find_first_of(".eE") == std::string::npos;
            char buf[64];
            if (integer) std::snprintf(buf, sizeof buf, "%lld", std::strtoll(v.text.c_str(), nullptr, 10) + 1);
            else {
                const double d = std::strtod(v.text.c_str(), nullptr);
                std::snprintf(buf, sizeof buf, "%.17g", d == 0 ? 1.0 : 2 * d);
            }
            add(std::string("value ") + v.text + " -> " + buf, Jv::number(buf));
            break;
        }
        case Jv::Kind::string: {
            const std::string& s = v.text;
            for (const char* w : {"proved", "refuted", "undecided"})
                if (s == "proved" || s == "refuted" || s == "undecided")
                    if (s != w) add("value " + s + " -> " + w, Jv::string_value(w));
            if (s == "A" || s == "B") add("branch swapped", Jv::string_value(s == "A" ? "B" : "A"));
            if (std::regex_match(s, rational) && s.size() < 2000) {
                mpq_class q(s);
                q.canonicalize();
                add("rational + 1/1000", Jv::string_value(mpq_class(q + mpq_class(1, 1000)).get_str()));
                if (q != 0) add("rational negated", Jv::string_value(mpq_class(-q).get_str()));
            } else if (std::regex_match(s, decimal)) {
                Rational q;
                decimal_value(s, q);
                add("decimal doubled", Jv::string_value(decimal_text(Rational(q * 2), 7, Rounding::up)));
                add("decimal set to 0", Jv::string_value("0"));
            } else if (std::regex_match(s, enclosure)) {
                add("enclosure [nan, nan]", Jv::string_value("[nan, nan]"));
                add("enclosure [-inf, inf]", Jv::string_value("[-inf, inf]"));
                add("enclosure moved", Jv::string_value("[1.0e+300, 2.0e+300]"));
            } else {
                add("text appended", Jv::string_value(s + " (edited)"));
            }
            add("look-alike characters", Jv::string_value(homoglyph(s)));
            break;
        }
        default: break;
    }
    // retyped
    if (!v.is(Jv::Kind::string)) add("retyped to a string", Jv::string_value(v.is(Jv::Kind::number) ? v.text : "x"));
    if (!v.is(Jv::Kind::number)) add("retyped to a number", Jv::number("1"));
    if (!v.is(Jv::Kind::null)) add("retyped to null", Jv());
    if (!v.is(Jv::Kind::array)) add("retyped to an array", Jv::array());
    if (!v.is(Jv::Kind::object)) add("retyped to an object", Jv::object());
    return out;
}

struct Walker {
    const Jv& root;
    const std::function<std::string(Jv)>& reseal;
    std::vector<Mutation> out;

    void emit(const std::string& path, const std::string& what, Jv mutated) {
        // (a forged digest is left as forged: recomputing the digests would undo it)
        out.push_back({path, what, path.rfind("digests", 0) == 0 ? canonical(mutated) : reseal(std::move(mutated))});
    }

    void walk(const Jv& node, std::vector<std::size_t>& loc, const std::string& path) {
        const std::size_t d = loc.size();
        if (d > 0) {
            Jv& parent0 = const_cast<Jv&>(at(const_cast<Jv&>(root), loc, d - 1));
            const bool in_object = parent0.is(Jv::Kind::object);
            {  // delete
                Jv m = root;
                Jv& p = at(m, loc, d - 1);
                if (in_object) p.members.erase(p.members.begin() + static_cast<long>(loc[d - 1]));
                else p.items.erase(p.items.begin() + static_cast<long>(loc[d - 1]));
                emit(path, "deleted", std::move(m));
            }
            if (in_object) {
                Jv m = root;  // renamed with look-alike characters
                Jv& p = at(m, loc, d - 1);
                p.members[loc[d - 1]].first = homoglyph(p.members[loc[d - 1]].first);
                emit(path, "key renamed with look-alike characters", std::move(m));
                Jv m2 = root;  // the key twice, the second with another value (a reader sees the first, a parser may keep either)
                Jv& p2 = at(m2, loc, d - 1);
                const auto member = p2.members[loc[d - 1]];
                std::vector<std::pair<std::string, Jv>> c = changes(member.second);
                p2.members.insert(p2.members.begin() + static_cast<long>(loc[d - 1]) + 1, {member.first, c.empty() ? Jv() : c.front().second});
                emit(path, "key duplicated", std::move(m2));
            } else {
                Jv m = root;  // an element repeated
                Jv& p = at(m, loc, d - 1);
                p.items.insert(p.items.begin() + static_cast<long>(loc[d - 1]) + 1, p.items[loc[d - 1]]);
                emit(path, "element repeated", std::move(m));
            }
        }
        if (node.is(Jv::Kind::object)) {
            Jv m = root;
            at(m, loc, d).members.emplace_back("unexpected", Jv::of(true));
            emit(path, "unknown key added", std::move(m));
            for (std::size_t k = 0; k < node.members.size(); ++k) {
                loc.push_back(k);
                walk(node.members[k].second, loc, path + (path.empty() ? "" : ".") + node.members[k].first);
                loc.pop_back();
            }
        } else if (node.is(Jv::Kind::array)) {
            Jv m = root;
            Jv& a = at(m, loc, d);
            a.items.push_back(a.items.empty() ? Jv() : a.items.back());
            emit(path, "element appended", std::move(m));
            for (std::size_t k = 0; k < node.items.size(); ++k) {
                loc.push_back(k);
                walk(node.items[k], loc, path + "[" + std::to_string(k) + "]");
                loc.pop_back();
            }
        }
        if (d > 0)
            for (auto& c : changes(node)) {
                if (node.is(Jv::Kind::object) || node.is(Jv::Kind::array))
                    if (c.first.rfind("retyped", 0) != 0) continue;
                Jv m = root;
                at(m, loc, d) = c.second;
                bool same = false;
                if (path.find("rotation_quaternion[") != std::string::npos && d > 0) {
                    // the old and new quaternion: the same rotation iff one is a nonzero multiple of the other
                    const Jv& q0 = at(const_cast<Jv&>(root), loc, d - 1);
                    const Jv& q1 = at(m, loc, d - 1);
                    mpq_class s = 0;
                    bool prop = q0.items.size() == 4 && q1.items.size() == 4;
                    for (std::size_t k = 0; k < 4 && prop; ++k) {
                        mpq_class a, b;
                        if (!q1.items[k].is(Jv::Kind::string) || a.set_str(q0.items[k].text, 10) != 0 || b.set_str(q1.items[k].text, 10) != 0 ||
                            a.get_den() == 0 || b.get_den() == 0) {
                            prop = false;
                        } else {
                            a.canonicalize();
                            b.canonicalize();
                            if (a == 0 || b == 0) prop = prop && a == b;
                            else if (s == 0) s = b / a;
                            else prop = prop && b == s * a;
                        }
                    }
                    same = prop && s != 0;  // q and -q too: the same rotation
                }
                emit(path, c.first, std::move(m));
                out.back().same_rotation = same;
            }
    }
};

}  // namespace

std::vector<Mutation> mutations(const Jv& cert, const std::function<std::string(Jv)>& reseal, std::size_t stride) {
    Walker w{cert, reseal, {}};
    std::vector<std::size_t> loc;
    w.walk(cert, loc, "");
    if (stride <= 1) return w.out;
    std::vector<Mutation> kept;
    for (std::size_t k = 0; k < w.out.size(); k += stride) kept.push_back(std::move(w.out[k]));
    return kept;
}

bool allowed(const Mutation& m) {
    // a rotation quaternion q scaled by a nonzero factor: the same rotation R(q) x = q x q* / |q|^2
    // (a change of the only nonzero component does that)
    if (m.path.find("rotation_quaternion[") != std::string::npos && m.same_rotation) return true;
    // an annotation the checker derives (the double run's agreement, the shape of a motion, a segment's
    // great-circle deviations, the residual and sup bound of the recorded double run) must be what it derives
    for (const char* derived : {"double_agreement", "annotations.shape", ".deviations", "residual_12_max_abs", "sup_abs_u_prime_dot_v_bound"})
        if (m.path.find(derived) != std::string::npos) return false;
    // another annotation: a record of the certifier's (the double run's values, the stages, the toolkit, an
    // enclosure that still holds the true value), shown apart from the claims as not checked
    if (m.path.rfind("annotations", 0) == 0) return true;
    // the signature re-made by the forger: the checker names the signer, and --trust refuses it (tested apart)
    if (m.path.rfind("signature", 0) == 0) return true;
    // other options for which every claim is as true: a tolerance the given frames also meet, a
    // max_degree above every k, a parametrization whose conditions the curves also meet
    for (const char* p : {"statement.options.tolerance", "statement.options.max_degree", "statement.options.parametrization"})
        if (m.path == p && m.what.rfind("retyped", 0) != 0 && m.what != "deleted") return true;
    return false;
}

bool set_at(Jv& root, const std::string& path, const Jv& value) {
    Jv* n = &root;
    std::size_t i = 0;
    while (i < path.size()) {
        if (path[i] == '.') ++i;
        if (path[i] == '[') {
            const std::size_t close = path.find(']', i);
            if (close == std::string::npos) return false;
            const std::size_t k = std::strtoul(path.substr(i + 1, close - i - 1).c_str(), nullptr, 10);
            if (!n->is(Jv::Kind::array) || k >= n->items.size()) return false;
            n = &n->items[k];
            i = close + 1;
            continue;
        }
        const std::size_t end = path.find_first_of(".[", i);
        const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
        if (!n->is(Jv::Kind::object)) return false;
        Jv* m = nullptr;
        for (auto& x : n->members)
            if (x.first == key) m = &x.second;
        if (!m) return false;
        n = m;
        i = end == std::string::npos ? path.size() : end;
    }
    *n = value;
    return true;
}

std::string completed(Jv cert, const std::function<std::string(Jv)>& reseal) {
    std::string text = reseal(cert);
    for (int round = 0; round < 8; ++round) {
        const Verification v = verify_certificate(text, "", true);
        if (v.ok()) break;
        Jv next;
        std::string error;
        if (!parse_json_strict(text, next, error)) break;
        bool changed = false;
        for (const auto& d : v.derived) {
            if (d.first == "digests") continue;  // (reseal recomputes them)
            Jv probe = next;
            if (set_at(probe, d.first, d.second) && canonical(probe) != canonical(next)) {
                next = std::move(probe);
                changed = true;
            }
        }
        if (!changed) break;
        text = reseal(std::move(next));
    }
    return text;
}

bool names_a_field(const std::string& f) {
    const std::size_t colon = f.find(": ");
    return colon != std::string::npos && colon > 0 && f.substr(0, colon).find_first_not_of(" ") == 0;
}

}  // namespace rmdf::test
