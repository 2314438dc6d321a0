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
include(GNUInstallDirs)
# The libraries are linked into the Python module too, which needs position-independent code
# (only then: -DRMDF_BUILD_PYTHON=OFF builds them without it).
option(RMDF_BUILD_PYTHON "Build the Python module (pybind11, numpy)" ON)
if(RMDF_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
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
  exact/child_process.cpp
  numeric/frames.cpp)
add_library(rmdf::core ALIAS rmdf_core)
target_include_directories(rmdf_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/numeric>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/exact>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rmdf_core PUBLIC Boost::headers nlohmann_json::nlohmann_json MPFI::MPFI ${MPFR_LIBRARY} ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_include_directories(rmdf_core PUBLIC $<BUILD_INTERFACE:${MPFR_INCLUDE_DIR}>)
target_compile_options(rmdf_core PUBLIC $<BUILD_INTERFACE:-Wall> $<BUILD_INTERFACE:-Wextra>)
set_target_properties(rmdf_core PROPERTIES EXPORT_NAME core)

# ---- the exact stage over CORE::Expr: one translation unit (CORE is slow to compile)
add_library(rmdf_exact_core exact/core_exact.cpp exact/exact_data.cpp)
target_link_libraries(rmdf_exact_core PUBLIC rmdf::core PRIVATE CGAL::CGAL CGAL::CGAL_Core)
add_library(rmdf::exact_core ALIAS rmdf_exact_core)
set_target_properties(rmdf_exact_core PROPERTIES EXPORT_NAME exact_core)

# ---- proofs/: the certifiers
file(GLOB RMDF_PROOFS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proofs/*.cpp)
add_library(rmdf_proofs ${RMDF_PROOFS_SOURCES})
target_include_directories(rmdf_proofs PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/proofs>)
target_link_libraries(rmdf_proofs PUBLIC rmdf::exact_core)
add_library(rmdf::proofs ALIAS rmdf_proofs)
set_target_properties(rmdf_proofs PROPERTIES EXPORT_NAME proofs)

# ---- reports/: the certificate file, its independent checker (core only), human reports
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(TinyGLTF REQUIRED)   # Debian libtinygltf-dev
add_library(rmdf_verify reports/verify.cpp reports/verify_spline.cpp reports/digests.cpp reports/rederive.cpp reports/signature.cpp)
target_include_directories(rmdf_verify PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/reports>)
target_link_libraries(rmdf_verify PUBLIC rmdf::core PRIVATE OpenSSL::Crypto)
add_library(rmdf::verify ALIAS rmdf_verify)
set_target_properties(rmdf_verify PROPERTIES EXPORT_NAME verify)
add_library(rmdf_reports reports/certificate.cpp reports/html_report.cpp reports/svg_plot.cpp reports/export.cpp reports/gltf.cpp reports/spline_certificate.cpp reports/audit.cpp reports/track.cpp)
target_link_libraries(rmdf_reports PUBLIC rmdf_verify rmdf::proofs PRIVATE TinyGLTF::TinyGLTF)
target_compile_definitions(rmdf_reports PRIVATE RMDF_VERSION="${PROJECT_VERSION}")
add_library(rmdf::reports ALIAS rmdf_reports)
set_target_properties(rmdf_reports PROPERTIES EXPORT_NAME reports)

# ---- api/: one entry point per command, from input text to JSON (the command and Python call it)
add_library(rmdf_api api/api.cpp)
target_include_directories(rmdf_api PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/api>)
target_link_libraries(rmdf_api PUBLIC rmdf::reports PRIVATE OpenSSL::Crypto)
target_compile_definitions(rmdf_api PRIVATE RMDF_VERSION="${PROJECT_VERSION}")
add_library(rmdf::api ALIAS rmdf_api)
set_target_properties(rmdf_api PROPERTIES EXPORT_NAME api)

# ---- fuzz/: the campaign near o_f = +-i (the libFuzzer targets: option RMDF_BUILD_FUZZERS)
add_library(rmdf_fuzz fuzz/cases.cpp fuzz/run.cpp fuzz/merge.cpp fuzz/report.cpp)
target_include_directories(rmdf_fuzz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
target_compile_definitions(rmdf_fuzz PRIVATE RMDF_VERSION="${PROJECT_VERSION}")
target_link_libraries(rmdf_fuzz PUBLIC rmdf::proofs rmdf_reports rmdf::api)

# ---- the command
add_executable(rmdf cli/main.cpp cli/common.cpp cli/construct.cpp cli/certify.cpp cli/verify.cpp cli/audit.cpp
  cli/audit_track.cpp cli/spline.cpp cli/export.cpp cli/fuzz.cpp)
target_link_libraries(rmdf PRIVATE rmdf::api rmdf_fuzz CLI11::CLI11)

# The libFuzzer targets fuzz/fuzz_<name>.cpp, each with its corpus fuzz/corpus/<corpus>
# (scripts/fuzz.sh runs them); in other builds the same code with a replay driver, run over its
# corpus by ctest, so that the targets compile and run in every build.
set(RMDF_FUZZ_TARGETS input certify verify audit track)
set(RMDF_FUZZ_LIB_input rmdf::core)
set(RMDF_FUZZ_LIB_certify rmdf::proofs)
foreach(t verify audit track)
  set(RMDF_FUZZ_LIB_${t} rmdf::api)
endforeach()
foreach(t ${RMDF_FUZZ_TARGETS})
  if(RMDF_BUILD_FUZZERS)
    add_executable(fuzz_${t} fuzz/fuzz_${t}.cpp)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${t} fuzz/fuzz_${t}.cpp fuzz/replay_main.cpp)
  endif()
  target_link_libraries(fuzz_${t} PRIVATE ${RMDF_FUZZ_LIB_${t}})
endforeach()

# ---- python/: the module rmdf (pybind11)
if(RMDF_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# ---- the installed package: headers, libraries, rmdfConfig.cmake, rmdf.pc, the command
include(cmake/install.cmake)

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
