# rmdf's GLB export read by Blender's own glTF importer, headless:
#   blender -b --factory-startup --python tests/blender/import_test.py -- SPLINE.json FILE.glb FPS [DURATION]
# (the README's tutorial: -- examples/orbit_free.json out/orbit.glb 30, the export's --fps, default 30).
# The key times are the nodes' "time", or where the nodes carry none export's chord-length spacing over
# DURATION seconds (its --duration, default 5); the importer puts the camera at each key's time (frame = time * fps,
# a fractional frame where the time is not a frame).  Checked at every key: the camera's world position is the
# node's p in Blender's +Z-up world (rmdf writes glTF's +Y up; the importer turns it back), and it looks at the
# target (the origin) along its local -Z.  Prints "rmdf-import: ok"; any failure raises.
import json
import math
import sys

import bpy
from mathutils import Vector


def angle_between(a, b):
    """The angle between two vectors, in double precision: mathutils' Vector.angle works in float32 and
    returns 0 for any angle below about 3.4e-4 rad (its cosine rounds to 1)."""
    a, b = [float(x) for x in a], [float(x) for x in b]
    c = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    return math.atan2(math.sqrt(sum(x * x for x in c)), sum(x * y for x, y in zip(a, b)))

args = sys.argv[sys.argv.index("--") + 1:]
spline_path, glb, fps = args[:3]
fps = float(fps)
duration = float(args[3]) if len(args) > 3 else 5.0
bpy.ops.wm.read_factory_settings(use_empty=True)
sc = bpy.context.scene
sc.render.fps, sc.render.fps_base = round(fps), 1.0
bpy.ops.import_scene.gltf(filepath=glb)
cams = [o for o in sc.objects if o.type == "CAMERA"]
assert len(cams) == 1, [o.name for o in sc.objects]
cam = cams[0]
nodes = json.load(open(spline_path))["nodes"]
if not all("time" in n for n in nodes):
    # export's chord-length spacing: each segment's share of the duration is its chord's share of the polyline
    ps = [Vector([float(x) for x in n["p"]]) for n in nodes]
    cum = [0.0]
    for a, b in zip(ps, ps[1:]):
        cum.append(cum[-1] + (b - a).length)
    for n, c in zip(nodes, cum):
        n["time"] = duration * c / cum[-1]
worst_p = worst_a = 0.0
for n in nodes:
    f = n["time"] * fps
    sc.frame_set(int(math.floor(f)), subframe=f - math.floor(f))
    m = cam.matrix_world
    want = Vector([float(x) for x in n["p"]])
    dp = (m.translation - want).length / want.length
    view = -Vector(m.col[2][:3]).normalized()
    da = angle_between(view, -want)
    print(f"rmdf-import: key at {n['time']} s (frame {f:.3f}): position off by {dp:.2e} of |p|, view off the target by {da:.2e} rad")
    worst_p, worst_a = max(worst_p, dp), max(worst_a, da)
    assert dp < 1e-5, (n, tuple(m.translation))  # (glTF stores float32)
    assert da < 1e-4, (n, da)
# and between keys the camera keeps looking at the target (the samples at every frame, interpolated)
for f in range(int(nodes[0]["time"] * fps), int(nodes[-1]["time"] * fps) + 1):
    sc.frame_set(f)
    m = cam.matrix_world
    view = -Vector(m.col[2][:3]).normalized()
    assert angle_between(view, -m.translation) < 1e-3, f
print(f"rmdf-import: ok ({len(nodes)} keys; worst position {worst_p:.2e} of |p|, worst view {worst_a:.2e} rad)")
