#!/usr/bin/env bash
# rmdf-verify is a program of its own with a small trusted base: it links the checker (verify/),
# exact arithmetic (exact/), the input reader (input/) and numeric/'s vectors, quaternions and
# intervals -- not the construction, not the certifier (proofs/), not CGAL/CORE, tinygltf or CLI11
# -- and the README states that base as the build makes it (scripts/trusted_base.py).
# usage: verify_links.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
bin=$build/rmdf-verify
fail=0
link=$(cat "$build/CMakeFiles/rmdf-verify.dir/link.txt")
for lib in proofs exact_core io reports campaign api cli; do
  if grep -q "librmdf_$lib" <<<"$link"; then echo "FAIL: rmdf-verify links librmdf_$lib"; fail=1; fi
done
if grep -qiE "cli11|tinygltf|cgal|boost_|python" <<<"$link"; then echo "FAIL: rmdf-verify links $(grep -oiE 'cli11|tinygltf|cgal|boost_[a-z]*|python[0-9.]*' <<<"$link" | head -1)"; fail=1; fi
# the objects the link pulled in: verify/, exact/, input/, numeric/; nothing else of the project (not exact_core/)
objs=$(grep -oE "librmdf_[a-z_]+\.a\([^)]+\.o\)" "$build/rmdf-verify.map" | sort -u)
echo "objects linked:"; sed 's/^/  /' <<<"$objs"
bad=$(grep -vE "^librmdf_(verify|exact|input|numeric)\.a\(" <<<"$objs" || true)
if [ -n "$bad" ]; then echo "FAIL: objects outside the trusted layers: $bad"; fail=1; fi
if grep -qE "core_exact|exact_data|frames\.cpp" <<<"$objs"; then echo "FAIL: the construction or the CORE stage is linked"; fail=1; fi
# no symbol of the construction, the certifier, CORE, tinygltf or CLI11
syms=$(nm -C "$bin" | grep -E " (rmdf::construct|rmdf::certify|rmdf::prepare|rmdf::Certificate|CORE::|tinygltf::|CLI::)" | head -5 || true)
if [ -n "$syms" ]; then echo "FAIL: symbols of the construction or the certifier: $syms"; fail=1; fi
libs=$(ldd "$bin" | awk '/=>/ {print $1}')
for l in $libs; do
  case "$l" in libgmp.so*|libgmpxx.so*|libmpfr.so*|libmpfi.so*|libcrypto.so*|libnettle.so*|libstdc++.so*|libm.so*|libgcc_s.so*|libc.so*|libtcmalloc_minimal.so*|libz.so*|libzstd.so*) ;;
    *) echo "FAIL: rmdf-verify loads $l"; fail=1 ;;
  esac
done
# docs/trusted-base.md is the build's table, and the README states its total
python3 "$src/scripts/trusted_base.py" "$build" "$src" --markdown > "$build/trusted_base.md"
if ! cmp -s "$build/trusted_base.md" "$src/docs/trusted-base.md"; then
  echo "FAIL: docs/trusted-base.md is not the trusted base the build made: python3 scripts/trusted_base.py build . --markdown > docs/trusted-base.md"; fail=1
fi
total=$(grep -oE '^\| \*\*[0-9]+\*\* \| [0-9]+ files' "$build/trusted_base.md" | grep -oE '[0-9]+' | head -2 | tr '\n' ' ')
set -- $total
if ! grep -qE "$1 lines in $2 files" "$src/README.md"; then echo "FAIL: the README does not state the trusted base's size ($1 lines in $2 files)"; fail=1; fi
cat "$build/trusted_base.md"
exit $fail
