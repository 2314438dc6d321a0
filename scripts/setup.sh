#!/usr/bin/env bash
# Installs the Debian packages rmdf needs (when missing) and builds it into build/.
# Usage: bash scripts/setup.sh [extra cmake arguments]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev libboost-dev catch2
          nlohmann-json3-dev libcli11-dev libssl-dev libfmt-dev libbenchmark-dev chromium clang libclang-rt-14-dev
          python3 python3-jsonschema python3-mpmath
          munge slurmctld slurmd slurm-client parallel
          libtinygltf-dev pybind11-dev python3-dev python3-numpy python3-pytest python3-venv python3-setuptools python3-pip pkg-config blender)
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

# The Khronos glTF validator for the export tests (npm registry), into tools/gltf/.
if [ ! -d tools/gltf/node_modules/gltf-validator ]; then
  if ! command -v npm >/dev/null; then
    SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq nodejs npm >/dev/null
  fi
  echo "setup: installing gltf-validator"
  npm install --silent --no-audit --no-fund --prefix tools/gltf gltf-validator@2.0.0-dev.3.10 >/dev/null
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j "$(nproc)"
