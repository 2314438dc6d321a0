#include "rmdf/input.hpp"

#include <fstream>
#include <sstream>
#include <vector>

namespace rmdf {
namespace {

using json = nlohmann::json;

/// A SAX handler that builds a DOM in which numbers keep their literal text.
class Literal_dom : public nlohmann::json_sax<json> {
public:
    static constexpr std::size_t max_depth = 64;
    json root;
    std::string error;

    bool null() override { return value(json(nullptr)); }
    bool boolean(bool b) override { return value(json(b)); }
    bool number_integer(number_integer_t v) override { return value(json(std::to_string(v))); }
    bool number_unsigned(number_unsigned_t v) override { return value(json(std::to_string(v))); }
    bool number_float(number_float_t, const string_t& s) override { return value(json(s)); }
    bool string(string_t& s) override { return value(json(s)); }
    bool binary(binary_t&) override { error = "binary values are not JSON"; return false; }
    bool start_object(std::size_t) override { return open(json::object()); }
    bool key(string_t& k) override {
        if (stack_.back()->contains(k)) {
            error = "duplicate key \"" + k + "\"";
            return false;
        }
        key_ = k;
        return true;
    }
    bool end_object() override { stack_.pop_back(); return true; }
    bool start_array(std::size_t) override { return open(json::array()); }
    bool end_array() override { stack_.pop_back(); return true; }
    bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& ex) override {
        error = "malformed JSON near byte " + std::to_string(pos) + " (" + ex.what() + ")";
        return false;
    }

private:
    bool value(json v) {
        insert(std::move(v));
        return true;
    }
    json* insert(json v) {
        if (stack_.empty()) {
            root = std::move(v);
            return &root;
        }
        json* top = stack_.back();
        if (top->is_array()) {
            top->push_back(std::move(v));
            return &top->back();
        }
        (*top)[key_] = std::move(v);
        return &(*top)[key_];
    }
    bool open(json v) {
        if (stack_.size() >= max_depth) {
            error = "JSON nested deeper than " + std::to_string(max_depth);
            return false;
        }
        stack_.push_back(insert(std::move(v)));
        return true;
    }
    std::vector<json*> stack_;
    std::string key_;
};

}  // namespace

json parse_json_keeping_numbers(const std::string& text) {
    Literal_dom dom;
    const bool ok = json::sax_parse(text, &dom);
    if (!ok) throw Input_error("json", dom.error.empty() ? "malformed JSON" : dom.error);
    return std::move(dom.root);
}

std::string read_file_limited(const std::string& path, std::size_t max_bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Input_error("file", "cannot open \"" + path + "\"");
    std::string s;
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        s.append(buf, static_cast<std::size_t>(in.gcount()));
        if (s.size() > max_bytes)
            throw Input_error("file", "\"" + path + "\" is larger than " + std::to_string(max_bytes) + " bytes");
    }
    if (in.bad()) throw Input_error("file", "cannot read \"" + path + "\"");
    return s;
}

Expr3 read_vector(const json& j, const std::string& name) {
    if (!j.is_array() || j.size() != 3) throw Input_error(name, "expected an array of 3 numbers or expression strings");
    Expr3 v;
    for (int c = 0; c < 3; ++c) {
        const std::string f = name + "[" + std::to_string(c) + "]";
        const json& x = j[static_cast<std::size_t>(c)];
        if (!x.is_string()) throw Input_error(f, "expected a number or an expression string");
        v[static_cast<std::size_t>(c)] = Expr::parse(x.get<std::string>(), f);
    }
    return v;
}

Segment_input read_segment(const json& j) {
    if (!j.is_object()) throw Input_error("json", "expected an object with fields p_i, u_i, v_i, p_f, u_f, v_f, t_i");
    for (auto it = j.begin(); it != j.end(); ++it) {
        bool known = false;
        for (const char* n : Segment_input::field_names) known = known || it.key() == n;
        if (!known) throw Input_error(it.key(), "unknown field (expected p_i, u_i, v_i, p_f, u_f, v_f, t_i)");
    }
    Segment_input s;
    for (int n = 0; n < 7; ++n) {
        const char* name = Segment_input::field_names[n];
        if (!j.contains(name)) throw Input_error(name, "missing field");
        s.field(n) = read_vector(j.at(name), name);
    }
    return s;
}

namespace {

Mpfr eval_mpfr(const Expr& e, const std::string& field) {
    auto make = [](const Expr_node& n) {
        return Mpfr(n.digits + "e" + std::to_string(n.exp10));
    };
    auto root = [&](const Mpfr& x) {
        if (x.sign() < 0) throw Input_error(field, "square root of a negative number in \"" + e.text() + "\"");
        return Mpfr(boost::multiprecision::sqrt(x));
    };
    auto is_zero = [](const Mpfr& x) { return x.sign() == 0; };
    Mpfr v = e.evaluate<Mpfr>(make, root, is_zero, field);
    if (!boost::multiprecision::isfinite(v)) throw Input_error(field, "value is not finite");
    return v;
}

template <class T, class F>
Segment<T> evaluate_with(const Segment_input& s, F&& conv) {
    Segment<T> out;
    Vec3<T>* dst[] = {&out.p_i, &out.u_i, &out.v_i, &out.p_f, &out.u_f, &out.v_f, &out.t_i};
    for (int n = 0; n < 7; ++n)
        for (int c = 0; c < 3; ++c) {
            const std::string f = std::string(Segment_input::field_names[n]) + "[" + std::to_string(c) + "]";
            (*dst[n])[c] = conv(eval_mpfr(s.field(n)[static_cast<std::size_t>(c)], f), f);
        }
    return out;
}

/// Restores the MPFR default precision on scope exit.
struct Precision_guard {
    unsigned saved = Mpfr::default_precision();
    explicit Precision_guard(unsigned digits10) { Mpfr::default_precision(digits10); }
    ~Precision_guard() { Mpfr::default_precision(saved); }
};

}  // namespace

Segment<Mpfr> evaluate_mpfr(const Segment_input& s) {
    return evaluate_with<Mpfr>(s, [](const Mpfr& x, const std::string&) { return x; });
}

Segment<double> evaluate_double(const Segment_input& s) {
    const Precision_guard guard(80);  // about 266 bits
    return evaluate_with<double>(s, [](const Mpfr& x, const std::string& f) {
        const double d = x.convert_to<double>();
        if (!std::isfinite(d)) throw Input_error(f, "value out of the range of double");
        return d;
    });
}

}  // namespace rmdf
