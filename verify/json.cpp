#include "rmdf/verify/json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "rmdf/input/input.hpp"

namespace rmdf {

Jv Jv::of(bool b) {
    Jv v;
    v.kind = Kind::boolean;
    v.boolean = b;
    return v;
}
Jv Jv::string_value(std::string s) {
    Jv v;
    v.kind = Kind::string;
    v.text = std::move(s);
    return v;
}
Jv Jv::number(std::string literal) {
    Jv v;
    v.kind = Kind::number;
    v.text = std::move(literal);
    return v;
}
Jv Jv::integer(long long x) { return number(std::to_string(x)); }
Jv Jv::array(std::vector<Jv> items) {
    Jv v;
    v.kind = Kind::array;
    v.items = std::move(items);
    return v;
}
Jv Jv::object(std::vector<std::pair<std::string, Jv>> m) {
    Jv v;
    v.kind = Kind::object;
    v.members = std::move(m);
    return v;
}

const Jv* Jv::find(const std::string& key) const {
    if (kind != Kind::object) return nullptr;
    for (const auto& m : members)
        if (m.first == key) return &m.second;
    return nullptr;
}

Jv& Jv::set(const std::string& key, Jv v) {
    kind = Kind::object;
    for (auto& m : members)
        if (m.first == key) return m.second = std::move(v);
    members.emplace_back(key, std::move(v));
    return members.back().second;
}

Jv& Jv::push(Jv v) {
    kind = Kind::array;
    items.push_back(std::move(v));
    return items.back();
}

const char* Jv::kind_name(Kind k) {
    switch (k) {
        case Kind::null: return "null";
        case Kind::boolean: return "a boolean";
        case Kind::number: return "a number";
        case Kind::string: return "a string";
        case Kind::array: return "an array";
        default: return "an object";
    }
}

bool operator==(const Jv& a, const Jv& b) {
    if (a.kind != b.kind) return false;
    switch (a.kind) {
        case Jv::Kind::null: return true;
        case Jv::Kind::boolean: return a.boolean == b.boolean;
        case Jv::Kind::number:
        case Jv::Kind::string: return a.text == b.text;
        case Jv::Kind::array: return a.items == b.items;
        default: {
            if (a.members.size() != b.members.size()) return false;
            for (const auto& m : a.members) {
                const Jv* o = b.find(m.first);
                if (!o || !(*o == m.second)) return false;
            }
            return true;
        }
    }
}

std::string double_text(double x) {
    char buf[64];
    char* end = nlohmann::detail::to_chars(buf, buf + sizeof buf, x);  // (the serializer's own, dump_float)
    return std::string(buf, end);
}

namespace {

/// Builds Jv values from nlohmann's SAX events, refusing what a certificate may not hold.
class Strict_dom : public nlohmann::json_sax<nlohmann::json> {
public:
    Jv root;
    std::string error;

    bool null() override { return value(Jv()); }
    bool boolean(bool b) override { return value(Jv::of(b)); }
    bool number_integer(number_integer_t v) override { return value(Jv::number(std::to_string(v))); }
    bool number_unsigned(number_unsigned_t v) override { return value(Jv::number(std::to_string(v))); }
    // a number with a fraction or an exponent is the double it denotes (what every JSON reader takes it
    // for), written as nlohmann writes that double: "-0.002489552872116868" (Python's shortest) and
    // "-0.0024895528721168682" (nlohmann's) are one number, with one digest (the certifier writes
    // nlohmann's text, so its certificates read as written)
    bool number_float(number_float_t x, const string_t& s) override { return value(Jv::number(std::isfinite(x) ? double_text(x) : s)); }
    bool string(string_t& s) override {
        if (s.size() > Jv::max_string) return fail("a string longer than " + std::to_string(Jv::max_string) + " bytes");
        if (s.find('\0') != std::string::npos) return fail("a string holding the character U+0000 (other readers end the text there)");
        return value(Jv::string_value(std::move(s)));
    }
    bool binary(binary_t&) override { return fail("binary values are not JSON"); }
    bool start_object(std::size_t) override { return open(Jv::object()); }
    bool key(string_t& k) override {
        Jv* top = stack_.back();
        // (a certificate's objects are small: the bound keeps the duplicate test linear overall)
        if (top->members.size() >= Jv::max_members) return fail("an object with more than " + std::to_string(Jv::max_members) + " members");
        if (k.find('\0') != std::string::npos) return fail("a key holding the character U+0000 (other readers end the text there)");
        if (top->find(k)) return fail("duplicate key \"" + utf8_prefix(k, 40) + "\" (a reader would see only one of them)");
        key_ = k;
        return true;
    }
    bool end_object() override {
        stack_.pop_back();
        return true;
    }
    bool start_array(std::size_t) override { return open(Jv::array()); }
    bool end_array() override {
        stack_.pop_back();
        return true;
    }
    bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& ex) override {
        if (error.empty()) error = std::string("near byte ") + std::to_string(pos) + "|" + ex.what();  // (translated by parse_json_strict)
        return false;
    }

private:
    bool fail(const std::string& why) {
        if (error.empty()) error = why;
        return false;
    }
    Jv* insert(Jv v) {
        if (++values_ > Jv::max_values) {
            fail("more than " + std::to_string(Jv::max_values) + " JSON values");
            return nullptr;
        }
        if (stack_.empty()) {
            root = std::move(v);
            return &root;
        }
        Jv* top = stack_.back();
        if (top->kind == Jv::Kind::array) {
            top->items.push_back(std::move(v));
            return &top->items.back();
        }
        top->members.emplace_back(key_, std::move(v));
        return &top->members.back().second;
    }
    bool value(Jv v) { return insert(std::move(v)) != nullptr; }
    bool open(Jv v) {
        if (stack_.size() >= Jv::max_depth) return fail("JSON nested deeper than " + std::to_string(Jv::max_depth));
        Jv* p = insert(std::move(v));
        if (!p) return false;
        stack_.push_back(p);
        return true;
    }
    std::vector<Jv*> stack_;  // (pointers stay valid: a container's elements are only appended while it is open and last)
    std::string key_;
    std::size_t values_ = 0;
};

void escape(const std::string& s, std::string& out) {
    out += '"';
    for (const char ch : s) {
        const unsigned char c = static_cast<unsigned char>(ch);
        switch (c) {
            case '\b': out += "\\b"; break;
            case '\t': out += "\\t"; break;
            case '\n': out += "\\n"; break;
            case '\f': out += "\\f"; break;
            case '\r': out += "\\r"; break;
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            default:
                if (c < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", c);
                    out += buf;
                } else {
                    out += ch;
                }
        }
    }
    out += '"';
}

void dump(const Jv& v, std::string& out) {
    switch (v.kind) {
        case Jv::Kind::null: out += "null"; return;
        case Jv::Kind::boolean: out += v.boolean ? "true" : "false"; return;
        case Jv::Kind::number: out += v.text; return;
        case Jv::Kind::string: escape(v.text, out); return;
        case Jv::Kind::array: {
            out += '[';
            for (std::size_t k = 0; k < v.items.size(); ++k) {
                if (k) out += ',';
                dump(v.items[k], out);
            }
            out += ']';
            return;
        }
        default: {
            std::vector<const std::pair<std::string, Jv>*> m;
            for (const auto& x : v.members) m.push_back(&x);
            std::sort(m.begin(), m.end(), [](const auto* a, const auto* b) { return a->first < b->first; });
            out += '{';
            for (std::size_t k = 0; k < m.size(); ++k) {
                if (k) out += ',';
                escape(m[k]->first, out);
                out += ':';
                dump(m[k]->second, out);
            }
            out += '}';
        }
    }
}

}  // namespace

bool parse_json_strict(const std::string& text, Jv& out, std::string& error) {
    if (text.size() > Jv::max_bytes) {
        error = "larger than " + std::to_string(Jv::max_bytes) + " bytes";
        return false;
    }
    // one reading of the bytes: a NUL ends the text for nlohmann's lexer (and for C strings), and a
    // byte-order mark is skipped by some readers and refused by others
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
        error = "byte " + std::to_string(nul) + " is NUL: JSON text holds no NUL byte (what follows it would go unread)";
        return false;
    }
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) {
        error = "the text starts with a byte-order mark: JSON text exchanged between tools has none (RFC 8259, 8.1)";
        return false;
    }
    Strict_dom dom;
    bool ok = false;
    try {
        ok = nlohmann::json::sax_parse(text, &dom);
    } catch (const std::exception& e) {
        error = json_syntax_error(text, e.what());
        return false;
    }
    if (!ok) {
        const std::size_t bar = dom.error.find('|');
        error = dom.error.rfind("near byte ", 0) == 0 && bar != std::string::npos
                    ? json_syntax_error(text, dom.error.substr(bar + 1)) +
                          (dom.error.find(" at line ") == std::string::npos ? " (" + dom.error.substr(0, bar) + ")" : "")
                : dom.error.empty() ? json_syntax_error(text, "")
                                    : dom.error;
        return false;
    }
    out = std::move(dom.root);
    return true;
}

std::string canonical(const Jv& v) {
    std::string out;
    dump(v, out);
    return out;
}

std::string brief(const Jv& v, std::size_t max) {
    std::string s = canonical(v);
    // (a string cut short keeps its closing quote: "3c1257...")
    if (s.size() > max) s = v.is(Jv::Kind::string) ? utf8_prefix(s, max - 4) + "...\"" : utf8_prefix(s, max - 3) + "...";
    return s;
}

}  // namespace rmdf
