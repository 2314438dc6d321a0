# docs/blender.md's figure of the Blender add-on: the scene of tests/blender/addon_test.py after
# "Build RMDF motion" with Rolls: free (the camera's path as a blue tube, its view axis every 5
# frames as a thin cone pointing at the target, the keyed poses as larger cones) beside the same
# keys with Rolls: keyed (the path as a red tube), rendered with Cycles (CPU):
#   blender -b --factory-startup --python scripts/blender_figure.py -- SOURCE_DIR OUT.png
import math
import os
import sys

import bpy
from mathutils import Quaternion, Vector

src, png = sys.argv[sys.argv.index("--") + 1:][:2]
sys.path.insert(0, os.path.join(src, "tests", "blender"))
sys.argv = [sys.argv[0], "--", src, os.path.join(os.path.dirname(os.path.abspath(png)), "figure-work")]
import addon_test  # noqa: E402  (builds the scenes and checks them; leaves scene 2 loaded)

sc, cam, target = addon_test.scene((0, 0, 0), "KEYED")
assert bpy.ops.rmdf.build_motion() == {"FINISHED"}
keyed_pts = []
for f in range(1, 101):
    sc.frame_set(f)
    keyed_pts.append(cam.matrix_world.translation.copy())
sc, cam, target = addon_test.scene((0, 0, 0), "FREE")
assert bpy.ops.rmdf.build_motion() == {"FINISHED"}


def material(name, rgb, strength=1.0):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    b = m.node_tree.nodes["Principled BSDF"]
    b.inputs["Base Color"].default_value = (*rgb, 1)
    b.inputs["Emission"].default_value = (*rgb, 1)
    b.inputs["Emission Strength"].default_value = strength
    return m


path_mat, key_mat, axis_mat = material("path", (0.1, 0.4, 1.0), 0.6), material("key", (1.0, 0.5, 0.05), 1.0), material("axis", (0.2, 0.8, 0.3), 0.6)
pts = []
for f in range(1, 101):
    sc.frame_set(f)
    pts.append(cam.matrix_world.copy())
def tube(name, points, mat, depth):
    curve = bpy.data.curves.new(name, "CURVE")
    curve.dimensions = "3D"
    curve.bevel_depth = depth
    spl = curve.splines.new("POLY")
    spl.points.add(len(points) - 1)
    for p, x in zip(spl.points, points):
        p.co = (*x, 1)
    ob = bpy.data.objects.new(name, curve)
    ob.data.materials.append(mat)
    sc.collection.objects.link(ob)


tube("path", [m.translation for m in pts], path_mat, 0.04)
tube("keyed path", keyed_pts, material("keyed", (0.9, 0.15, 0.1), 0.5), 0.025)
keyed = {f for f, _, _ in addon_test.POSES}
flip = Quaternion((1, 0, 0), math.pi)  # a cone's tip is its +Z: turn it to the camera's -Z, the view axis
for f in sorted(set(range(1, 101, 5)) | keyed):
    m = pts[f - 1]
    big = f in keyed
    bpy.ops.mesh.primitive_cone_add(radius1=0.2 if big else 0.08, depth=0.8 if big else 0.5)
    c = bpy.context.active_object
    c.rotation_mode = "QUATERNION"
    c.rotation_quaternion = m.to_quaternion() @ flip
    c.location = m.translation + (m.to_quaternion() @ Vector((0, 0, -0.4 if big else -0.25)))
    c.data.materials.append(key_mat if big else axis_mat)
world = bpy.data.worlds.new("w")
world.color = (0.02, 0.02, 0.025)
sc.world = world
view = bpy.data.objects.new("view", bpy.data.cameras.new("view"))
sc.collection.objects.link(view)
allp = [m.translation for m in pts] + keyed_pts
lo = Vector([min(p[i] for p in allp) for i in range(3)])
hi = Vector([max(p[i] for p in allp) for i in range(3)])
centre, extent = (lo + hi) / 2, (hi - lo).length
view.location = centre + Vector((0.55, -0.75, 0.75)).normalized() * 1.45 * extent
view.rotation_euler = (centre - view.location).to_track_quat("-Z", "Y").to_euler()
view.data.lens = 35
sc.camera = view
light = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
light.data.energy = 3
light.rotation_euler = (0.6, 0.2, 0.4)
sc.collection.objects.link(light)
sc.render.engine = "CYCLES"
sc.cycles.device = "CPU"
sc.cycles.samples = 24
sc.cycles.use_denoising = False
sc.render.resolution_x, sc.render.resolution_y, sc.render.resolution_percentage = 960, 540, 100
sc.render.filepath = png
sc.frame_set(1)
bpy.ops.render.render(write_still=True)
print("rmdf: figure written to", png)
