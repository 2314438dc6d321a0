#!/usr/bin/env bash
# The reports as a reader sees them: every kind of report (the certificates of Examples 1, 2 and 3,
# of a spline, an audit of a curve, audit-track of an exported motion, fuzz-report of a small
# campaign) is loaded in headless
# Chromium by harness.html, which checks every SVG figure (elements inside the viewBox, no stroke
# but the faint grid across a text, no two
# text boxes overlapping), and screenshotted into WORK_DIR (kept as test artifacts).
# Usage: check_reports.sh RMDF SOURCE_DIR WORK_DIR
set -euo pipefail
rmdf=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || { echo "FAIL: chromium is not installed (scripts/setup.sh installs it)"; exit 1; }
"$rmdf" certify "$src/examples/example1.json" --html "$work/example1.html" >/dev/null
"$rmdf" certify "$src/examples/example2.json" --html "$work/example2.html" >/dev/null
"$rmdf" certify "$src/examples/example3.json" --html "$work/example3.html" >/dev/null
"$rmdf" certify "$src/examples/orbit_free.json" --html "$work/spline.html" >/dev/null
"$rmdf" audit "$src/examples/example1.json" "$src/examples/audit/example1_quaternion.json" --html "$work/audit.html" >/dev/null
"$rmdf" export "$src/examples/helix4_full.json" --format glb --fps 24 --duration 4 -o "$work/helix.glb" >/dev/null
"$rmdf" audit-track "$work/helix.glb" --html "$work/track.html" >/dev/null
"$rmdf" fuzz --near both --cases 60 --seed 4 --out "$work/campaign.jsonl" >/dev/null 2>&1
"$rmdf" fuzz-report "$work/campaign.jsonl" --html "$work/fuzz.html" >/dev/null
cp "$src/tests/layout/harness.html" "$work/"
fail=0
for r in example1 example2 example3 spline audit track fuzz; do
  dom=$(timeout 120 "$browser" --headless --no-sandbox --disable-gpu --allow-file-access-from-files --virtual-time-budget=10000 \
        --window-size=1280,2000 --dump-dom "file://$work/harness.html?report=$r.html" 2>/dev/null || true)
  result=$(printf '%s' "$dom" | python3 -c 'import html, re, sys; m = re.search(r"<pre id=\"result\">(.*?)</pre>", sys.stdin.read(), re.S); print(html.unescape(m.group(1)) if m else "LAYOUT FAIL: no result")')
  echo "$r: $result" | head -20
  case $result in "LAYOUT OK"*) ;; *) fail=1 ;; esac
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --window-size=1280,2000 --screenshot="$work/$r.png" "file://$work/$r.html" >/dev/null 2>&1 || true
done
exit $fail
