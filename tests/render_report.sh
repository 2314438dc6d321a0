#!/usr/bin/env bash
# Renders the HTML report of Example 1 in headless Chromium (Debian's) and checks that
# a screenshot with content came out.  Usage: render_report.sh RMDF_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
rmdf=$1; src=$2; work=$3
mkdir -p "$work"
"$rmdf" certify "$src/examples/example1.json" --html "$work/report.html" > /dev/null
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then echo "chromium is not installed (scripts/setup.sh installs it)"; exit 1; fi
rm -f "$work/report.png"
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$work/profile" --window-size=1300,2400 --screenshot="$work/report.png" \
  "file://$work/report.html" > "$work/chromium.log" 2>&1 || { cat "$work/chromium.log"; exit 1; }
size=$(stat -c %s "$work/report.png")
echo "rendered $work/report.png: $size bytes"
# a blank 1300x2400 page compresses to a few kB; the report with its figures is far larger
[ "$size" -gt 60000 ]
