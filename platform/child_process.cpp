#include "rmdf/platform/child_process.hpp"

#include <dirent.h>
#include <poll.h>
#include <signal.h>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rmdf {

namespace {

/// The text of every file in dir (then removed with the directory).
std::string drain_directory(const std::string& dir) {
    std::string text;
    if (DIR* d = opendir(dir.c_str())) {
        while (dirent* e = readdir(d)) {
            const std::string name = e->d_name;
            if (name == "." || name == "..") continue;
            const std::string path = dir + "/" + name;
            std::ifstream f(path);
            std::stringstream ss;
            ss << f.rdbuf();
            text += ss.str();
            std::remove(path.c_str());
        }
        closedir(d);
    }
    rmdir(dir.c_str());
    return text;
}

}  // namespace

Child_result run_in_child(double seconds, const std::function<std::string()>& f) {
    Child_result r;
    const auto t0 = std::chrono::steady_clock::now();
    char templ[] = "/tmp/rmdf-exact-XXXXXX";
    const char* dir = mkdtemp(templ);
    int fd[2];
    if (!dir || pipe(fd) != 0) {
        r.why = "cannot create the exact stage's working directory or pipe";
        if (dir) rmdir(dir);
        return r;
    }
    std::fflush(nullptr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) {
        r.why = "fork() failed";
        close(fd[0]);
        close(fd[1]);
        rmdir(dir);
        return r;
    }
    if (pid == 0) {
        // a stop signal is for the parent, which waits for this (time-limited) child or kills
        // it; and the child dies with its parent rather than run on alone
        signal(SIGINT, SIG_IGN);
        signal(SIGTERM, SIG_IGN);
        // the parent's handlers of a crash (a test framework's, an interpreter's) are not the child's: it dies of it
        for (int sig : {SIGABRT, SIGSEGV, SIGFPE, SIGBUS, SIGILL}) signal(sig, SIG_DFL);
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(6);
        close(fd[0]);
        std::string out;
        int code = 0;
        if (chdir(dir) != 0) _exit(5);
        // what a library prints (GMP's "Cannot allocate memory" before it aborts) goes to the
        // diagnostics, not to the command's one line on stderr
        const int err = open("stderr", O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (err >= 0) {
            dup2(err, 2);
            close(err);
        }
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RMDF_CHILD_UNDER_ASAN 1  // (clang's spelling; GCC defines __SANITIZE_ADDRESS__)
#endif
#endif
#if !defined(__SANITIZE_ADDRESS__) && !defined(RMDF_CHILD_UNDER_ASAN) && !defined(RMDF_NO_CHILD_MEMORY_LIMIT)
        // the budget's memory half (docs/trusted-base.md): an exact stage that would take more
        // address space than this fails (its allocation throws or GMP aborts) instead of exhausting the machine
        const rlimit as{child_address_space, child_address_space};
        setrlimit(RLIMIT_AS, &as);
#endif
        try {
            out = "ok " + f();
        } catch (const std::exception& e) {
            out = std::string("error ") + e.what();
            code = 3;
        } catch (...) {
            out = "error unknown";
            code = 3;
        }
        std::size_t done = 0;
        while (done < out.size()) {
            const ssize_t n = write(fd[1], out.data() + done, out.size() - done);
            if (n <= 0) _exit(4);
            done += static_cast<std::size_t>(n);
        }
        _exit(code);
    }
    close(fd[1]);
    std::string got;
    char buf[4096];
    const auto deadline = t0 + std::chrono::duration<double>(seconds);
    bool timed_out = false;
    for (;;) {
        const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0) {
            timed_out = true;
            break;
        }
        pollfd p{fd[0], POLLIN, 0};
        const int ready = poll(&p, 1, static_cast<int>(left * 1000) + 1);
        if (ready < 0) continue;
        if (ready == 0) continue;
        const ssize_t n = read(fd[0], buf, sizeof buf);
        if (n <= 0) break;  // end of output: the child finished
        got.append(buf, static_cast<std::size_t>(n));
    }
    if (timed_out) kill(pid, SIGKILL);
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    r.diagnostics = drain_directory(dir);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (timed_out) {
        char msg[160];
        std::snprintf(msg, sizeof msg, "the exact stage (CORE::Expr) exceeded its time budget of %.3g s", seconds);
        r.why = msg;
    } else if (got.rfind("ok ", 0) == 0) {
        r.ok = true;
        r.output = got.substr(3);
    } else if (got.rfind("error ", 0) == 0) {
        r.why = "the exact stage failed: " + got.substr(6);
    } else {
        r.why = WIFSIGNALED(status) ? "the exact stage died of signal " + std::to_string(WTERMSIG(status)) + " (an allocation past its " +
                                          std::to_string(child_address_space >> 20) + " MiB, or a library's abort)"
                                    : "the exact stage failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
    }
    return r;
}

}  // namespace rmdf
