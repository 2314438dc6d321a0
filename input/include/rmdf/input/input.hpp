// Reading a segment from JSON.
//
// {"p_i": V, "u_i": V, "v_i": V, "p_f": V, "u_f": V, "v_f": V, "t_i": V}, V = [x, y, z],
// each coordinate a JSON number or a string holding an expression (expr.hpp).
// A JSON number is taken as the decimal it spells ("0.1" is 1/10, not the
// double nearest to it), so that exact evaluation sees the data as written.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmdf/input/expr.hpp"
#include "rmdf/numeric/data.hpp"
#include "rmdf/numeric/scalar_traits.hpp"

namespace rmdf {

/// Parses JSON text keeping every number as its literal text (a JSON string).
/// \throws Input_error (field "json") on malformed JSON, duplicate keys or nesting deeper than 64.
nlohmann::json parse_json_keeping_numbers(const std::string& text);

/// A JSON syntax error in the project's words: "empty: expected a JSON object", or "not valid JSON
/// at line L, column C: <what the parser met>" (from nlohmann's message, without its codes).
std::string json_syntax_error(const std::string& text, const std::string& parser_message);

/// Reads a whole file ("-": standard input, read only up to the limit); \throws Input_error ("file") if it cannot be
/// read or exceeds `max_bytes`.
std::string read_file_limited(const std::string& path, std::size_t max_bytes = std::size_t(1) << 22);

using Expr3 = std::array<Expr, 3>;

struct Segment_input {
    Expr3 p_i, u_i, v_i, p_f, u_f, v_f, t_i;
    static constexpr const char* field_names[7] = {"p_i", "u_i", "v_i", "p_f", "u_f", "v_f", "t_i"};
    Expr3& field(int n) {
        Expr3* f[] = {&p_i, &u_i, &v_i, &p_f, &u_f, &v_f, &t_i};
        return *f[n];
    }
    const Expr3& field(int n) const { return const_cast<Segment_input*>(this)->field(n); }
};

/// Reads a vector [x, y, z] of expressions; `name` is used in messages.
Expr3 read_vector(const nlohmann::json& j, const std::string& name);

/// \throws Input_error naming the field.
Segment_input read_segment(const nlohmann::json& j);

/// A spline: {"nodes": [{"p": V, "u": V, "v": V}, ...], "t_i": V}.  A segment file is
/// also accepted (as the spline of its two nodes).  A node after the first may give p only (its
/// roll is free: rmdf chooses it), and t_i may be left out (rmdf chooses it): see
/// rmdf/numeric/motion_choice.hpp and resolved().
struct Spline_input {
    std::vector<std::array<Expr3, 3>> nodes;  ///< p, u, v of each node (u, v empty where the roll is free)
    std::vector<char> free_roll;              ///< per node: 1 when u, v were not given
    Expr3 t_i;                                ///< empty when free_tangent
    bool free_tangent = false;
    /// Each node's key time in seconds ("time", strictly increasing), or empty: then rmdf spaces the
    /// keys by chord length over the export's duration (io/export.hpp, key_times).  Times shape the
    /// motion's timing only, never its geometry or its certificate's claims.
    std::vector<double> times;
    bool level_first = false;  ///< the first node gave p only: its frame is the level one (level_frame_text)

    bool has_free() const;
};
/// \throws Input_error naming the field ("nodes[2].u[1]", ...).
Spline_input read_spline(const nlohmann::json& j);
/// The level frame (u, v) of a camera at p looking at the origin, world up +Z, as exact expressions
/// of p's text: u = (e3 x p)/|e3 x p| horizontal, v = o x u.  \throws Input_error when p lies on
/// the vertical axis (no level roll).
std::array<Expr3, 2> level_frame_text(const nlohmann::json& p, const std::string& where);

/// What rmdf chose for a spline's free parameters, as exact text (decimals): the initial tangent
/// when it was free, the frame of every free node.
struct Spline_choice {
    std::optional<std::array<std::string, 3>> t_i;
    std::vector<std::pair<std::size_t, std::array<std::array<std::string, 3>, 2>>> frames;  ///< node, (u, v)
};
/// The spline with its free parameters filled in from `c`.
/// \throws Input_error when `c` does not fill exactly the free parameters (field `where`).
Spline_input resolved(const Spline_input& in, const Spline_choice& c, const std::string& where = "choice");
/// Every node in double (a free node's u and v are zero vectors: resolve it first).
std::vector<Node<double>> evaluate_nodes_double(const Spline_input& s);
Vec3<double> evaluate_vector_double(const Expr3& v, const std::string& name);

/// Evaluates the expressions in MPFR at the current default precision.
/// \throws Input_error for a negative radicand, a division by zero, or a non-finite value.
Segment<Mpfr> evaluate_mpfr(const Segment_input& s);
/// Evaluates in MPFR at 256 bits, then rounds to double (nearly correctly rounded data).
Segment<double> evaluate_double(const Segment_input& s);

}  // namespace rmdf
