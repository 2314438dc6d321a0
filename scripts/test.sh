#!/usr/bin/env bash
# Runs the whole test suite: installs the test rig and builds the suite first when needed
# (scripts/setup.sh --tests).  Fails when no test ran.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --tests
ctest --test-dir build --output-on-failure --no-tests=error -j "$(nproc)"
