// Where the time goes: named stages of the certifier and the checker, timed only when a benchmark
// asks (bench/bench_certify.cpp installs a Stage_clock; otherwise a Stage_scope costs one branch).
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace rmdf {

/// The time spent in each named stage since the clock was installed (nested stages count in their
/// parent too).
struct Stage_clock {
    std::vector<std::pair<const char*, double>> seconds;  ///< by stage, in the order first entered

    /// The clock of this thread, or nullptr (no timing).
    static Stage_clock*& current() {
        thread_local Stage_clock* c = nullptr;
        return c;
    }
    void add(const char* stage, double s) {
        for (auto& x : seconds)
            if (x.first == stage || std::string(x.first) == stage) {
                x.second += s;
                return;
            }
        seconds.emplace_back(stage, s);
    }
};

/// Times the enclosing block as `stage` (a string literal) when a Stage_clock is installed.
class Stage_scope {
public:
    explicit Stage_scope(const char* stage) : stage_(stage), clock_(Stage_clock::current()) {
        if (clock_) t0_ = std::chrono::steady_clock::now();
    }
    ~Stage_scope() {
        if (clock_) clock_->add(stage_, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count());
    }
    Stage_scope(const Stage_scope&) = delete;
    Stage_scope& operator=(const Stage_scope&) = delete;

private:
    const char* stage_;
    Stage_clock* clock_;
    std::chrono::steady_clock::time_point t0_;
};

/// f(), timed as `stage`.
template <class F> decltype(auto) timed(const char* stage, F&& f) {
    const Stage_scope s(stage);
    return f();
}

}  // namespace rmdf
