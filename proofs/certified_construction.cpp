// Step 3 of the pipeline: the construction over MPFI intervals at growing precision,
// taking the exact data-level decisions where an enclosure cannot decide, then the
// construction over CORE::Expr (signs only) in a child process with a time budget.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "rmdf/certify.hpp"
#include "rmdf/core_exact.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

/// Runs exact_construction_decisions in a child process with a time budget.
/// Returns false (and a reason) when the budget ran out or the child failed.
bool exact_stage(const Segment_input& in, const Decision_log& known, const Certify_options& opt, Decision_log& out,
                 std::string& why) {
    constexpr int n_signs = static_cast<int>(Branch::count) + 2;
    int fd[2];
    if (pipe(fd) != 0) {
        why = "pipe() failed";
        return false;
    }
    const pid_t pid = fork();
    if (pid < 0) {
        why = "fork() failed";
        return false;
    }
    if (pid == 0) {
        close(fd[0]);
        int signs[n_signs];
        try {
            const Decision_log log = exact_construction_decisions(in, known, opt.tolerance, opt.max_degree);
            for (int b = 0; b < static_cast<int>(Branch::count); ++b) signs[b] = log.get(static_cast<Branch>(b));
            signs[static_cast<int>(Branch::count)] = log.get_k(0);
            signs[static_cast<int>(Branch::count) + 1] = log.get_k(1);
        } catch (...) {
            _exit(3);
        }
        const ssize_t n = write(fd[1], signs, sizeof signs);
        _exit(n == static_cast<ssize_t>(sizeof signs) ? 0 : 4);
    }
    close(fd[1]);
    pollfd p{fd[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(opt.exact_seconds * 1000));
    int signs[n_signs];
    bool ok = false;
    if (ready > 0) {
        std::size_t got = 0;
        while (got < sizeof signs) {
            const ssize_t n = read(fd[0], reinterpret_cast<char*>(signs) + got, sizeof signs - got);
            if (n <= 0) break;
            got += static_cast<std::size_t>(n);
        }
        ok = got == sizeof signs;
        if (!ok) why = "the exact stage failed";
    } else {
        why = "the exact stage (CORE::Expr) exceeded its time budget of " + short_decimal(opt.exact_seconds) + " s";
        kill(pid, SIGKILL);
    }
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!ok) return false;
    for (int b = 0; b < static_cast<int>(Branch::count); ++b)
        if (signs[b] != Decision_log::none) out.set(static_cast<Branch>(b), signs[b]);
    out.set_k(0, signs[static_cast<int>(Branch::count)]);
    out.set_k(1, signs[static_cast<int>(Branch::count) + 1]);
    return true;
}

/// Every value of every solution is a finite enclosure (near o_f = i, low precision may overflow).
bool finite(const Construction<Interval>& c) {
    using Tr = Scalar_traits<Interval>;
    for (int n = 0; n < c.count; ++n) {
        const Solution<Interval>& s = c.solution[n];
        bool ok = Tr::is_finite(s.lambda) && Tr::is_finite(s.mu) && Tr::is_finite(s.rho.rho1);
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k) ok = ok && Tr::is_finite(s.A[j][k]) && Tr::is_finite(s.W[j][k]);
        if (!ok) return false;
    }
    return true;
}

}  // namespace

Certified_construction certified_construction(const Segment_input& in, const Certify_options& opt,
                                              const Decision_log& known) {
    Certified_construction cc;
    json attempts = json::array();
    // One interval run at `digits`, taking `decisions` where an enclosure cannot decide.
    auto attempt = [&](unsigned digits, const Decision_log& decisions, json record) {
        const Interval_precision prec(digits);
        try {
            cc.p = prepare(evaluate_interval(in), opt.tolerance);
            Context<Interval> ctx;
            ctx.known = &decisions;
            construct(cc.p.data, ctx, cc.c, opt.max_degree);
            if (!finite(cc.c)) throw Undecided("an enclosure of the solution is not finite");
            cc.digits10 = digits;
            cc.decided = true;
            record["result"] = "decided";
        } catch (const Undecided& u) {
            record["result"] = "undecided";
            record["at"] = u.what_id;
            cc.undecided_at = u.what_id;
        }
        attempts.push_back(record);
        return cc.decided;
    };
    const unsigned ladder[] = {20, 40, 80, 160, 320};  // decimal digits: about 64 ... 1064 bits
    for (unsigned digits : ladder)
        if (attempt(digits, known, {{"stage", "interval"}, {"digits", digits}})) break;
    if (!cc.decided) {
        Decision_log exact = known;
        std::string why;
        if (exact_stage(in, known, opt, exact, why)) {
            attempt(40, exact, {{"stage", "exact"}});
        } else {
            attempts.push_back({{"stage", "exact"}, {"result", "undecided"}, {"why", why}});
            cc.undecided_at += " (" + why + ")";
        }
    }
    cc.stages = attempts;
    return cc;
}

}  // namespace rmdf
