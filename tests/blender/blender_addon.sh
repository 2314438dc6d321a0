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
measure() { "$rmdf" audit-track "$1" --camera Camera --json "${@:2}" | python3 -c '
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
# the target away from the origin, (3, -1, 2) in Blender (Z up) is (3, 2, 1) in glTF (Y up): about it the
# motion is on axis; about the origin it is not
read -r t_ex t_var t_off < <(measure "$work/after_target.glb" --target 3,2,1)
read -r o_ex o_var o_off < <(measure "$work/after_target.glb")
echo "target at (3, -1, 2): about the target excess roll $t_ex, max off-axis $t_off rad; about the origin max off-axis $o_off rad"
python3 -c "import sys; t, o = float(sys.argv[1]), float(sys.argv[2]); ok = t < 1e-5 and o > 0.1; print('ok  ' if ok else 'FAIL', 'off-axis about the target < 1e-5, about the origin > 0.1'); sys.exit(0 if ok else 1)" "$t_off" "$o_off"
read -r n_ex n_var n_off < <(measure "$work/after_target.glb" --target-node Target)
echo "target node 'Target' (its position from the file): max off-axis $n_off rad"
python3 -c "import sys; o = float(sys.argv[1]); ok = o < 1e-5; print('ok  ' if ok else 'FAIL', '--target-node: off-axis < 1e-5'); sys.exit(0 if ok else 1)" "$n_off"
read -r f_ex f_var f_off < <(measure "$work/after_free.glb")
echo "free rolls: excess roll $f_ex, total variation $f_var, max off-axis $f_off rad"
python3 -c "import sys; e, v, o = map(float, sys.argv[1:]); ok = abs(e) < 5e-3 and v < 2e-2 and o < 1e-5; print('ok  ' if ok else 'FAIL', 'free rolls: rotation-minimizing too'); sys.exit(0 if ok else 1)" "$f_ex" "$f_var" "$f_off"
