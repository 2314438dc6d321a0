#!/usr/bin/env bash
# rmdf export's GLB read by Blender 3.4's own glTF importer (tests/blender/import_test.py): the camera at each
# key's position at the key's time, looking at the target; and the control, the same keys written without the
# +Z-up -> +Y-up conversion (--up y), must fail.  No Blender is a failure, not a skip.
# Usage: blender_import.sh RMDF SOURCE_DIR WORK_DIR
set -euo pipefail
rmdf=$1 src=$2 work=$3
command -v blender >/dev/null || { echo "FAIL: blender is not installed (Debian: blender; scripts/setup.sh installs it)"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
keys=$src/tests/data/keys_timed.json
"$rmdf" export "$keys" --format glb --fps 30 -o "$work/keys.glb"
blender -b --factory-startup --python-exit-code 1 --python "$src/tests/blender/import_test.py" -- "$keys" "$work/keys.glb" 30 >"$work/blender.log" 2>&1 ||
  { grep -v '^Fra:' "$work/blender.log" | tail -20; echo "FAIL: Blender's importer does not put the camera at the keys"; exit 1; }
grep '^rmdf-import' "$work/blender.log"
"$rmdf" export "$keys" --format glb --up y --fps 30 -o "$work/control.glb"
if blender -b --factory-startup --python-exit-code 1 --python "$src/tests/blender/import_test.py" -- "$keys" "$work/control.glb" 30 >"$work/control.log" 2>&1; then
  echo "FAIL: the control (no up-axis conversion) passed: the test cannot tell"; exit 1
fi
echo "ok: the control without the up-axis conversion fails ($(grep -m1 '^rmdf-import: key' "$work/control.log"))"
