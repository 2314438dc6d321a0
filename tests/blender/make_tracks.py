# Writes look-at camera tracks with Blender's own glTF exporter (Blender 3.4, headless):
#   blender -b --factory-startup --python tests/blender/make_tracks.py -- OUTDIR
# For each elevation (30 and 0 degrees) a camera circles the origin once at that elevation,
# looking at the origin, in the forms Blender writes:
#   keys-E.glb            GLB (Blender's default), location and rotation keyed at every frame,
#                         with a second, still camera in the scene (choose with --camera Orbit)
#   keys-E.gltf + .bin    glTF with a separate buffer
#   keys-E-embedded.gltf  glTF with the buffer embedded
#   parented-E.glb        the camera still in the frame of two nested empties at the origin
#                         whose rotations are keyed at every frame (an animated hierarchy)
#   bezier-E.glb          the same empties keyed every 10 degrees of the turn with Bezier
#                         keys, exported without sampling (CUBICSPLINE samplers)
#   flip-30.glb           one empty turning the whole revolution, Bezier keys: quaternion keys of
#                         opposite signs at the half turn (audit-track warns)
# The excess roll of a look-at camera (up +Z) once round a circle of latitude e is the
# holonomy 2 pi sin(e): pi at 30 degrees, 0 at 0.
import math
import os
import sys

import bpy
from mathutils import Quaternion, Vector

out = sys.argv[sys.argv.index("--") + 1]
os.makedirs(out, exist_ok=True)
R = 6.0


def clear():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = 24
    return scene


def look_at(p):
    """The rotation of a Blender camera at p looking at the origin, up towards +Z."""
    return Vector(p).normalized().to_track_quat("Z", "Y")


def camera(name, data_name):
    cam = bpy.data.objects.new(name, bpy.data.cameras.new(data_name))
    bpy.context.scene.collection.objects.link(cam)
    cam.rotation_mode = "QUATERNION"
    return cam


def export(path, fmt, sampling=True):
    bpy.ops.export_scene.gltf(filepath=path, export_format=fmt, export_cameras=True, export_animations=True,
                              export_force_sampling=sampling, export_yup=True)


def keyed_circle(elev, frames=240, still=False):
    scene = clear()
    scene.frame_start, scene.frame_end = 1, frames + 1
    cam = camera("Orbit", "OrbitCam")
    for f in range(frames + 1):
        th = 2 * math.pi * f / frames
        p = (R * math.cos(elev) * math.cos(th), R * math.cos(elev) * math.sin(th), R * math.sin(elev))
        cam.location = p
        cam.rotation_quaternion = look_at(p)
        cam.keyframe_insert("location", frame=f + 1)
        cam.keyframe_insert("rotation_quaternion", frame=f + 1)
    if still:
        s = camera("Still", "StillCam")
        s.location = (0, 0, 10)
        s.rotation_quaternion = look_at((0, 0, 10))


def rig(elev, keys, step, bezier, empties=2):
    """The camera still in the frame of nested empties at the origin that together turn a full
    revolution about Z.  Two (the default), each keyed to turn half of it: every key's quaternion
    has w >= cos(45 degrees), so no exporter flips its sign.  One: Blender 3.4 writes the keys of a
    node that turns past 180 degrees with w >= 0, so the neighbouring keys at the half turn have
    opposite signs (its CUBICSPLINE tangent there is garbage; audit-track warns)."""
    scene = clear()
    scene.frame_start, scene.frame_end = 1, keys * step + 1
    chain = [bpy.data.objects.new("Rig" + ".inner" * j, None) for j in range(empties)]
    for j, e in enumerate(chain):
        scene.collection.objects.link(e)
        e.rotation_mode = "QUATERNION"
        if j:
            e.parent = chain[j - 1]
    cam = camera("Orbit", "OrbitCam")
    cam.parent = chain[-1]
    p = (R * math.cos(elev), 0.0, R * math.sin(elev))
    cam.location = p
    cam.rotation_quaternion = look_at(p)
    for k in range(keys + 1):
        q = Quaternion((0, 0, 1), 2 * math.pi * k / (keys * empties))
        for e in chain:
            e.rotation_quaternion = q
            e.keyframe_insert("rotation_quaternion", frame=k * step + 1)
    for e in chain:
        for fc in e.animation_data.action.fcurves:
            for kp in fc.keyframe_points:
                kp.interpolation = "BEZIER" if bezier else "LINEAR"


for deg in (30, 0):
    e = math.radians(deg)
    keyed_circle(e, still=True)
    export(os.path.join(out, f"keys-{deg}.glb"), "GLB")
    keyed_circle(e)
    export(os.path.join(out, f"keys-{deg}.gltf"), "GLTF_SEPARATE")
    export(os.path.join(out, f"keys-{deg}-embedded.gltf"), "GLTF_EMBEDDED")
    rig(e, 240, 1, bezier=False)
    export(os.path.join(out, f"parented-{deg}.glb"), "GLB")
    rig(e, 36, 5, bezier=True)
    export(os.path.join(out, f"bezier-{deg}.glb"), "GLB", sampling=False)
rig(math.radians(30), 36, 5, bezier=True, empties=1)
export(os.path.join(out, "flip-30.glb"), "GLB", sampling=False)
print("rmdf: tracks written to", out)
