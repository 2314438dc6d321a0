// The commands' work, from input text to JSON (api/include/rmdf/api/api.hpp).
#include "rmdf/api/api.hpp"

#include <algorithm>
#include <functional>
#include <array>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>

#include "rmdf/exact/lazy.hpp"
#include "rmdf/exact_core/core_exact.hpp"
#include "rmdf/numeric/frames.hpp"
#include "rmdf/api/motion.hpp"
#include "rmdf/api/output.hpp"
#include "rmdf/platform/output.hpp"
#include "rmdf/verify/format.hpp"
#include "rmdf/verify/signature.hpp"

namespace rmdf::api {

namespace {

Segment_input read_segment_text(const std::string& text) { return read_segment(parse_json_keeping_numbers(text)); }

/// An admissible interpolant is never dropped silently: one refused by max_degree is warned
/// about (and listed in the output's "refused"); with none left the command fails with the reason.
template <class T> void report_left_out(const Construction<T>& c, const Options& o, const Warn& warn) {
    std::string refused;
    for (const Beta_branch<T>& b : c.branch) {
        if (b.refused) {
            if (warn)
                warn(std::string("branch ") + b.label + " is admissible but its rho needs the degree k = " + b.refused_k + ", above --max-degree " +
                     std::to_string(o.max_degree) + ": left out");
            refused += (refused.empty() ? "" : ", ") + std::string(1, b.label) + " (k = " + b.refused_k + ")";
        }
        if (b.overflow)
            throw Double_limit(
                "p_f", std::string("the degree k of rho for branch ") + b.label + " overflows double (o_f too close to o_i for double arithmetic)");
    }
    if (c.count == 0 && !refused.empty())
        throw No_interpolant("every admissible interpolant needs a degree k of rho above --max-degree " + std::to_string(o.max_degree) + ": " +
                             refused);
    if (c.count == 0) throw No_interpolant("condition (35), o_f . f_i cos(beta) + o_f . g_i sin(beta) > 0, fails for both beta_A and beta_B");
}

/// A rounded run (double, MPFR) whose condition (35) was decided within rounding of zero may print
/// an interpolant the data do not have, or miss one they have: said, never silent.
template <class T> void warn_within_rounding(const Decision_log& log, const Construction<T>& c, const Warn& warn) {
    if (!warn) return;
    for (int k = 0; k < 2; ++k) {
        const Branch b = k == 0 ? Branch::admissible_A : Branch::admissible_B;
        if (!log.within_rounding(b)) continue;
        char v[64];
        std::snprintf(v, sizeof v, "%.3g", Scalar_traits<T>::to_double(c.branch[k].w_dot_f));
        warn(std::string("the ") + Scalar_traits<T>::name() + " run is unreliable here: condition (35) for beta_" + c.branch[k].label +
             " is w . f_i = " + v + ", within rounding error of 0, so whether branch " + c.branch[k].label +
             " is admissible is rounding's decision, not the data's: rmdf certify (or --arith interval) decides it exactly");
    }
}

/// Steps 1-7 on one segment: the data validated and in the standard frame, and every admissible
/// interpolant (none dropped silently).
template <class T> struct Run {
    Prepared<T> p;
    Construction<T> c;
};
template <class T> Run<T> run(const Segment<T>& seg, const Options& o, const Warn& warn) {
    Run<T> r;
    r.p = prepare(seg, o.tolerance);
    Context<T> ctx;
    construct(r.p.data, ctx, r.c, construct_options(o, false));
    report_left_out(r.c, o, warn);
    warn_within_rounding(ctx.log, r.c, warn);
    return r;
}

template <class T> json construct_or_sample(const Segment<T>& seg, const Options& o, bool sample, int digits, const Warn& warn) {
    const Run<T> r = run(seg, o, warn);
    const Prepared<T>& p = r.p;
    const Construction<T>& c = r.c;
    Writer<T> w;
    w.digits = digits;
    return sample ? sample_json(p, c, o.samples, w) : construct_json(p, c, w);
}

/// arith interval and exact: the certified construction (intervals, escalating to exact signs).
json certified_output(const Segment_input& in, const Options& o, bool sample, const Warn& warn) {
    // validate exactly as the double path does (same errors, same order; o_f = o_i decided exactly
    // below: in double directions 1e-300 apart are one); data beyond double range are validated in MPFR instead
    try {
        prepare(evaluate_double(in), o.tolerance, Distinct_check::exactly_later);
    } catch (const Double_range_error&) {
        const unsigned saved = Mpfr::default_precision();
        Mpfr::default_precision(60);
        try {
            prepare(evaluate_mpfr(in), o.tolerance, Distinct_check::exactly_later);
        } catch (...) {
            Mpfr::default_precision(saved);
            throw;
        }
        Mpfr::default_precision(saved);
    }
    const Certify_options co = certify_options(o);
    const Exact_data ex = exact_data(in, o.exact_seconds);
    if (!ex.decided) throw std::runtime_error("the data-level predicates stayed undecided: " + ex.undecided_why);
    if (ex.o_f_equals_o_i) throw Input_error("p_f", "o_f equals o_i exactly (the scheme needs o_f != o_i)");
    const Certified_construction cc = certified_construction(in, co, ex.known);
    if (!cc.decided) throw std::runtime_error("the certified construction stayed undecided at " + cc.undecided_at);
    report_left_out(cc.c, o, warn);
    const Interval_precision prec(cc.digits10);
    if (o.arith == "exact") {
        const std::vector<Rational_curve> curves = emit_curves(cc, in, co);
        return sample ? exact_sample_json(curves, o.samples) : exact_construct_json(curves);
    }
    Writer<Interval> w;
    json j = sample ? sample_json(cc.p, cc.c, o.samples, w) : construct_json(cc.p, cc.c, w);
    j["stages"] = cc.stages;
    return j;
}

json construct_or_sample_text(const std::string& text, const Options& o, bool sample, const Warn& warn) {
    check(o);
    if (sample && o.samples > 1000000)
        throw Input_error("n", "more than 1e6 samples do not fit a JSON document in memory: stream them (rmdf sample -o FILE, --format csv|npy)");
    const Segment_input in = read_segment_text(text);
    if (o.arith == "double") return construct_or_sample(evaluate_double(in), o, sample, 17, warn);
    if (o.arith == "interval" || o.arith == "exact") return certified_output(in, o, sample, warn);
    // MPFR: the working precision carries 10 guard digits beyond those printed.
    Mpfr::default_precision(static_cast<unsigned>(o.digits + 10));
    return construct_or_sample(evaluate_mpfr(in), o, sample, o.digits, warn);
}

}  // namespace

void check(const Options& o) {
    if (o.arith != "double" && o.arith != "mpfr" && o.arith != "interval" && o.arith != "exact")
        throw Input_error("arith", "must be double, mpfr, interval or exact (got '" + o.arith + "')");
    if (o.digits < 10 || o.digits > 10000) throw Input_error("digits", "must lie in [10, 10000]");
    if (!(o.tolerance >= 0 && o.tolerance <= format::max_tolerance_double)) throw Input_error("tolerance", "must lie in [0, 1e-3]");
    if (o.max_degree != 0 && (o.max_degree < 2 || o.max_degree > format::max_degree_option))
        throw Input_error("max_degree", "must be 0 (no limit) or from 2 to " + std::to_string(format::max_degree_option));
    if (!o.parametrization.empty() && o.parametrization != "paper" && o.parametrization != "balanced")
        throw Input_error("parametrization", "must be paper or balanced (got '" + o.parametrization + "')");
    if (o.samples < 1 || o.samples > 100000000) throw Input_error("n", "the number of samples must lie in [1, 1e8]");
    // (in mpfr, interval and exact arithmetic every sample is held: 300,000 in intervals took 1.23 GB and 36 s,
    // the nineteenth red team's R3; 100,000 about 0.4 GB)
    if (o.samples > 100000 && o.arith != "double")
        throw Input_error(
            "n", "more than 1e5 samples in " + o.arith + " arithmetic (each held, about 4 KB): more are streamed in double only (--arith double)");
    if (!(o.exact_seconds >= 0.1 && o.exact_seconds <= 86400)) throw Input_error("exact_seconds", "must lie in [0.1, 86400]");
}

Parametrization parametrization(const Options& o, bool spline) {
    if (o.parametrization.empty()) return spline ? Parametrization::balanced : Parametrization::paper;
    return o.parametrization == "balanced" ? Parametrization::balanced : Parametrization::paper;
}

Construct_options construct_options(const Options& o, bool spline) {
    Construct_options co;
    co.parametrization = parametrization(o, spline);
    co.max_degree = o.max_degree;
    return co;
}

Certify_options certify_options(const Options& o, bool spline) {
    Certify_options co;
    co.tolerance = o.tolerance + 0.0;  // (-0 is 0: a certificate never says "-0.0")
    co.max_degree = o.max_degree;
    co.exact_seconds = o.exact_seconds;
    co.parametrization = parametrization(o, spline);
    return co;
}

json construct(const std::string& text, const Options& o, const Warn& warn) { return construct_or_sample_text(text, o, false, warn); }
json sample(const std::string& text, const Options& o, const Warn& warn) { return construct_or_sample_text(text, o, true, warn); }

std::vector<Sampled> sample_arrays(const std::string& text, const Options& o, const Warn& warn) {
    check(o);
    if (o.arith == "interval") throw Input_error("arith", "interval samples are enclosures, not numbers: use double, mpfr or exact for arrays");
    if (o.samples > 10000000) throw Input_error("n", "more than 1e7 samples as arrays (1 GB each): stream them with rmdf sample --format npy");
    std::vector<Sampled> out;
    const auto n = static_cast<std::size_t>(o.samples);
    if (o.arith == "double") {
        const Run<double> r = run(evaluate_double(read_segment_text(text)), o, warn);
        const Prepared<double>& p = r.p;
        const Construction<double>& c = r.c;
        for (int s = 0; s < c.count; ++s) {
            Sampled a;
            a.branch = c.solution[s].label;
            a.t.resize(n);
            for (auto* v : {&a.position, &a.o, &a.u, &a.v}) v->resize(3 * n);
            for (std::size_t j = 0; j < n; ++j) a.t[j] = n == 1 ? 0.0 : static_cast<double>(j) / static_cast<double>(n - 1);
            evaluate_frames(frame_kernel(c.solution[s], p.R), a.t.data(), n, a.position.data(), a.o.data(), a.u.data(), a.v.data());
            out.push_back(std::move(a));
        }
        return out;
    }
    const json j = sample(text, o, warn);  // mpfr (decimal strings) or exact (nearest doubles)
    auto num = [](const json& x) { return x.is_number() ? x.get<double>() : std::stod(x.get<std::string>()); };
    for (const json& sol : j["solutions"]) {
        Sampled a;
        a.branch = sol["branch"].get<std::string>()[0];
        for (const json& smp : sol["samples"]) {
            a.t.push_back(num(smp["t"]));
            for (const auto& [key, dst] :
                 {std::pair<const char*, std::vector<double>*>{"position", &a.position}, {"o", &a.o}, {"u", &a.u}, {"v", &a.v}})
                for (const json& x : smp[key]) dst->push_back(num(x));
        }
        out.push_back(std::move(a));
    }
    return out;
}

namespace {

/// One sample as nlohmann's dump(2) writes it inside "samples" (keys sorted; 8 spaces deep).
void json_sample(std::ostream& out, double t, const double* p, const double* o, const double* u, const double* v) {
    auto num = [](double x) { return json(x).dump(); };
    auto vec = [&](const char* key, const double* a, bool last) {
        out << "          \"" << key << "\": [\n            " << num(a[0]) << ",\n            " << num(a[1]) << ",\n            " << num(a[2])
            << "\n          ]" << (last ? "\n" : ",\n");
    };
    out << "        {\n";
    vec("o", o, false);
    vec("position", p, false);
    out << "          \"t\": " << num(t) << ",\n";
    vec("u", u, false);
    vec("v", v, true);
    out << "        }";
}

/// NumPy's format 1.0 header of a little-endian float64 array of `shape` (Python's tuple text).
void npy_header(std::ostream& out, const std::string& shape) {
    std::string h = "{'descr': '<f8', 'fortran_order': False, 'shape': " + shape + ", }";
    while ((10 + h.size() + 1) % 64 != 0) h += ' ';
    h += '\n';
    const unsigned short len = static_cast<unsigned short>(h.size());
    out.write("\x93NUMPY\x01\x00", 8);
    out.put(static_cast<char>(len & 0xff));
    out.put(static_cast<char>(len >> 8));
    out << h;
}

}  // namespace

bool is_spline_text(const std::string& text) {
    try {
        const json j = parse_json_keeping_numbers(text);
        return j.is_object() && j.contains("nodes");
    } catch (const Input_error&) {
        return false;  // (the segment's reader says what is wrong)
    }
}

namespace {
/// The spline's motion sampled at o.samples times, spaced evenly over its key times: `keys` gets the key times
/// first, then `each` every sample as it is made (none kept: rmdf sample of a spline held 1e7 samples, 1.6 GB --
/// the sixteenth red team's R1).
void each_spline_sample(const std::string& text, const Options& o, const std::function<void(const std::vector<double>&)>& keys,
                        const std::function<void(double, int, double, const Frame_jet<double>&)>& each) {
    check(o);
    if (o.arith != "double") throw Input_error("arith", "a spline's motion is sampled in double (its choices and timing are): use --arith double");
    if (o.samples > 10000000) throw Input_error("n", "more than 1e7 samples of a spline");
    if (!(o.duration >= 0.001 && o.duration <= 1e6)) throw Input_error("duration", "must lie in [0.001, 1e6] seconds");
    const Resolved_spline r = resolve_spline(text, o);
    const std::vector<Spline_segment<double>> sp = spline(r, o);
    const Motion_timing m = key_timing(sp, r.in.times, o.duration);
    keys(m.key_time);
    const auto n = static_cast<std::size_t>(o.samples);
    const double t0 = m.key_time.front(), t1 = m.key_time.back();
    const int last = static_cast<int>(sp.size()) - 1;
    for (std::size_t j = 0; j < n; ++j) {
        const double time = n == 1 ? t0 : (j + 1 == n ? t1 : t0 + (t1 - t0) * static_cast<double>(j) / static_cast<double>(n - 1));
        double s = 0;
        const Frame_jet<double> f = evaluate_timed(sp, m, time, &s);
        const int seg = std::clamp(static_cast<int>(std::floor(s)), 0, last);
        each(time, seg, s - seg, f);
    }
}
}  // namespace

Spline_samples sample_spline(const std::string& text, const Options& o) {
    Spline_samples out;
    auto push = [](std::vector<double>& dst, const Vec3<double>& v) { dst.insert(dst.end(), {v.x, v.y, v.z}); };
    each_spline_sample(
        text, o, [&](const std::vector<double>& k) { out.key_time = k; },
        [&](double time, int seg, double t, const Frame_jet<double>& f) {
            out.time.push_back(time);
            out.segment.push_back(seg);
            out.t.push_back(t);
            push(out.position, f.position);
            push(out.o, f.o);
            push(out.u, f.u);
            push(out.v, f.v);
        });
    return out;
}

namespace {
void spline_sample_stream(const std::string& text, const Options& o, const std::string& format, std::ostream& out) {
    const auto n = static_cast<std::size_t>(o.samples);
    char line[640];
    std::size_t j = 0;
    each_spline_sample(
        text, o,
        [&](const std::vector<double>& key_time) {
            if (format == "json") {
                out << "{\n  \"kind\": \"spline\",\n  \"key_times\": [";
                for (std::size_t k = 0; k < key_time.size(); ++k) {
                    std::snprintf(line, sizeof line, "%s%.17g", k ? ", " : "", key_time[k]);
                    out << line;
                }
                out << "],\n  \"samples\": [\n";
            }
            if (format == "csv") out << "time,segment,t,x,y,z,ox,oy,oz,ux,uy,uz,vx,vy,vz\n";
            if (format == "npy") npy_header(out, "(" + std::to_string(n) + ", 15)");
        },
        [&](double time, int seg, double t, const Frame_jet<double>& f) {
            const Vec3<double>&P = f.position, &O = f.o, &U = f.u, &V = f.v;
            if (format == "json") {
                std::snprintf(
                    line, sizeof line,
                    "    {\"time\": %.17g, \"segment\": %d, \"t\": %.17g, \"position\": [%.17g, %.17g, %.17g], \"o\": [%.17g, %.17g, %.17g], "
                    "\"u\": [%.17g, %.17g, %.17g], \"v\": [%.17g, %.17g, %.17g]}%s\n",
                    time, seg, t, P.x, P.y, P.z, O.x, O.y, O.z, U.x, U.y, U.z, V.x, V.y, V.z, j + 1 < n ? "," : "");
                out << line;
            } else if (format == "csv") {
                std::snprintf(line, sizeof line, "%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", time,
                              seg, t, P.x, P.y, P.z, O.x, O.y, O.z, U.x, U.y, U.z, V.x, V.y, V.z);
                out << line;
            } else {
                const double row[15] = {time, static_cast<double>(seg), t, P.x, P.y, P.z, O.x, O.y, O.z, U.x, U.y, U.z, V.x, V.y, V.z};
                out.write(reinterpret_cast<const char*>(row), sizeof row);
            }
            ++j;
        });
    if (format == "json") out << "  ]\n}\n";
    if (!out) throw Write_error("the samples' stream", errno ? errno : EIO);  // (the caller names the file)
}
}  // namespace

void sample_stream(const std::string& text, const Options& o, const std::string& format, std::ostream& out, const Warn& warn) {
    check(o);
    if (format != "json" && format != "csv" && format != "npy") throw Input_error("format", "must be json, csv or npy");
    if (is_spline_text(text)) {
        spline_sample_stream(text, o, format, out);
        return;
    }
    if (o.arith != "double") {
        if (format != "json") throw Input_error("format", "csv and npy samples are written in double: use --arith double");
        out << sample(text, o, warn).dump(2) << "\n";
        return;
    }
    const Run<double> r = run(evaluate_double(read_segment_text(text)), o, warn);
    const Prepared<double>& p = r.p;
    const Construction<double>& c = r.c;
    const auto n = static_cast<std::size_t>(o.samples);
    constexpr std::size_t chunk = 4096;
    std::vector<double> t(chunk), pos(3 * chunk), fo(3 * chunk), fu(3 * chunk), fv(3 * chunk), row(13 * chunk);
    if (format == "json") out << "{\n  \"arith\": \"double\",\n  \"solutions\": [";
    if (format == "csv") out << "branch,t,x,y,z,ox,oy,oz,ux,uy,uz,vx,vy,vz\n";
    if (format == "npy") npy_header(out, "(" + std::to_string(c.count) + ", " + std::to_string(n) + ", 13)");
    char line[512];
    for (int s = 0; s < c.count; ++s) {
        const Frame_kernel K = frame_kernel(c.solution[s], p.R);
        if (format == "json") out << (s ? "," : "") << "\n    {\n      \"branch\": \"" << c.solution[s].label << "\",\n      \"samples\": [\n";
        for (std::size_t base = 0; base < n; base += chunk) {
            const std::size_t m = std::min(chunk, n - base);
            for (std::size_t j = 0; j < m; ++j) t[j] = n == 1 ? 0.0 : static_cast<double>(base + j) / static_cast<double>(n - 1);
            evaluate_frames(K, t.data(), m, pos.data(), fo.data(), fu.data(), fv.data());
            for (std::size_t j = 0; j < m; ++j) {
                const double* P = &pos[3 * j];
                const double* O = &fo[3 * j];
                const double* U = &fu[3 * j];
                const double* V = &fv[3 * j];
                if (format == "json") {
                    if (base + j) out << ",\n";
                    json_sample(out, t[j], P, O, U, V);
                } else if (format == "csv") {
                    std::snprintf(line, sizeof line, "%c,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                                  c.solution[s].label, t[j], P[0], P[1], P[2], O[0], O[1], O[2], U[0], U[1], U[2], V[0], V[1], V[2]);
                    out << line;
                } else {
                    double* r = &row[13 * j];
                    r[0] = t[j];
                    for (int q = 0; q < 3; ++q) r[1 + q] = P[q], r[4 + q] = O[q], r[7 + q] = U[q], r[10 + q] = V[q];
                }
            }
            if (format == "npy")
                out.write(reinterpret_cast<const char*>(row.data()),
                          static_cast<std::streamsize>(13 * m * sizeof(double)));     // little-endian, as this machine
            if (!out) throw Write_error("the samples' stream", errno ? errno : EIO);  // (the caller names the file)
        }
        if (format == "json") out << "\n      ]\n    }";
    }
    if (format == "json") out << "\n  ]\n}\n";
}

namespace {
/// Every certificate the library writes is first checked by the checker: one it rejects is a bug
/// (of the certifier or of the checker), reported as such and never written.
/// The checker on the certificate's own bytes (the text written; dumped once, #28).
void self_check_text(const std::string& text) {
    const Verification v = verify_certificate(text);
    if (v.ok()) return;
    // data beyond the checker's exact stage: a certificate nobody can check is not one
    if (v.status == Verification::Status::cannot_verify) throw Cannot_certify(v.undecidable);
    std::string why;
    for (std::size_t k = 0; k < v.failures.size() && k < 5; ++k) why += (why.empty() ? "" : "; ") + v.failures[k];
    throw std::logic_error("the checker does not accept the certificate written for these data (please report): " + why);
}
void self_check(const json& cert) { self_check_text(cert.dump(2) + "\n"); }
}  // namespace

Certified certify(const std::string& text, const Options& o, const std::string& sign_key) {
    check(o);
    const json raw = parse_json_keeping_numbers(text);
    Certified out;
    if (raw.is_object() && raw.contains("nodes")) {
        const Resolved_spline r = resolve_spline(text, o);
        out.certificate = certify_spline(text, r.in, r.resolved, r.choice, r.labels, certify_options(o, true));
        out.verdict = out.certificate["verdict"].get<std::string>();
    } else {
        const Segment_input in = read_segment(raw);
        const Certify_options co = certify_options(o);
        out.segment = rmdf::certify(in, co);
        out.certificate = certificate_file(*out.segment, text, in, co);
        out.verdict = to_string(out.segment->overall());
    }
    out.text = out.certificate.dump(2) + "\n";
    self_check_text(out.text);
    if (!sign_key.empty()) {
        sign_certificate(out.certificate, sign_key);
        out.text = out.certificate.dump(2) + "\n";
    }
    return out;
}

Verification verify(const std::string& text, const std::string& trust) { return verify_certificate(text, trust); }

json audit(const std::string& data_text, const std::string& curve_text, const Options& o) {
    check(o);
    try {
        json cert = audit_curve(data_text, curve_text, certify_options(o));
        self_check(cert);
        return cert;
    } catch (const json::exception& e) {  // a field of the wrong JSON type that no check named
        std::string m = e.what();         // (in the project's words: without nlohmann's "[json.exception.type_error.302] ")
        if (m.rfind("[json.exception.", 0) == 0 && m.find("] ") != std::string::npos) m = m.substr(m.find("] ") + 2);
        throw Input_error("curve", "malformed curve: " + m);
    }
}

std::string track_format(const std::string& f) {
    auto ends = [&](const char* e) {
        const std::string s(e);
        return f.size() >= s.size() && f.compare(f.size() - s.size(), s.size(), s) == 0;
    };
    return ends(".csv") ? "csv" : (ends(".json") ? "json" : "gltf");
}

Track_audit audit_track(const std::string& bytes, const std::string& format, double half_fov, const std::string& camera, const std::string& base_dir,
                        const Vec3<double>& target, const std::string& target_node) {
    if (format != "gltf" && format != "glb" && format != "csv" && format != "json") throw Input_error("format", "must be gltf, glb, csv or json");
    if (!(half_fov >= 0 && half_fov <= 3.2)) throw Input_error("half_fov", "must lie in [0, 3.2] radians");
    if (!camera.empty() && (format == "csv" || format == "json"))
        throw Input_error("camera", "names a camera of a glTF file; a " + format + " track holds one");
    std::vector<std::string> warnings;
    Track_audit a =
        rmdf::audit_track(read_track(bytes, format == "glb" ? "gltf" : format, camera, base_dir, target_node, &warnings), half_fov, target);
    a.target_node = target_node;
    a.warnings = warnings;
    return a;
}

Track_audit audit_track_file(const std::string& path, const std::string& format, double half_fov, const std::string& camera,
                             const Vec3<double>& target, const std::string& target_node) {
    const std::size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
    const std::string bytes = read_file_limited(path, max_track_bytes);
    try {
        return audit_track(bytes, format.empty() ? track_format(path) : format, half_fov, camera, dir.empty() ? "/" : dir, target, target_node);
    } catch (const Input_error& e) {
        // what is wrong in the file is said of the file ("t.csv: line 1: not a CSV track ..."); the options name themselves
        static const char* const options[] = {"format", "half_fov", "camera", "target", "target_node"};
        if (std::find(std::begin(options), std::end(options), e.field) != std::end(options)) throw;
        const std::string why = std::string(e.what()).substr(e.field.size() + 2);
        if (path == "-" && format.empty() && e.field.rfind("gltf", 0) == 0)  // (a JSON track: the eighteenth red team's C8)
            throw Input_error("standard input: " + e.field,
                              why + " (standard input is read as glTF unless --format csv or --format json says otherwise)");
        throw Input_error((path == "-" ? std::string("standard input") : path) + ": " + e.field, why);
    }
}

namespace {
/// The shortest decimal (no exponent) that reads back as x: the chosen parameters as exact text.
std::string decimal_of(double x) {
    char b[400];
    const auto r = std::to_chars(b, b + sizeof b, x, std::chars_format::fixed);
    return std::string(b, r.ptr);
}
std::array<std::string, 3> decimals(const Vec3<double>& v) { return {decimal_of(v.x), decimal_of(v.y), decimal_of(v.z)}; }
}  // namespace

namespace {
Resolved_spline resolve_spline_in_double(const std::string& text, const Options& o);
}  // namespace

Resolved_spline resolve_spline(const std::string& text, const Options& o) {
    try {
        Resolved_spline r = resolve_spline_in_double(text, o);
        for (std::size_t k = 0; k < r.resolved.nodes.size(); ++k)  // (the motion is measured and flown in double)
            evaluate_vector_double(r.resolved.nodes[k][0], "nodes[" + std::to_string(k) + "].p");
        return r;
    } catch (const Double_range_error& e) {
        // a spline's free parameters, its shape and its export are computed in double: for a spline a value
        // beyond double is bad input (a segment's certify reads it exactly)
        throw Input_error(e.field, "beyond the range of double: a spline's choices, shape and export are computed in double (scale the scene)");
    }
}

namespace {
Resolved_spline resolve_spline_in_double(const std::string& text, const Options& o) {
    check(o);
    Resolved_spline r;
    r.in = read_spline(parse_json_keeping_numbers(text));
    r.resolved = r.in;
    // a spline's choices (free rolls, t_i, branches) and its shape are made in double: a key whose
    // coordinates are subnormal has lost its digits there (orbit keys times 1e-320 came out "no
    // interpolant"); the scheme is scale-free, so the user can scale the scene
    double nearest = HUGE_VAL, farthest = 0;
    std::size_t near_node = 0, far_node = 0;
    for (std::size_t k = 0; k < r.in.nodes.size(); ++k) {
        const std::string f = "nodes[" + std::to_string(k) + "].p";
        const double d = norm(evaluate_vector_double(r.in.nodes[k][0], f));
        if (d > 0 && !(d >= 1e-300 && d <= 1e300)) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.3g", d);
            throw Input_error(f, std::string("|p| = ") + buf +
                                     " is outside [1e-300, 1e300], where a spline's choices, made in double, lose their digits (scale the scene)");
        }
        if (d > 0 && d < nearest) nearest = d, near_node = k;
        if (d > farthest) farthest = d, far_node = k;
    }
    if (!r.in.has_free()) return r;
    // two consecutive keys exactly on one ray from the object: o_f = o_i, which no choice of the free parameters
    // mends -- bad input, as for a keyed spline (the twelfth run-through's F3: exit 12, and its advice led to exit 3);
    // within 1e-12 of one ray but off it, a limit of double (motion_choice.cpp)
    for (std::size_t k = 0; k + 1 < r.in.nodes.size(); ++k) {
        const std::string fa = "nodes[" + std::to_string(k) + "].p", fb = "nodes[" + std::to_string(k + 1) + "].p";
        const Vec3<double> a = evaluate_vector_double(r.in.nodes[k][0], fa), b = evaluate_vector_double(r.in.nodes[k + 1][0], fb);
        if (!(norm(a) > 0 && norm(b) > 0 && norm(a / norm(a) - b / norm(b)) < 1e-12)) continue;
        try {
            Lazy_arena arena;
            const Lazy_arena::Scope scope(arena);
            const Vec3<Lazy> x = evaluate_lazy(r.in.nodes[k][0], fa), y = evaluate_lazy(r.in.nodes[k + 1][0], fb);
            const Vec3<Lazy> c = cross(x, y);
            if (c.x.sign() == 0 && c.y.sign() == 0 && c.z.sign() == 0 && dot(x, y).sign() > 0)
                throw Input_error(fb, "o_f = p_f/|p_f| equals o_i = p_i/|p_i| for segment " + std::to_string(k) + " (nodes " + std::to_string(k) +
                                          " -> " + std::to_string(k + 1) +
                                          "): the two keys lie on one ray from the object (the scheme needs o_f != o_i; move a node off the ray)");
        } catch (const Lazy_undecidable&) {}  // (then double says what it can)
    }
    // distances 60 decades apart: the search for the free parameters takes seconds (1e300 apart: 9.5 s)
    if (farthest > 1e60 * nearest) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "|p| = %.3g is below 1e-60 times |nodes[%zu].p| = %.3g", nearest, far_node, farthest);
        throw Input_error(
            "nodes[" + std::to_string(near_node) + "].p",
            std::string(buf) + ": a spline with free rolls or t_i spans at most 60 decades of distance (key them, or split the motion)");
    }
    Motion_freedom m;
    for (std::size_t k = 0; k < r.in.nodes.size(); ++k) {
        const std::string f = "nodes[" + std::to_string(k) + "]";
        m.p.push_back(evaluate_vector_double(r.in.nodes[k][0], f + ".p"));
        if (r.in.free_roll[k]) m.frame.emplace_back();
        else
            m.frame.push_back(
                std::array<Vec3<double>, 2>{evaluate_vector_double(r.in.nodes[k][1], f + ".u"), evaluate_vector_double(r.in.nodes[k][2], f + ".v")});
    }
    if (!r.in.free_tangent) m.t_i = evaluate_vector_double(r.in.t_i, "t_i");
    Choice_options co;
    co.construct = construct_options(o, true);
    const Motion_choice mc = choose_motion(m, o.tolerance, co);
    Spline_choice c;
    if (r.in.free_tangent) c.t_i = decimals(mc.t_i);
    for (std::size_t k = 0; k < r.in.nodes.size(); ++k)
        if (r.in.free_roll[k]) c.frames.push_back({k, {decimals(mc.u[k]), decimals(mc.v[k])}});
    r.resolved = resolved(r.in, c);
    r.choice = c;
    r.labels = mc.labels;
    r.constructions = mc.constructions;
    return r;
}
}  // namespace

std::vector<Spline_segment<double>> spline(const Resolved_spline& r, const Options& o) {
    return construct_spline(evaluate_nodes_double(r.resolved), evaluate_vector_double(r.resolved.t_i, "t_i"), o.tolerance, construct_options(o, true),
                            r.labels);
}

std::vector<Spline_segment<double>> spline(const std::string& text, const Options& o) { return spline(resolve_spline(text, o), o); }

namespace {
/// The segments of a double spline whose (35) was decided within rounding of zero, said (warn_within_rounding).
void warn_unreliable_segments(const std::vector<Spline_segment<double>>& sp, const Warn& warn) {
    if (!warn) return;
    for (std::size_t j = 0; j < sp.size(); ++j) {
        warn_within_rounding(sp[j].log, sp[j].c, [&](const std::string& w) {
            warn("segment " + std::to_string(j) + " (nodes " + std::to_string(j) + " -> " + std::to_string(j + 1) + "): " + w +
                 "; the branch flown here may not be the one certify proves");
        });
    }
}
}  // namespace

json spline_json(const std::string& text, const Options& o, const Warn& warn) {
    const Resolved_spline r = resolve_spline(text, o);
    const std::vector<Spline_segment<double>> sp = spline(r, o);
    warn_unreliable_segments(sp, warn);
    json j = api::spline_json(sp);
    if (!r.labels.empty())
        for (json& s : j["segments"])
            if (s["admissible"] == 2) s["why"] = "the motion's choice: the least length over the chord polyline (rmdf/numeric/motion_choice.hpp)";
    std::vector<Vec3<double>> keys;
    for (const auto& n : r.resolved.nodes) keys.push_back(evaluate_vector_double(n[0], "p"));
    j["choice"] = choice_json(r.choice);
    if (r.choice) j["choice"]["measure"] = "path length over the chord polyline through the keys, minimized over the free rolls, t_i and branches";
    j["shape"] = shape_json(measure_shape(sp, keys));
    return j;
}

std::vector<Keyframe> keys(const std::string& text, const Options& o, double fps, double duration, const std::string& by, Motion_timing* timing,
                           const Warn& warn) {
    if (!(fps >= 0.01 && fps <= 10000)) throw Input_error("fps", "must lie in [0.01, 10000]");
    if (!(duration >= 0.001 && duration <= 1e6)) throw Input_error("duration", "must lie in [0.001, 1e6] seconds");
    if (by != "keys" && by != "t" && by != "arclength") throw Input_error("by", "must be keys, t or arclength");
    const Resolved_spline r = resolve_spline(text, o);
    const std::vector<Spline_segment<double>> sp = spline(r, o);
    warn_unreliable_segments(sp, warn);
    if (by != "keys") {
        if (!r.in.times.empty()) throw Input_error("by", "the nodes carry key times: --by " + by + " would move the keys off them (use --by keys)");
        return keyframes(sp, fps, duration, by == "arclength");
    }
    const Motion_timing m = key_timing(sp, r.in.times, duration);
    if (timing) *timing = m;
    return timed_keyframes(sp, m, fps);
}

std::string export_bytes(const std::vector<Keyframe>& keys, const std::string& format, const std::string& up) {
    if (format != "gltf" && format != "glb" && format != "csv") throw Input_error("format", "must be gltf, glb or csv");
    if (up != "z" && up != "y") throw Input_error("up", "must be z (the input is +Z up: converted to glTF's +Y up) or y");
    if (format == "csv") return to_csv(keys);
    std::vector<Keyframe> k = keys;
    if (up == "z") z_up_to_y_up(k);
    return format == "gltf" ? to_gltf(k) : to_glb(k);
}

std::string version() { return RMDF_VERSION; }

}  // namespace rmdf::api
