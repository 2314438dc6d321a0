# The Blender add-on (blender/rmdf_camera.py) in Blender itself, headless:
#   blender -b --factory-startup --python tests/blender/addon_test.py -- SOURCE_DIR OUTDIR
# Builds a scene with a target sphere and a camera keyed at four poses that look at it (with
# rolls), exports the keyed animation (before.glb), runs the add-on's operator, and checks:
# every segment certified "proved"; the camera passes through each keyed pose at its frame
# (position and image axes); it looks at the target at every frame; exports the new motion with
# Blender's glTF exporter (after.glb, measured by `rmdf audit-track` in blender_addon.sh); the
# same with the target away from the origin (poses relative to it); and renders frame 50 with
# Cycles on the CPU (render.png), requiring the target in the middle of the image.
# Prints "rmdf-addon: ok" at the end; any failure raises.
import json
import math
import os
import sys

import bpy
from mathutils import Quaternion, Vector

src, out = sys.argv[sys.argv.index("--") + 1:][:2]
os.makedirs(out, exist_ok=True)
sys.path.insert(0, os.path.join(src, "blender"))
import rmdf_camera  # noqa: E402

rmdf_camera.register()
POSES = [(1, (6, 0, 2), 0.0), (30, (2, 5, 3), 0.3), (70, (-4, 3, 1), -0.2), (100, (-3, -4, 4), 0.1)]


def look_at(p, roll):
    return Vector(p).normalized().to_track_quat("Z", "Y") @ Quaternion((0, 0, 1), roll)


def scene(target_at, rolls="KEYED"):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    sc = bpy.context.scene
    sc.render.fps = 24
    sc.frame_start, sc.frame_end = 1, 100
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.5, location=target_at)
    target = bpy.context.active_object
    target.name = "Target"
    mat = bpy.data.materials.new("glow")
    mat.use_nodes = True
    nodes = mat.node_tree.nodes
    nodes.clear()
    em = nodes.new("ShaderNodeEmission")
    em.inputs["Strength"].default_value = 5.0
    nodes.new("ShaderNodeOutputMaterial")
    mat.node_tree.links.new(em.outputs[0], nodes["Material Output"].inputs[0])
    target.data.materials.append(mat)
    cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    sc.collection.objects.link(cam)
    sc.camera = cam
    cam.rotation_mode = "QUATERNION"
    for f, p, roll in POSES:
        cam.location = Vector(p) + Vector(target_at)
        cam.rotation_quaternion = look_at(p, roll)
        cam.keyframe_insert("location", frame=f)
        cam.keyframe_insert("rotation_quaternion", frame=f)
    bpy.context.view_layer.objects.active = cam
    sc.rmdf_target = target
    sc.rmdf_rolls = rolls
    return sc, cam, target


def export(path):
    bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", export_cameras=True, export_animations=True,
                              export_force_sampling=True, export_yup=True, use_selection=False)


def check_motion(sc, cam, target, target_at, keyed=True):
    r = json.loads(sc.rmdf_report)
    assert len(r["segments"]) == 3, r
    for s in r["segments"]:
        assert s["verdict"] == "proved", s
    assert r["rolls"] == ("KEYED" if keyed else "FREE"), r
    assert r["chosen_rolls"] == (0 if keyed else 3), r
    for n, (f, p, roll) in enumerate(POSES):
        sc.frame_set(f)
        m = cam.matrix_world
        want = Vector(p) + Vector(target_at)
        assert (m.translation - want).length < 1e-4, (f, m.translation, want)
        q = look_at(p, roll).to_matrix()
        for c in range(3 if keyed or n == 0 else 0):  # image axes x, y and the view axis (free rolls: the first pose only)
            assert (Vector(m.col[c][:3]) - q.col[c]).length < 1e-4, (f, c, m, q)
    # no jerk at a key: the velocity from the frames on either side of each interior key (one-sided second-order
    # differences) differs by no more than those differences' own error, |p"'| h^2 / 3 on each side (estimated by
    # the third differences of the same frames); a segment mapped linearly onto its frames jumps by tens of %
    def at(f):
        sc.frame_set(f)
        return cam.matrix_world.translation.copy() - target.matrix_world.translation
    for f, p, roll in POSES[1:-1]:
        left = (3 * at(f) - 4 * at(f - 1) + at(f - 2)) / 2
        right = (-3 * at(f) + 4 * at(f + 1) - at(f + 2)) / 2
        third = ((at(f) - 3 * at(f - 1) + 3 * at(f - 2) - at(f - 3)).length + (at(f + 3) - 3 * at(f + 2) + 3 * at(f + 1) - at(f)).length) / 3
        jump = (left - right).length
        print(f"rmdf add-on test: velocity jump at the key of frame {f}: {jump / right.length:.2e} of the speed "
              f"(the differences' own error {third / right.length:.2e})")
        assert jump <= 1.5 * third + 1e-5 * right.length, (f, jump, third, left, right)
    for f in range(1, 101):
        sc.frame_set(f)
        m = cam.matrix_world
        to_target = (target.matrix_world.translation - m.translation).normalized()
        view = -Vector(m.col[2][:3]).normalized()
        assert rmdf_camera.angle_between(view, to_target) < 1e-4, (f, rmdf_camera.angle_between(view, to_target))
    return r


# 1. the target at the origin: before/after exports for audit-track
sc, cam, target = scene((0, 0, 0))
export(os.path.join(out, "before.glb"))
assert bpy.ops.rmdf.build_motion() == {"FINISHED"}
r = check_motion(sc, cam, target, (0, 0, 0))
export(os.path.join(out, "after.glb"))
with open(os.path.join(out, "report.json"), "w") as f:
    json.dump(r, f, indent=1)

# 2. the target elsewhere: the poses are taken relative to it
at = (3.0, -1.0, 2.0)
sc, cam, target = scene(at)
assert bpy.ops.rmdf.build_motion() == {"FINISHED"}
check_motion(sc, cam, target, at)

# 3. a render of a frame between keys: the target in the middle of the image
sc.render.engine = "CYCLES"
sc.cycles.device = "CPU"
sc.cycles.samples = 4
sc.cycles.use_denoising = False  # Debian's Blender is built without OpenImageDenoise
sc.render.resolution_x, sc.render.resolution_y, sc.render.resolution_percentage = 160, 120, 100
sc.render.image_settings.file_format = "PNG"
sc.frame_set(50)
sc.render.filepath = os.path.join(out, "render.png")
bpy.ops.render.render(write_still=True)
img = bpy.data.images.load(sc.render.filepath)
w, h = img.size
px = img.pixels[:]
bright = [(i % w, i // w) for i in range(w * h) if px[4 * i] > 0.5]
assert len(bright) > 20, f"the target is not in the image ({len(bright)} bright pixels)"
cx = sum(x for x, _ in bright) / len(bright) / w
cy = sum(y for _, y in bright) / len(bright) / h
assert abs(cx - 0.5) < 0.1 and abs(cy - 0.5) < 0.1, (cx, cy)
print(f"rmdf-addon: render: target at ({cx:.3f}, {cy:.3f}) of the image, {len(bright)} bright pixels")
export(os.path.join(out, "after_target.glb"))  # measured about the target by audit-track --target in blender_addon.sh

# 4. free rolls (the default): the same keys flown without the loop that keyed level rolls force
sc, cam, target = scene((0, 0, 0), "FREE")
assert bpy.ops.rmdf.build_motion() == {"FINISHED"}
free = check_motion(sc, cam, target, (0, 0, 0), keyed=False)
export(os.path.join(out, "after_free.glb"))
kl, fl = r["shape"]["length_over_chord"], free["shape"]["length_over_chord"]
print(f"rmdf-addon: length over the keys' polyline: keyed rolls {kl:.3f}, free rolls {fl:.3f}; warnings keyed {r['warnings']}, free {free['warnings']}")
assert fl < 1.3 and fl < kl, (fl, kl)
with open(os.path.join(out, "report_free.json"), "w") as f:
    json.dump(free, f, indent=1)
# 5. the usual rig: a Track To constraint aims the keyed camera, no target chosen in the panel; the add-on takes the
# constraint's target, mutes the constraint (saying so) and sets the frame range to the motion's
sc, cam, target = scene((0, 0, 0))
sc.rmdf_target = None
sc.frame_start, sc.frame_end = 0, 250
c = cam.constraints.new("TRACK_TO")
c.target, c.track_axis, c.up_axis = target, "TRACK_NEGATIVE_Z", "UP_Y"
assert bpy.ops.rmdf.build_motion() == {"FINISHED"}
rig = json.loads(sc.rmdf_report)
assert c.mute, "the Track To constraint still wins over the RMDF keys"
assert any("muted the Track To constraint" in w for w in rig["warnings"]), rig["warnings"]
assert (sc.frame_start, sc.frame_end) == (POSES[0][0], POSES[-1][0]), (sc.frame_start, sc.frame_end)
for f in range(POSES[0][0], POSES[-1][0] + 1):
    sc.frame_set(f)
    m = cam.matrix_world
    to_target = (target.matrix_world.translation - m.translation).normalized()
    assert rmdf_camera.angle_between(-Vector(m.col[2][:3]), to_target) < 1e-4, f
for f, p, roll in POSES:
    sc.frame_set(f)
    assert (cam.matrix_world.translation - Vector(p)).length < 1e-4, f
print(f"rmdf-addon: Track To rig: {rig['warnings']}")
# a second press with other rolls builds from the keyed poses, not from the 100 frames the first one wrote (the
# ninth run-through: "3 segments" became "119 segments"); and the constraint aims the poses again
sc.rmdf_rolls = "FREE" if sc.rmdf_rolls == "KEYED" else "KEYED"
assert bpy.ops.rmdf.build_motion() == {"FINISHED"}
again = json.loads(sc.rmdf_report)
assert len(again["segments"]) == len(POSES) - 1, len(again["segments"])
assert any("built again from the 4 keyed poses" in w for w in again["warnings"]), again["warnings"]
assert c.mute
for f, p, roll in POSES:
    sc.frame_set(f)
    assert (cam.matrix_world.translation - Vector(p)).length < 1e-4, f
# a motion edited after the build is the user's own: its keys are read as poses, nothing restored
sc.frame_set(50)
cam.location = cam.location + Vector((0, 0, 0.5))
cam.keyframe_insert("location", frame=50)
assert not rmdf_camera.restore_poses(cam)
assert len(rmdf_camera.keyed_frames(cam)) == POSES[-1][0] - POSES[0][0] + 1
print(f"rmdf-addon: a second press: {len(again['segments'])} segments from the kept poses; an edited motion is not restored")
# an error of the module is one line of Blender's report (from a script, the operator raises it), not a traceback:
# a key straight behind the first one, o_f = o_i
sc, cam, target = scene((0, 0, 0))
cam.location = Vector(POSES[0][1]) * 2
cam.keyframe_insert("location", frame=POSES[1][0])
try:
    bpy.ops.rmdf.build_motion()
    raise AssertionError("a motion was built through o_f = o_i")
except RuntimeError as e:
    assert str(e).startswith("Error: rmdf:") and "o_f" in str(e) and "Traceback" not in str(e), str(e)
    print(f"rmdf-addon: the error reported: {str(e).strip()}")
print("rmdf-addon: segments", [(s["chosen"], s["k"], s["verdict"]) for s in r["segments"]])
print("rmdf-addon: ok")
