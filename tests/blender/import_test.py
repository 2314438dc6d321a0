# rmdf's GLB export read by Blender's own glTF importer, headless:
#   blender -b --factory-startup --python tests/blender/import_test.py -- SPLINE.json FILE.glb FPS
# The spline's nodes carry key times; the importer puts the camera at each key's time (frame = time * fps,
# a fractional frame where the time is not a frame).  Checked at every key: the camera's world position is the
# node's p in Blender's +Z-up world (rmdf writes glTF's +Y up; the importer turns it back), and it looks at the
# target (the origin) along its local -Z.  Prints "rmdf-import: ok"; any failure raises.
import json
import math
import sys

import bpy
from mathutils import Vector

spline_path, glb, fps = sys.argv[sys.argv.index("--") + 1:][:3]
fps = float(fps)
bpy.ops.wm.read_factory_settings(use_empty=True)
sc = bpy.context.scene
sc.render.fps, sc.render.fps_base = round(fps), 1.0
bpy.ops.import_scene.gltf(filepath=glb)
cams = [o for o in sc.objects if o.type == "CAMERA"]
assert len(cams) == 1, [o.name for o in sc.objects]
cam = cams[0]
nodes = json.load(open(spline_path))["nodes"]
worst_p = worst_a = 0.0
for n in nodes:
    f = n["time"] * fps
    sc.frame_set(int(math.floor(f)), subframe=f - math.floor(f))
    m = cam.matrix_world
    want = Vector([float(x) for x in n["p"]])
    dp = (m.translation - want).length / want.length
    view = -Vector(m.col[2][:3]).normalized()
    da = view.angle(-want.normalized(), 0.0)
    print(f"rmdf-import: key at {n['time']} s (frame {f:.3f}): position off by {dp:.2e} of |p|, view off the target by {da:.2e} rad")
    worst_p, worst_a = max(worst_p, dp), max(worst_a, da)
    assert dp < 1e-5, (n, tuple(m.translation))  # (glTF stores float32)
    assert da < 1e-4, (n, da)
# and between keys the camera keeps looking at the target (the samples at every frame, interpolated)
for f in range(int(nodes[0]["time"] * fps), int(nodes[-1]["time"] * fps) + 1):
    sc.frame_set(f)
    m = cam.matrix_world
    view = -Vector(m.col[2][:3]).normalized()
    assert view.angle(-m.translation.normalized(), 0.0) < 1e-3, f
print(f"rmdf-import: ok ({len(nodes)} keys; worst position {worst_p:.2e} of |p|, worst view {worst_a:.2e} rad)")
