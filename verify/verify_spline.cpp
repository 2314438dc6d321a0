// The checker of spline certificates: each segment's certificate (reports/verify.cpp), and the
// joints re-derived from the curves.  Part of the trusted base.
#include "verify_common.hpp"

#include "rmdf/verify/signature.hpp"

namespace rmdf {

using namespace verify_detail;

Verification verify_spline_certificate(const json& cert, const std::string& trusted_key_pem) {
    Verification v;
    Checker ck(v);
    if (cert.is_object() && cert.contains("signature")) {
        std::string why;
        if (signature_valid(cert, why)) v.signer = cert["signature"]["public_key"].get<std::string>();
        else v.failures.push_back("signature: " + why);
    }
    if (!trusted_key_pem.empty()) {
        try {
            const std::string trusted = public_key_hex(trusted_key_pem);
            if (v.signer != trusted) v.failures.push_back(v.signer.empty() ? "signature: missing or not valid" : "signature.public_key: signed by another key than " + trusted_key_pem);
        } catch (const Signature_error& e) {
            v.failures.push_back(std::string("--trust: ") + e.what());
        }
    }
    try {
        if (ck.at(cert, "format", "certificate") != "rmdf-spline-certificate") ck.fail("format", "not an rmdf spline certificate");
        const json& segs = ck.at(cert, "segments", "certificate");
        const json& chosen = ck.at(cert, "chosen", "certificate");
        const json& joints = ck.at(cert, "joints", "certificate");
        if (!segs.is_array() || !chosen.is_array() || chosen.size() != segs.size()) {
            ck.fail("chosen", "one index per segment expected");
            return v;
        }
        bool refuted = false, undecided = false;
        Ends prev;
        for (std::size_t j = 0; j < segs.size(); ++j) {
            const std::string f = "segments[" + std::to_string(j) + "]";
            const Verification sv = verify_certificate(segs[j].dump());
            for (const std::string& x : sv.failures) v.failures.push_back(f + "." + x);
            refuted = refuted || ck.at(segs[j], "verdict", f) == "refuted";
            undecided = undecided || ck.at(segs[j], "verdict", f) == "undecided";
            const json& curves = ck.at(segs[j], "curves", f);
            const std::size_t c = chosen[j].get<std::size_t>();
            if (c >= curves.size()) {
                ck.fail("chosen[" + std::to_string(j) + "]", "no such curve");
                return v;
            }
            Ends e;
            if (!curve_ends(ck, curves[c], f + ".curves[" + std::to_string(c) + "]", e)) return v;
            if (j > 0) {
                // the joint: exact continuity of position and frame, and the initial tangent taken from the previous end
                const std::string jf = "joints[" + std::to_string(j - 1) + "]";
                const bool cont = prev.p1.x == e.p0.x && prev.p1.y == e.p0.y && prev.p1.z == e.p0.z && prev.u1.x == e.u0.x &&
                                  prev.u1.y == e.u0.y && prev.u1.z == e.u0.z && prev.v1.x == e.v0.x && prev.v1.y == e.v0.y &&
                                  prev.v1.z == e.v0.z && prev.o1.x == e.o0.x && prev.o1.y == e.o0.y && prev.o1.z == e.o0.z;
                const json& jc = ck.idx(joints, j - 1, "joints");
                if ((ck.at(jc, "verdict", jf) == "proved") != cont) ck.fail(jf + ".verdict", "position/frame continuity does not agree");
                // t_i of this segment is the previous final tangent (rounded to 64 bits a component)
                const Segment_input si = read_segment(parse_json_keeping_numbers(ck.at(ck.at(segs[j], "input", f), "given_text", f).get<std::string>()));
                VR t;
                for (int k = 0; k < 3; ++k) t[k] = evaluate_rational(si.t_i[static_cast<std::size_t>(k)], f + ".t_i");
                {
                    const Interval_precision prec(40);
                    const Vec3<Interval> a = enc(prev.t1), b = enc(t);
                    if (!(dot(t, prev.t1) > 0) || !(upper(dist(a / norm(a), b / norm(b))).convert_to<double>() <= 1e-15))
                        ck.fail(f + ".input.t_i", "is not the final tangent of the previous segment's curve");
                }
                // the tangent continuity bound
                const Interval_precision prec(40);
                const Vec3<Interval> a = enc(prev.t1), b = enc(e.t0);
                const Interval miss = dist(a / norm(a), b / norm(b));
                const Rational claimed = ck.decimal(ck.at(ck.at(jc, "evidence", jf), "tangent_gap_bound", jf + ".evidence"), jf + ".evidence.tangent_gap_bound");
                if (claimed < to_rational(upper(miss))) ck.fail(jf + ".evidence.tangent_gap_bound", "does not hold");
                refuted = refuted || ck.at(jc, "verdict", jf) == "refuted";
                undecided = undecided || ck.at(jc, "verdict", jf) == "undecided";
            }
            prev = e;
        }
        const std::string overall = refuted ? "refuted" : (undecided ? "undecided" : "proved");
        if (ck.at(cert, "verdict", "certificate") != overall) ck.fail("verdict", "does not follow from the segments and joints");
        if (v.failures.empty()) v.checked.push_back("spline: every segment certificate and every joint re-derived");
    } catch (const Failed&) {
    } catch (const std::exception& e) {
        ck.fail("certificate", std::string("malformed: ") + e.what());
    }
    return v;
}


}  // namespace rmdf
