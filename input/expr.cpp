// Recursive-descent parser of input expressions.
//   expr    := term (('+' | '-') term)*
//   term    := unary (('*' | '/') unary)*
//   unary   := ('+' | '-') unary | primary
//   primary := number | '(' expr ')' | 'sqrt' '(' expr ')'
//   number  := digits ['.' digits] [('e' | 'E') ['+' | '-'] digits]   (also '.5', '5.')
#include <cstdio>
#include "rmdf/input/expr.hpp"

#include <cctype>

namespace rmdf {
namespace {

class Parser {
public:
    Parser(const std::string& s, const std::string& field, std::vector<Expr_node>& nodes) : s_(s), field_(field), nodes_(nodes) {}

    int parse_all() {
        skip();
        if (pos_ == s_.size()) fail("empty expression");
        const int r = expr(0);
        skip();
        if (pos_ != s_.size()) fail("unexpected " + char_name(s_[pos_]));
        return r;
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw Input_error(field_, "cannot parse \"" + printable() + "\": " + what + " at character " + std::to_string(pos_ + 1));
    }
    std::string printable() const {
        std::string out;
        for (char c : utf8_prefix(s_, 80)) out += (static_cast<unsigned char>(c) < 32 || c == '"') ? '?' : c;
        if (s_.size() > 80) out += "...";
        return out;
    }
    void skip() {
        while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
    }
    bool eat(char c) {
        skip();
        if (pos_ < s_.size() && s_[pos_] == c) {
            ++pos_;
            return true;
        }
        return false;
    }
    int add(Expr_node n) {
        nodes_.push_back(std::move(n));
        return static_cast<int>(nodes_.size()) - 1;
    }
    int binary(Expr_node::Kind k, int a, int b) {
        Expr_node n;
        n.kind = k;
        n.a = a;
        n.b = b;
        return add(std::move(n));
    }
    void deeper(int depth) const {
        if (depth > Expr_limits::max_depth) fail("nesting deeper than " + std::to_string(Expr_limits::max_depth));
    }
    int expr(int depth) {
        deeper(depth);
        int a = term(depth);
        for (;;) {
            if (eat('+')) a = binary(Expr_node::add, a, term(depth));
            else if (eat('-')) a = binary(Expr_node::sub, a, term(depth));
            else return a;
        }
    }
    int term(int depth) {
        int a = unary(depth);
        for (;;) {
            if (eat('*')) a = binary(Expr_node::mul, a, unary(depth));
            else if (eat('/')) a = binary(Expr_node::div, a, unary(depth));
            else return a;
        }
    }
    int unary(int depth) {
        deeper(depth);
        if (eat('+')) return unary(depth + 1);
        if (eat('-')) {
            Expr_node n;
            n.kind = Expr_node::neg;
            n.a = unary(depth + 1);
            return add(std::move(n));
        }
        return primary(depth);
    }
    int primary(int depth) {
        skip();
        if (pos_ >= s_.size()) fail("unexpected end");
        if (eat('(')) {
            const int r = expr(depth + 1);
            if (!eat(')')) fail("missing ')'");
            return r;
        }
        if (s_.compare(pos_, 4, "sqrt") == 0) {
            pos_ += 4;
            if (!eat('(')) fail("expected '(' after sqrt");
            Expr_node n;
            n.kind = Expr_node::sqrt;
            n.a = expr(depth + 1);
            if (!eat(')')) fail("missing ')'");
            return add(std::move(n));
        }
        if (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.') return number();
        fail("unexpected " + char_name(s_[pos_]));
    }
    /// A character as a message names it: 'x', or a control character by its name (a line break printed
    /// raw read as the space that a terminal shows, the fourteenth red team's C2).
    static std::string char_name(char c) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (c == '\n') return "line break (\\n)";
        if (c == '\r') return "carriage return (\\r)";
        if (u < 0x20 || u == 0x7f) {
            char b[48];
            std::snprintf(b, sizeof b, "control character U+%04X", u);
            return b;
        }
        return "'" + std::string(1, c) + "'";
    }
    int number() {
        Expr_node n;
        std::string digits;
        long frac = 0;
        bool any = false;
        while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
            digits += s_[pos_++];
            any = true;
        }
        if (pos_ < s_.size() && s_[pos_] == '.') {
            ++pos_;
            while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
                digits += s_[pos_++];
                ++frac;
                any = true;
            }
        }
        if (!any) fail("a number needs a digit");
        long ex = 0;
        if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
            ++pos_;
            bool neg = false;
            if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) neg = s_[pos_++] == '-';
            if (pos_ >= s_.size() || !std::isdigit(static_cast<unsigned char>(s_[pos_]))) fail("exponent needs a digit");
            while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
                ex = ex * 10 + (s_[pos_++] - '0');
                if (ex > Expr_limits::max_exponent) fail("exponent larger than " + std::to_string(Expr_limits::max_exponent));
            }
            if (neg) ex = -ex;
        }
        // strip leading zeros (keep one)
        std::size_t z = 0;
        while (z + 1 < digits.size() && digits[z] == '0') ++z;
        digits.erase(0, z);
        if (static_cast<long>(digits.size()) > Expr_limits::max_digits)
            fail("number with more than " + std::to_string(Expr_limits::max_digits) + " digits");
        n.kind = Expr_node::number;
        n.digits = digits;
        n.exp10 = ex - frac;
        return add(std::move(n));
    }

    const std::string& s_;
    const std::string& field_;
    std::vector<Expr_node>& nodes_;
    std::size_t pos_ = 0;
};

}  // namespace

Expr Expr::parse(const std::string& text, const std::string& field) {
    if (text.size() > Expr_limits::max_length)
        throw Input_error(field, "expression longer than " + std::to_string(Expr_limits::max_length) + " characters");
    Expr e;
    e.text_ = text;
    Parser p(e.text_, field, e.nodes_);
    e.root_ = p.parse_all();
    return e;
}

bool Expr::is_rational() const {
    for (const Expr_node& n : nodes_)
        if (n.kind == Expr_node::sqrt) return false;
    return true;
}

}  // namespace rmdf
