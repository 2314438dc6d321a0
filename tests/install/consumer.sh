#!/usr/bin/env bash
# The installed package: `cmake --install` into a fresh prefix, then a consumer
# project built with find_package(rmdf CONFIG REQUIRED), a program compiled with pkg-config
# alone, the installed command, and the installed Python module, each run on Example 1.
# Usage: consumer.sh BUILD_DIR SOURCE_DIR WORK_DIR PYTHON
set -euo pipefail
build=$1 src=$2 work=$3 py=$4
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
ex1=$src/examples/example1.json
want="k = 3 proved valid"

cmake -S "$src/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >"$work/consumer.log"
cmake --build "$work/consumer" >>"$work/consumer.log"
got=$("$work/consumer/consumer" "$ex1")
[ "$got" = "$want" ] || { echo "FAIL find_package consumer printed '$got'"; exit 1; }
echo "ok   find_package(rmdf) consumer: $got"

export PKG_CONFIG_PATH=$prefix/lib/pkgconfig:$prefix/lib/x86_64-linux-gnu/pkgconfig
pkg-config --exists rmdf || { echo "FAIL pkg-config does not find rmdf"; exit 1; }
[ "$(pkg-config --modversion rmdf)" = "$("$prefix/bin/rmdf" --version | cut -d' ' -f2)" ] || { echo "FAIL pkg-config version"; exit 1; }
# shellcheck disable=SC2046
c++ -std=c++17 -O1 "$src/tests/install/consumer/main.cpp" -o "$work/pc-consumer" $(pkg-config --cflags --libs rmdf)
got=$("$work/pc-consumer" "$ex1")
[ "$got" = "$want" ] || { echo "FAIL pkg-config consumer printed '$got'"; exit 1; }
echo "ok   pkg-config consumer: $got"

"$prefix/bin/rmdf" certify "$ex1" -o "$work/installed.cert.json" >/dev/null && echo "ok   installed command certifies Example 1"
"$prefix/bin/rmdf-verify" "$work/installed.cert.json" >/dev/null && echo "ok   installed checker rmdf-verify accepts it"

pydir=$(find "$prefix" -type d -name rmdf -path "*dist-packages*" | head -1)
[ -n "$pydir" ] || { echo "FAIL the Python package is not installed"; exit 1; }
got=$(cd "$work" && PYTHONPATH=$(dirname "$pydir") "$py" -c "
import rmdf, sys
assert rmdf.__file__.startswith('$prefix'), rmdf.__file__
s = rmdf.construct('$ex1')['solutions'][0]
c = rmdf.certify('$ex1')
print('k =', s['k'], c['verdict'], 'valid' if rmdf.verify(c)['valid'] else 'rejected')")
[ "$got" = "$want" ] || { echo "FAIL installed Python module printed '$got'"; exit 1; }
echo "ok   installed Python module ($pydir): $got"
