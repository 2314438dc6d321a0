"""rmdf camera: replace a camera's keyed animation by a G1 rational rotation-minimizing motion.

A Blender add-on (Blender 3.4, Debian's; it uses the Python module of rmdf, see
docs/blender.md).  In the 3D View's sidebar, tab "rmdf": choose the target (the object imaged)
and press "Build RMDF motion" with the camera selected.  The camera's keyed poses (every frame
that has a location or rotation key) become the nodes of a G1 spline of rational RMDF segments
(Farouki, Giannelli, Sestini 2011) in the balanced parametrization; the camera's location and
rotation animation is replaced by keys at every frame of the scene's frame rate, hitting each
keyed pose exactly at its frame.  Positions are taken relative to the target (its location at
each keyed frame): the camera looks at the target all the way.  The panel shows, per segment,
the interpolant chosen, the degree k of rho and whether its certificate (`rmdf certify`) is
proved, and the motion's shape: its length over the polyline through the keys, the view's sweep,
the largest horizon tilt and whether it dips below the lowest key.

The usual rig works as it is: a camera aimed by a Track To (or Damped Track, Locked Track)
constraint gives its keyed poses as the constraint aims them, the constraint's target is the target
when the panel names none, and the constraint is muted once the motion is built (said in the
report: the RMDF keys aim at the target themselves).  Each node is keyed at its frame with the
velocity continuous there (rmdf export --by keys); the scene's frame range becomes the motion's.
Every error is one line in Blender's report, never a traceback.

Rolls: "free" (recommended) keeps the first key's pose and only the positions of the later keys:
rmdf chooses their rolls and the initial direction for the shortest motion (a rotation-minimizing
camera cannot keep a level horizon on an orbit without looping: keyed level rolls give paths of
about 5x the polyline).  "keyed" passes through every keyed pose, image axes included.
"""

bl_info = {
    "name": "rmdf camera",
    "author": "rmdf",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > rmdf",
    "description": "Rotation-minimizing camera motion through keyed poses (rational RMDF splines, certified)",
    "category": "Animation",
}

import json
import math
import os
import sys

import bpy
from mathutils import Matrix, Quaternion, Vector


def _import_rmdf():
    """The rmdf module: on sys.path, or in the directory of the add-on's preference."""
    try:
        import rmdf
        return rmdf
    except ImportError:
        pass
    prefs = bpy.context.preferences.addons.get(__name__)
    path = prefs.preferences.module_path if prefs else ""
    tried = []
    if path:
        # "//dir" is relative to the .blend file (Blender's convention), a plain relative path too; an
        # unsaved file has no folder to resolve it against
        if path.startswith("//") or not os.path.isabs(path):
            if not bpy.data.filepath:
                raise RmdfError(f"the preference's module path '{path}' is relative and this .blend file is not saved: "
                                "give an absolute path, or save the file")
            path = os.path.normpath(os.path.join(os.path.dirname(bpy.data.filepath), path[2:] if path.startswith("//") else path))
        tried.append(path)
    if os.environ.get("RMDF_PYTHONPATH"):
        tried.append(os.environ["RMDF_PYTHONPATH"])
    for p in tried:
        if p not in sys.path:
            sys.path.append(p)
    try:
        import rmdf
    except ImportError as e:
        raise RmdfError(f"cannot import the rmdf module ({e}); looked in {', '.join(repr(t) for t in tried) or 'sys.path only'} "
                        "(set the add-on's preference: the folder that holds the package rmdf)") from None
    return rmdf


class RmdfError(Exception):
    """A reason the motion cannot be built, shown to the user in one line."""


# ---- the poses and the spline input ---------------------------------------------------------

def keyed_frames(cam):
    """The frames at which the camera has a location or rotation key, ascending."""
    ad = cam.animation_data
    if ad is None or ad.action is None:
        raise RmdfError(f"camera '{cam.name}' has no animation: key two or more poses")
    frames = set()
    for fc in ad.action.fcurves:
        if fc.data_path in ("location", "rotation_euler", "rotation_quaternion", "rotation_axis_angle"):
            frames.update(round(k.co.x) for k in fc.keyframe_points)
    frames = sorted(frames)
    if len(frames) < 2:
        raise RmdfError(f"camera '{cam.name}' has {len(frames)} keyed pose(s): key two or more")
    return frames


def angle_between(a, b):
    """The angle between two vectors, in double precision: mathutils' Vector.angle works in float32 and
    returns 0 for any angle below about 3.4e-4 rad (its cosine rounds to 1)."""
    a, b = [float(x) for x in a], [float(x) for x in b]
    c = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    return math.atan2(math.sqrt(sum(x * x for x in c)), sum(x * y for x, y in zip(a, b)))


def pose(scene, cam, target, frame):
    """(p, u, v) of the camera at a frame: p relative to the target; o = p/|p| (the camera looks
    along its local -Z, at the target), u its image x axis made orthogonal to o, v = o x u.
    Returns also the angle by which the keyed camera missed the target."""
    scene.frame_set(frame)
    m = cam.matrix_world
    p = m.translation - target.matrix_world.translation
    if p.length <= 1e-9:
        raise RmdfError(f"frame {frame}: the camera is at the target")
    o = p.normalized()
    z = Vector(m.col[2][:3]).normalized()
    miss = angle_between(z, o)
    x = Vector(m.col[0][:3])
    u = x - x.dot(o) * o
    if u.length <= 1e-9:
        raise RmdfError(f"frame {frame}: the camera's image x axis points at the target")
    u.normalize()
    v = o.cross(u)
    return p, u, v, miss


def tangent(scene, cam, target, frame, next_frame):
    """The initial direction of motion: the derivative of the keyed animation at the first key
    (relative to the target), or the chord to the next key where the keys stand still."""
    scene.frame_set(frame)
    a = cam.matrix_world.translation - target.matrix_world.translation
    scene.frame_set(frame, subframe=0.01)
    b = cam.matrix_world.translation - target.matrix_world.translation
    t = b - a
    if t.length < 1e-9 * max(1.0, a.length):
        scene.frame_set(next_frame)
        t = cam.matrix_world.translation - target.matrix_world.translation - a
    return t.normalized()


def spline_input(scene, cam, target, rolls="FREE"):
    """The spline input of the keyed poses: with rolls "FREE", nodes after the first by position
    only and no t_i (rmdf chooses them); with "KEYED", every pose and the animation's direction."""
    frames = keyed_frames(cam)
    nodes, miss = [], 0.0
    for k, f in enumerate(frames):
        p, u, v, m = pose(scene, cam, target, f)
        miss = max(miss, m)
        nodes.append({"p": list(p), "u": list(u), "v": list(v)} if rolls == "KEYED" or k == 0 else {"p": list(p)})
    if rolls != "KEYED":
        return frames, {"nodes": nodes}, miss
    t_i = tangent(scene, cam, target, frames[0], frames[1])
    o_i = Vector(nodes[0]["p"]).normalized()
    if abs(t_i.dot(o_i)) > 1 - 1e-9:
        raise RmdfError("the initial direction of motion points along the line of sight (t_i parallel to o_i)")
    return frames, {"nodes": nodes, "t_i": list(t_i)}, miss


# ---- the motion ---------------------------------------------------------------------------------

POSE_PATHS = ("location", "rotation_euler", "rotation_quaternion", "rotation_axis_angle")


def fingerprint(action):
    """The camera's pose keys as built (paths, frames, values): tells a motion the add-on wrote from one edited since."""
    import hashlib
    h = hashlib.sha256()
    for fc in sorted((fc for fc in action.fcurves if fc.data_path in POSE_PATHS), key=lambda fc: (fc.data_path, fc.array_index)):
        h.update(f"{fc.data_path}[{fc.array_index}]".encode())
        for k in fc.keyframe_points:
            h.update(f"{k.co.x:.6f},{k.co.y:.9g};".encode())
    return h.hexdigest()


def restore_poses(cam):
    """A second press builds from the keyed poses, not from the frames the first one wrote: where the camera's
    animation is still the add-on's own (unchanged since), its action goes back to a copy of the poses kept then.
    Returns True when it did."""
    ad = cam.animation_data
    kept = bpy.data.actions.get(cam.get("rmdf_poses_action", ""))
    if ad is None or ad.action is None or kept is None or cam.get("rmdf_built") != fingerprint(ad.action):
        return False
    built = ad.action
    ad.action = kept.copy()
    ad.action.name = built.name
    if built.users == 0:
        bpy.data.actions.remove(built)
    for name in cam.get("rmdf_muted", []):  # (the aim constraints muted then aim the poses again)
        c = cam.constraints.get(name)
        if c is not None:
            c.mute = False
    return True


def keep_poses(cam):
    """Keeps a copy of the camera's keyed poses (a fake-user action) for restore_poses."""
    old = bpy.data.actions.get(cam.get("rmdf_poses_action", ""))
    if old is not None:
        bpy.data.actions.remove(old)
    kept = cam.animation_data.action.copy()
    kept.name = f"{cam.name} poses (rmdf)"
    kept.use_fake_user = True
    cam["rmdf_poses_action"] = kept.name

def segment(data, j, t_i):
    n0, n1 = data["nodes"][j], data["nodes"][j + 1]
    return {"p_i": n0["p"], "u_i": n0["u"], "v_i": n0["v"], "p_f": n1["p"], "u_f": n1["u"], "v_f": n1["v"], "t_i": t_i}


AIM_CONSTRAINTS = ("TRACK_TO", "DAMPED_TRACK", "LOCKED_TRACK")


def aim_constraints(cam):
    """The camera's active aim constraints (Track To, Damped Track, Locked Track) with a target."""
    return [c for c in cam.constraints if c.type in AIM_CONSTRAINTS and not c.mute and getattr(c, "target", None) is not None]


def build(scene, cam, target, certify=True, rolls="FREE", rebuilt=None):
    """Builds the motion and replaces the camera's animation.  Returns the per-segment report."""
    rmdf = _import_rmdf()
    aims = aim_constraints(cam)  # (they aim the keyed poses, read with them; muted once the motion aims itself)
    if cam.parent is not None:
        raise RmdfError(f"camera '{cam.name}' has a parent: clear it (Alt+P, keep transform) first")
    if rebuilt is None:  # (a second press, Rolls changed: from the poses, not from the first motion's frames)
        rebuilt = restore_poses(cam)
    frames, data, miss = spline_input(scene, cam, target, rolls)
    try:
        spl = rmdf.spline(data, parametrization="balanced")
    except rmdf.NoInterpolant as e:  # (keyed rolls leave the scheme no curve more often than free ones)
        raise RmdfError(str(e) + (" (try Rolls: free: rmdf then chooses the rolls)" if rolls == "KEYED" else "")) from None
    except rmdf.Error as e:
        raise RmdfError(str(e)) from None
    for c in spl["choice"]["frames"]:  # the rolls rmdf chose
        data["nodes"][c["node"]].update(u=[float(x) for x in c["u"]], v=[float(x) for x in c["v"]])
    targets = []
    for f in frames:
        scene.frame_set(f)
        targets.append(target.matrix_world.translation.copy())
    keys, report = [], []
    # the motion in time: each node keyed at its frame, the velocity continuous at every key
    # (rmdf export --by keys: a Moebius factor per segment, chained), sampled at every frame
    fps = scene.render.fps / scene.render.fps_base
    timed = {"nodes": [dict(n, time=f / fps) for n, f in zip(data["nodes"], frames)]}
    if "t_i" in data:
        timed["t_i"] = data["t_i"]
    for n in timed["nodes"][1:]:
        if rolls != "KEYED":
            n.pop("u", None), n.pop("v", None)  # (the rolls rmdf chose are chosen again, the same)
    try:
        csv = rmdf.export(timed, format="csv", fps=fps, by="keys", up="z", parametrization="balanced").decode()
    except rmdf.Error as e:
        raise RmdfError(str(e)) from None
    rows = [[float(x) for x in line.split(",")] for line in csv.splitlines()[1:]]
    for j, g in enumerate(spl["segments"]):
        verdict = "not certified"
        if certify:
            verdict = rmdf.certify(segment(data, j, g["t_i"]), parametrization="balanced")["verdict"]
        report.append({"segment": j, "frames": [frames[j], frames[j + 1]], "chosen": g["chosen"], "admissible": g["admissible"],
                       "k": g["k"], "verdict": verdict})
    for t, x, y, z, qw, qx, qy, qz in rows:
        f = round(t * fps)
        if abs(f - t * fps) > 1e-6:
            continue  # (every key is at a frame here: the file holds frames only)
        j = max(k for k in range(len(frames) - 1) if frames[k] <= f) if f < frames[-1] else len(frames) - 2
        w = (f - frames[j]) / (frames[j + 1] - frames[j])
        tgt = targets[j].lerp(targets[j + 1], w)  # the target's path between its keyed positions
        keys.append((f, Vector((x, y, z)) + tgt, Quaternion((qw, qx, qy, qz))))
    # replace the location and rotation animation (the poses kept, for a later press)
    keep_poses(cam)
    action = cam.animation_data.action
    for fc in [fc for fc in action.fcurves if fc.data_path in POSE_PATHS]:
        action.fcurves.remove(fc)
    cam.rotation_mode = "QUATERNION"
    prev = None
    for f, pos, rot in keys:
        if prev is not None and rot.dot(prev) < 0:
            rot.negate()  # one sign along the motion: quaternion keys are interpolated componentwise
        prev = rot
        cam.location = pos
        cam.rotation_quaternion = rot
        cam.keyframe_insert("location", frame=f)
        cam.keyframe_insert("rotation_quaternion", frame=f)
    for fc in action.fcurves:
        if fc.data_path in ("location", "rotation_quaternion"):
            for k in fc.keyframe_points:
                k.interpolation = "LINEAR"
    cam["rmdf_built"] = fingerprint(action)
    warnings = [f"built again from the {len(frames)} keyed poses (kept as the action '{cam['rmdf_poses_action']}')"] if rebuilt else []
    cam["rmdf_muted"] = [c.name for c in aims]
    for c in aims:
        c.mute = True
        warnings.append(f"muted the {c.type.replace('_', ' ').title()} constraint '{c.name}': the motion aims at the target itself")
    # the scene plays the motion: its frame range is the motion's
    scene.frame_start, scene.frame_end = frames[0], frames[-1]
    scene.frame_set(frames[0])
    shape = spl["shape"]
    if shape["length_over_chord"] > 1.5:
        warnings.append(f"long motion: {shape['length_over_chord']:.2f}x the polyline through the keys" +
                        (" (try Rolls: free)" if rolls == "KEYED" else ""))
    if shape["below_lowest_key"] > 0:
        warnings.append(f"dips {shape['below_lowest_key']:.3g} below the lowest key")
    return {"segments": report, "keys": len(keys), "aim_correction": miss, "rolls": rolls, "shape": shape, "warnings": warnings,
            "chosen_rolls": len(spl["choice"]["frames"])}


# ---- the user interface -------------------------------------------------------------------------

class RMDF_OT_build_motion(bpy.types.Operator):
    """Replace the active camera's keyed animation by a G1 rotation-minimizing motion through its keyed poses"""
    bl_idname = "rmdf.build_motion"
    bl_label = "Build RMDF motion"
    bl_options = {"REGISTER", "UNDO"}

    certify: bpy.props.BoolProperty(name="Certify segments", default=True,
                                    description="run rmdf certify on every segment (proved / refuted / undecided)")

    @classmethod
    def poll(cls, context):
        ob = context.active_object
        return ob is not None and ob.type == "CAMERA"

    def execute(self, context):
        scene, cam = context.scene, context.active_object
        rebuilt = cam.parent is None and restore_poses(cam)  # (before the aim is read: it unmutes what the last press muted)
        target = scene.rmdf_target
        aims = aim_constraints(cam)
        if target is None and aims:
            target = aims[0].target  # the rig's own aim: the object its Track To constraint follows
        if target is None:
            self.report({"ERROR"}, "rmdf: choose the target (the object imaged) in the rmdf panel")
            return {"CANCELLED"}
        if aims and any(c.target != target for c in aims):
            self.report({"ERROR"}, f"rmdf: the camera's constraint '{aims[0].name}' aims at '{aims[0].target.name}', "
                                   f"not at the target '{target.name}': choose one")
            return {"CANCELLED"}
        try:
            r = build(scene, cam, target, self.certify, scene.rmdf_rolls, rebuilt)
        except RmdfError as e:
            self.report({"ERROR"}, f"rmdf: {e}")
            return {"CANCELLED"}
        except Exception as e:  # an error of the rmdf module (rmdf.Error) or a bug: said in Blender's report, no traceback
            self.report({"ERROR"}, f"rmdf: {type(e).__name__}: {e}")
            return {"CANCELLED"}
        scene.rmdf_report = json.dumps(r)
        bad = [s for s in r["segments"] if s["verdict"] not in ("proved", "not certified")]
        self.report({"WARNING"} if bad or r["warnings"] else {"INFO"},
                    f"rmdf: {len(r['segments'])} segments, {r['keys']} keys" + (f"; {len(bad)} not proved" if bad else "") +
                    "".join("; " + w for w in r["warnings"]))
        return {"FINISHED"}


class RMDF_PT_panel(bpy.types.Panel):
    bl_label = "rmdf camera motion"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "rmdf"

    def draw(self, context):
        layout, scene = self.layout, context.scene
        layout.prop(scene, "rmdf_target", text="Target")
        layout.prop(scene, "rmdf_rolls", text="Rolls")
        layout.operator(RMDF_OT_build_motion.bl_idname)
        if not scene.rmdf_report:
            return
        r = json.loads(scene.rmdf_report)
        col = layout.column(align=True)
        row = col.row()
        for h in ("segment", "frames", "chosen", "k", "certificate"):
            row.label(text=h)
        for s in r["segments"]:
            row = col.row()
            row.label(text=str(s["segment"]))
            row.label(text=f"{s['frames'][0]}-{s['frames'][1]}")
            row.label(text=f"{s['chosen']} of {s['admissible']}")
            row.label(text=str(s["k"]))
            row.label(text=s["verdict"], icon="CHECKMARK" if s["verdict"] == "proved" else "ERROR")
        layout.label(text=f"{r['keys']} keys; aim corrected by up to {math.degrees(r['aim_correction']):.3g} deg")
        sh = r.get("shape")
        if sh:
            box = layout.box()
            ratio = sh.get("sweep_over_great_circle")  # (None where the keys' directions lie within 1e-6 rad: no ratio)
            sweep = f"{ratio:.2f}x" if ratio is not None else f"{sh['sweep']:.3g} rad (keys within 1e-6 rad: no ratio)"
            box.label(text=f"length {sh['length_over_chord']:.2f}x the keys' polyline, view sweep {sweep}")
            box.label(text=f"horizon tilt up to {math.degrees(sh['horizon_tilt']):.1f} deg; "
                           f"{'dips ' + format(sh['below_lowest_key'], '.3g') + ' below the lowest key' if sh['below_lowest_key'] > 0 else 'never below the lowest key'}")
            for w in r.get("warnings", []):
                box.label(text=w, icon="ERROR")


class RMDF_preferences(bpy.types.AddonPreferences):
    bl_idname = __name__
    module_path: bpy.props.StringProperty(name="rmdf Python module directory", subtype="DIR_PATH",
                                          description="the directory holding the package rmdf (e.g. build/python), if not on sys.path")

    def draw(self, context):
        self.layout.prop(self, "module_path")


classes = (RMDF_OT_build_motion, RMDF_PT_panel, RMDF_preferences)


def register():
    for c in classes:
        bpy.utils.register_class(c)
    bpy.types.Scene.rmdf_target = bpy.props.PointerProperty(name="rmdf target", type=bpy.types.Object,
                                                            description="the object the camera images")
    bpy.types.Scene.rmdf_report = bpy.props.StringProperty(name="rmdf report", default="")
    bpy.types.Scene.rmdf_rolls = bpy.props.EnumProperty(
        name="rmdf rolls",
        items=[("FREE", "free (recommended)", "keep the first pose and the later positions; rmdf chooses the rolls and the initial direction "
                "for the shortest motion"),
               ("KEYED", "keyed", "pass through every keyed pose, image axes included (an orbit with level horizons loops)")],
        default="FREE")


def unregister():
    del bpy.types.Scene.rmdf_rolls
    del bpy.types.Scene.rmdf_report
    del bpy.types.Scene.rmdf_target
    for c in reversed(classes):
        bpy.utils.unregister_class(c)


if __name__ == "__main__":
    register()
