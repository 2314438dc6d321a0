// Spline certificates: the segments derived from the spline's statement (its nodes and t_i): the
// data of segment j are nodes j and j + 1, its t_i (j > 0) the final velocity of segment j - 1's
// chosen curve with each component rounded to 64 bits; the segments end with the first that has
// no interpolant; the joints (count = segments - 1) are derived from the two curves they join.
// Part of the checker's trusted base.
#include "check.hpp"

#include "rmdf/exact/decimal.hpp"
#include "rmdf/exact/quadratic_tower.hpp"
#include "rmdf/verify/format.hpp"
#include "rmdf/verify/shape.hpp"

namespace rmdf::verify_detail {

namespace {

Expr3 rational_vector(const VR& v) {
    Expr3 e;
    for (int k = 0; k < 3; ++k) e[static_cast<std::size_t>(k)] = Expr::parse(text(v[k]), "t_i");
    return e;
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}

/// Which branch a witness picked is its choice (rmdf's: the least great-circle deviation, unless a
/// later segment then has no interpolant, or a free motion's search picks for length): a pick of the
/// larger deviation said as it is ("segment 0 picks B, of larger ..."), else "".
std::string larger_deviation_pick(std::size_t j, const Jv& devs, char mine, char other, std::size_t chosen) {
    // (keys whose directions lie within 1e-6 rad of the same or the opposite fix no great circle: no deviation is
    // measured, and the pick is no least one -- the fifteenth red team's P1: "checked ... least" was said of it)
    if (devs.items.empty())
        return "segment " + std::to_string(j) + " picks " + std::string(1, mine) +
               ": its keys' directions lie within 1e-6 rad of the same or the opposite, where no great-circle deviation is measured";
    if (devs.items.size() != 2 ||
        !(std::strtod(devs.items[chosen].text.c_str(), nullptr) > std::strtod(devs.items[1 - chosen].text.c_str(), nullptr)))
        return "";
    return "segment " + std::to_string(j) + " picks " + std::string(1, mine) + ", of larger great-circle deviation (" + devs.items[chosen].text +
           " against " + std::string(1, other) + "'s " + devs.items[1 - chosen].text + ")";
}

bool equal(const VR& a, const VR& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

Jv joint(std::size_t j, const Ends& prev, const Ends& cur) {
    const bool cont = equal(prev.p1, cur.p0) && equal(prev.o1, cur.o0) && equal(prev.u1, cur.u0) && equal(prev.v1, cur.v0);
    auto unit = [](const VR& v) {
        const LV x(Lazy(v.x), Lazy(v.y), Lazy(v.z));
        return x / norm(x);
    };
    const Lazy gap = norm(unit(prev.t1) - unit(cur.t0));
    const bool g1 = (gap - Lazy(format::tangent_gap_threshold())).sign() <= 0;
    return make_claim("joint", format::joint_statement(j - 1), cont && g1 ? "proved" : "refuted", format::exact_rational,
                      Jv::object({{"position_and_frame_equal", Jv::of(cont)}, {"tangent_gap_bound", Jv::string_value(up(gap))}}));
}

/// witness.choice: {"t_i": null or [x, y, z], "frames": [{"node": k, "u": V, "v": V}]}, each
/// number decimal text; it must fill exactly the parameters the statement leaves free.
Spline_input resolved_by_choice(Reader& rd, const Spline_input& in, const Jv& choice) {
    const std::string p = "witness.choice";
    rd.object(choice, p, {"t_i", "frames"});
    auto vec = [&](const Jv& v, const std::string& f) {
        const Jv& a = rd.array_of(v, f, 3);
        std::array<std::string, 3> out;
        for (std::size_t c = 0; c < 3; ++c) {
            out[c] = rd.string(a.items[c], f + "[" + std::to_string(c) + "]", 400);
            Rational q;
            if (!decimal_value(out[c], q))
                rd.reject(f + "[" + std::to_string(c) + "]", "expected a decimal, found \"" + utf8_prefix(out[c], 40) + "\"");
        }
        return out;
    };
    Spline_choice c;
    const Jv& t = rd.member(choice, p, "t_i");
    if (!t.is(Jv::Kind::null)) c.t_i = vec(t, p + ".t_i");
    const Jv& frames = rd.array(rd.member(choice, p, "frames"), p + ".frames", 0, in.nodes.size());
    for (std::size_t k = 0; k < frames.items.size(); ++k) {
        const std::string f = p + ".frames[" + std::to_string(k) + "]";
        const Jv& fr = rd.object(frames.items[k], f, {"node", "u", "v"});
        const long long node = rd.integer(rd.member(fr, f, "node"), f + ".node", 1, static_cast<long long>(in.nodes.size()) - 1);
        c.frames.push_back({static_cast<std::size_t>(node), {vec(rd.member(fr, f, "u"), f + ".u"), vec(rd.member(fr, f, "v"), f + ".v")}});
    }
    try {
        return resolved(in, c, p);
    } catch (const Input_error& e) {
        rd.reject(e.field, std::string(e.what()).substr(e.field.size() + 2));
    }
    return in;
}

/// A measure the certificate records (annotations.shape, a segment's deviations) against the one
/// measured here on the verified witness (rmdf/verify/shape.hpp).
void check_measures(Reader& rd, const Jv& recorded, const Jv& derived, const std::string& p) {
    rd.derived(p, derived);
    std::string why;
    if (!same_measures(recorded, derived, why)) rd.fail(p, why);
}

std::array<double, 3> key_of(const Expr3& p) {
    const Vec3<double> v = evaluate_vector_double(p, "p");
    return {v.x, v.y, v.z};
}

/// What a spline's check established, in the words the checker prints.
void say_checked(Verification& v, std::size_t nodes, std::size_t free_rolls, bool chosen_t, std::size_t j, long exact_signs, std::size_t joint_count,
                 const std::vector<std::string>& other_picks) {
    v.checked.push_back("statement: the spline reads (" + std::to_string(nodes) +
                        " nodes); segment j's data are nodes j, j + 1 and, for j > 0, the previous chosen curve's final velocity rounded to 64 bits");
    if (free_rolls > 0 || chosen_t)
        v.checked.push_back("witness.choice: rmdf's choice of " + std::to_string(free_rolls) + " free roll(s)" +
                            (chosen_t ? " and the initial tangent" : "") +
                            " fills exactly what the statement leaves free; each segment's data checks hold the chosen frames to the tolerance");
    v.checked.push_back("segments: " + std::to_string(j) + ", each derived as a segment certificate is, field for field (" +
                        exact_signs_text(exact_signs) + ")");
    v.checked.push_back("joints: " + std::to_string(joint_count) + ", position and frame compared exactly, the tangent gap bounded");
    v.checked.push_back(
        "annotations.shape and each segment's deviations: measured again on the verified witness curves, equal to within 1e-9 (lengths relative to "
        "the keys' chord)");
    v.checked.push_back(other_picks.empty()
                            ? std::string("branch picks: where a segment has two interpolants, the one of least great-circle deviation")
                            : "branch picks: " + joined(other_picks) + ": the witness's picks, and the motion is certified as picked");
}

}  // namespace

void check_spline_certificate(Reader& rd, Verification& v, const Jv& root) {
    rd.object(root, "certificate", {"format", "version", "kind", "statement", "witness", "segments", "joints", "verdict", "annotations", "digests"},
              {"signature"});
    const Jv& stj = rd.object(rd.member(root, "certificate", "statement"), "statement", {"input", "options"});
    const Segment_statement options = read_options(rd, stj, "statement");
    Spline_input spline;
    try {
        spline = read_spline(parse_json_keeping_numbers(read_input_text(rd, stj, "statement", "input")));
    } catch (const Input_error& e) {
        rd.reject("statement.input", std::string("does not read as a spline: ") + e.what());
    }
    const std::size_t n_max = spline.nodes.size() - 1;
    const Jv& wit = rd.object(rd.member(root, "certificate", "witness"), "witness", {"choice", "segments"});
    // the free parameters (rolls of nodes given by p only, an absent t_i): the certifier's choice is a
    // witness; the segments are derived from the statement with it filled in (no search here)
    spline = resolved_by_choice(rd, spline, rd.member(wit, "witness", "choice"));
    const Jv& wsegs = rd.array(rd.member(wit, "witness", "segments"), "witness.segments", 1, n_max);
    {
        // the exact work grows with the witness's numbers along the spline: bounded before any is done
        std::size_t bytes = 0;
        std::vector<const Jv*> todo{&wsegs};
        while (!todo.empty()) {
            const Jv* x = todo.back();
            todo.pop_back();
            bytes += x->text.size();
            for (const Jv& i : x->items) todo.push_back(&i);
            for (const auto& m : x->members) todo.push_back(&m.second);
        }
        if (bytes > format::max_spline_witness_bytes)
            throw Lazy_undecidable("witness.segments: the spline's curves hold " + std::to_string(bytes) +
                                   " bytes of numbers, above the checker's budget of " + std::to_string(format::max_spline_witness_bytes) +
                                   " (docs/trusted-base.md, Budgets): split the motion into shorter splines");
    }
    const Jv& ann = rd.object(rd.member(root, "certificate", "annotations"), "annotations", {"toolkit", "segments", "shape"});
    check_toolkit(rd, rd.member(ann, "annotations", "toolkit"), "annotations.toolkit");
    const Jv& asegs = rd.array_of(rd.member(ann, "annotations", "segments"), "annotations.segments", wsegs.items.size());
    Jv segments = Jv::array(), joints = Jv::array();
    Expr3 t_i = spline.t_i;
    Pin pin;
    // the witness's choices: free rolls (by node), a chosen t_i, the latest branch picked among two
    std::vector<std::size_t> free_nodes;
    const Jv& wchoice = rd.member(wit, "witness", "choice");
    const bool chosen_t = !rd.member(wchoice, "witness.choice", "t_i").is(Jv::Kind::null);
    for (const Jv& f : rd.member(wchoice, "witness.choice", "frames").items)
        if (const Jv* node = f.find("node")) free_nodes.push_back(static_cast<std::size_t>(std::strtoul(node->text.c_str(), nullptr, 10)));
    long fork = -1;
    std::vector<std::string> other_picks;  // the forks where the witness picked the branch of larger deviation
    long exact_signs = 0;
    struct Measure {
        const Jv* recorded;
        Jv derived;
        std::string path;
    };
    std::vector<Measure> measures;
    std::size_t j = 0;
    for (; j < n_max; ++j) {
        const std::string w = "witness.segments[" + std::to_string(j) + "]", a = "annotations.segments[" + std::to_string(j) + "]";
        if (j >= wsegs.items.size())
            rd.reject("witness.segments", "holds " + std::to_string(wsegs.items.size()) + " segments; the spline has an interpolant on segment " +
                                              std::to_string(j - 1) + ", so segment " + std::to_string(j) + " must follow");
        Segment_statement st = options;
        st.in.p_i = spline.nodes[j][0], st.in.u_i = spline.nodes[j][1], st.in.v_i = spline.nodes[j][2];
        st.in.p_f = spline.nodes[j + 1][0], st.in.u_f = spline.nodes[j + 1][1], st.in.v_f = spline.nodes[j + 1][2];
        st.in.t_i = t_i;
        st.field = "statement.input (segment " + std::to_string(j) + ", nodes " + std::to_string(j) + " -> " + std::to_string(j + 1) + ")";
        st.spline = true;
        const Jv& as = rd.object(asegs.items[j], a, {"double_run", "double_agreement", "enclosures", "stages", "deviations"});
        check_stages(rd, rd.member(as, a, "stages"), a + ".stages");
        Tower_budget budget(Tower::max_run_work);  // each segment's check its own tower work
        const Tower_budget::Scope budget_scope(budget);
        Lazy_arena arena;
        const Lazy_arena::Scope scope(arena);
        const Segment_result r = check_segment(rd, st, pin, wsegs.items[j], as, w, a, v.checked);
        // the great-circle deviation of each verified curve, measured again (compared after the claims)
        measures.push_back({&rd.member(as, a, "deviations"), deviations(wsegs.items[j], key_of(spline.nodes[j][0]), key_of(spline.nodes[j + 1][0])),
                            a + ".deviations"});
        exact_signs += arena.exact_signs();
        segments.push(Jv::object({{"parsed", parsed_of(st.in)}, {"claims", r.claims}, {"verdict", Jv::string_value(r.verdict)}}));
        // a verdict other than proved is a fact about the statement only when this segment's data are
        // the statement's alone: no free roll up to its end node, no chosen t_i, no branch picked among
        // two before it, and no curve before it (segment j's t_i is the final tangent of segment j - 1's
        // curve, which the statement fixes only within the interpolation tolerance: a curve turned by
        // 1e-10 moves it), so only segment 0 can be refuted or left undecided; elsewhere another choice
        // may carry the motion on (or prove what this one leaves open)
        auto rests_on_choice = [&]() -> std::string {
            if (chosen_t) return "witness.choice.t_i";
            if (j > 0)
                return "its t_i, the final tangent of segment " + std::to_string(j - 1) + "'s curve (witness.segments[" + std::to_string(j - 1) +
                       "]), which the statement fixes only within the interpolation tolerance";
            for (std::size_t node : free_nodes)
                if (node <= j + 1) return "the free roll of node " + std::to_string(node) + " (witness.choice.frames)";
            if (fork >= 0) return "the branch picked on segment " + std::to_string(fork) + " (witness.segments[" + std::to_string(fork) + "].chosen)";
            return "";
        };
        if (!r.has_interpolant) {
            rd.integer(rd.member(wsegs.items[j], w, "chosen"), w + ".chosen", 0, 0);
            const std::string why = rests_on_choice();
            if (!why.empty())
                rd.reject(w, "admits no interpolant for the data that the witness's choice gives it (" + why +
                                 "): a certificate refutes only what its statement determines");
            ++j;
            break;
        }
        if (r.verdict != "proved") {
            const std::string why = rests_on_choice();
            if (!why.empty())
                rd.reject(w, "is " + r.verdict + " for the data that the witness's choice gives it (" + why +
                                 "): a spline's verdict rests only on what its statement determines, so every segment after a choice must be proved");
        }
        const std::size_t chosen = static_cast<std::size_t>(
            rd.integer(rd.member(wsegs.items[j], w, "chosen"), w + ".chosen", 0, static_cast<long long>(r.curves.size()) - 1));
        if (r.curves.size() == 2) {
            fork = static_cast<long>(j);
            const std::string note = larger_deviation_pick(j, measures.back().derived, r.curves[chosen].branch, r.curves[1 - chosen].branch, chosen);
            if (!note.empty()) other_picks.push_back(note);
        }
        const Ends& e = r.ends[chosen];
        if (pin.on) {
            // the scheme's spline starts segment j where segment j - 1's chosen curve ends (its frame and
            // point, exactly, and its final direction as t_i): a joint that fails is a fault of the witness
            joints.push(joint(j, pin.prev, e));
            if (joints.items.back().find("verdict")->text != "proved")
                rd.reject(w + ".curves[" + std::to_string(chosen) + "]", "does not continue segment " + std::to_string(j - 1) +
                                                                             "'s chosen curve: the joint's position, frame or direction differ (" +
                                                                             brief(*joints.items.back().find("evidence"), 120) + ")");
        }
        pin.on = true;
        pin.prev = e;
        t_i = rational_vector(VR(round_to_bits(e.t1.x, 64), round_to_bits(e.t1.y, 64), round_to_bits(e.t1.z, 64)));
    }
    if (wsegs.items.size() != j)
        rd.reject("witness.segments", "holds " + std::to_string(wsegs.items.size()) + " segments, the checker derives " + std::to_string(j));
    compare(rd, rd.member(root, "certificate", "segments"), segments, "segments");
    compare(rd, rd.member(root, "certificate", "joints"), joints, "joints");
    // the segments' deviations and the motion's shape, measured again on the verified witness (when the
    // witness holds the whole motion; after the claims, so that a wrong verdict is the first failure named)
    for (const Measure& m : measures) check_measures(rd, *m.recorded, m.derived, m.path);
    {
        std::vector<std::array<double, 3>> keys;
        for (const auto& node : spline.nodes) keys.push_back(key_of(node[0]));
        check_measures(rd, rd.member(ann, "annotations", "shape"), shape_measures(wsegs, keys), "annotations.shape");
    }
    Jv all = Jv::array();
    for (const Jv& s : segments.items) all.push(Jv::object({{"verdict", *s.find("verdict")}}));
    for (const Jv& c : joints.items) all.push(Jv::object({{"verdict", *c.find("verdict")}}));
    v.verdict = overall(all);
    compare(rd, rd.member(root, "certificate", "verdict"), Jv::string_value(v.verdict), "verdict");
    say_checked(v, spline.nodes.size(), free_nodes.size(), chosen_t, j, exact_signs, joints.items.size(), other_picks);
    v.annotations.push_back("segments' double_run, enclosures, stages: recorded; checked as for a segment");
}

}  // namespace rmdf::verify_detail
