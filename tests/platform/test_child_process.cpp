// platform/child_process.cpp: the child process the certifier's CORE stage runs in -- its result,
// its failures, its time budget, its memory limit, its stderr and its working directory.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "rmdf/platform/child_process.hpp"

using namespace rmdf;

TEST_CASE("child process: f's result comes back, its exception is the reason", "[platform]") {
    const Child_result ok = run_in_child(5, [] { return std::string("42 and more"); });
    CHECK(ok.ok);
    CHECK(ok.output == "42 and more");
    const Child_result err = run_in_child(5, []() -> std::string { throw std::runtime_error("the tower is too tall"); });
    CHECK_FALSE(err.ok);
    CHECK(err.why.find("the tower is too tall") != std::string::npos);
}

TEST_CASE("child process: the time budget ends a child that runs on", "[platform]") {
    const auto t0 = std::chrono::steady_clock::now();
    const Child_result r = run_in_child(0.2, [] {
        std::this_thread::sleep_for(std::chrono::seconds(20));
        return std::string("late");
    });
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK_FALSE(r.ok);
    CHECK(r.why.find("time budget") != std::string::npos);
    CHECK(s < 5);
}

TEST_CASE("child process: what the child prints on stderr is its diagnostics, and its files stay in its own folder", "[platform]") {
    const Child_result r = run_in_child(5, [] {
        std::fprintf(stderr, "GNU MP: Cannot allocate memory (a library's last words)\n");
        std::ofstream("Core_Diagnostics") << "CORE wrote this\n";
        return std::string("done");
    });
    CHECK(r.ok);
    CHECK(r.diagnostics.find("a library's last words") != std::string::npos);
    CHECK(r.diagnostics.find("CORE wrote this") != std::string::npos);
    CHECK_FALSE(std::ifstream("Core_Diagnostics").good());  // (not in the caller's folder)
}

TEST_CASE("child process: a child that dies of a signal is said so", "[platform]") {
    const Child_result r = run_in_child(5, []() -> std::string {
        raise(SIGABRT);  // (as GMP does when an allocation fails)
        return "unreachable";
    });
    CHECK_FALSE(r.ok);
    CHECK(r.why.find("signal " + std::to_string(SIGABRT)) != std::string::npos);
}

#ifndef RMDF_TEST_SANITIZED
TEST_CASE("child process: the child's address space is bounded (child_address_space)", "[platform]") {
    // 2 GiB touched: past the 1 GiB limit the allocation fails in the child, not on the machine
    const Child_result r = run_in_child(10, [] {
        std::vector<char> big(std::size_t(2) << 30, 1);
        return std::to_string(big[12345]);
    });
    CHECK_FALSE(r.ok);
    CHECK((r.why.find("bad_alloc") != std::string::npos || r.why.find("signal") != std::string::npos));
}
#endif
