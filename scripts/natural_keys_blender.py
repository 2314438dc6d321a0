# The peer of scripts/natural_keys.py: Blender's own interpolation of the same keys (location
# Bezier with Blender's default auto-clamped handles, rotation quaternions), sampled at 40 points
# per key interval; writes per scene a track CSV (t,x,y,z,qw,qx,qy,qz: for `rmdf audit-track`) and
# the path's measures.  Run by natural_keys.py --blender:
#   blender -b --factory-startup --python scripts/natural_keys_blender.py -- KEYS.json OUTDIR
import json
import math
import os
import sys

import bpy
from mathutils import Matrix, Vector

keys_file, out = sys.argv[sys.argv.index("--") + 1:][:2]
scenes = json.load(open(keys_file))["keys"]
os.makedirs(out, exist_ok=True)
measures = []
for s, keys in enumerate(scenes):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    sc = bpy.context.scene
    cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    sc.collection.objects.link(cam)
    cam.rotation_mode = "QUATERNION"
    prev = None
    for k, (p, u, v) in enumerate(keys):
        o = Vector(p).normalized()
        q = Matrix((u, v, list(o))).transposed().to_quaternion()  # columns u, v, o: camera X, Y, Z
        if prev is not None and q.dot(prev) < 0:
            q.negate()
        prev = q
        cam.location = p
        cam.rotation_quaternion = q
        cam.keyframe_insert("location", frame=1 + 30 * k)
        cam.keyframe_insert("rotation_quaternion", frame=1 + 30 * k)
    rows, pts, tilt = [], [], 0.0
    n = 40 * (len(keys) - 1)
    for j in range(n + 1):
        f = 1 + 30 * (len(keys) - 1) * j / n
        sc.frame_set(int(f), subframe=f - int(f))
        m = cam.matrix_world
        q = m.to_quaternion()
        t = m.translation
        pts.append(t.copy())
        x = Vector(m.col[0][:3]).normalized()
        tilt = max(tilt, math.asin(min(1.0, abs(x.z))))
        rows.append(f"{j / n:.17g},{t.x:.17g},{t.y:.17g},{t.z:.17g},{q.w:.17g},{q.x:.17g},{q.y:.17g},{q.z:.17g}")
    with open(os.path.join(out, f"scene{s}.csv"), "w") as fh:
        fh.write("t,x,y,z,qw,qx,qy,qz\n" + "\n".join(rows) + "\n")
    length = sum((pts[j + 1] - pts[j]).length for j in range(n))
    chord = sum((Vector(keys[k + 1][0]) - Vector(keys[k][0])).length for k in range(len(keys) - 1))
    lowest_key = min(p[2] for p, _, _ in keys)
    # in time: the velocity jump at each interior key (one-sided second-order differences over 0.01 frame) and the
    # speed range max/min over the motion (central differences at the 40 samples per key interval)
    def at(f):
        sc.frame_set(int(math.floor(f)), subframe=f - math.floor(f))
        return cam.matrix_world.translation.copy()
    jump, h = 0.0, 0.01
    for k in range(1, len(keys) - 1):
        f = 1 + 30 * k
        left = (3 * at(f) - 4 * at(f - h) + at(f - 2 * h)) / (2 * h)
        right = (-3 * at(f) + 4 * at(f + h) - at(f + 2 * h)) / (2 * h)
        jump = max(jump, (left - right).length / right.length)
    speeds = [(at(1 + 30 * (len(keys) - 1) * (j + 0.5) / n) - at(1 + 30 * (len(keys) - 1) * (j - 0.5) / n)).length for j in range(1, n)]
    mean_distance = sum(Vector(k[0]).length for k in keys) / len(keys)
    # (Blender's positions are float32: a key's own height evaluated again may come out ~1e-7 of it
    # lower, which is no dip -- the rule of rmdf's shape measure with float32's rounding)
    below = lowest_key - min(p.z for p in pts)
    below = below if below > 1e-6 * max(1.0, abs(lowest_key)) else 0.0
    measures.append({"length_over_chord": length / chord, "horizon_tilt": tilt, "below_lowest_key": below,
                     "below_relative": below / mean_distance,
                     "speed_jump": jump, "speed_range": max(speeds) / min(speeds)})
json.dump(measures, open(os.path.join(out, "measures.json"), "w"))
print("natural-keys-blender: ok", len(measures))
