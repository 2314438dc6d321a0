#!/usr/bin/env bash
# Installs the Debian packages rmdf needs (when missing) and builds it into build/.
#   bash scripts/setup.sh [extra cmake arguments]          the main job: rmdf, rmdf-verify, the Python module
#   bash scripts/setup.sh --tests [extra cmake arguments]  and the test rig: the test suite, the benchmarks,
#                                                          and the tools the tests drive (scripts/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
tests=0
if [ "${1:-}" = "--tests" ]; then tests=1; shift; fi

# what the programs and the module are built from
packages=(build-essential cmake libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev libboost-dev
          nlohmann-json3-dev libcli11-dev libssl-dev nettle-dev libtinygltf-dev libgoogle-perftools-dev
          pybind11-dev python3 python3-dev python3-numpy)
# what the tests build against and drive: Catch2, Google Benchmark, Chromium (the reports' layout),
# clang and its libFuzzer runtime, clang-format (the tree's style), the reference checks (jsonschema, mpmath), pytest and pip (the
# module's tests and its install), Slurm and GNU parallel (the cluster tests), Blender (the add-on and
# glTF import), pkg-config (an installed prefix), the openssl command (keys for the signature tests), Node's npm
# (the Khronos glTF validator)
if [ $tests = 1 ]; then
  packages+=(catch2 libbenchmark-dev chromium clang clang-format libclang-rt-14-dev python3-jsonschema python3-mpmath
             python3-pytest python3-venv python3-setuptools python3-pip pkg-config openssl
             munge slurmctld slurmd slurm-client parallel blender)
  command -v npm >/dev/null || packages+=(nodejs npm)  # (a machine may have Node from elsewhere)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

if [ $tests = 1 ] && [ ! -d tools/gltf/node_modules/gltf-validator ]; then
  # the Khronos glTF validator for the export tests (npm registry), into tools/gltf/
  echo "setup: installing gltf-validator"
  npm install --silent --no-audit --no-fund --prefix tools/gltf gltf-validator@2.0.0-dev.3.10 >/dev/null
fi

# (build/ is one tree: the main job's targets, and with --tests the suite's on top of them)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DRMDF_BUILD_TESTS=$([ $tests = 1 ] && echo ON || echo OFF) \
  -DRMDF_BUILD_BENCHMARKS=$([ $tests = 1 ] && echo ON || echo OFF) "$@" >/dev/null
cmake --build build -j "$(nproc)"
