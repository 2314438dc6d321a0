#include "rmdf/input/input.hpp"

#include "rmdf/input/evaluate.hpp"
#include "rmdf/input/exact_input.hpp"
#include "rmdf/input/json_shape.hpp"
#include "rmdf/numeric/utf8.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

namespace rmdf {
namespace {

using json = nlohmann::json;

/// A SAX handler that builds a DOM in which numbers keep their literal text.
class Literal_dom : public nlohmann::json_sax<json> {
public:
    /// (the inputs rmdf reads this way hold thousands of values: json_shape.hpp says why there is a limit)
    static constexpr Json_limits limits{std::size_t(1) << 22, SIZE_MAX, 64};
    json root;
    std::string error;

    bool null() override { return value(json(nullptr)); }
    bool boolean(bool b) override { return value(json(b)); }
    bool number_integer(number_integer_t v) override { return value(json(std::to_string(v))); }
    bool number_unsigned(number_unsigned_t v) override { return value(json(std::to_string(v))); }
    bool number_float(number_float_t, const string_t& s) override { return value(json(s)); }
    bool string(string_t& s) override {
        if (s.find('\0') != std::string::npos) {
            error = "a string holds the character U+0000";
            return false;
        }
        return value(json(s));
    }
    bool binary(binary_t&) override {
        error = "binary values are not JSON";
        return false;
    }
    bool start_object(std::size_t) override { return open(json::object()); }
    bool key(string_t& k) override {
        if (stack_.back()->contains(k)) {
            error = "duplicate key \"" + utf8_prefix(k, 60) + "\"";
            return false;
        }
        key_ = k;
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(json::array()); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& ex) override {
        error = ex.what();  // (translated by the caller, who has the text)
        return false;
    }

private:
    bool value(json v) {
        if (!shape_.value()) return beyond_limits();
        insert(std::move(v));
        return true;
    }
    bool beyond_limits() {
        error = "the JSON text " + shape_.why() + ": more than any input rmdf reads";
        return false;
    }
    Json_shape shape_{limits};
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
        if (!shape_.open(v.is_object())) return beyond_limits();
        stack_.push_back(insert(std::move(v)));
        return true;
    }
    bool close() {
        shape_.close();
        stack_.pop_back();
        return true;
    }
    std::vector<json*> stack_;
    std::string key_;
};

/// nlohmann's parser refuses a number literal beyond double range (1e400) before the SAX
/// handler sees its text.  Such literals (outside strings) are quoted, which the DOM above
/// makes no different from the number itself: every number is kept as its text.
std::string quote_huge_numbers(const std::string& text) {
    std::string out;
    bool changed = false, in_string = false;
    std::size_t copied = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
            continue;
        }
        if (c == '"') {
            in_string = true;
            continue;
        }
        if (c != '-' && !(c >= '0' && c <= '9')) continue;
        std::size_t j = i + (c == '-' ? 1 : 0);
        while (j < text.size() && ((text[j] >= '0' && text[j] <= '9') || text[j] == '.' || text[j] == 'e' || text[j] == 'E' ||
                                   ((text[j] == '+' || text[j] == '-') && (text[j - 1] == 'e' || text[j - 1] == 'E'))))
            ++j;
        const std::string lit = text.substr(i, j - i);
        const bool exponent = lit.find_first_of("eE") != std::string::npos;
        if ((exponent || lit.size() > 300) && std::isinf(std::strtod(lit.c_str(), nullptr))) {
            out.append(text, copied, i - copied);
            out += '"' + lit + '"';
            copied = j;
            changed = true;
        }
        i = j - 1;
    }
    if (!changed) return text;
    out.append(text, copied, std::string::npos);
    return out;
}

}  // namespace

json parse_json_keeping_numbers(const std::string& raw) {
    // one reading of the bytes (as the checker's reader, rmdf/verify/json.hpp): nlohmann's lexer ends
    // the text at a NUL, so what follows one would be silently dropped
    if (const std::size_t nul = raw.find('\0'); nul != std::string::npos)
        throw Input_error("json", "byte " + std::to_string(nul) + " is NUL: JSON text holds no NUL byte");
    if (raw.compare(0, 3, "\xEF\xBB\xBF") == 0) throw Input_error("json", "the text starts with a byte-order mark (save it as UTF-8 without BOM)");
    const std::string text = quote_huge_numbers(raw);
    Literal_dom dom;
    const bool ok = json::sax_parse(text, &dom);
    if (!ok)
        throw Input_error("json", dom.error.rfind("[json.exception", 0) == 0 ? json_syntax_error(text, dom.error)
                                  : dom.error.empty()                        ? json_syntax_error(text, "")
                                                                             : dom.error);
    return std::move(dom.root);
}

std::string json_syntax_error(const std::string& text, const std::string& m) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) return "empty: expected a JSON object";
    std::string where, what;
    const std::size_t at = m.find(" at line ");
    if (at != std::string::npos) {
        const std::size_t colon = m.find(':', at);
        where = m.substr(at + 4, colon == std::string::npos ? std::string::npos : colon - at - 4);  // "line L, column C"
    }
    const std::size_t dash = m.find(" - ");
    what = dash != std::string::npos ? m.substr(dash + 3)
           : m.rfind("[json.exception.", 0) == 0 && m.find("] ") != std::string::npos
               ? m.substr(m.find("] ") + 2)  // ("number overflow parsing '1e400'")
               : std::string("not JSON");
    if (what.rfind("number overflow", 0) == 0) what = "a number beyond the range of a double (" + what + ")";
    const std::size_t last = what.find("; last read: ");
    if (last != std::string::npos) what = what.substr(0, last) + " at " + what.substr(last + 13);
    if (what.rfind("unexpected end of input", 0) == 0) what = "the text ends too early" + what.substr(23);
    return "not valid JSON" + (where.empty() ? std::string() : " at " + where) + ": " + utf8_prefix(what, 120);
}

namespace {
/// All of a stream, up to max_bytes (`name` says what it is in the messages).
std::string read_limited(std::istream& in, std::size_t max_bytes, const std::string& name) {
    std::string s;
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        s.append(buf, static_cast<std::size_t>(in.gcount()));
        if (s.size() > max_bytes) throw Input_error("file", name + " is larger than " + std::to_string(max_bytes) + " bytes");
    }
    if (in.bad()) throw Input_error("file", name + " cannot be read");
    return s;
}
}  // namespace

std::string read_file_limited(const std::string& path, std::size_t max_bytes) {
    if (path == "-") {  // standard input, read up to the same limit (rmdf-verify - read it all first: 2.5 GB of /dev/zero)
        struct stat st0 {};
        if (::fstat(0, &st0) != 0) throw Input_error("file", std::string("standard input cannot be read: ") + std::strerror(errno));
        // (a directory, or a descriptor open for writing, read as empty: the eighteenth red team's C8)
        if (S_ISDIR(st0.st_mode)) throw Input_error("file", "standard input is a directory, not a file");
        if (const int fl = ::fcntl(0, F_GETFL); fl >= 0 && (fl & O_ACCMODE) == O_WRONLY)
            throw Input_error("file", "standard input is open for writing only: it cannot be read");
        return read_limited(std::cin, max_bytes, "standard input");
    }
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw Input_error("file", "\"" + path + "\" is a directory, not a file");
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Input_error("file", "cannot open \"" + path + "\": " + std::strerror(errno ? errno : ENOENT));
    return read_limited(in, max_bytes, "\"" + path + "\"");
}

Expr3 read_vector(const json& j, const std::string& name) {
    if (!j.is_array() || j.size() != 3) throw Input_error(name, "expected an array of 3 numbers or expression strings");
    Expr3 v;
    for (int c = 0; c < 3; ++c) {
        const std::string f = name + "[" + std::to_string(c) + "]";
        const json& x = j[static_cast<std::size_t>(c)];
        if (!x.is_string()) throw Input_error(f, "expected a number or an expression string");
        v[static_cast<std::size_t>(c)] = Expr::parse(x.get<std::string>(), f);
        // a rational value is formed exactly (the certificate's parsed section, the exact stages): its
        // size limit is checked here, naming the field, before any work is done on it
        if (v[static_cast<std::size_t>(c)].is_rational()) evaluate_rational(v[static_cast<std::size_t>(c)], f);
    }
    return v;
}

Segment_input read_segment(const json& j) {
    if (!j.is_object()) throw Input_error("json", "expected an object with fields p_i, u_i, v_i, p_f, u_f, v_f, t_i");
    if (j.contains("nodes"))
        throw Input_error("nodes",
                          "a spline (nodes), where one segment (p_i, u_i, v_i, p_f, u_f, v_f, t_i) is expected: rmdf spline, certify, "
                          "sample and export take splines (Python: rmdf.spline, rmdf.certify, rmdf.sample, rmdf.export)");
    for (auto it = j.begin(); it != j.end(); ++it) {
        bool known = false;
        for (const char* n : Segment_input::field_names) known = known || it.key() == n;
        if (!known) {
            // (a spline whose "nodes" is misspelt was told only of a segment's fields: the eleventh run-through's F6)
            std::string k = it.key();
            for (char& c : k) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            const bool spline_like = k.rfind("node", 0) == 0 || k == "keys" || k == "knots" || k == "points" || k == "poses";
            throw Input_error(utf8_prefix(it.key(), 60), std::string("unknown field (expected p_i, u_i, v_i, p_f, u_f, v_f, t_i") +
                                                             (spline_like ? "; or, for a spline, \"nodes\": [{\"p\", \"u\", \"v\"}, ...])" : ")"));
        }
    }
    Segment_input s;
    for (int n = 0; n < 7; ++n) {
        const char* name = Segment_input::field_names[n];
        if (!j.contains(name)) throw Input_error(name, "missing field");
        s.field(n) = read_vector(j.at(name), name);
    }
    return s;
}

bool Spline_input::has_free() const { return free_tangent || std::find(free_roll.begin(), free_roll.end(), 1) != free_roll.end(); }

std::array<Expr3, 2> level_frame_text(const json& p, const std::string& where) {
    // o = p/|p|, u = (e3 x p)/|e3 x p| = (-y, x, 0)/sqrt(x^2 + y^2), v = o x u = (-z x, -z y, x^2 + y^2)/(|p| sqrt(x^2 + y^2)):
    // u x v = o, u has no vertical part (the horizon level), and the camera looks along -o (at the origin)
    const Expr3 pe = read_vector(p, where + ".p");
    {
        // on the axis when x = y = 0 exactly: decided on enclosures (1e-330 is not 0, though it is in double); one that
        // cannot tell is left to the exact evaluation of the frame, where h = 0 is a division by zero, naming the field
        const Interval_precision prec(40);
        const Interval x = evaluate_interval(pe[0], where + ".p[0]"), y = evaluate_interval(pe[1], where + ".p[1]");
        if (Scalar_traits<Interval>::sign(x).certainly_zero() && Scalar_traits<Interval>::sign(y).certainly_zero())
            throw Input_error(
                where + ".p",
                "on the vertical axis through the target: the camera looks straight down or up, so no roll is level; give the node's u and v");
    }
    const std::string x = "(" + p[0].get<std::string>() + ")", y = "(" + p[1].get<std::string>() + ")", z = "(" + p[2].get<std::string>() + ")";
    const std::string h = "sqrt(" + x + "*" + x + "+" + y + "*" + y + ")";
    const std::string r = "sqrt(" + x + "*" + x + "+" + y + "*" + y + "+" + z + "*" + z + ")";
    auto vec = [&](const std::string& a, const std::string& b, const std::string& c, const std::string& name) {
        return read_vector(json::array({a, b, c}), where + "." + name + " (the level first pose)");
    };
    try {
        return {vec("-" + y + "/" + h, x + "/" + h, "0", "u"),
                vec("-" + z + "*" + x + "/(" + r + "*" + h + ")", "-" + z + "*" + y + "/(" + r + "*" + h + ")", h + "/" + r, "v")};
    } catch (const Input_error&) {
        // (the frame's expressions are p's inside two more square roots and a quotient: within the limits for p, past
        // them for the frame; the user wrote p, so p is named)
        throw Input_error(where + ".p",
                          "the level first pose derived from it (u and v from p's expressions, two levels deeper) is past the "
                          "input's limits (nesting " +
                              std::to_string(Expr_limits::max_depth) + ", " + std::to_string(Expr_limits::max_length) +
                              " characters): give the node's u and v, or p in fewer levels");
    }
}

Spline_input read_spline(const json& j) {
    Spline_input s;
    if (j.is_object() && !j.contains("nodes")) {
        const Segment_input seg = read_segment(j);
        s.nodes.push_back({seg.p_i, seg.u_i, seg.v_i});
        s.nodes.push_back({seg.p_f, seg.u_f, seg.v_f});
        s.free_roll.assign(2, 0);
        s.t_i = seg.t_i;
        return s;
    }
    if (!j.is_object()) throw Input_error("json", "expected an object with fields nodes, t_i");
    // (the fields of a node: p, and u, v or neither, and time)
    for (auto it = j.begin(); it != j.end(); ++it)
        if (it.key() != "nodes" && it.key() != "t_i") throw Input_error(it.key(), "unknown field (expected nodes, t_i)");
    const json& n = j["nodes"];
    if (!n.is_array() || n.size() < 2) throw Input_error("nodes", "expected an array of at least 2 nodes");
    if (n.size() > 100000) throw Input_error("nodes", "more than 100000 nodes");
    for (std::size_t k = 0; k < n.size(); ++k) {
        const std::string f = "nodes[" + std::to_string(k) + "]";
        if (!n[k].is_object())
            throw Input_error(f, "expected an object {\"p\": V, \"u\": V, \"v\": V, \"time\": seconds} ({\"p\": V} alone: rmdf chooses the roll)");
        for (auto it = n[k].begin(); it != n[k].end(); ++it)
            if (it.key() != "p" && it.key() != "u" && it.key() != "v" && it.key() != "time")
                throw Input_error(f + "." + it.key(), "unknown field (expected p, u, v, time)");
        if (!n[k].contains("p")) throw Input_error(f + ".p", "missing field");
        const bool has_u = n[k].contains("u"), has_v = n[k].contains("v");
        if (has_u != has_v) throw Input_error(f + (has_u ? ".v" : ".u"), "missing field (give both u and v, or neither to leave the roll to rmdf)");
        std::array<Expr3, 3> node;
        node[0] = read_vector(n[k]["p"], f + ".p");
        if (has_u) {
            node[1] = read_vector(n[k]["u"], f + ".u");
            node[2] = read_vector(n[k]["v"], f + ".v");
        } else if (k == 0) {
            // the first pose, when only p is given: level (u horizontal) and looking at the target
            const std::array<Expr3, 2> level = level_frame_text(n[k]["p"], f);
            node[1] = level[0];
            node[2] = level[1];
            s.level_first = true;
        }
        s.nodes.push_back(node);
        s.free_roll.push_back(has_u || k == 0 ? 0 : 1);
        // key times: all nodes or none, seconds, strictly increasing
        if (n[k].contains("time") != n[0].contains("time"))
            throw Input_error(f + ".time", n[0].contains("time") ? "missing: give every node a time, or none"
                                                                 : "given here but not at node 0: give every node a time, or none");
        if (n[k].contains("time")) {
            const json& t = n[k]["time"];
            const std::string text = t.is_string() ? t.get<std::string>() : std::string();
            char* end = nullptr;
            const double v = text.empty() ? NAN : std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0' || !std::isfinite(v) || std::fabs(v) > 1e9)
                throw Input_error(f + ".time", "expected a number of seconds (finite, at most 1e9 in magnitude)");
            // (read as doubles: 1e-1000 after 0 is 0; a microsecond is a frame at 10^6 fps, and at |t| <= 1e9 a double
            // resolves it)
            if (!s.times.empty() && !(v - s.times.back() >= 1e-6))
                throw Input_error(f + ".time", "not at least 1e-6 s after the time of node " + std::to_string(k - 1) +
                                                   ": key times must increase, by a microsecond at least");
            s.times.push_back(v);
        }
    }
    s.free_tangent = !j.contains("t_i");
    if (!s.free_tangent) s.t_i = read_vector(j["t_i"], "t_i");
    return s;
}

Spline_input resolved(const Spline_input& in, const Spline_choice& c, const std::string& where) {
    Spline_input out = in;
    auto vec = [](const std::array<std::string, 3>& t, const std::string& name) {
        json a = json::array();
        for (const std::string& x : t) a.push_back(x);
        return read_vector(a, name);
    };
    if (in.free_tangent != c.t_i.has_value())
        throw Input_error(where + ".t_i", in.free_tangent ? "missing: the input leaves t_i to rmdf" : "must be null: the input gives t_i");
    if (c.t_i) out.t_i = vec(*c.t_i, where + ".t_i");
    out.free_tangent = false;
    std::size_t f = 0;
    for (std::size_t k = 0; k < in.nodes.size(); ++k) {
        if (!in.free_roll[k]) continue;
        const std::string w = where + ".frames[" + std::to_string(f) + "]";
        if (f >= c.frames.size()) throw Input_error(where + ".frames", "misses node " + std::to_string(k) + ", whose roll the input leaves to rmdf");
        if (c.frames[f].first != k)
            throw Input_error(w + ".node", "is " + std::to_string(c.frames[f].first) + ", the next free node is " + std::to_string(k));
        out.nodes[k][1] = vec(c.frames[f].second[0], w + ".u");
        out.nodes[k][2] = vec(c.frames[f].second[1], w + ".v");
        out.free_roll[k] = 0;
        ++f;
    }
    if (f != c.frames.size())
        throw Input_error(where + ".frames",
                          "holds " + std::to_string(c.frames.size()) + " frames, the input has " + std::to_string(f) + " free nodes");
    return out;
}

namespace {

/// The input's numbers in MPFR at the current default precision (the double path rounds these once).
struct Mpfr_ops {
    Mpfr number(const Expr_node& n) const { return Mpfr(n.digits + "e" + std::to_string(n.exp10)); }
    bool negative(const Mpfr& x) const { return x.sign() < 0; }
    Mpfr sqrt(const Mpfr& x) const { return Mpfr(boost::multiprecision::sqrt(x)); }
    bool zero(const Mpfr& x) const { return x.sign() == 0; }
};

Mpfr eval_mpfr(const Expr& e, const std::string& field) {
    Mpfr v = evaluate_expr<Mpfr>(e, field, Mpfr_ops{});
    if (!boost::multiprecision::isfinite(v)) throw Input_error(field, "value is not finite");
    return v;
}

/// A double, rounded once from MPFR; one that is not finite is named.
double eval_double(const Expr& e, const std::string& field) {
    const double d = eval_mpfr(e, field).convert_to<double>();
    if (!std::isfinite(d)) throw Double_range_error(field);
    return d;
}

/// Restores the MPFR default precision on scope exit.
struct Precision_guard {
    unsigned saved = Mpfr::default_precision();
    explicit Precision_guard(unsigned digits10) { Mpfr::default_precision(digits10); }
    ~Precision_guard() { Mpfr::default_precision(saved); }
};

}  // namespace

Segment<Mpfr> evaluate_mpfr(const Segment_input& s) { return evaluate_fields<Mpfr>(s, eval_mpfr); }

Vec3<double> evaluate_vector_double(const Expr3& v, const std::string& name) {
    const Precision_guard guard(80);
    return evaluate_components<double>(v, name, eval_double);
}

namespace {
/// A segment's vector in double: one every component of which is below double's range is no zero vector (3e-400
/// was "zero vector" to construct, where certify proves the input: the nineteenth red team's C10).  (A spline's
/// keys keep their own rule: its shape is then not measured.)
Vec3<double> segment_vector_double(const Expr3& v, const std::string& name) {
    const Vec3<double> d = evaluate_components<double>(v, name, eval_double);
    if (d.x == 0 && d.y == 0 && d.z == 0) {
        const Vec3<Mpfr> m = evaluate_components<Mpfr>(v, name, eval_mpfr);
        if (m.x != 0 || m.y != 0 || m.z != 0) throw Double_range_error(name);
    }
    return d;
}
}  // namespace

std::vector<Node<double>> evaluate_nodes_double(const Spline_input& s) {
    std::vector<Node<double>> out;
    for (std::size_t k = 0; k < s.nodes.size(); ++k) {
        const std::string f = "nodes[" + std::to_string(k) + "]";
        const bool keyed = k >= s.free_roll.size() || !s.free_roll[k];  // a free node's u, v stay zero
        out.push_back({evaluate_vector_double(s.nodes[k][0], f + ".p"), keyed ? evaluate_vector_double(s.nodes[k][1], f + ".u") : Vec3<double>(),
                       keyed ? evaluate_vector_double(s.nodes[k][2], f + ".v") : Vec3<double>()});
    }
    return out;
}

Segment<double> evaluate_double(const Segment_input& s) {
    const Precision_guard guard(80);  // about 266 bits
    Segment<double> out;
    Vec3<double>* dst[] = {&out.p_i, &out.u_i, &out.v_i, &out.p_f, &out.u_f, &out.v_f, &out.t_i};
    for (int n = 0; n < 7; ++n) *dst[n] = segment_vector_double(s.field(n), Segment_input::field_names[n]);
    return out;
}

}  // namespace rmdf
