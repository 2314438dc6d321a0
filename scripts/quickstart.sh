#!/usr/bin/env bash
# The main job on the bundled examples: installs and builds (scripts/setup.sh), then
# certifies the paper's Examples 1-3 (out/exampleN.cert.json and the reports
# out/exampleN.report.{html,md}, the Markdown one's figures out/exampleN.report.figure-*.svg;
# the verdict table on the terminal), verifies each
# certificate independently, and writes the constructions in double and MPFR and
# samples to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
out=${1:-out}
mkdir -p "$out"
for n in 1 2 3; do
  ex=examples/example$n.json
  for arith in double mpfr; do
    ./build/rmdf construct "$ex" --arith "$arith" > "$out/example$n.$arith.json.tmp"
    mv "$out/example$n.$arith.json.tmp" "$out/example$n.$arith.json"
  done
  echo "== Example $n: rmdf certify $ex"
  ./build/rmdf certify "$ex" -o "$out/example$n.cert.json" --html "$out/example$n.report.html" --md "$out/example$n.report.md"
  echo "== Example $n: rmdf verify $out/example$n.cert.json"
  ./build/rmdf verify "$out/example$n.cert.json" | tail -n 1
  ./build/rmdf sample "$ex" --n 33 > "$out/example$n.samples.json.tmp"
  mv "$out/example$n.samples.json.tmp" "$out/example$n.samples.json"
  /usr/bin/python3 - "$out/example$n.double.json" "$n" <<'PY'  # (Debian's, which setup.sh installs)
import json, sys
d = json.load(open(sys.argv[1]))
for s in d["solutions"]:
    print(f"example {sys.argv[2]}: branch {s['branch']}  phi = ({s['phi'][0]:.6f}, {s['phi'][1]:.6f}, {s['phi'][2]:.6f})"
          f"  mu = {s['mu']:.6f}  k = {s['k']}")
PY
done
echo "results in $out/"
