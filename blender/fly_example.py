# Scripting the add-on headless (docs/blender.md): four keyed poses around a sphere, the motion built by
# rmdf, the panel's report printed, the scene saved.  Run from anywhere:
#   blender -b --factory-startup --python blender/fly_example.py -- /path/to/rmdf [OUT.blend]
import json, os, sys
import bpy
from mathutils import Vector, Quaternion

rmdf_src = sys.argv[sys.argv.index("--") + 1]
os.environ.setdefault("RMDF_PYTHONPATH", os.path.join(rmdf_src, "build", "python"))  # the module's folder
sys.path.insert(0, os.path.join(rmdf_src, "blender"))
import rmdf_camera
rmdf_camera.register()

sc = bpy.context.scene
bpy.ops.mesh.primitive_uv_sphere_add(radius=0.5)
target = bpy.context.active_object
cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
sc.collection.objects.link(cam)
cam.rotation_mode = "QUATERNION"
for frame, p in [(1, (6, 0, 2)), (30, (2, 5, 3)), (70, (-4, 3, 1)), (100, (-3, -4, 4))]:
    cam.location = p
    cam.rotation_quaternion = Vector(p).normalized().to_track_quat("Z", "Y")  # looking at the origin
    cam.keyframe_insert("location", frame=frame)
    cam.keyframe_insert("rotation_quaternion", frame=frame)
sc.rmdf_target = target          # the object imaged
sc.rmdf_rolls = "FREE"           # or "KEYED"
bpy.context.view_layer.objects.active = cam
assert bpy.ops.rmdf.build_motion(certify=True) == {"FINISHED"}
report = json.loads(sc.rmdf_report)  # what the panel shows: segments, verdicts, shape
for n, s in enumerate(report["segments"]):
    print("segment", n, "frames", s["frames"], "interpolant", s["chosen"], "k", s["k"], s["verdict"])
shape = report["shape"]
print("length over the keys' polyline %.3f, below the lowest key %.3g" % (shape["length_over_chord"], shape["below_lowest_key"]))
args = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args[1] if len(args) > 1 else "rmdf_motion.blend"))
