// `rmdf fuzz`: the cases of the campaign (exact rational data near o_f = +-i), their
// conditioning, and one JSON line per case (the double run against the certified one).
#include "rmdf/campaign/campaign.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/certify.hpp"
#include "rmdf/input/exact_input.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

std::uint64_t splitmix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

json vec(const VR& v) { return json::array({to_string(v.x), to_string(v.y), to_string(v.z)}); }

double as_double(const json& j) {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
        try {
            return std::stod(j.get<std::string>());
        } catch (const std::exception&) {}
    }
    return std::nan("");
}

/// How far the solutions of y are from those of x (the reference): for each solution of x the
/// nearest of y, by the largest coefficient difference of A relative to max(1, |coefficient of x|),
/// and the worst of these (the measure of double-agreement, without the enclosure).  \pre y.count > 0.
template <class T> double coefficient_distance(const Construction<Mpfr>& x, const Construction<T>& y) {
    using Tr = Scalar_traits<Mpfr>;
    double worst = 0;
    for (int n = 0; n < x.count; ++n) {
        double scale = 1, best = HUGE_VAL;
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k) scale = std::max(scale, std::abs(Tr::to_double(x.solution[n].A[j][k])));
        for (int m = 0; m < y.count; ++m) {
            double dist = 0;
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 4; ++k)
                    dist = std::max(dist, std::abs(Tr::to_double(Mpfr(x.solution[n].A[j][k] - Mpfr(y.solution[m].A[j][k])))) / scale);
            best = std::min(best, dist);
        }
        worst = std::max(worst, best);
    }
    return worst;
}

}  // namespace

json campaign_case_data(const Campaign_options& o, long index, double& eps, std::string& near) {
    std::mt19937_64 rng(splitmix(o.seed * 0x100000001B3ull + static_cast<std::uint64_t>(index)));
    std::uniform_real_distribution<double> u01(0, 1);
    std::uniform_int_distribution<int> small(-5, 5), pos(1, 6);
    near = o.near == "both" ? (index % 2 ? "-i" : "+i") : o.near;
    const double e = std::exp(std::log(o.eps_min) + u01(rng) * (std::log(o.eps_max) - std::log(o.eps_min)));
    // o_f = ((1 - s^2), 2 s a, 2 s b) / (1 + s^2), (a, b) a rational point of the unit circle,
    // s a double (an exact rational): the angle from +-i is exactly 2 atan(s).
    const double sd = std::tan(e / 2);
    eps = 2 * std::atan(sd);
    const Rational s = exact(sd);
    Rational w(small(rng), pos(rng));
    w.canonicalize();
    const Rational ca = (1 - w * w) / (1 + w * w), cb = 2 * w / (1 + w * w);
    const Rational sx = near == "+i" ? 1 : -1;
    const VR of(sx * (1 - s * s) / (1 + s * s), 2 * s * ca / (1 + s * s), 2 * s * cb / (1 + s * s));
    // the rotation taking i to o_f, then a random roll about i: the final frame R(q)(i, j, k)
    QR q(1 + of.x, 0, -of.z, of.y);
    if (norm2(q) == 0) q = QR(0, 0, 1, 0);  // o_f = -i exactly: a half turn about j
    int r1 = small(rng), r2 = small(rng);
    if (r1 == 0 && r2 == 0) r1 = 1;
    q = q * QR(r1, r2, 0, 0);
    const VR uf = rotate(q, VR(0, 1, 0)), vf = rotate(q, VR(0, 0, 1));
    VR t(small(rng), small(rng), small(rng));
    if (t.y == 0 && t.z == 0) t.y = 1;
    const Rational di(pos(rng), 2), df(pos(rng), 2);
    QR Q(small(rng), small(rng), small(rng), small(rng));
    if (norm2(Q) == 0) Q = QR(1, 0, 0, 0);
    auto R = [&](const VR& x) { return rotate(Q, x); };
    return {{"p_i", vec(di * R(VR(1, 0, 0)))},
            {"u_i", vec(R(VR(0, -1, 0)))},
            {"v_i", vec(R(VR(0, 0, -1)))},
            {"p_f", vec(df * R(of))},
            {"u_f", vec(R(uf))},
            {"v_f", vec(R(vf))},
            {"t_i", vec(R(t))}};
}

namespace {

/// The parameters at which frames are compared: t = j/16 and, where the paper's parametrization
/// near o_f = +i moves fastest, t = 2^-m and 1 - 2^-m for m = 6, 9, ..., 48.
const std::vector<std::pair<long, int>>& frame_samples() {
    static const std::vector<std::pair<long, int>> s = [] {
        std::vector<std::pair<long, int>> v;  // t = n / 2^e
        for (long j = 0; j <= 16; ++j) v.push_back({j, 4});
        for (int m = 6; m <= 48; m += 3) {
            v.push_back({1, m});
            v.push_back({(1L << m) - 1, m});
        }
        return v;
    }();
    return s;
}

/// The frames (o, u, v) in the user's coordinates of every solution at the sample parameters.
template <class T> std::vector<std::vector<Vec3<double>>> frames_of(const Construction<T>& c, const Mat3<T>& R) {
    std::vector<std::vector<Vec3<double>>> out;
    for (int n = 0; n < c.count; ++n) {
        std::vector<Vec3<double>> f;
        for (const auto& [num, e] : frame_samples()) {
            Vec3<T> o, u, v;
            frame_at(c.solution[n], T(num) / T(1L << e), o, u, v);
            for (const Vec3<T>& x : {Vec3<T>(R * o), Vec3<T>(R * u), Vec3<T>(R * v)})
                f.push_back({Scalar_traits<T>::to_double(x.x), Scalar_traits<T>::to_double(x.y), Scalar_traits<T>::to_double(x.z)});
        }
        out.push_back(f);
    }
    return out;
}

/// The same for the emitted exact curves, evaluated in MPFR at 30 digits (their coefficients
/// and rotation converted once; the frame (13) of B = A W*, rotated by R(q)).
std::vector<std::vector<Vec3<double>>> frames_of(const std::vector<Rational_curve>& curves) {
    const Interval_precision prec(30);  // (compared with a double run's frames: 30 digits leave no trace in a double)
    auto mp = [](const Rational& q) {
        Mpfr x;
        mpfr_set_q(x.backend().data(), q.get_mpq_t(), MPFR_RNDN);
        return x;
    };
    std::vector<std::vector<Vec3<double>>> out;
    for (const Rational_curve& c : curves) {
        Solution<Mpfr> s;
        for (int j = 0; j < 3; ++j) {
            s.A[j] = Quat<Mpfr>(mp(c.A[j].w), mp(c.A[j].x), mp(c.A[j].y), mp(c.A[j].z));
            s.W[j] = Quat<Mpfr>(mp(c.W[j].w), mp(c.W[j].x), mp(c.W[j].y), mp(c.W[j].z));
        }
        Mat3<Mpfr> R;
        {
            Vec3<Mpfr> col[3];
            frame_of(Quat<Mpfr>(mp(c.q.w), mp(c.q.x), mp(c.q.y), mp(c.q.z)), col[0], col[1], col[2]);
            R = Mat3<Mpfr>::from_columns(col[0], col[1], col[2]);
        }
        Construction<Mpfr> one;
        one.count = 1;
        one.solution[0] = s;
        out.push_back(frames_of(one, R)[0]);
    }
    return out;
}

/// For each solution of x (the reference) the nearest of y by the largest distance of a frame
/// vector at matched parameters, and the worst of these: how differently a camera flies.  \pre y nonempty.
double frames_distance(const std::vector<std::vector<Vec3<double>>>& x, const std::vector<std::vector<Vec3<double>>>& y) {
    double worst = 0;
    for (const auto& fx : x) {
        double best = HUGE_VAL;
        for (const auto& fy : y) {
            double d = 0;
            for (std::size_t k = 0; k < fx.size(); ++k) d = std::max(d, norm(fx[k] - fy[k]));
            best = std::min(best, d);
        }
        worst = std::max(worst, best);
    }
    return worst;
}

}  // namespace

json campaign_conditioning(const Segment_input& in, const Campaign_options& o, long index, double tolerance, const Double_run* dbl,
                           const Decision_log* known) {
    // The exact data moved by one unit in the last place of their doubles (each coordinate, a random
    // sign), and rounded to their doubles (what the double run is given); the movement of the solution
    // is then forced by the problem, whatever formulas compute it.  Both solutions in MPFR at 60 digits, matched by the curve.
    // The unmoved solution takes the exact data-level decisions (an exact zero is noise in MPFR); both
    // take the same Moebius factor a = 2^e as the certified one (a choice, not a result).
    const Interval_precision prec(60);
    using Tr = Scalar_traits<Mpfr>;
    Construct_options copt;
    copt.parametrization = o.parametrization;
    Decision_log exponents;
    if (known)
        for (int b = 0; b < 2; ++b) exponents.set_exponent(b, known->get_exponent(b));
    const Segment<Mpfr> s0 = evaluate_mpfr(in);
    Context<Mpfr> c0;
    c0.known = known;
    Construction<Mpfr> x0;
    const Prepared<Mpfr> p0 = prepare(s0, tolerance);
    construct(p0.data, c0, x0, copt);
    const auto f0 = frames_of(x0, p0.R);
    std::mt19937_64 rng(splitmix(o.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(index) + 0xC0FFEEull));
    double forced = 0, forced_frames = 0;
    bool count_changes = false, degree_changes = false;
    // A perturbed solution against the unmoved one: the number of interpolants, their degrees k, and
    // (when these agree) the movement of the coefficients and of the camera frames.
    auto compare = [&](const Segment<Mpfr>& s1) {
        Context<Mpfr> c1;
        c1.known = &exponents;
        Construction<Mpfr> x1;
        const Prepared<Mpfr> p1 = prepare(s1, tolerance);
        construct(p1.data, c1, x1, copt);
        if (x1.count != x0.count) {
            count_changes = true;
            return;
        }
        if (x0.count == 0) return;
        // the degree k = max(2, floor(q) + 1) changes, or could: the bound q of (46) moves (matched by the
        // nearest q) by as much as its distance to the nearest integer above 2
        for (int n = 0; n < x0.count; ++n) {
            const Mpfr q0 = -x0.solution[n].mu * x0.s_i / x0.c_i;
            Mpfr moved = -1;
            bool same = false;
            for (int m = 0; m < x1.count; ++m) {
                same = same || x0.solution[n].rho.k == x1.solution[m].rho.k;
                const Mpfr d = boost::multiprecision::abs(Mpfr(-x1.solution[m].mu * x1.s_i / x1.c_i - q0));
                if (moved < 0 || d < moved) moved = d;
            }
            const Mpfr margin = boost::multiprecision::abs(Mpfr(q0 - boost::multiprecision::round(q0)));
            // (ten times the movement: a double computation adds a few ulps to the half ulp of its rounded data)
            degree_changes = degree_changes || !same || (q0 > 1.5 && 10 * moved >= margin);
        }
        forced = std::max(forced, coefficient_distance(x0, x1));
        forced_frames = std::max(forced_frames, frames_distance(f0, frames_of(x1, p1.R)));
    };
    // The data as the double run sees them: each coordinate rounded to the nearest double.
    {
        const Segment<double> sd = evaluate_double(in);
        Segment<Mpfr> s1;
        const Vec3<double>* from[] = {&sd.p_i, &sd.u_i, &sd.v_i, &sd.p_f, &sd.u_f, &sd.v_f, &sd.t_i};
        Vec3<Mpfr>* to[] = {&s1.p_i, &s1.u_i, &s1.v_i, &s1.p_f, &s1.u_f, &s1.v_f, &s1.t_i};
        for (int v = 0; v < 7; ++v)
            for (int k = 0; k < 3; ++k) (*to[v])[k] = Mpfr((*from[v])[k]);
        compare(s1);
    }
    // The final frame rolled about o_f by +-2^-53 rad (u_f, v_f move by one ulp of 1): at the double root
    // of the squared (51) (v_f = k2) the number of interpolants can hinge on the sign of such a roll.
    for (const int sg : {1, -1}) {
        Segment<Mpfr> s1 = s0;
        const Mpfr th = Mpfr(sg) * boost::multiprecision::ldexp(Mpfr(1), -53);
        const Mpfr ct = boost::multiprecision::cos(th), st = boost::multiprecision::sin(th);
        s1.u_f = ct * s0.u_f + st * s0.v_f;
        s1.v_f = ct * s0.v_f - st * s0.u_f;
        compare(s1);
    }
    // Two random sign patterns, each also with the signs of the final data (p_f, u_f, v_f) flipped: near
    // o_f = +i the solution is sensitive to the direction of o_f relative to o_i, and a pattern that moves
    // p_i and p_f alike (they are nearly parallel there) would hide that; one of each pair does not.
    int sign[21] = {};
    for (int trial = 0; trial < 4; ++trial) {
        if (trial % 2 == 0)
            for (int& x : sign) x = (rng() & 1) ? 1 : -1;
        else
            for (int f = 9; f < 18; ++f) sign[f] = -sign[f];
        Segment<Mpfr> s1 = s0;
        int f = 0;
        for (Vec3<Mpfr>* v : {&s1.p_i, &s1.u_i, &s1.v_i, &s1.p_f, &s1.u_f, &s1.v_f, &s1.t_i})
            for (int k = 0; k < 3; ++k, ++f) {
                const double d = std::abs(Tr::to_double((*v)[k]));
                const double ulp = std::nextafter(d, HUGE_VAL) - d;
                (*v)[k] += Mpfr(sign[f] * ulp);
            }
        compare(s1);
    }
    json out = {{"count_changes", count_changes}, {"degree_changes", degree_changes}, {"digits", 60}, {"perturbations", 7}};
    if (x0.count > 0) {  // (no solution: nothing to move)
        out["forced_coefficients"] = forced;
        out["forced_frames"] = forced_frames;
    }
    // the double run's own error against the same MPFR solution (the certified bound of double-agreement also holds the
    // width of the enclosure, which near -i is far wider than the double run's error)
    if (dbl && dbl->c.count > 0 && x0.count > 0) {
        out["double_coefficients"] = coefficient_distance(x0, dbl->c);
        out["double_frames"] = frames_distance(f0, frames_of(dbl->c, dbl->p.R));
    }
    return out;
}

namespace {

/// What the certificate says of the case: the certified interpolants, the double run's, every
/// verdict, the disagreements and the double run's certified error bounds.
void certified_summary(const Certificate& c, json& line, json& errors) {
    json verdicts = json::object();
    json certified = {{"count", c.curves.size()}, {"labels", json::array()}, {"k", json::array()}};
    for (const Rational_curve& rc : c.curves) {
        certified["labels"].push_back(std::string(1, rc.label));
        certified["k"].push_back(integer_json(rc.k()));
    }
    const Construction<double>& cd = c.double_run->c;
    json dbl = {{"count", cd.count}, {"labels", json::array()}, {"k", json::array()}};
    for (int n = 0; n < cd.count; ++n) {
        dbl["labels"].push_back(std::string(1, cd.solution[n].label));
        dbl["k"].push_back(integer_json(cd.solution[n].rho.k));
    }
    for (const Claim& cl : c.claims) {
        const std::string& id = cl.id;
        const json& ev = cl.evidence;
        verdicts[id] = to_string(cl.verdict);
        if (id.rfind("proposition-", 0) == 0 && ev.value("applies", false)) certified["proposition"] = id;
        // (an undecided claim has no branches in its evidence, only a reason)
        const bool branches = ev.is_object() && ev.contains("branches") && ev["branches"].is_array() && !ev["branches"].empty();
        if (id == "constraint-12" && branches)
            errors["constraint_12_residual"] = as_double(ev["branches"][0].value("double_run_residual_max_abs", json()));
        if (id == "omega-dot-o" && branches)
            errors["sup_u_prime_dot_v"] = as_double(ev["branches"][0].value("double_curve_sup_abs_u_prime_dot_v_bound", json()));
    }
    line["certified"] = certified;
    line["double"] = dbl;
    line["verdicts"] = verdicts;
    line["verdict"] = to_string(c.overall());
    // the double run's agreement is an annotation of the certificate, no part of its verdicts
    bool agrees = false;
    if (c.double_agreement) {
        const json& ev = c.double_agreement->evidence;
        agrees = c.double_agreement->verdict == Verdict::proved;
        line["disagreements"] = ev.value("disagreements", json::array());
        // only when a double solution was matched to a certified one (absent otherwise, not 0)
        double worst = -1;
        for (const json& s : ev.value("solutions", json::array()))
            if (s.contains("max_coefficient_error")) worst = std::max(worst, as_double(s["max_coefficient_error"]));
        if (worst >= 0) errors["coefficients"] = worst;
    }
    line["double_agrees"] = agrees;
    // refuted: a proved difference between the double run and the certified interpolants
    line["double_disagrees"] = c.double_agreement && c.double_agreement->verdict == Verdict::refuted;
}

/// The double run's misses of the end point and the end frame, against the data in MPFR at
/// `digits` (40; more when the data are too near o_f = o_i for 40 digits to tell them apart).
void end_data_errors(const Segment_input& in, const Double_run& d, double tolerance, json& errors, unsigned digits = 40) {
    const Construction<double>& cd = d.c;
    if (cd.count == 0) return;
    const unsigned saved = Mpfr::default_precision();
    Mpfr::default_precision(digits);
    Prepared<Mpfr> pm;
    try {
        pm = prepare(evaluate_mpfr(in), tolerance);
    } catch (const Input_error&) {
        Mpfr::default_precision(saved);
        if (digits >= 1280) throw;
        end_data_errors(in, d, tolerance, errors, digits * 4);
        return;
    }
    double point = 0, frame = 0;
    for (int n = 0; n < cd.count; ++n) {
        const Frame_jet<double> e = evaluate(cd.solution[n], 1.0);
        const Vec3<double> p = d.p.R * e.position, uu = d.p.R * e.u, vv = d.p.R * e.v;
        auto gap = [](const Vec3<double>& a, const Vec3<Mpfr>& b) {
            return Scalar_traits<Mpfr>::to_double(norm(Vec3<Mpfr>(Mpfr(a.x) - b.x, Mpfr(a.y) - b.y, Mpfr(a.z) - b.z)));
        };
        point = std::max(point, gap(p, Vec3<Mpfr>(pm.final_.d * pm.final_.o)) / Scalar_traits<Mpfr>::to_double(pm.final_.d));
        frame = std::max({frame, gap(uu, pm.final_.u), gap(vv, pm.final_.v)});
    }
    Mpfr::default_precision(saved);
    errors["end_point"] = point;
    errors["end_frame"] = frame;
}

}  // namespace

json campaign_identity(const Campaign_options& o) {
    return {{"seed", o.seed},
            {"cases", o.cases},
            {"near", o.near},
            {"eps_min", o.eps_min},
            {"eps_max", o.eps_max},
            {"parametrization", to_string(o.parametrization)},
            {"conditioning_every", o.conditioning_every},
            {"rmdf", RMDF_VERSION}};
}

std::string campaign_case(const Campaign_options& o, long index) {
    double eps = 0;
    std::string near;
    const json data = campaign_case_data(o, index, eps, near);
    json line = {{"case", index},
                 {"seed", o.seed},
                 {"near", near},
                 {"eps", eps},
                 {"parametrization", to_string(o.parametrization)},
                 {"campaign", campaign_identity(o)},
                 {"shard", {o.shard, o.shards}}};
    const auto t0 = std::chrono::steady_clock::now();
    try {
        const Segment_input in = read_segment(parse_json_keeping_numbers(data.dump()));
        Certify_options opt;
        opt.exact_seconds = 5;
        opt.parametrization = o.parametrization;
        const Certificate c = certify(in, opt);
        json errors = json::object();
        certified_summary(c, line, errors);
        {
            // the certificate file, and whether the independent checker accepts it
            const std::string text = certificate_file(c, data.dump(), in, opt).dump(2) + "\n";
            const Verification v = verify_certificate(text);
            line["certificate"] = {{"bytes", text.size()}, {"verified", v.ok()}, {"status", to_string(v.status)}};
            if (!v.failures.empty()) line["certificate"]["failure"] = v.failures.front();
            if (v.status == Verification::Status::cannot_verify) line["certificate"]["undecidable"] = v.undecidable;
        }
        try {
            end_data_errors(in, *c.double_run, opt.tolerance, errors);
        } catch (const std::exception& e) {  // (a measurement of the double run; the certificate stands)
            errors["end_data"] = e.what();
        }
        // how differently the double run's camera flies: frames at matched parameters against the emitted curves
        if (!c.curves.empty() && c.double_run->c.count > 0)
            errors["frames"] = frames_distance(frames_of(c.curves), frames_of(c.double_run->c, c.double_run->p.R));
        if (conditioning_sampled(o, index)) try {
                // the exact data-level decisions, and the certified run's choice of a (when the data claim held)
                Decision_log known = c.data_decisions;
                if (c.construction)
                    for (int b = 0; b < 2; ++b) known.set_exponent(b, c.construction->c.log.get_exponent(b));
                line["conditioning"] = campaign_conditioning(in, o, index, opt.tolerance, &*c.double_run, c.construction ? &known : nullptr);
            } catch (const std::exception& e) {
                line["conditioning"] = {{"error", e.what()}};
            }
        line["double_errors"] = errors;
    } catch (const std::exception& e) {
        line["verdict"] = "error";
        line["error"] = e.what();
    }
    line["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return line.dump();
}

}  // namespace rmdf
