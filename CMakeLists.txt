cmake_minimum_required(VERSION 3.18)
project(rmdf VERSION 0.1.0 LANGUAGES CXX)

option(RMDF_BUILD_TESTS "Build the test suite" ON)
option(RMDF_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(RMDF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RMDF_BUILD_FUZZERS "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)
if(RMDF_BUILD_FUZZERS)
  set(RMDF_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(RMDF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(Boost 1.71 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)
find_package(MPFI REQUIRED)   # cmake/FindMPFI.cmake: MPFI ships no CMake config
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_package(CGAL 5 REQUIRED COMPONENTS Core)

# ---- the library: numeric/ (construction over any scalar), exact/ (expressions, exact numbers)
add_library(rmdf_core
  exact/expr.cpp
  exact/input.cpp
  exact/exact_input.cpp
  exact/polynomial.cpp
  exact/rational_curve.cpp
  exact/recover.cpp
  exact/quadratic_tower.cpp
  exact/child_process.cpp)
add_library(rmdf::core ALIAS rmdf_core)
target_include_directories(rmdf_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/numeric
  ${CMAKE_CURRENT_SOURCE_DIR}/exact)
target_link_libraries(rmdf_core PUBLIC Boost::headers nlohmann_json::nlohmann_json MPFI::MPFI ${MPFR_LIBRARY} ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_include_directories(rmdf_core PUBLIC ${MPFR_INCLUDE_DIR})
target_compile_options(rmdf_core PUBLIC -Wall -Wextra)

# ---- the exact stage over CORE::Expr: one translation unit (CORE is slow to compile)
add_library(rmdf_exact_core exact/core_exact.cpp exact/exact_data.cpp)
target_link_libraries(rmdf_exact_core PUBLIC rmdf::core PRIVATE CGAL::CGAL CGAL::CGAL_Core)
add_library(rmdf::exact_core ALIAS rmdf_exact_core)

# ---- proofs/: the certifiers
file(GLOB RMDF_PROOFS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proofs/*.cpp)
add_library(rmdf_proofs ${RMDF_PROOFS_SOURCES})
target_include_directories(rmdf_proofs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/proofs)
target_link_libraries(rmdf_proofs PUBLIC rmdf::exact_core)
add_library(rmdf::proofs ALIAS rmdf_proofs)

# ---- reports/: the certificate file, its independent checker (core only), human reports
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(rmdf_verify reports/verify.cpp reports/verify_spline.cpp reports/digests.cpp reports/rederive.cpp reports/signature.cpp)
target_include_directories(rmdf_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/reports)
target_link_libraries(rmdf_verify PUBLIC rmdf::core PRIVATE OpenSSL::Crypto)
add_library(rmdf_reports reports/certificate.cpp reports/html_report.cpp reports/export.cpp reports/spline_certificate.cpp reports/audit.cpp reports/track.cpp)
target_link_libraries(rmdf_reports PUBLIC rmdf_verify rmdf::proofs)
target_compile_definitions(rmdf_reports PRIVATE RMDF_VERSION="${PROJECT_VERSION}")

# ---- fuzz/: the campaign near o_f = +-i (the libFuzzer targets: option RMDF_BUILD_FUZZERS)
add_library(rmdf_fuzz fuzz/cases.cpp fuzz/run.cpp fuzz/merge.cpp fuzz/report.cpp)
target_include_directories(rmdf_fuzz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
target_compile_definitions(rmdf_fuzz PRIVATE RMDF_VERSION="${PROJECT_VERSION}")
target_link_libraries(rmdf_fuzz PUBLIC rmdf::proofs rmdf_reports)

# ---- the command
add_executable(rmdf cli/main.cpp cli/common.cpp cli/construct.cpp cli/certify.cpp cli/verify.cpp cli/audit.cpp
  cli/audit_track.cpp cli/spline.cpp cli/export.cpp cli/fuzz.cpp)
target_link_libraries(rmdf PRIVATE rmdf_reports rmdf_fuzz CLI11::CLI11)

if(RMDF_BUILD_FUZZERS)
  add_executable(fuzz_input fuzz/fuzz_input.cpp)
  target_link_libraries(fuzz_input PRIVATE rmdf::core)
  add_executable(fuzz_certify fuzz/fuzz_certify.cpp)
  target_link_libraries(fuzz_certify PRIVATE rmdf::proofs)
  foreach(t fuzz_input fuzz_certify)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
else()
  # The same targets with a replay driver, so that they compile and run in every build.
  add_executable(fuzz_input_replay fuzz/fuzz_input.cpp fuzz/replay_main.cpp)
  target_link_libraries(fuzz_input_replay PRIVATE rmdf::core)
  add_executable(fuzz_certify_replay fuzz/fuzz_certify.cpp fuzz/replay_main.cpp)
  target_link_libraries(fuzz_certify_replay PRIVATE rmdf::proofs)
endif()

if(RMDF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(RMDF_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks disabled")
  endif()
endif()
