#!/usr/bin/env bash
# Writes the outputs of one build's commands on the bundled inputs into OUTDIR, so that two builds
# (before and after a refactor) can be compared byte for byte (diff -r): certificates, constructions
# in every arithmetic, samples, splines, exports, audits, a campaign's lines (timings removed) and
# its report.  usage: snapshot_outputs.sh RMDF SOURCE_DIR OUTDIR
set -uo pipefail
rmdf=$1 src=$2 out=$3
mkdir -p "$out"
inputs="$src/examples/example1.json $src/examples/example2.json $src/examples/example3.json $src/tests/data/prop1_violated.json $src/tests/data/rho1_zero_at_k.json"
for f in $inputs; do
  b=$(basename "$f" .json)
  for a in double mpfr interval exact; do "$rmdf" construct "$f" --arith $a > "$out/$b.construct.$a.json" 2>&1; echo "rc=$?" >> "$out/$b.construct.$a.json"; done
  "$rmdf" construct "$f" --parametrization balanced > "$out/$b.construct.balanced.json" 2>&1
  "$rmdf" sample "$f" --n 17 > "$out/$b.sample.json" 2>&1
  "$rmdf" certify "$f" -o "$out/$b.cert.json" > "$out/$b.certify.txt" 2>&1; echo "rc=$?" >> "$out/$b.certify.txt"
  "$rmdf" certify "$f" --parametrization balanced -o "$out/$b.cert.balanced.json" > /dev/null 2>&1
  "$rmdf" verify "$out/$b.cert.json" > "$out/$b.verify.txt" 2>&1; echo "rc=$?" >> "$out/$b.verify.txt"
done
for f in "$src"/examples/helix4_*.json "$src/tests/data/spline_middle_fails.json"; do
  b=$(basename "$f" .json)
  "$rmdf" spline "$f" > "$out/$b.spline.json" 2>&1; echo "rc=$?" >> "$out/$b.spline.json"
  "$rmdf" certify "$f" -o "$out/$b.cert.json" > "$out/$b.certify.txt" 2>&1; echo "rc=$?" >> "$out/$b.certify.txt"
  "$rmdf" export "$f" --format gltf --fps 10 --duration 2 -o "$out/$b.gltf" > /dev/null 2>&1
  "$rmdf" export "$f" --format csv --fps 10 --duration 2 -o "$out/$b.csv" > /dev/null 2>&1
done
for f in "$src"/examples/audit/*.json; do
  b=$(basename "$f" .json)
  "$rmdf" audit "$src/examples/example1.json" "$f" -o "$out/$b.audit.json" > "$out/$b.audit.txt" 2>&1; echo "rc=$?" >> "$out/$b.audit.txt"
done
"$rmdf" audit-track "$out/helix4_full.csv" --format csv > "$out/track.txt" 2>&1
"$rmdf" helix --r 2 --k 1 --theta-max 6.283185307179586 --samples 4 > "$out/helix.json" 2>&1
"$rmdf" helix-study > "$out/helix-study.txt" 2>&1
"$rmdf" fuzz --near both --cases 200 --seed 7 --jobs 2 --out "$out/campaign.raw.jsonl" > /dev/null 2>&1
python3 - "$out/campaign.raw.jsonl" "$out/campaign.jsonl" <<'PY'
import json, sys
with open(sys.argv[2], "w") as o:
    for line in open(sys.argv[1]):
        d = json.loads(line); d.pop("seconds", None)
        o.write(json.dumps(d, sort_keys=True) + "\n")
PY
rm -f "$out/campaign.raw.jsonl"
"$rmdf" fuzz-report "$out/campaign.jsonl" 2>&1 | grep -v -i "seconds\|time\| ms" > "$out/campaign.report.txt"
