#!/usr/bin/env bash
# The seed corpus of a libFuzzer target, made from the repository's own inputs rather than copies
# of them: fuzz/corpus/<name>/ holds only regressions (inputs that once failed); the examples, the
# test data and certificates of them are added here, fresh from the tree and from RMDF.
# usage: seed_corpus.sh NAME RMDF SOURCE_DIR OUT_DIR      (NAME: input, audit, verify, track)
set -euo pipefail
name=$1 rmdf=$2 src=$3 out=$4
rm -rf "$out" && mkdir -p "$out"
[ -d "$src/fuzz/corpus/$name" ] && cp "$src/fuzz/corpus/$name"/* "$out/" 2>/dev/null || true
case "$name" in
  input) cp "$src"/examples/*.json "$src"/tests/data/*.json "$out/" ;;
  audit) cp "$src"/examples/audit/*.json "$out/" ;;
  verify)
    for f in "$src"/examples/example1.json "$src"/examples/example2.json "$src"/examples/helix4_quarter.json "$src"/tests/data/rho1_zero_at_k.json; do
      "$rmdf" certify "$f" -o "$out/$(basename "$f" .json).cert.json" >/dev/null || true
    done
    "$rmdf" audit "$src/examples/example1.json" "$src/examples/audit/example1_control_points.json" -o "$out/audit.cert.json" >/dev/null || true ;;
  track) ;;
  *) echo "seed_corpus.sh: no corpus $name" >&2; exit 2 ;;
esac
ls "$out" | wc -l >/dev/null
