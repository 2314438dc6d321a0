// Certification of G1 splines (kind "spline", reports/CERTIFICATE.md): segments chained exactly,
// joints certified.  Segment j's data are nodes j and j + 1 and, for j > 0, the initial tangent
// is the chosen curve of segment j - 1's final velocity, each component rounded to 64 bits (the
// exact one has numbers that grow from segment to segment; the joint's tangent gap bounds the
// rounding); its curves start exactly where that curve ends (Certify_options::pin_start).
#include <cmath>
#include <map>
#include <stdexcept>

#include "rmdf/exact/decimal.hpp"
#include "rmdf/numeric/great_circle.hpp"
#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/claims.hpp"
#include "rmdf/verify/format.hpp"
#include "rmdf/verify/shape.hpp"
#include "rmdf/verify/verify.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

Expr3 rational_vector(const VR& v) {
    Expr3 e;
    for (int k = 0; k < 3; ++k) e[static_cast<std::size_t>(k)] = Expr::parse(to_string(v[k]), "t_i");
    return e;
}

/// Joint j (segments j - 1 and j): position and frame equal exactly, unit tangents within the threshold.
json joint_claim(std::size_t j, const Rational_curve& prev, const Rational_curve& cur) {
    const Rational_jet e = evaluate(prev, Rational(1)), s = evaluate(cur, Rational(0));
    auto eq = [](const VR& a, const VR& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
    const bool cont = eq(e.position, s.position) && eq(e.o, s.o) && eq(e.u, s.u) && eq(e.v, s.v);
    Lazy_arena arena;
    const Lazy_arena::Scope scope(arena);
    auto unit = [](const VR& v) {
        const Vec3<Lazy> x(Lazy(v.x), Lazy(v.y), Lazy(v.z));
        return x / norm(x);
    };
    const Lazy gap = norm(unit(e.velocity) - unit(s.velocity));
    const bool g1 = (gap - Lazy(format::tangent_gap_threshold())).sign() <= 0;
    Claim c{"joint",
            format::joint_statement(j - 1),
            cont && g1 ? Verdict::proved : Verdict::refuted,
            format::exact_rational,
            {{"position_and_frame_equal", cont}, {"tangent_gap_bound", decimal_text(gap, format::digits, Rounding::up)}}};
    return claims_json({c})[0];
}

}  // namespace

json choice_json(const std::optional<Spline_choice>& c) {
    json frames = json::array();
    if (!c) return {{"t_i", nullptr}, {"frames", frames}};
    for (const auto& f : c->frames) frames.push_back({{"node", f.first}, {"u", f.second[0]}, {"v", f.second[1]}});
    return {{"t_i", c->t_i ? json(*c->t_i) : json()}, {"frames", frames}};
}

json shape_json(const Motion_shape& s) {
    return {{"length", s.length},
            {"chord", s.chord},
            {"length_over_chord", s.length_over_chord},
            {"sweep", s.sweep},
            {"great_circle", s.great_circle},
            // (no ratio to a great circle shorter than 1e-6 rad, which the keys' rounding decides: as the checker)
            {"sweep_over_great_circle", s.great_circle >= great_circle::least_angle ? json(s.sweep_over_great_circle) : json()},
            {"horizon_tilt", s.horizon_tilt},
            {"lowest_key_z", s.lowest_key_z},
            {"lowest_z", s.lowest_z},
            {"below_lowest_key", s.below_lowest_key},
            {"below_relative", s.below_relative}};
}

json certify_spline(const std::string& given_text, const Spline_input& in, const Certify_options& opt) {
    if (in.has_free()) throw Input_error(in.free_tangent ? "t_i" : "nodes", "left to rmdf: choose the free parameters first (api::resolve_spline)");
    return certify_spline(given_text, in, in, std::nullopt, {}, opt);
}

namespace {

/// The certified chain of segments for given branch picks (by default the least great-circle
/// deviation, or the motion's labels); it stops at the first segment without an interpolant.
struct Chain {
    json wsegs = json::array(), segs = json::array(), asegs = json::array(), joints = json::array();
    bool refuted = false, undecided = false;
    long failed_at = -1;             ///< the segment without interpolant (its claims say so), or -1
    std::vector<long> unproved;      ///< the segments whose verdict is not proved (failed_at too), in order
    std::vector<std::size_t> forks;  ///< the segments where a branch was picked among two
    std::size_t witness_bytes = 0;   ///< the JSON of the witness curves so far (format::max_spline_witness_bytes)
};

Chain certify_chain(const Spline_input& in, const std::vector<char>& labels, const std::map<std::size_t, int>& overrides,
                    const Certify_options& opt0) {
    Chain ch;
    Rational_curve prev;
    bool have_prev = false;
    Expr3 t_i = in.t_i;
    for (std::size_t j = 0; j + 1 < in.nodes.size(); ++j) {
        Segment_input si;
        si.p_i = in.nodes[j][0], si.u_i = in.nodes[j][1], si.v_i = in.nodes[j][2];
        si.p_f = in.nodes[j + 1][0], si.u_f = in.nodes[j + 1][1], si.v_f = in.nodes[j + 1][2];
        si.t_i = t_i;
        Certify_options opt = opt0;
        opt.pin_start = have_prev ? &prev : nullptr;
        Certificate c;
        try {
            c = certify(si, opt);
        } catch (const Input_error& e) {
            // the segment's field as the spline's node field (p_f[1] of segment 1 is nodes[2].p[1]), as rmdf spline names
            // it (the twelfth run-through's F6: "segment 1 (nodes 1 -> 2): p_f: p_f: ...")
            std::string field = e.field, why = std::string(e.what()).substr(std::min(e.field.size() + 2, std::string(e.what()).size()));
            static const char* const ends[] = {"p_i", "u_i", "v_i", "p_f", "u_f", "v_f"};
            for (int k = 0; k < 6; ++k)
                if (field.rfind(ends[k], 0) == 0 && (field.size() == 3 || field[3] == '[' || field[3] == ',')) {
                    field = "nodes[" + std::to_string(j + (k >= 3 ? 1 : 0)) + "]." + std::string(1, ends[k][0]) + field.substr(3);
                    break;
                }
            if (why.rfind(e.field + ": ", 0) == 0) why = why.substr(e.field.size() + 2);
            throw Input_error(field, why + " (segment " + std::to_string(j) + ", nodes " + std::to_string(j) + " -> " + std::to_string(j + 1) + ")");
        }
        const Verdict v = c.overall();
        ch.refuted = ch.refuted || v == Verdict::refuted;
        ch.undecided = ch.undecided || v == Verdict::undecided;
        if (v != Verdict::proved) ch.unproved.push_back(static_cast<long>(j));
        // choose by the least great-circle deviation (section 5)
        int pick = 0;
        json deviations = json::array();
        json w = witness_json(c);
        {
            // measured on the witness as the checker measures it (rmdf/verify/shape.hpp)
            const Vec3<double> pi = evaluate_vector_double(in.nodes[j][0], "p"), pf = evaluate_vector_double(in.nodes[j + 1][0], "p");
            deviations = json::parse(canonical(rmdf::deviations(to_jv(w), {pi.x, pi.y, pi.z}, {pf.x, pf.y, pf.z})));
            if (c.curves.size() == 2 && deviations.size() == 2 && deviations[1].get<double>() < deviations[0].get<double>()) pick = 1;
        }
        if (j < labels.size() && c.curves.size() == 2) pick = c.curves[1].label == labels[j] ? 1 : 0;  // the motion's choice
        if (c.curves.size() == 2) {
            ch.forks.push_back(j);
            if (const auto o = overrides.find(j); o != overrides.end()) pick = o->second;
        }
        w["chosen"] = pick;
        ch.wsegs.push_back(w);
        // the curves' numbers grow along the spline (each pinned to the end of the one before): past the
        // checker's budget no certificate could be verified, so none is made
        // (a segment's curve holds at least the numbers of the one before it, so this segment's size times
        // the segments still to come, added to the sum so far, is a lower bound of the whole: stop as soon as
        // even that is past the budget)
        const std::size_t here = w.dump().size(), to_come = in.nodes.size() - 2 - j;
        ch.witness_bytes += here;
        if (ch.witness_bytes + here * to_come > format::max_spline_witness_bytes)
            throw Input_error(
                "nodes", "the spline's exact curves would pass the checker's budget of " + std::to_string(format::max_spline_witness_bytes) +
                             " bytes (" + std::to_string(ch.witness_bytes) + " after segment " + std::to_string(j) + " of " +
                             std::to_string(in.nodes.size() - 1) + ", about " + std::to_string(here) +
                             " more each; docs/trusted-base.md, Budgets): certify it as shorter splines, each starting where the one before ends");
        ch.segs.push_back({{"parsed", parsed_json(si)}, {"claims", claims_json(c.claims)}, {"verdict", to_string(v)}});
        ch.asegs.push_back({{"double_run", c.double_run ? double_run_json(*c.double_run) : json()},
                            {"double_agreement", double_agreement_json(c.double_agreement)},
                            {"enclosures", c.construction ? enclosures_json(*c.construction) : json()},
                            {"stages", c.stages},
                            {"deviations", deviations}});
        if (c.curves.empty()) {  // no curve: the motion stops here
            // (without interpolant only when that is what the segment's claims say; a construction left
            // undecided, by a budget of the exact stage, has no curve either, and is no proof that there is none)
            if (v != Verdict::undecided) ch.failed_at = static_cast<long>(j);
            break;
        }
        const Rational_curve& cur = c.curves[static_cast<std::size_t>(pick)];
        if (have_prev) {
            ch.joints.push_back(joint_claim(j, prev, cur));
            ch.refuted = ch.refuted || ch.joints.back()["verdict"] == "refuted";
        }
        prev = cur;
        have_prev = true;
        if (j + 2 >= in.nodes.size()) break;  // (the last segment: no tangent to chain)
        const Rational_jet end = evaluate(cur, Rational(1));
        try {
            t_i = rational_vector(VR(round_to_bits(end.velocity.x, 64), round_to_bits(end.velocity.y, 64), round_to_bits(end.velocity.z, 64)));
        } catch (const Input_error&) {
            // (the next segment's t_i is this one's final tangent, written in the certificate; a number past the
            // input reader's digits is one the checker cannot read back: not the user's t_i, the thirteenth red team's S3)
            throw Cannot_certify("segment " + std::to_string(j + 1) + "'s initial tangent, the final tangent of segment " + std::to_string(j) +
                                 " rounded to 64 bits, has more digits than the input reader takes");
        }
    }
    return ch;
}

}  // namespace

json certify_spline(const std::string& given_text, const Spline_input& given, const Spline_input& in, const std::optional<Spline_choice>& choice,
                    const std::vector<char>& labels, const Certify_options& opt0) {
    // A segment without interpolant refutes the motion, and a segment left undecided leaves it
    // undecided, only when its data are the statement's alone: no free roll up to its end node, no
    // chosen t_i, no branch picked before it, no curve before it (the checker requires it so:
    // verify/spline.cpp).  Where the picks made it, the other branches are tried (the latest fork
    // first, at most 16 chains); where rmdf's choice of rolls or t_i made it, there is nothing to
    // certify: that is said, not refuted.
    std::map<std::size_t, int> overrides;
    Chain ch = certify_chain(in, labels, overrides, opt0);
    // whether segment `at` (a failure, or the first unproved one) has data the choices made
    auto dep_at = [&](const Chain& c, long at) {
        if (at < 0) return false;
        if (at > 0) return true;  // (its t_i is the curve before it's final tangent: the witness's, within tolerance)
        if (choice && choice->t_i) return true;
        if (choice)
            for (const auto& f : choice->frames)
                if (f.first <= static_cast<std::size_t>(at) + 1) return true;
        for (std::size_t f : c.forks)
            if (f < static_cast<std::size_t>(at)) return true;
        return false;
    };
    // the first segment whose verdict (not proved: undecided, refuted or without interpolant) rests on a choice
    auto dependent = [&](const Chain& c) {
        for (long at : c.unproved)
            if (dep_at(c, at)) return at;
        return -1L;
    };
    auto depends_on_choice = [&](const Chain& c) { return dependent(c) >= 0; };
    for (int tries = 0; tries < 16 && depends_on_choice(ch); ++tries) {
        // flip the latest fork not yet flipped before that segment, and keep the earlier picks
        const long at = dependent(ch);
        long fork = -1;
        for (std::size_t f : ch.forks)
            if (f < static_cast<std::size_t>(at) && !overrides.count(f)) fork = static_cast<long>(f);
        if (fork < 0) break;
        std::map<std::size_t, int> next;
        for (const auto& o : overrides)
            if (o.first < static_cast<std::size_t>(fork)) next.insert(o);
        next[static_cast<std::size_t>(fork)] = 1 - ch.wsegs[static_cast<std::size_t>(fork)]["chosen"].get<int>();
        overrides = next;
        ch = certify_chain(in, labels, overrides, opt0);
    }
    if (depends_on_choice(ch) && dependent(ch) != ch.failed_at) {
        const long at = dependent(ch);
        const std::string seg = "segment " + std::to_string(at) + " (nodes " + std::to_string(at) + " -> " + std::to_string(at + 1) + ")";
        std::string why;
        for (const auto& c : ch.segs[static_cast<std::size_t>(at)]["claims"])
            if (c["verdict"] != "proved") {
                why = c["id"].get<std::string>() + " " + c["verdict"].get<std::string>();
                if (c.contains("evidence") && c["evidence"].contains("reason")) why += ": " + c["evidence"]["reason"].get<std::string>();
                break;
            }
        throw Undecided_by_choice(seg + " is not proved for the data that the choices before it give it (" + why +
                                  "), and no other pick of branches proves it: a spline's verdict rests on its keys alone, so no certificate is made "
                                  "(raise --max-degree, free the rolls, or split the motion at node " +
                                  std::to_string(at) + " and give its t_i)");
    }
    if (depends_on_choice(ch))
        throw No_interpolant("segment " + std::to_string(ch.failed_at) + " (nodes " + std::to_string(ch.failed_at) + " -> " +
                             std::to_string(ch.failed_at + 1) + ") admits no interpolant for the data that the choices before it give it (" +
                             (choice && (choice->t_i || !choice->frames.empty()) ? "rmdf's free rolls or t_i, " : "") +
                             "the branches picked and the final tangent of the curve before it, which the keys fix only within the "
                             "interpolation tolerance), and no other pick of branches carried the motion on: this is no refutation of "
                             "the keys (free the rolls, or split the motion at node " +
                             std::to_string(ch.failed_at) + " and give its t_i)");
    json& wsegs = ch.wsegs;
    const json &segs = ch.segs, &asegs = ch.asegs, &joints = ch.joints;
    const bool refuted = ch.refuted, undecided = ch.undecided;
    // the motion's shape, measured on the witness curves as the checker measures it again
    json shape;
    {
        std::vector<std::array<double, 3>> keys;
        for (const auto& n : in.nodes) {
            const Vec3<double> p = evaluate_vector_double(n[0], "p");
            keys.push_back({p.x, p.y, p.z});
        }
        shape = json::parse(canonical(shape_measures(to_jv(wsegs), keys)));
    }
    if (given.nodes.size() != in.nodes.size()) throw std::logic_error("certify_spline: the resolved spline has other nodes than the given one");
    json cert = {{"format", format::name},
                 {"version", format::version},
                 {"kind", "spline"},
                 {"statement", {{"input", given_text}, {"options", options_json(opt0)}}},
                 {"witness", {{"choice", choice_json(choice)}, {"segments", wsegs}}},
                 {"segments", segs},
                 {"joints", joints},
                 {"verdict", refuted ? "refuted" : (undecided ? "undecided" : "proved")},
                 {"annotations", {{"toolkit", toolkit_json()}, {"segments", asegs}, {"shape", shape}}}};
    seal(cert);
    return cert;
}

}  // namespace rmdf
