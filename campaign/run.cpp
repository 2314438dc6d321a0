// `rmdf fuzz`: running the campaign (worker processes, case order, progress, interrupts, resume).
#include <chrono>
#include <cerrno>
#include <cstring>
#include <glob.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <new>
#include <set>
#include <vector>

#include "rmdf/platform/output.hpp"
#include "rmdf/campaign/campaign.hpp"
#include "rmdf/numeric/errors.hpp"

namespace rmdf {

using json = nlohmann::json;

namespace {

volatile sig_atomic_t g_stop = 0;  // the signal that asked the run to stop
void on_signal(int s) { g_stop = s; }

/// SIGINT and SIGTERM set g_stop for the lifetime of the object (the previous handlers come back).
struct Stop_on_signals {
    struct sigaction old_int {
    }, old_term{};
    Stop_on_signals() {
        g_stop = 0;
        struct sigaction sa {};
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &old_int);
        sigaction(SIGTERM, &sa, &old_term);
    }
    ~Stop_on_signals() {
        sigaction(SIGINT, &old_int, nullptr);
        sigaction(SIGTERM, &old_term, nullptr);
    }
};

long case_of(const std::string& line) {
    try {
        const json j = parse_campaign_line(line);
        return j.at("case").get<long>();
    } catch (const std::exception&) {
        return -1;
    }
}

/// The complete lines of `path` from `in`'s position on (a last line without newline is left).
std::vector<std::pair<long, std::string>> complete_lines(std::istream& in) {
    std::vector<std::pair<long, std::string>> out;
    std::string l;
    while (std::getline(in, l) && !in.eof())
        if (!l.empty()) out.emplace_back(case_of(l), l);
    return out;
}

/// Cuts off an unfinished last line (a run killed while writing it); the file must end in '\n'.
void cut_unfinished(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) return;
    const std::streamoff size = in.tellg();
    std::streamoff keep = size;
    for (std::streamoff p = size - 1; p >= 0; --p) {
        in.seekg(p);
        if (in.get() == '\n') break;
        keep = p;
    }
    in.close();
    if (keep < size && truncate(path.c_str(), keep) != 0) throw Input_error(path, "cannot cut off its unfinished last line");
}

/// --resume: the cases `o.out` already holds as lines of this campaign, after appending the
/// complete lines of the worker files a killed run left (OUT.part-PID-W).
std::set<long> resume(const Campaign_options& o, Campaign_run& run) {
    std::set<long> held;
    const json id = campaign_identity(o);
    if (access(o.out.c_str(), F_OK) == 0) {
        cut_unfinished(o.out);
        const Campaign_set set = gather_campaign({o.out});
        if (set.lines > 0 && set.identity != id)
            throw Input_error(o.out,
                              "holds lines of another campaign (seed, cases, near, eps range, parametrization or rmdf version "
                              "differ): resume with its options, or write to another --out");
        if (set.conflict_count) throw Input_error(o.out, set.conflicts.front());
        for (const auto& r : set.cases) held.insert(r.index);
    }
    glob_t g{};
    const std::string pattern = o.out + ".part-*";
    if (glob(pattern.c_str(), 0, nullptr, &g) == 0) {
        std::ofstream out(o.out, std::ios::app);
        for (std::size_t i = 0; i < g.gl_pathc; ++i) {
            const std::string part = g.gl_pathv[i];
            const long pid = std::atol(part.c_str() + o.out.size() + 6);
            if (pid > 0 && pid != getpid() && kill(static_cast<pid_t>(pid), 0) == 0) {
                globfree(&g);
                throw Input_error(o.out, "another rmdf fuzz (pid " + std::to_string(pid) + ") is writing to this file");
            }
            std::ifstream in(part);
            auto lines = complete_lines(in);
            std::sort(lines.begin(), lines.end());
            for (const auto& [index, l] : lines) {
                if (index < 0 || held.count(index)) continue;
                if (parse_campaign_line(l).value("campaign", json()) != id) continue;
                out << l << "\n";
                held.insert(index);
                ++run.recovered;
            }
            out.flush();
            if (!out) throw Write_error(o.out, errno ? errno : EIO);
            std::remove(part.c_str());
        }
    }
    globfree(&g);
    return held;
}

/// A worker's exit status when it could not write its file.
constexpr int worker_write_failed = 11;

/// What the workers and the parent share (an anonymous shared mapping made before fork): the next
/// case to claim, and for each of the last `window` claimed positions the worker that took it.  A
/// worker claims the next case when it is free (the cases near o_f = +i cost about 1.6 times those
/// near -i, and `--near both` alternates them: a fixed share, worker w every J-th case, left one
/// worker idle a third of the run), so the shares even out whatever the cases cost.
struct Work_queue {
    static constexpr std::size_t window = 1 << 16;  ///< claims at most this far ahead of the parent
    std::atomic<std::size_t> next{0};               ///< the next position of `mine` to claim
    std::atomic<std::size_t> appended{0};           ///< positions the parent has appended
    std::atomic<bool> unbounded{false};             ///< a worker died: claim without waiting (no order kept)
    std::atomic<int> owner[window];                 ///< position % window: its worker, or -1

    static Work_queue* make() {
        void* m = mmap(nullptr, sizeof(Work_queue), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
        if (m == MAP_FAILED) return nullptr;
        Work_queue* q = new (m) Work_queue;
        for (auto& o : q->owner) o.store(-1, std::memory_order_relaxed);
        return q;
    }
    static void unmap(Work_queue* q) {
        if (q) munmap(q, sizeof(Work_queue));
    }
    /// The worker's next position, or `size` when none is left (or the run stops).
    std::size_t claim(int worker, std::size_t size) {
        const std::size_t k = next.fetch_add(1);
        if (k >= size) return size;
        while (k - appended.load() >= window && !unbounded.load()) {  // (the parent is behind: wait for it)
            if (g_stop) return size;
            usleep(1000);
        }
        owner[k % window].store(worker, std::memory_order_release);
        return k;
    }
};

/// J worker processes, each claiming the next case when it is free (Work_queue); each writes its
/// own file (its cases in increasing order), and the parent appends the lines in case order as soon
/// as they are there.  On a stop signal the parent passes SIGTERM to the workers, which stop after
/// their case in progress; the lines past the first gap are then appended out of order.
void run_workers(const Campaign_options& o, const std::vector<long>& mine, std::ostream& out, Campaign_run& run,
                 const std::function<void()>& progress) {
    const std::string base = (o.out.empty() ? std::string("/tmp/rmdf-fuzz") : o.out) + ".part-" + std::to_string(getpid()) + "-";
    const std::size_t jobs = static_cast<std::size_t>(o.jobs);
    const std::unique_ptr<Work_queue, void (*)(Work_queue*)> queue(Work_queue::make(), Work_queue::unmap);
    if (!queue) {
        run.failure = std::string("mmap() failed: ") + std::strerror(errno);
        return;
    }
    std::vector<pid_t> pids;
    // a failure of the parent's own output (Write_error out of drain()): the workers are stopped, and
    // without --out (nothing to --resume) their files are removed; with --out they stay for --resume
    struct On_failure {
        const std::vector<pid_t>& pids;
        const std::string& base;
        std::size_t jobs;
        bool remove_parts;
        int exceptions = std::uncaught_exceptions();
        ~On_failure() {
            if (std::uncaught_exceptions() <= exceptions) return;  // (the normal end removes the files itself)
            for (pid_t p : pids) kill(p, SIGTERM);
            for (pid_t p : pids) waitpid(p, nullptr, 0);
            if (remove_parts)
                for (std::size_t w = 0; w < jobs; ++w) std::remove((base + std::to_string(w)).c_str());
        }
    } on_failure{pids, base, jobs, o.out.empty()};
    const pid_t parent = getpid();
    for (std::size_t w = 0; w < jobs; ++w) {
        const pid_t pid = fork();
        if (pid < 0) {
            run.failure = "fork() failed";
            break;
        }
        if (pid == 0) {
            // a worker whose parent is killed (SIGKILL) stops after its case; --resume gathers its file
            prctl(PR_SET_PDEATHSIG, SIGTERM);
            if (getppid() != parent) _exit(4);
            const std::string name = base + std::to_string(w);
            std::ofstream part(name);
            for (std::size_t k; part && !g_stop && (k = queue->claim(static_cast<int>(w), mine.size())) < mine.size();)
                part << campaign_case(o, mine[k]) << "\n" << std::flush;
            if (!part) {  // (a full disk: every complete line stays; the parent says so and --resume continues)
                std::fprintf(stderr, "rmdf: fuzz: %s: cannot be written: %s\n", name.c_str(), std::strerror(errno ? errno : EIO));
                _exit(worker_write_failed);
            }
            _exit(0);
        }
        pids.push_back(pid);
    }
    std::vector<std::ifstream> parts(jobs);
    std::size_t next = 0;
    auto drain = [&]() {
        // append every line whose turn has come: position `next` is the next line of the file of the
        // worker that claimed it (a worker's positions increase)
        while (next < mine.size() && pids.size() == jobs && !queue->unbounded.load()) {
            const int w = queue->owner[next % Work_queue::window].load(std::memory_order_acquire);
            if (w < 0) return;
            std::ifstream& p = parts[static_cast<std::size_t>(w)];
            if (!p.is_open()) p.open(base + std::to_string(w));
            const auto pos = p.tellg();
            std::string l;
            if (!(p.is_open() && std::getline(p, l) && !p.eof())) {
                p.clear();
                if (pos >= 0) p.seekg(pos);
                return;
            }
            out << l << "\n" << std::flush;
            if (!out) throw Write_error(o.out.empty() ? "-" : o.out, errno ? errno : EIO);
            queue->owner[next % Work_queue::window].store(-1, std::memory_order_relaxed);
            ++next;
            queue->appended.store(next);
            ++run.written;
            progress();
        }
    };
    std::size_t alive = pids.size();
    bool passed_on = false;
    while (alive > 0) {
        if (g_stop && !passed_on) {
            for (pid_t p : pids) kill(p, SIGTERM);
            passed_on = true;
        }
        int status = 0;
        const pid_t r = waitpid(-1, &status, WNOHANG);
        if (r > 0) {
            --alive;
            const bool stopped = passed_on && WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM;
            if (WIFEXITED(status) && WEXITSTATUS(status) == worker_write_failed) run.write_failed = true;
            if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0) && !stopped) queue->unbounded = true;  // (its claimed case never comes)
            if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0) && !stopped && run.failure.empty())
                run.failure = "a worker process " + (WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                                     : WEXITSTATUS(status) == worker_write_failed
                                                         ? std::string("could not write its file (above)")
                                                         : "exited with status " + std::to_string(WEXITSTATUS(status)));
        } else {
            usleep(20000);
        }
        drain();
    }
    drain();
    if (next < mine.size()) {
        // interrupted: every complete line the workers wrote past the first gap, in case order
        std::vector<std::pair<long, std::string>> rest;
        for (std::size_t w = 0; w < parts.size(); ++w) {
            if (!parts[w].is_open()) parts[w].open(base + std::to_string(w));
            for (auto& x : complete_lines(parts[w])) rest.push_back(std::move(x));
        }
        std::sort(rest.begin(), rest.end());
        for (const auto& x : rest) {
            out << x.second << "\n";
            ++run.written;
        }
        out.flush();
        if (!out) throw Write_error(o.out.empty() ? "-" : o.out, errno ? errno : EIO);
    }
    for (std::size_t w = 0; w < jobs; ++w) std::remove((base + std::to_string(w)).c_str());
}

}  // namespace

Campaign_run run_campaign(const Campaign_options& o) {
    Stop_on_signals stop;
    Campaign_run run;
    std::set<long> held;
    if (o.resume) {
        if (o.out.empty()) throw Input_error("--resume", "needs --out (the file to resume)");
        held = resume(o, run);
    }
    const auto started = std::chrono::steady_clock::now();
    std::vector<long> mine;
    long shard_cases = 0;
    for (long i = o.shard; i < o.cases; i += o.shards) {
        ++shard_cases;
        if (held.count(i)) ++run.already;
        else mine.push_back(i);
    }
    std::ofstream file;
    if (!o.out.empty() && !o.resume) {
        // lines are appended: to a file that holds something else (a segment's JSON) they were, exit 0 (the thirteenth
        // run-through's F9)
        struct stat st {};
        std::ifstream old;
        if (::stat(o.out.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) old.open(o.out, std::ios::binary);  // (not /dev/full)
        std::string first(std::size_t(1) << 20, '\0');
        if (old) {
            old.read(&first[0], static_cast<std::streamsize>(first.size()));
            first.resize(static_cast<std::size_t>(old.gcount()));
            first = first.substr(0, first.find('\n'));
        } else first.clear();
        if (!first.empty()) {
            const json j = json::parse(first, nullptr, false);
            if (!j.is_object() || !j.contains("campaign") || !j.contains("case"))
                throw Input_error(o.out,
                                  "holds something other than rmdf fuzz's JSON lines: the campaign is appended to its --out (give another file)");
        }
    }
    if (!o.out.empty()) {
        file.open(o.out, std::ios::app);
        if (!file) throw Write_error(o.out, errno ? errno : EIO);
    }
    std::ostream& out = o.out.empty() ? std::cout : file;
    auto progress = [&]() {
        if (!o.progress) return;
        const long done = run.already + run.written;
        const int w = 40, f = shard_cases ? static_cast<int>(w * done / shard_cases) : w;
        std::fprintf(stderr, "\r[%s%s] %ld/%ld", std::string(static_cast<std::size_t>(f), '#').c_str(),
                     std::string(static_cast<std::size_t>(w - f), '.').c_str(), done, shard_cases);
        std::fflush(stderr);
    };
    progress();
    if (o.jobs <= 1) {
        for (long i : mine) {
            if (g_stop) break;
            out << campaign_case(o, i) << "\n" << std::flush;
            if (!out) throw Write_error(o.out.empty() ? "-" : o.out, errno ? errno : EIO);
            ++run.written;
            progress();
        }
    } else if (!mine.empty()) {
        run_workers(o, mine, out, run, progress);
    }
    if (o.progress) std::fprintf(stderr, "\n");
    if (!out) throw Write_error(o.out.empty() ? "-" : o.out, errno ? errno : EIO);
    // the rate, certified and self-checked cases a minute (the one figure a cluster's planner needs)
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (run.written > 0 && seconds > 0)
        std::fprintf(stderr, "rmdf fuzz: %ld cases in %.1f s: %.0f certified and self-checked cases a minute (--jobs %d)\n", run.written, seconds,
                     60.0 * static_cast<double>(run.written) / seconds, o.jobs);
    run.remaining = static_cast<long>(mine.size()) - run.written;
    run.signal = run.remaining > 0 ? static_cast<int>(g_stop) : 0;
    return run;
}

}  // namespace rmdf
