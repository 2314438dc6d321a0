#!/usr/bin/env bash
# The Blender add-on in Blender 3.4 itself (tests/blender/addon_test.py), then `rmdf audit-track`
# on Blender's own exports of the camera before (keyed poses, Blender's interpolation) and after
# the add-on (the RMDF motion): after, only sampling-level excess roll and the target in view.
# No Blender is a failure, not a skip.  Usage: blender_addon.sh RMDF SOURCE_DIR PYTHON_BUILD_DIR WORK_DIR
set -euo pipefail
rmdf=$1 src=$2 pydir=$3 work=$4
command -v blender >/dev/null || { echo "FAIL: blender is not installed (Debian: blender; scripts/setup.sh installs it)"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
RMDF_PYTHONPATH=$pydir blender -b --factory-startup --python-exit-code 1 --python "$src/tests/blender/addon_test.py" -- "$src" "$work" \
  >"$work/blender.log" 2>&1 || { grep -v '^Fra:' "$work/blender.log" | tail -25; echo "FAIL: the add-on test failed in Blender"; exit 1; }
grep '^rmdf-addon' "$work/blender.log"
grep -q '^rmdf-addon: ok' "$work/blender.log" || { echo "FAIL: the add-on test did not finish"; exit 1; }
measure() { "$rmdf" audit-track "$1" --camera Camera --json | python3 -c '
import json, sys
a = json.load(sys.stdin)
print(a["total_excess_roll"], a["total_variation_of_excess_roll"], a["max_off_axis_angle"])'; }
read -r b_ex b_var b_off < <(measure "$work/before.glb")
read -r a_ex a_var a_off < <(measure "$work/after.glb")
echo "before (Blender's interpolation of the keys): excess roll $b_ex, total variation $b_var, max off-axis $b_off rad"
echo "after  (the add-on's RMDF motion):            excess roll $a_ex, total variation $a_var, max off-axis $a_off rad"
python3 - "$a_ex" "$a_var" "$a_off" "$b_var" <<'PY'
import sys
a_ex, a_var, a_off, b_var = map(float, sys.argv[1:])
ok = abs(a_ex) < 5e-3 and a_var < 2e-2 and a_off < 1e-5 and b_var > 100 * a_var
print("ok  " if ok else "FAIL", "after: |excess| < 5e-3, variation < 2e-2, off-axis < 1e-5, and 100x below the keyed animation's variation")
sys.exit(0 if ok else 1)
PY
