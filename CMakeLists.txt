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
# The programs (rmdf, rmdf-verify, the benchmarks) allocate through tcmalloc-minimal (gperftools,
# Debian libgoogle-perftools-dev): GMP, MPFR and MPFI allocate and free a few limbs per operation,
# and glibc's malloc took about 40% of certify's time (perf); with tcmalloc certify and verify are
# 20-30% faster, their output the same bytes.  Not in the libraries (the Python module and a
# user's program keep their own allocator) and not under the sanitizers (ASan has its own).
option(RMDF_TCMALLOC "Link the programs with tcmalloc-minimal" ON)
set(RMDF_MALLOC_LIBRARY "")
if(RMDF_TCMALLOC AND NOT RMDF_SANITIZE)
  find_library(RMDF_MALLOC_LIBRARY_PATH tcmalloc_minimal)
  if(RMDF_MALLOC_LIBRARY_PATH)
    set(RMDF_MALLOC_LIBRARY -Wl,--no-as-needed ${RMDF_MALLOC_LIBRARY_PATH} -Wl,--as-needed)
  else()
    message(STATUS "rmdf: tcmalloc-minimal not found (libgoogle-perftools-dev): the programs use the C library's malloc")
  endif()
endif()

# ---- the layers, each a library in its own folder, with its headers in <layer>/include/rmdf/<layer>/
# and included as "rmdf/<layer>/x.hpp".  A layer uses only the layers below it, in this order
# (tests/layers.py checks every include against it; docs/building.md):
#   platform  numeric  input  exact  verify  exact_core  proofs  io  reports  campaign  api  cli
# A library sees the include directories of the layers it links, and no others.
function(rmdf_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(L_SOURCES)
    add_library(rmdf_${name} ${L_SOURCES})
    target_include_directories(rmdf_${name} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(rmdf_${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
    target_compile_options(rmdf_${name} PRIVATE -Wall -Wextra)
  else()
    add_library(rmdf_${name} INTERFACE)
    target_include_directories(rmdf_${name} INTERFACE
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(rmdf_${name} INTERFACE ${L_PUBLIC})
  endif()
  add_library(rmdf::${name} ALIAS rmdf_${name})
  set_target_properties(rmdf_${name} PROPERTIES EXPORT_NAME ${name})
endfunction()

# platform/: child processes with a time budget (fork, poll), the campaign's worker pool
rmdf_layer(platform SOURCES platform/child_process.cpp platform/output.cpp)
# numeric/: the scheme over any scalar T (construction, segment, frames) and what it is written on
rmdf_layer(numeric SOURCES numeric/frames.cpp numeric/motion_choice.cpp numeric/utf8.cpp
  PUBLIC Boost::headers MPFI::MPFI ${MPFR_LIBRARY} ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_include_directories(rmdf_numeric PUBLIC $<BUILD_INTERFACE:${MPFR_INCLUDE_DIR}>)
# input/: the expressions, the JSON reader, the evaluation of a segment's leaves
rmdf_layer(input SOURCES input/expr.cpp input/input.cpp input/exact_input.cpp
  PUBLIC rmdf::numeric nlohmann_json::nlohmann_json)
# exact/: exact arithmetic: polynomials over Q and Sturm, the tower of quadratic extensions,
# quaternion polynomials, the recovery of A from control points
rmdf_layer(exact SOURCES exact/polynomial.cpp exact/quadratic_tower.cpp exact/recover.cpp exact/quaternion_poly.cpp
  exact/lazy.cpp exact/decimal.cpp
  PUBLIC rmdf::input)

# verify/: the certificate checker (its trusted base: docs/certificates.md)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)   # (Ed25519 signatures)
find_package(Nettle REQUIRED)                      # cmake/FindNettle.cmake: SHA-256 of the digests
file(GLOB RMDF_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/verify/*.cpp)
rmdf_layer(verify SOURCES ${RMDF_VERIFY_SOURCES} PUBLIC rmdf::exact PRIVATE OpenSSL::Crypto Nettle::Nettle)
target_compile_definitions(rmdf_verify PRIVATE RMDF_VERSION="${PROJECT_VERSION}")  # (rmdf-verify --version)
# rmdf-verify: the checker as a program of its own, linked with its trusted base alone (no
# construction, no certifier, no CGAL, tinygltf or CLI11: tests/verify_links.sh checks it)
add_executable(rmdf-verify verify/tool/rmdf-verify.cpp)
target_link_libraries(rmdf-verify PRIVATE rmdf::verify ${RMDF_MALLOC_LIBRARY})
# the link map names every object the program holds: the trusted base, as the build made it
# (scripts/trusted_base.py reads it; tests/verify_links.sh checks it)
target_link_options(rmdf-verify PRIVATE "LINKER:-Map=${CMAKE_CURRENT_BINARY_DIR}/rmdf-verify.map")

# exact_core/: the certifier's exact stages, outside the checker's trusted base: the data-level
# predicates and the construction's signs over the Lazy DAG, then over CGAL's CORE::Expr in a child
# process with a time budget (CORE is slow to compile: it is in core_exact.cpp alone)
rmdf_layer(exact_core SOURCES exact_core/core_exact.cpp exact_core/exact_data.cpp exact_core/lazy_construction.cpp
  PUBLIC rmdf::exact rmdf::platform PRIVATE CGAL::CGAL CGAL::CGAL_Core)
# CORE's extLong (CGAL/CORE/extLong_impl.h, operator*=) detects an overflowing product of two longs by
# computing it and comparing with the product in double: it relies on signed wraparound, which -fwrapv
# makes defined (without it the comparison is undefined behaviour; UBSan stops the exact stage there).
# Clang's UBSan checks signed overflow even under -fwrapv, so the check is off for this one file.
set_property(SOURCE exact_core/core_exact.cpp APPEND PROPERTY COMPILE_OPTIONS -fwrapv)
if(RMDF_SANITIZE)
  set_property(SOURCE exact_core/core_exact.cpp APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=signed-integer-overflow)
endif()

# proofs/: the certifiers, one per claim, the certified construction, the emitted curves and
# the certificate writer (segments, splines, audits)
file(GLOB RMDF_PROOFS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proofs/*.cpp)
rmdf_layer(proofs SOURCES ${RMDF_PROOFS_SOURCES} PUBLIC rmdf::verify rmdf::exact_core)
target_compile_definitions(rmdf_proofs PRIVATE RMDF_VERSION="${PROJECT_VERSION}")

# io/: glTF (tinygltf), camera tracks, export
find_package(TinyGLTF REQUIRED)   # Debian libtinygltf-dev
rmdf_layer(io SOURCES io/export.cpp io/gltf.cpp io/track.cpp PUBLIC rmdf::proofs PRIVATE TinyGLTF::TinyGLTF)

# reports/: HTML, SVG and Markdown
rmdf_layer(reports SOURCES reports/html_report.cpp reports/svg_plot.cpp reports/track_report.cpp PUBLIC rmdf::io)

# campaign/: the campaign near o_f = +-i: cases, run, merge, report
rmdf_layer(campaign SOURCES campaign/cases.cpp campaign/run.cpp campaign/merge.cpp campaign/report.cpp
  PUBLIC rmdf::reports)
target_compile_definitions(rmdf_campaign PRIVATE RMDF_VERSION="${PROJECT_VERSION}")

# api/: one entry point per command, from input text to JSON (the command and Python call it)
rmdf_layer(api SOURCES api/api.cpp PUBLIC rmdf::reports PRIVATE OpenSSL::Crypto)
target_compile_definitions(rmdf_api PRIVATE RMDF_VERSION="${PROJECT_VERSION}")

# ---- the command
rmdf_layer(cli PUBLIC rmdf::api)
add_executable(rmdf cli/main.cpp cli/common.cpp cli/construct.cpp cli/certify.cpp cli/verify.cpp cli/audit.cpp
  cli/audit_track.cpp cli/spline.cpp cli/export.cpp cli/fuzz.cpp)
target_link_libraries(rmdf PRIVATE rmdf::cli rmdf::campaign CLI11::CLI11 ${RMDF_MALLOC_LIBRARY})

# The libFuzzer targets fuzz/fuzz_<name>.cpp, each with its corpus fuzz/corpus/<corpus>
# (scripts/fuzz.sh runs them); in other builds the same code with a replay driver, run over its
# corpus by ctest, so that the targets compile and run in every build with the tests.
set(RMDF_FUZZ_TARGETS input certify verify audit track)
set(RMDF_FUZZ_LIB_input rmdf::input)
set(RMDF_FUZZ_LIB_certify rmdf::proofs)
set(RMDF_FUZZ_LIB_verify rmdf::verify)
foreach(t audit track)
  set(RMDF_FUZZ_LIB_${t} rmdf::api)
endforeach()
foreach(t ${RMDF_FUZZ_TARGETS})
  if(NOT RMDF_BUILD_FUZZERS AND NOT RMDF_BUILD_TESTS)
    continue()  # (the replay drivers are tests: the main job does not build them)
  endif()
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
