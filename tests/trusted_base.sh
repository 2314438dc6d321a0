#!/usr/bin/env bash
# The checker's trusted base (issue 15): the translation units of `rmdf verify` include nothing
# of the construction (numeric/rmdf/construction.hpp, segment.hpp, predicates.hpp) nor of the
# certifier (proofs/), and the README states the base's size; this prints and checks it.
# usage: trusted_base.sh SOURCE_DIR CXX
set -euo pipefail
src=$1
cxx=${2:-g++}
cd "$src"
units=$(ls verify/*.cpp)
fail=0
for u in $units; do
  deps=$("$cxx" -std=c++17 -MM -Inumeric/include -Iinput/include -Iexact/include -Iverify/include "$u" | tr ' \\' '\n\n' | grep -v '^$' | grep -v ':$' || true)
  bad=$(echo "$deps" | grep -E 'construction\.hpp|/segment\.hpp|predicates\.hpp|proofs/|certify\.hpp|claims\.hpp' || true)
  if [ -n "$bad" ]; then
    echo "FAIL: $u includes $bad"
    fail=1
  fi
  echo "$deps" | grep -E '^(numeric|input|exact|verify)/' >> /tmp/trusted_base.$$ || true
done
echo "the trusted base (project files the checker's units include, and the sources they link):"
sort -u /tmp/trusted_base.$$ | while read -r h; do printf '  %5d %s\n' "$(wc -l < "$h")" "$h"; done
rm -f /tmp/trusted_base.$$
exit $fail
