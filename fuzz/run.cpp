// `rmdf fuzz`: running the campaign (worker processes, case order, progress, interrupts).
#include "rmdf/campaign.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <vector>

namespace rmdf {

namespace {

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

}  // namespace

long run_campaign(const Campaign_options& o) {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::vector<long> mine;
    for (long i = 0; i < o.cases; ++i)
        if (i % o.shards == o.shard) mine.push_back(i);
    std::ofstream file;
    if (!o.out.empty()) file.open(o.out, std::ios::app);
    std::ostream& out = o.out.empty() ? std::cout : file;
    auto bar = [&](long done) {
        if (!o.progress) return;
        const int w = 40, f = mine.empty() ? w : static_cast<int>(w * done / static_cast<long>(mine.size()));
        std::fprintf(stderr, "\r[%s%s] %ld/%zu", std::string(static_cast<std::size_t>(f), '#').c_str(),
                     std::string(static_cast<std::size_t>(w - f), '.').c_str(), done, mine.size());
        std::fflush(stderr);
    };
    long written = 0;
    if (o.jobs <= 1) {
        for (long i : mine) {
            if (g_stop) break;
            out << campaign_case(o, i) << "\n" << std::flush;
            bar(++written);
        }
    } else {
        // J worker processes, worker w taking every J-th case; each writes its own file, and
        // the parent appends the lines in case order as soon as they are all there.
        const std::string base = (o.out.empty() ? std::string("/tmp/rmdf-fuzz") : o.out) + ".part" + std::to_string(getpid());
        std::vector<pid_t> pids;
        for (int w = 0; w < o.jobs; ++w) {
            const pid_t pid = fork();
            if (pid == 0) {
                std::ofstream part(base + std::to_string(w));
                for (std::size_t k = static_cast<std::size_t>(w); k < mine.size(); k += static_cast<std::size_t>(o.jobs)) {
                    if (g_stop) break;
                    part << campaign_case(o, mine[k]) << "\n" << std::flush;
                }
                _exit(0);
            }
            pids.push_back(pid);
        }
        std::vector<std::ifstream> parts(static_cast<std::size_t>(o.jobs));
        std::size_t next = 0;
        auto drain = [&](bool final) {
            // append every line whose turn has come
            for (;;) {
                if (next >= mine.size()) return;
                std::ifstream& p = parts[next % static_cast<std::size_t>(o.jobs)];
                if (!p.is_open()) p.open(base + std::to_string(next % static_cast<std::size_t>(o.jobs)));
                const auto pos = p.tellg();
                std::string l;
                if (p.is_open() && std::getline(p, l) && !p.eof()) {
                    out << l << "\n" << std::flush;
                    ++next;
                    bar(++written);
                } else {
                    p.clear();
                    if (pos >= 0) p.seekg(pos);
                    if (!final) return;
                    return;
                }
            }
        };
        int alive = o.jobs;
        while (alive > 0) {
            int status;
            const pid_t r = waitpid(-1, &status, WNOHANG);
            if (r > 0) --alive;
            else usleep(50000);
            drain(false);
        }
        drain(true);
        for (int w = 0; w < o.jobs; ++w) std::remove((base + std::to_string(w)).c_str());
    }
    if (o.progress) std::fprintf(stderr, "\n");
    return written;
}

}  // namespace rmdf
