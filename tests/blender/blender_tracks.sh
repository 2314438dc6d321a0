#!/usr/bin/env bash
# Tracks written by Blender 3.4's own glTF exporter (tests/blender/make_tracks.py: GLB, .gltf
# with a separate .bin, embedded .gltf, an animated hierarchy, CUBICSPLINE keys) are read by
# `rmdf audit-track` and measured right: excess roll pi once round the circle at 30 degrees of
# elevation, 0 at 0.  No Blender is a failure, not a skip (scripts/setup.sh installs it).
# Usage: blender_tracks.sh RMDF SOURCE_DIR WORK_DIR
set -euo pipefail
rmdf=$1 src=$2 work=$3
command -v blender >/dev/null || { echo "FAIL: blender is not installed (Debian: blender; scripts/setup.sh installs it)"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
blender -b --factory-startup --python "$src/tests/blender/make_tracks.py" -- "$work" >"$work/blender.log" 2>&1 ||
  { tail -20 "$work/blender.log"; echo "FAIL: Blender could not write the tracks"; exit 1; }
fail=0
check() {  # FILE EXPECTED TOLERANCE [rmdf options]
  local f=$1 want=$2 tol=$3
  shift 3
  local got
  got=$("$rmdf" audit-track "$work/$f" --json "$@" | python3 -c 'import json,sys; print(json.load(sys.stdin)["total_excess_roll"])') ||
    { echo "FAIL: $f: audit-track failed"; fail=1; return; }
  if python3 -c "import sys; sys.exit(0 if abs($got - $want) <= $tol else 1)"; then
    echo "ok   $f: excess roll $got (theory $want)"
  else
    echo "FAIL $f: excess roll $got, theory $want (tolerance $tol)"
    fail=1
  fi
}
pi=3.141592653589793
for form in "keys-30.glb --camera Orbit" keys-30.gltf keys-30-embedded.gltf parented-30.glb bezier-30.glb; do
  set -- $form
  f=$1; shift
  check "$f" $pi 1e-3 "$@"
done
for form in "keys-0.glb --camera Orbit" keys-0.gltf keys-0-embedded.gltf parented-0.glb bezier-0.glb; do
  set -- $form
  f=$1; shift
  check "$f" 0 1e-4 "$@"
done
python3 - "$work/bezier-30.glb" <<'PY' || fail=1
import json, struct, sys
b = open(sys.argv[1], "rb").read()
j = json.loads(b[20:20 + struct.unpack("<I", b[12:16])[0]])
kinds = {s["interpolation"] for a in j["animations"] for s in a["samplers"]}
moved = {c["target"]["node"] for a in j["animations"] for c in a["channels"]}
ok = kinds == {"CUBICSPLINE"} and len(moved) == 2
print(("ok  " if ok else "FAIL") + f" bezier-30.glb holds {sorted(kinds)} samplers on {len(moved)} animated nodes (want CUBICSPLINE on 2)")
sys.exit(0 if ok else 1)
PY
# CUBICSPLINE quaternion keys of opposite signs: a warning naming the channel; none for the split rig
"$rmdf" audit-track "$work/flip-30.glb" >/dev/null 2>"$work/warn.txt" || true
if grep -q "warning: gltf.animations\[0\].channels\[[0-9]*\]: 1 pair(s) of neighbouring CUBICSPLINE rotation keys have opposite signs" "$work/warn.txt"; then
  echo "ok   flip-30.glb: $(head -c 160 "$work/warn.txt")"; else echo "FAIL: no sign warning on flip-30.glb: $(cat "$work/warn.txt")"; fail=1; fi
"$rmdf" audit-track "$work/bezier-30.glb" >/dev/null 2>"$work/warn.txt"
if [ -s "$work/warn.txt" ]; then echo "FAIL: warnings on bezier-30.glb: $(cat "$work/warn.txt")"; fail=1; else echo "ok   bezier-30.glb: no warning"; fi
# a file with two cameras needs --camera; a .gltf without its .bin names the buffer
if "$rmdf" audit-track "$work/keys-30.glb" >/dev/null 2>"$work/err.txt"; then echo "FAIL: two cameras accepted without --camera"; fail=1; fi
grep -q "camera: the file holds several cameras ('Orbit', 'Still')" "$work/err.txt" && echo "ok   two cameras: $(cat "$work/err.txt")" || { cat "$work/err.txt"; fail=1; }
mkdir -p "$work/alone" && cp "$work/keys-30.gltf" "$work/alone/"
set +e
"$rmdf" audit-track "$work/alone/keys-30.gltf" >/dev/null 2>"$work/err.txt"
rc=$?
set -e
if [ $rc -eq 3 ] && grep -q "keys-30.bin" "$work/err.txt"; then echo "ok   missing .bin (exit 3): $(cat "$work/err.txt")"; else echo "FAIL: missing .bin gave exit $rc: $(cat "$work/err.txt")"; fail=1; fi
exit $fail
