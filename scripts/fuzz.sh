#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz/ and runs each for
# a bounded time (default 30 s) from its seed corpus (fuzz/seed_corpus.sh: the examples, the test data,
# their certificates and the regressions of fuzz/corpus/<name>; certify: input):
# the input readers, certify, verify (certificates), audit (curves) and audit-track (glTF, GLB, CSV, JSON).
# Usage: bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-30}
command -v clang++ >/dev/null || { echo "clang++ is needed (Debian: clang, libclang-rt-14-dev)"; exit 1; }
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRMDF_BUILD_FUZZERS=ON \
  -DRMDF_BUILD_TESTS=OFF -DRMDF_BUILD_BENCHMARKS=OFF >/dev/null
targets="fuzz_input fuzz_certify fuzz_verify fuzz_audit fuzz_track"
cmake --build build-fuzz -j "$(nproc)" --target $targets rmdf >/dev/null
for t in $targets; do
  corpus=${t#fuzz_}
  [ "$corpus" = certify ] && corpus=input
  work=$(mktemp -d)
  ASAN_OPTIONS=detect_leaks=0 bash fuzz/seed_corpus.sh "$corpus" ./build-fuzz/rmdf . "$work"
  echo "== $t for ${secs}s"
  ASAN_OPTIONS=detect_leaks=0 ./build-fuzz/$t "$work" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
    -max_len=4096 -print_final_stats=1 2>&1 | tail -n 12
  rm -rf "$work"
done
