// `rmdf construct` and `rmdf sample`: the interpolants of one segment, and samples of them.
#include "common.hpp"
#include "output.hpp"
#include "rmdf/core_exact.hpp"

namespace rmdf::cli {

namespace {

template <class T>
struct Run {
    Prepared<T> p;
    Construction<T> c;
};

/// An admissible interpolant is never dropped silently: one refused by --max-degree is named on
/// stderr (and in the output's "refused"); with none left the command fails with the reason.
template <class T>
void report_left_out(const Construction<T>& c, const Options& o) {
    std::string refused;
    for (const Beta_branch<T>& b : c.branch) {
        if (b.refused) {
            std::fprintf(stderr, "rmdf: warning: branch %c is admissible but its rho needs the degree k = %s, above --max-degree %ld: left out\n",
                         b.label, b.refused_k.c_str(), o.max_degree);
            refused += (refused.empty() ? "" : ", ") + std::string(1, b.label) + " (k = " + b.refused_k + ")";
        }
        if (b.overflow)
            throw Input_error("p_f", std::string("the double run overflowed computing the degree k of rho for branch ") + b.label +
                                         " (o_f too close to o_i for double arithmetic): use --arith mpfr or --arith interval");
    }
    if (c.count == 0 && !refused.empty())
        throw No_interpolant("every admissible interpolant needs a degree k of rho above --max-degree " + std::to_string(o.max_degree) + ": " + refused);
    if (c.count == 0)
        throw No_interpolant("condition (35), o_f . f_i cos(beta) + o_f . g_i sin(beta) > 0, fails for both beta_A and beta_B");
}

template <class T>
Run<T> run(const Segment<T>& seg, const Options& o) {
    Run<T> r;
    r.p = prepare(seg, o.tolerance);
    Context<T> ctx;
    construct(r.p.data, ctx, r.c, construct_options(o, false));
    report_left_out(r.c, o);
    return r;
}

template <class T>
json construct_or_sample(const Segment<T>& seg, const Options& o, bool sample, int digits) {
    Run<T> r = run(seg, o);
    Writer<T> w;
    w.digits = digits;
    return sample ? sample_json(r.p, r.c, o.samples, w) : construct_json(r.p, r.c, w);
}

/// --arith interval and exact: the certified construction (intervals, escalating to exact signs).
json certified_output(const Segment_input& in, const Options& o, bool sample) {
    // validate exactly as the double path does (same errors, same order)
    prepare(evaluate_double(in), o.tolerance);
    const Certify_options co = certify_options(o);
    const Exact_data ex = exact_data(in, o.exact_seconds);
    if (!ex.decided) throw std::runtime_error("the data-level predicates stayed undecided: " + ex.undecided_why);
    if (ex.o_f_equals_o_i) throw Input_error("p_f", "o_f equals o_i exactly (the scheme needs o_f != o_i)");
    const Certified_construction cc = certified_construction(in, co, ex.known);
    if (!cc.decided) throw std::runtime_error("the certified construction stayed undecided at " + cc.undecided_at);
    report_left_out(cc.c, o);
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

json execute(const Options& o, bool sample) {
    const Segment_input in = load(o.file);
    if (o.arith == "double") return construct_or_sample(evaluate_double(in), o, sample, 17);
    if (o.arith == "interval" || o.arith == "exact") return certified_output(in, o, sample);
    // MPFR: the working precision carries 10 guard digits beyond those printed.
    Mpfr::default_precision(static_cast<unsigned>(o.digits + 10));
    return construct_or_sample(evaluate_mpfr(in), o, sample, o.digits);
}

}  // namespace

CLI::App* add_construct(CLI::App& app, Options& o, bool sample) {
    CLI::App* sc = sample ? app.add_subcommand("sample", "print N samples of position and frame of each interpolant")
                          : app.add_subcommand("construct", "construct the interpolants of one segment and print them as JSON");
    sc->add_option("FILE", o.file, "segment input (JSON)")->required();
    sc->add_option("--arith", o.arith, "arithmetic: double, mpfr, interval (certified enclosures) or exact (the emitted rational curve)")->check(CLI::IsMember({"double", "mpfr", "interval", "exact"}));
    sc->add_option("--digits", o.digits, "decimal digits for --arith mpfr (>= 50 recommended)")->check(CLI::Range(10, 10000));
    sc->add_option("--tolerance", o.tolerance, "tolerance of the frame checks (default 1e-5)")->check(CLI::Range(0.0, 1.0));
    add_construction_options(sc, o, "paper");
    if (sample) sc->add_option("--n", o.samples, "number of samples at t = j/(N-1)")->check(CLI::Range(1, 1000000));
    sc->add_option("--exact-seconds", o.exact_seconds, "time budget of the exact (CORE) stage")->check(CLI::Range(0.1, 86400.0));
    return sc;
}

int run_construct(const Options& o, bool sample) {
    return guarded([&]() -> int { return print(execute(o, sample).dump(2) + "\n"); });
}

}  // namespace rmdf::cli
