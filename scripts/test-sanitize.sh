#!/usr/bin/env bash
# The whole test suite in an AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan/).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRMDF_SANITIZE=ON -DRMDF_BUILD_BENCHMARKS=OFF -DRMDF_BUILD_PYTHON=OFF >/dev/null
# (no Python module: an ASan-instrumented extension cannot load into an uninstrumented python3)
cmake --build build-asan -j "$(nproc)"
# (the cluster tests, label "cluster", check orchestration: they run in the ordinary build only)
# leak checking off: CORE::Expr keeps memory pools for the life of the process by design;
# malloc_context_size=4: with full allocation stacks ASan's stack depot grows without bound on the
# exact tower's recursive products (a spline certificate took > 14 min and 7 GB; 39 s with this)
# the red team: every 7th mutation (under ASan one full pass over a spline takes the better part of an
# hour; the ordinary build runs every mutation)
export RMDF_REDTEAM_STRIDE="${RMDF_REDTEAM_STRIDE:-7}"
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:malloc_context_size=4 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure --no-tests=error -LE cluster -j "$(nproc)"
