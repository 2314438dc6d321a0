#!/usr/bin/env python3
"""Every command of rmdf on bad input and failing outputs (issue: no output lost or half-written).

For each case: the exit code is the documented one for its cause (never 0, never 1 "internal",
never a signal), standard error holds exactly one line that starts with "rmdf:" and names the
problem (a field, a file or an option, checked by a substring), standard output is empty, and the
output folder holds afterwards exactly what it held before (no output, no temporary).

Also: the README's exit-code table lists every code of cli/include/rmdf/cli/exit_codes.hpp.

usage: bad_input.py RMDF SOURCE_DIR WORK_DIR
"""
import copy
import json
import math
import os
import re
import shutil
import subprocess
import sys

RMDF, SRC, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
OUT = os.path.join(WORK, "out")  # where the outputs of failing commands would land
os.makedirs(OUT)


def path(name):
    return os.path.join(WORK, name)


def write(name, text, mode="w"):
    with open(path(name), mode) as f:
        f.write(text)
    return path(name)


def run_ok(args):
    r = subprocess.run([RMDF] + args, capture_output=True, timeout=300)
    assert r.returncode == 0, (args, r.returncode, r.stderr.decode())
    return r.stdout


ex1 = os.path.join(SRC, "examples/example1.json")
spline = os.path.join(SRC, "examples/orbit_keyed.json")
orbit_free = os.path.join(SRC, "examples/orbit_free.json")
curve = os.path.join(SRC, "examples/audit/example1_quaternion.json")
# files of the wrong kind, each valid of its own kind
cert = path("example1.cert.json")
run_ok(["certify", ex1, "-o", cert])
campaign = write("campaign.jsonl", run_ok(["fuzz", "--cases", "2", "--seed", "1"]).decode())
track_csv = path("track.csv")
run_ok(["export", ex1, "--format", "csv", "-o", track_csv])
empty = write("empty.json", "")
blank = write("blank.json", "  \n\n ")
text = write("text.txt", "hello, world\n")
binary = write("binary.json", b"\x00\x01\xfe\xff", "wb")
truncated = write("truncated.json", '{"p_i": [3, 0, 0], "u_i": [0, -1')
nan_number = write("nan.json", open(ex1).read().replace('"p_i": [3, 0, 0]', '"p_i": [NaN, 0, 0]'))
nan_expr = write("nan_expr.json", open(ex1).read().replace('"p_i": [3, 0, 0]', '"p_i": ["nan", 0, 0]'))
huge_number = write("huge_number.json", open(ex1).read().replace('"p_i": [3, 0, 0]', '"p_i": [1e999999999, 0, 0]'))
beyond_double = write("beyond_double.json", open(ex1).read().replace('"p_i": [3, 0, 0]', '"p_i": [3e400, 0, 0]'))
huge_file = write("huge.json", '{"p_i": [' + "0," * 3000000 + "0]}")
zero_vector = write("zero.json", open(ex1).read().replace('"u_i": [0, -1, 0]', '"u_i": [0, 0, 0]'))
not_orthonormal = write("skew.json", open(ex1).read().replace('"u_i": [0, -1, 0]', '"u_i": [0, -1, 0.5]'))
same_ends = write("same.json", json.dumps({"p_i": [3, 0, 0], "u_i": [0, -1, 0], "v_i": [0, 0, -1], "p_f": [6, 0, 0],
                                           "u_f": [0, -1, 0], "v_f": [0, 0, -1], "t_i": [0, 1, 0]}))
folder = path("folder")
os.makedirs(folder)
missing = path("no_such_file.json")
unreadable = write("unreadable.json", open(ex1).read())
os.chmod(unreadable, 0)
as_root = os.geteuid() == 0  # (root reads a file of mode 0: that case is skipped)

failures = []
count = 0


def case(args, codes, names, stdout_to=None, label=None):
    """Runs rmdf ARGS; checks the exit code (one of `codes`), one line on stderr naming `names`
    (each a substring), nothing on stdout, OUT unchanged."""
    global count
    count += 1
    before = sorted(os.listdir(OUT))
    sink = open(stdout_to, "wb") if stdout_to else subprocess.PIPE
    try:
        r = subprocess.run([RMDF] + args, stdout=sink, stderr=subprocess.PIPE, timeout=120)
    finally:
        if stdout_to:
            sink.close()
    err = r.stderr.decode("utf-8", "replace")
    lines = [l for l in err.split("\n") if l]
    what = label or " ".join(a.replace(WORK + "/", "") for a in args)
    problems = []
    if r.returncode not in codes:
        problems.append("exit %d, expected %s" % (r.returncode, codes))
    if len(lines) != 1:
        problems.append("%d lines on stderr" % len(lines))
    elif not lines[0].startswith("rmdf: "):
        problems.append("stderr does not start with 'rmdf: '")
    for n in names:
        if n not in err:
            problems.append("stderr does not name %r" % n)
    if not stdout_to and r.stdout:
        problems.append("%d bytes on stdout" % len(r.stdout))
    after = sorted(os.listdir(OUT))
    if after != before:
        problems.append("left in the output folder: %s" % sorted(set(after) - set(before)))
        for f in set(after) - set(before):
            os.remove(os.path.join(OUT, f))
    if problems:
        failures.append("%s: %s\n    stderr: %s" % (what, "; ".join(problems), err.strip()[:400]))


BAD, USAGE, NO_INTERPOLANT, REJECTED, INCOMPLETE, WRITE = 3, 2, 4, 7, 9, 11

# ---- the readers of every command, on files that are not what they expect
readers = {
    # command: (args before FILE, args after FILE, the wrong kinds of file it must refuse)
    "construct": ([], [], [spline, cert, campaign, track_csv]),
    "sample": ([], [], [cert, campaign, track_csv]),  # (a spline: its motion in time)
    "certify": ([], [], [cert, campaign, track_csv]),
    "spline": ([], [], [cert, campaign, track_csv]),  # (a segment file is the spline of its two nodes)
    "export": ([], ["-o", os.path.join(OUT, "x.gltf")], [cert, campaign, track_csv]),
    "verify": ([], [], [ex1, spline, campaign, track_csv]),
    "audit": ([], [curve], [spline, cert, campaign, track_csv]),
    "audit-track": ([], ["--format", "json"], [ex1, spline, cert, campaign]),
    "fuzz-report": ([], [], [ex1, spline, cert, track_csv]),
    "fuzz-merge": ([], ["-o", os.path.join(OUT, "m.jsonl")], [ex1, spline, cert, track_csv]),
}
for cmd, (pre, post, wrong) in readers.items():
    nice_post = [a for a in post]
    for f, names in [(empty, ["empty"]), (blank, ["empty"]), (text, ["text.txt"]), (binary, ["binary.json"]),
                     (truncated, ["truncated.json"]), (folder, ["folder", "directory"]),
                     (missing, ["no_such_file.json", "No such file"]), (huge_file, ["huge.json", "larger than"])]:
        if cmd in ("fuzz-report", "fuzz-merge") and f == truncated:
            continue  # (a last line without its newline is a run killed while writing: kept apart, then "empty")
        # (verify: a file it cannot read is 3, a file that is not a certificate 7, "rejected")
        codes = [REJECTED] if cmd == "verify" and f not in (folder, missing) else [BAD]
        if cmd == "verify" and f == huge_file:
            names = ["huge.json", "JSON values"]  # (the checker reads up to its own limit, then counts values)
        if cmd in ("fuzz-report", "fuzz-merge") and f == blank:
            names = ["blank.json"]  # (a line of blanks is not a line of rmdf fuzz)
        case([cmd] + pre + [f] + post, codes, names[:1] if f not in (folder, missing) else names)
    if not as_root:
        case([cmd] + pre + [unreadable] + post, [BAD], ["unreadable.json", "Permission denied"])
    for f in wrong:
        case([cmd] + pre + [f] + post, [REJECTED] if cmd == "verify" else [BAD], [], label="%s on %s" % (cmd, os.path.basename(f)))
    case([cmd, "--bogus"] + pre + [ex1] + post, [USAGE], ["--bogus"])
    case([cmd] + pre + [ex1, "--ouput", "x"] + post, [USAGE], ["--ouput"])

# ---- values inside a segment file
for cmd in ["construct", "sample", "certify"]:
    case([cmd, nan_number], [BAD], ["nan.json"])
    case([cmd, nan_expr], [BAD], ["p_i"])
    case([cmd, zero_vector], [BAD], ["u_i", "zero"])
    case([cmd, not_orthonormal], [BAD], ["u_i"])
    case([cmd, same_ends], [BAD], ["o_f"])
case(["construct", huge_number], [BAD], ["p_i", "exponent"])  # (a number that would exhaust memory)
case(["certify", huge_number], [BAD], ["p_i", "exponent"])
# valid data beyond double: the double run says what it cannot do, with its own code (certify proves them)
case(["construct", beyond_double], [12], ["p_i", "range of double", "--arith mpfr"])
case(["sample", beyond_double], [12], ["p_i", "range of double"])
# --digits with another arithmetic than mpfr was ignored (the thirteenth run-through's F12); a usage error points at
# the subcommand's own help (F16)
case(["construct", ex1, "--digits", "60"], [USAGE], ["--digits", "--arith mpfr"])
case(["sample", ex1, "--n", "x"], [USAGE], ["--n", "try rmdf sample --help"])
# a campaign appended to a file that is no campaign (the thirteenth run-through's F9: exit 0); audit's --tolerance (F3)
not_campaign = write("not_campaign.json", open(ex1).read())
case(["fuzz", "--cases", "1", "--out", not_campaign], [BAD], ["not_campaign.json", "holds something other than rmdf fuzz's JSON lines"])
if open(not_campaign).read() != open(ex1).read():
    failures.append("fuzz --out of a segment file changed it")
case(["audit", ex1, os.path.join(SRC, "examples/audit/example1_matrix.json"), "--tolerance", "0.01"], [USAGE], ["--tolerance"])
run_ok(["audit", ex1, os.path.join(SRC, "examples/audit/example1_matrix.json"), "--tolerance", "1e-6"])
# a vector every component of which is below double's range is no zero vector (the nineteenth red team's C10:
# "zero vector", exit 3, where certify proves the input); the interval path holds every sample: at most 1e5 (R3)
below_double = write("below_double.json", open(ex1).read().replace('"p_i": [3, 0, 0]', '"p_i": ["3e-400", 0, 0]'))
case(["construct", below_double], [12], ["p_i", "range of double"])
case(["sample", ex1, "--arith", "interval", "--n", "100001"], [BAD], ["n", "more than 1e5 samples in interval arithmetic"])
# keys one ulp off a ray with free rolls: the search goes on past a choice whose segment double sees as o_f = o_i,
# and the motion is found (it was "no interpolant: o_f = o_i", exit 4, a false statement of these data: the
# nineteenth red team's S1; the keyed spline of the same positions is proved)
near_ray = write("near_ray.json", json.dumps({"nodes": [{"p": [6, 0, 2], "u": ["0", "1.0", "0"], "v": ["-0.31622776601683794", "0", "0.9486832980505138"]},
                                                        {"p": [3, 5, 3]}, {"p": [6, 10, "5.999999999999999"]}]}))
count += 1
r = subprocess.run([RMDF, "certify", near_ray], capture_output=True, timeout=120)
if r.returncode != 0 or b"overall: proved" not in r.stdout:
    failures.append("certify of keys one ulp off a ray: exit %d (expected a proved motion)" % r.returncode)
# a track beyond what audit-track reads (64 MiB: a sparse file, nothing written to disk)
huge_track = os.path.join(WORK, "huge_track.csv")
with open(huge_track, "wb") as f:
    f.write(b"t,x,y,z,qw,qx,qy,qz\n")
    f.truncate((64 << 20) + 1)
case(["audit-track", huge_track], [BAD], ["huge_track.csv", "larger than"])
# a spline of 33 nodes with free rolls: the search chooses them for at most 32 (the sixth red team: 200 nodes ran past
# 100 s), refused before any work
orbit33 = write("orbit33.json", json.dumps({"nodes": [{"p": [round(6 * math.cos(2 * math.pi * j / 7), 6), round(6 * math.sin(2 * math.pi * j / 7), 6),
                                                            round(2 + 0.25 * j, 6)]} for j in range(33)]}))
for cmd in (["spline", orbit33], ["certify", orbit33]):
    case(cmd, [BAD], ["nodes", "at most 32 nodes"])
# a camera 70 nodes deep in the glTF hierarchy: each sample composes the whole chain (the sixth red team: 1000 deep
# with 100,000 samples took 20 s)
case(["audit-track", os.path.join(SRC, "tests", "data", "redteam", "I4_track_camera_70_levels_deep.glb")], [BAD], ["gltf.nodes", "64 levels deep"])
# glTF offsets, counts and strides whose sums or products wrap round 2^64 (the eighth red team: an accessor byteOffset of
# 2^64 - 2^30 passed the bounds check and read before the buffer, SIGSEGV; counts 2^62 + 1 and 2^57 + 1 at stride 128
# were reserved: "internal error")
for name, field in [("K1_gltf_accessor_offset_wrap.gltf", "gltf.accessors[2]"), ("K1_gltf_count_wrap_2e62.gltf", "gltf.accessors[0]"),
                    ("K1_gltf_count_wrap_stride_128.gltf", "gltf.accessors[2]")]:
    case(["audit-track", os.path.join(SRC, "tests", "data", "redteam", name)], [BAD], [field, "runs past its buffer view"])
wrap = json.load(open(os.path.join(SRC, "tests", "data", "redteam", "K1_gltf_accessor_offset_wrap.gltf")))
wrap["accessors"][2].update(count=153, byteOffset=0)
del wrap["bufferViews"][2]["byteStride"]
run_ok(["audit-track", write("unwrapped.gltf", json.dumps(wrap))])  # (the file mended: read)
for view, names in [({"byteOffset": 2**64 - 2448}, ["gltf.bufferViews[2]", "runs past its buffer"]),
                    ({"byteLength": 2**64 - 1}, ["gltf.bufferViews[2]", "runs past its buffer"]),
                    ({"byteStride": 4}, ["gltf.bufferViews[2].byteStride", "16-byte element of gltf.accessors[2]"])]:
    forged = copy.deepcopy(wrap)
    forged["bufferViews"][2].update(view)
    case(["audit-track", write("wrapped_view.gltf", json.dumps(forged))], [BAD], names, label="audit-track with bufferViews[2] %r" % view)

# a spline where rmdf chooses rolls or t_i: what the user gave is checked first, as a keyed spline's (the eleventh
# run-through: a zero, left-handed or non-unit u, a zero or radial t_i were "no interpolant for any roll tried", exit 4,
# naming no field or another node's roll)
free = json.load(open(orbit_free))
for label, edit, names in [("nodes[0].u zero", lambda g: g["nodes"][0].update(u=[0, 0, 0]), ["nodes[0].u", "zero vector"]),
                           ("nodes[0] left-handed", lambda g: g["nodes"][0].update(u=[0, -1, 0]),
                            ["nodes[0].u, nodes[0].v", "left-handed"]),
                           ("nodes[0].u not unit", lambda g: g["nodes"][0].update(u=[0, 1, 0.01]),
                            ["nodes[0].u", "not a unit vector"]),
                           ("t_i zero", lambda g: g.update(t_i=[0, 0, 0]), ["t_i", "zero vector"]),
                           ("t_i radial", lambda g: g.update(t_i=g["nodes"][0]["p"]), ["t_i", "parallel to o_i"]),
                           ("nodes[2] keyed zero", lambda g: g["nodes"][2].update(u=[0, 0, 0], v=[0, 0, 1]), ["nodes[2].u", "zero vector"])]:
    g = copy.deepcopy(free)
    edit(g)
    for cmd in ("spline", "certify"):
        case([cmd, write("free_bad.json", json.dumps(g))], [BAD], names, label="%s of orbit_free with %s" % (cmd, label))

# glTF indices that tinygltf reads as int (the fifteenth red team's T5: target.node 4294967296 animated node 0; node 5 of
# a file of one node was dropped and reported as "no animation moves the camera"; camera 3 of one camera was accepted)
def indexed(edit):
    g = copy.deepcopy(wrap)
    edit(g)
    return write("indexed.gltf", json.dumps(g))
for label, edit, names in [
        ("target.node 2^32", lambda g: g["animations"][0]["channels"][0]["target"].update(node=2**32),
         ["gltf.animations[0].channels[0].target.node", "4294967296 is no index"]),
        ("target.node -2^32", lambda g: g["animations"][0]["channels"][1]["target"].update(node=-2**32),
         ["gltf.animations[0].channels[1].target.node", "-4294967296 is no index"]),
        ("target.node 2^63", lambda g: g["animations"][0]["channels"][0]["target"].update(node=2**63),
         ["gltf.animations[0].channels[0].target.node", "is no index"]),
        ("target.node '0'", lambda g: g["animations"][0]["channels"][0]["target"].update(node="0"),
         ["gltf.animations[0].channels[0].target.node", "a string is no index"]),
        ("target.node 1.5", lambda g: g["animations"][0]["channels"][0]["target"].update(node=1.5),
         ["gltf.animations[0].channels[0].target.node", "1.5 is no index"]),
        ("target.node 5", lambda g: g["animations"][0]["channels"][0]["target"].update(node=5),
         ["gltf.animations[0].channels[0].target.node", "5 names no node (the file holds 1)"]),
        ("sampler 2^32", lambda g: g["animations"][0]["channels"][0].update(sampler=2**32),
         ["gltf.animations[0].channels[0].sampler", "is no index"]),
        ("output 2^32 + 1", lambda g: g["animations"][0]["samplers"][1].update(output=2**32 + 1),
         ["gltf.animations[0].samplers[1].output", "4294967297 is no index"]),
        ("camera 2^32", lambda g: g["nodes"][0].update(camera=2**32), ["gltf.nodes[0].camera", "is no index"]),
        ("camera 3", lambda g: g["nodes"][0].update(camera=3), ["gltf.nodes[0].camera", "3 names no camera (the file holds 1)"]),
        ("children [2^32]", lambda g: g["nodes"].append({"children": [2**32]}), ["gltf.nodes[1].children[0]", "is no index"]),
        ("children [0, 0]", lambda g: (g["nodes"].append({"children": [0, 0]}), g["scenes"][0].update(nodes=[1])),
         ["gltf.nodes[1].children", "lists node 0 twice"]),
        ("scene.nodes [2^32]", lambda g: g["scenes"][0].update(nodes=[2**32]), ["gltf.scenes[0].nodes[0]", "is no index"])]:
    case(["audit-track", indexed(edit)], [BAD], names, label="audit-track with %s" % label)
# sizes, transforms, sparse accessors, paths and the other indices (the sixteenth red team's T5c, T9, T5e, T5f, C4:
# byteOffset "200", 200.0, -200 or 2^64 + 200 read as 0, a transform of a string dropped, a sparse substitution
# ignored, a channel path "foo" measured as a still camera, scene 5 of one accepted, indices reported on other members)
for label, edit, names in [
        ("byteOffset '200'", lambda g: g["bufferViews"][1].update(byteOffset="612"), ["gltf.bufferViews[1].byteOffset", "a string is no size"]),
        ("byteOffset 612.0", lambda g: g["bufferViews"][1].update(byteOffset=612.0), ["gltf.bufferViews[1].byteOffset", "612.0 is no size"]),
        ("byteOffset -200", lambda g: g["accessors"][1].update(byteOffset=-200), ["gltf.accessors[1].byteOffset", "-200 is no size"]),
        ("byteOffset 2^64 + 200", lambda g: g["accessors"][1].update(byteOffset=2**64 + 200), ["gltf.accessors[1].byteOffset", "is no size"]),
        ("translation of strings", lambda g: (g["nodes"].append({"children": [0], "translation": ["0", "0", "3"]}), g["scenes"][0].update(nodes=[1])),
         ["gltf.nodes[1].translation[0]", "a string is no number"]),
        ("sparse output", lambda g: g["accessors"][1].update(sparse={"count": 1, "indices": {"bufferView": 0, "componentType": 5125}, "values": {"bufferView": 1}}),
         ["gltf.accessors[1].sparse", "sparse accessors are not read"]),
        ("path foo", lambda g: g["animations"][0]["channels"][0]["target"].update(path="foo"),
         ["gltf.animations[0].channels[0].target.path", '"foo" is no glTF animation path']),
        ("scene 5", lambda g: g.update(scene=5), ["gltf.scene", "5 names no scene (the file holds 1)"]),
        ("sampler input 5", lambda g: g["animations"][0]["samplers"][0].update(input=5),
         ["gltf.animations[0].samplers[0].input", "5 names no accessor (the file holds 3)"]),
        ("accessor bufferView 5", lambda g: g["accessors"][1].update(bufferView=5), ["gltf.accessors[1].bufferView", "5 names no buffer view"]),
        ("bufferView buffer 5", lambda g: g["bufferViews"][1].update(buffer=5), ["gltf.bufferViews[1].buffer", "5 names no buffer"])]:
    case(["audit-track", indexed(edit)], [BAD], names, label="audit-track with %s" % label)
# required extensions, channels tinygltf drops and the indices that no measurement reads (the seventeenth red team's
# T10: a KHR_animation_pointer channel on the camera's rotation was dropped and another track measured, the
# EXT_meshopt_compression fallback measured; C7c: a material's texture 7 of one accepted, an image view in tinygltf's words)
pointer = {"sampler": 1, "target": {"path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": "/nodes/0/rotation"}}}}
for label, edit, names in [
        ("extensionsRequired meshopt", lambda g: g.update(extensionsUsed=["EXT_meshopt_compression"], extensionsRequired=["EXT_meshopt_compression"]),
         ["gltf.extensionsRequired[0]", '"EXT_meshopt_compression" is required by the file and not read']),
        ("a pointer channel on the camera", lambda g: (g.update(extensionsUsed=["KHR_animation_pointer"]), g["animations"][0]["channels"].__setitem__(1, pointer)),
         ["gltf.animations[0].channels[1].target.extensions.KHR_animation_pointer.pointer", "animates a node through KHR_animation_pointer"]),
        ("a channel without a node", lambda g: g["animations"][0]["channels"][1]["target"].pop("node"),
         ["gltf.animations[0].channels[1].target.node", "is missing"]),
        ("a channel without a sampler", lambda g: g["animations"][0]["channels"][1].pop("sampler"), ["gltf.animations[0].channels[1].sampler", "is missing"]),
        ("a texture 7", lambda g: g.update(materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 7}}}]),
         ["gltf.materials[0].pbrMetallicRoughness.baseColorTexture.index", "7 names no texture (the file holds 0)"]),
        ("an image view 70", lambda g: g.update(images=[{"bufferView": 70, "mimeType": "image/png"}]),
         ["gltf.images[0].bufferView", "70 names no buffer view"]),
        ("a joint 70", lambda g: g.update(skins=[{"joints": [0, 70]}]), ["gltf.skins[0].joints[1]", "70 names no node"]),
        ("an attribute 70", lambda g: g.update(meshes=[{"primitives": [{"attributes": {"POSITION": 70}}]}]),
         ["gltf.meshes[0].primitives[0].attributes.POSITION", "70 names no accessor"])]:
    case(["audit-track", indexed(edit)], [BAD], names, label="audit-track with %s" % label)
# (a required extension of materials, and a pointer channel on a material, change no camera: read)
run_ok(["audit-track", indexed(lambda g: g.update(extensionsUsed=["KHR_materials_emissive_strength", "KHR_animation_pointer"],
                                                  extensionsRequired=["KHR_materials_emissive_strength"]))])
run_ok(["audit-track", indexed(lambda g: (g["animations"][0]["channels"].append(
    {"sampler": 1, "target": {"path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": "/materials/0/emissiveFactor"}}}}),
    g.update(extensionsUsed=["KHR_animation_pointer"], materials=[{"emissiveFactor": [0, 0, 0]}])))])
# (a pointer that names nothing in the file, or is no JSON pointer, or is a node's in another spelling: refused;
# the eighteenth red team's G3; a required extension list of another type: G2; hierarchies glTF forbids: G4)
for label, edit, names in [
        ("a pointer to a material the file lacks", lambda g: (g["animations"][0]["channels"].append(
            {"sampler": 1, "target": {"path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": "/materials/0/emissiveFactor"}}}})),
         ["KHR_animation_pointer.pointer", "names no material"]),
        ("a pointer without its slash", lambda g: g["animations"][0]["channels"].__setitem__(1,
            {"sampler": 1, "target": {"path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": "nodes/0/rotation"}}}}),
         ["KHR_animation_pointer.pointer", "names no material"]),
        ("extensionsRequired a string", lambda g: g.update(extensionsRequired="EXT_meshopt_compression"),
         ["gltf.extensionsRequired", "is no array"]),
        ("extensionsRequired [5]", lambda g: g.update(extensionsRequired=[5]), ["gltf.extensionsRequired[0]", "is no extension name"]),
        ("a two-node cycle", lambda g: g["nodes"].extend([{"children": [2]}, {"children": [1]}]), ["is its own ancestor"]),
        ("a scene root that is a child", lambda g: (g["nodes"].append({"children": [0]}), g["scenes"][0].update(nodes=[1, 0])),
         ["gltf.scenes[0].nodes[1]", "is a child of node 1"]),
        ("a scene listing a node twice", lambda g: g["scenes"][0].update(nodes=[0, 0]), ["gltf.scenes[0].nodes[1]", "lists node 0 twice"])]:
    case(["audit-track", indexed(edit)], [BAD], names, label="audit-track with %s" % label)
# (the nineteenth red team's G5, G6: a pointer of 64 million slashes took 3.26 GB; /extensions/NAME was read of a
# file holding another extension)
for label, edit, names in [
        ("a pointer of 2,000 slashes", lambda g: g["animations"][0]["channels"].append(
            {"sampler": 1, "target": {"path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": "/" * 2000}}}}),
         ["KHR_animation_pointer.pointer", "more than 1024 characters"]),
        ("a pointer to an extension the file lacks", lambda g: (g.update(extensions={"KHR_lights_punctual": {"lights": []}}),
                                                                g["animations"][0]["channels"].append(
            {"sampler": 1, "target": {"path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": "/extensions/EXT_other/x"}}}})),
         ["KHR_animation_pointer.pointer", "names no material"])]:
    case(["audit-track", indexed(edit)], [BAD], names, label="audit-track with %s" % label)
# (numbers beyond 32 bits in extras, and a member beside them, as glTF allows)
run_ok(["audit-track", indexed(lambda g: g["nodes"][0].update(extras={"node": 2**40, "camera": "x"}, name="c"))])
# a buffer URI that is there but refused (absolute, or ../): said so (the fifteenth red team's C3: "File not found")
for uri in (os.path.abspath(write("buf.bin", "")), "../buf.bin"):
    g = copy.deepcopy(wrap)
    g["buffers"][0]["uri"] = uri
    case(["audit-track", write("uri.gltf", json.dumps(g))], [BAD], ["not a relative path inside the file's directory"], label="audit-track of buffer %s" % uri)

# a buffer that is no regular file inside the folder, or a URL (the sixteenth red team's T8, C3b: a FIFO blocked for
# ever, a link to /etc/hostname was read and its size told, a folder was "larger than 256 MiB", a URL "missing")
os.makedirs(path("bufs/sub"), exist_ok=True)
if not os.path.exists(path("bufs/fifo.bin")):
    os.mkfifo(path("bufs/fifo.bin"))
if not os.path.lexists(path("bufs/out.bin")):
    os.symlink("/etc/hostname", path("bufs/out.bin"))
for uri, names in [("sub", ["not a regular file (a directory)"]), ("fifo.bin", ["not a regular file (a FIFO)"]),
                   ("out.bin", ["a link to a file outside the file's directory"]), ("http://example.com/b.bin", ["is a URL"]),
                   ("file:///etc/hostname", ["is a URL"])]:
    g = copy.deepcopy(wrap)
    g["buffers"][0]["uri"] = uri
    case(["audit-track", write("bufs/uri.gltf", json.dumps(g))], [BAD], names, label="audit-track of buffer %s" % uri)

# a node's translation, rotation, scale or matrix of another length than glTF's 3, 4, 3, 16 (the ninth red team: tinygltf
# keeps them as written, and "translation": [1] was read past its end: a wrong audit, exit 0; ASan: heap-buffer-overflow)
for key, value, names in [("translation", [1], ["gltf.nodes[1].translation", "expected 3 numbers, found 1"]),
                          ("rotation", [0, 1], ["gltf.nodes[1].rotation", "expected 4 numbers, found 2"]),
                          ("scale", [1, 1, 1, 1], ["gltf.nodes[1].scale", "expected 3 numbers, found 4"]),
                          ("matrix", [1, 0, 0, 1], ["gltf.nodes[1].matrix", "expected 16 numbers, found 4"])]:
    g = copy.deepcopy(wrap)
    g["nodes"].append({"name": "parent", "children": [0], key: value})
    g["scenes"][g.get("scene", 0)]["nodes"] = [len(g["nodes"]) - 1]
    case(["audit-track", write("short_trs.gltf", json.dumps(g))], [BAD], [n.replace("nodes[1]", "nodes[%d]" % (len(g["nodes"]) - 1)) for n in names],
         label="audit-track with a parent node's %s = %r" % (key, value))

# ---- lines of a campaign that rmdf fuzz cannot have written: a report of them would be false (the seventh red team:
# cases -1 or 2^63 read as "complete: every case 0..-2 exactly once", a pole "+j" got a row of its own)
camp_lines = [json.loads(l) for l in open(campaign).read().splitlines() if l.strip()]
for field, value in [("campaign.cases", -1), ("campaign.cases", 2**63), ("campaign.cases", 1.5), ("campaign.cases", "6"),
                     ("campaign.near", "+j"), ("near", "+j"), ("eps", 1e308), ("eps", -1.0), ("shard", [3, 2]), ("shard", [0, 0]),
                     ("seconds", -1), ("double_errors.end_point", -1e308), ("verdict", "maybe")]:
    lines = copy.deepcopy(camp_lines)
    for l in lines:
        where = l
        keys = field.split(".")
        for k in keys[:-1]:
            where = where[k]
        where[keys[-1]] = value
    forged = write("forged_campaign.jsonl", "".join(json.dumps(l) + "\n" for l in lines))
    for cmd in (["fuzz-report", forged], ["fuzz-merge", forged, "-o", os.path.join(OUT, "m.jsonl")]):
        case(cmd, [BAD], [field], label="%s with %s = %r" % (cmd[0], field, value))

# a line without a verdict was counted as decided (the sixteenth red team's F2b)
lines = copy.deepcopy(camp_lines)
del lines[-1]["verdict"]
case(["fuzz-report", write("forged_campaign.jsonl", "".join(json.dumps(l) + "\n" for l in lines))], [BAD], [".verdict", "missing"],
     label="fuzz-report of a line without a verdict")

# members a report reads, of another type than rmdf fuzz writes (the eighth red team: "internal error: type must be string,
# but is number" from nlohmann's value(); a count 1e300 or k an object were read as something): the file, line and field
for name, field in [("param_int", ":1.parametrization"), ("verdict_int", ":1.verdict"), ("disagree_str", ":1.double_disagrees"),
                    ("count_str", ":1.certified.count"), ("count_big", ":1.certified.count"), ("cc_str", ":1.conditioning.count_changes"),
                    ("k_obj", ":1.certified.k")]:
    f = os.path.join(SRC, "tests", "data", "redteam", "K3_fuzz_report_%s.jsonl" % name)
    case(["fuzz-report", f], [BAD], ["K3_fuzz_report_%s.jsonl%s" % (name, field)])
# a campaign identity of another type: shown, not an internal error
lines = copy.deepcopy(camp_lines)
for l in lines:
    l["campaign"]["parametrization"] = 5
forged = write("forged_campaign.jsonl", "".join(json.dumps(l) + "\n" for l in lines))
run_ok(["fuzz-report", forged])
# the HTML report escapes what comes from its input (a parametrization "<script>alert(1)</script>" was copied as it was)
page = path("fr_html.html")
run_ok(["fuzz-report", os.path.join(SRC, "tests", "data", "redteam", "K3_fuzz_report_html.jsonl"), "--html", page])
count += 1
html = open(page).read()
if "<script" in html or "&lt;script&gt;alert(1)&lt;/script&gt;" not in html:
    failures.append("fuzz-report --html: the parametrization <script>alert(1)</script> is not escaped in the page")

# ---- key times an export cannot hold (the seventh red team: times near 1e8 s wrote a glTF of 46 equal float times, and
# times 1e-320 apart a file of one key, both exit 0; 1e7 keys took 4 GB)
def timed(times):
    nodes = [{"p": [6, 0, 2], "u": ["0", "1.0", "0"], "v": ["-0.31622776601683794", "0", "0.9486832980505138"]},
             {"p": [3, 5, 3]}, {"p": [-4, 4, 2.5]}, {"p": [-6, -1, 4]}]
    for n, t in zip(nodes, times):
        n["time"] = t
    return json.dumps({"nodes": nodes})
far = write("times_near_1e8.json", timed([100000000, 100000000.5, 100000001, 100000001.5]))
for fmt in ("gltf", "glb"):
    case(["export", far, "--format", fmt, "-o", os.path.join(OUT, "x." + fmt)], [BAD], ["time", "32-bit floats"])
for times, name in [(["0", "1e-320", "2e-320", "3e-320"], "subnormal"), (["0", "1e-1000", "1", "2"], "1e-1000"), ([0, 1e-7, 1, 2], "1e-7")]:
    f = write("times_%s.json" % name, timed(times))
    case(["export", f, "--format", "csv", "-o", os.path.join(OUT, "x.csv")], [BAD], ["nodes[1].time", "1e-6 s"])
case(["export", orbit_free, "--format", "glb", "--fps", "10000", "--duration", "999", "-o", os.path.join(OUT, "x.glb")], [BAD], ["fps", "1e6"])
case(["export", orbit_free, "--by", "t", "--format", "csv", "--fps", "10000", "--duration", "1000", "-o", os.path.join(OUT, "x.csv")], [BAD],
     ["fps", "1e6"])

# ---- a track whose consecutive samples look from opposite sides of the target: the least rotation between them is not
# unique, and the roll transported across it any number (the seventh red team: exit 0, excess roll 0)
antipodal = write("antipodal.csv", "t,x,y,z,qw,qx,qy,qz\n0,5,0,0,0.70710678118654752,0,0.70710678118654752,0\n"
                  "1,-5,0,0,0.70710678118654752,0,-0.70710678118654752,0\n2,5,0,0,0.70710678118654752,0,0.70710678118654752,0\n")
case(["audit-track", antipodal], [BAD], ["track sample 1", "opposite to sample 0"])
# a subnormal number is a finite number (it was refused as "expected a finite number")
track_lines = open(track_csv).read().splitlines(True)
cols = track_lines[2].split(",")
cols[3] = "1e-310"  # (the second sample's z)
track_lines[2] = ",".join(cols)
subnormal = write("subnormal.csv", "".join(track_lines))
run_ok(["audit-track", subnormal])
# a JSON track's misplaced values name their member and what was found (the fifteenth red team's C3: "track sample 1:
# expected a number" of "position": null); numbers given as text are decimal, as JSON's (T2b: "0x10" was read as 16)
good = [{"t": k, "position": [5, 0.1 * k, 1], "rotation": [0.5, 0.5, -0.5, -0.5]} for k in range(3)]
for label, edit, names in [
        ("position null", lambda s: s[1].update(position=None), ["track sample 1.position", "expected [x, y, z], found null"]),
        ("t true", lambda s: s[1].update(t=True), ["track sample 1.t", "expected a number, found true"]),
        ("rotation an object", lambda s: s[1].update(rotation={"w": 1}), ["track sample 1.rotation", "found an object"]),
        ("position[1] an array", lambda s: s[1].update(position=[5, [0], 1]), ["track sample 1.position[1]", "expected a number, found an array"]),
        ("a sample an array", lambda s: s.__setitem__(1, [[0]]), ["track sample 1", "expected an object", "found an array"]),
        ("t hex", lambda s: s[1].update(t="0x10"), ["track sample 1.t", "expected a finite decimal number"]),
        ("position hex float", lambda s: s[1].update(position=[5, "0x1.999999999999ap-4", 1]), ["track sample 1.position", "decimal"])]:
    samples = copy.deepcopy(good)
    edit(samples)
    case(["audit-track", write("misplaced.json", json.dumps({"samples": samples}))], [BAD], names, label="audit-track with %s" % label)
run_ok(["audit-track", write("decimal_text.json", json.dumps({"samples": good[:1] + [dict(good[1], t="1.0e0")] + good[2:]}))])
case(["audit-track", write("bom_track.json", "\ufeff" + json.dumps({"samples": good}))], [BAD], ["json", "byte-order mark"])
case(["audit-track", write("hex.csv", "t,x,y,z,qw,qx,qy,qz\n0,5,0,1,0.5,0.5,-0.5,-0.5\n0x1,5,0.1,1,0.5,0.5,-0.5,-0.5\n2,5,0.2,1,0.5,0.5,-0.5,-0.5\n")],
     [BAD], ["line 3", "decimal"])

# ---- a level first pose (p alone): on the vertical axis exactly when x = y = 0, decided on enclosures (1e-330 underflows
# in double and was refused as "on the vertical axis"); a p within the input's limits whose derived frame is not names p
near_axis = write("near_axis.json", json.dumps({"nodes": [{"p": ["1e-330", "1e-330", 1]}, {"p": [3, 5, 3]}]}))
run_ok(["spline", near_axis])
on_axis = write("on_axis.json", json.dumps({"nodes": [{"p": [0, "0", 2]}, {"p": [3, 5, 3]}]}))
case(["spline", on_axis], [BAD], ["nodes[0].p", "vertical axis"])
deep = "2"
for _ in range(62):
    deep = "sqrt(" + deep + ")"
deep_p = write("deep_p.json", json.dumps({"nodes": [{"p": [deep, "1", "1"]}, {"p": [3, 5, 3]}]}))
case(["spline", deep_p], [BAD], ["nodes[0].p", "level first pose"])

# ---- numbers on the command line, checked like numbers in files
for args, name in [(["helix", "--r", "nan"], "--r"), (["helix", "--k", "inf"], "--k"), (["helix", "--theta-max", "-1"], "--theta-max"),
                   (["helix", "--samples", "1"], "--samples"), (["helix-study", "--r", "nan"], "--r"),
                   (["fuzz", "--eps-min", "nan"], "--eps-min"), (["fuzz", "--eps-max", "1e999"], "--eps-max"),
                   (["fuzz", "--cases", "0"], "--cases"), (["fuzz", "--cases", "abc"], "--cases"),
                   (["certify", ex1, "--tolerance", "nan"], "--tolerance"), (["certify", ex1, "--tolerance", "1"], "--tolerance"),
                   (["certify", ex1, "--exact-seconds", "inf"], "--exact-seconds"),
                   (["sample", ex1, "--n", "0"], "--n"), (["construct", ex1, "--digits", "1e9"], "--digits"),
                   (["construct", ex1, "--arith", "quad"], "--arith"),
                   (["export", ex1, "--fps", "nan", "-o", os.path.join(OUT, "x.csv")], "--fps"),
                   (["export", ex1, "--duration", "0", "-o", os.path.join(OUT, "x.csv")], "--duration"),
                   (["audit-track", track_csv, "--target", "0,nan,0"], "--target"),
                   (["audit-track", track_csv, "--half-fov", "-0.1"], "--half-fov"),
                   (["nonsense"], "nonsense"), ([], "")]:
    case(args, [USAGE], [name] if name else [])
case(["fuzz", "--shard", "3/2"], [USAGE, BAD], ["--shard"])
case(["fuzz", "--resume"], [USAGE], ["--resume"])
case(["export", ex1], [USAGE], ["--output"])

# ---- failing outputs: a full disk, a missing folder, a folder in the way; nothing left behind
gone = os.path.join(OUT, "no_such_folder", "x")
writers = [
    ["certify", ex1, "-o", "{}"], ["certify", ex1, "--html", "{}"], ["certify", ex1, "--md", "{}"],
    ["sample", ex1, "-o", "{}"], ["sample", ex1, "--format", "npy", "-o", "{}"], ["sample", ex1, "--format", "csv", "-o", "{}"],
    ["export", ex1, "-o", "{}"], ["export", ex1, "--format", "glb", "-o", "{}"], ["export", ex1, "--format", "csv", "-o", "{}"],
    ["audit", ex1, curve, "-o", "{}"], ["audit", ex1, curve, "--html", "{}"], ["audit-track", track_csv, "--html", "{}"],
    ["fuzz-report", campaign, "--html", "{}"], ["fuzz-merge", campaign, "-o", "{}"],
    ["fuzz", "--cases", "2", "--out", "{}"], ["fuzz", "--write-case", "1", "--out", "{}"],
]
for w in writers:
    for target, names in [("/dev/full", ["/dev/full", "No space left"]), (gone, ["no_such_folder", "No such file"]),
                          (folder, ["folder"])]:
        case([a.replace("{}", target) for a in w], [WRITE], names)
# all outputs or none: the certificate is not left when the report cannot be written
case(["certify", ex1, "-o", os.path.join(OUT, "c.json"), "--html", gone], [WRITE], ["no_such_folder"])
case(["certify", ex1, "-o", os.path.join(OUT, "c.json"), "--md", "/dev/full"], [WRITE], ["/dev/full"])
case(["certify", ex1, "-o", "-", "--html", "-"], [USAGE], ["only one output can be standard output"])
case(["fuzz", "--near", "-i", "--cases", "0"], [USAGE], ["--cases"])  # (-i is the value of --near, not an option)
# standard output on a full disk
for args in [["construct", ex1], ["sample", ex1], ["sample", ex1, "--format", "npy"], ["certify", ex1], ["certify", ex1, "--json"],
             ["spline", spline], ["helix"], ["audit", ex1, curve], ["audit-track", track_csv], ["fuzz-report", campaign],
             ["fuzz-merge", campaign], ["fuzz", "--cases", "2"], ["export", ex1, "--format", "csv", "-o", "-"]]:
    case(args, [WRITE], ["standard output", "No space left"], stdout_to="/dev/full", label=" ".join(args) + " > /dev/full")
# workers whose parent cannot write standard output leave no files (the ninth red team: /tmp/rmdf-fuzz.part-PID-W stayed,
# and without --out no --resume can gather them)
import glob
before = set(glob.glob("/tmp/rmdf-fuzz.part-*"))
case(["fuzz", "--cases", "20", "--jobs", "2", "--seed", "1"], [WRITE], ["standard output", "No space left"], stdout_to="/dev/full",
     label="fuzz --jobs 2 > /dev/full")
count += 1
if set(glob.glob("/tmp/rmdf-fuzz.part-*")) - before:
    failures.append("fuzz --jobs 2 > /dev/full left worker files: %s" % sorted(set(glob.glob("/tmp/rmdf-fuzz.part-*")) - before))

# ---- a campaign whose disk fills up: exit 11 naming the file, every complete line kept, and --resume completes it
shard = path("full_disk.jsonl")
r = subprocess.run(["bash", "-c", f"ulimit -f 8; exec {RMDF} fuzz --cases 60 --seed 3 --jobs 2 --out {shard}"], capture_output=True, timeout=300)
count += 1
if r.returncode != WRITE or "full_disk.jsonl" not in r.stderr.decode():
    failures.append(f"fuzz on a full disk: exit {r.returncode}, stderr {r.stderr.decode().strip()[:300]}")
lines = open(shard).read().split("\n")
if any(l and not l.endswith("}") for l in lines[:-1]):
    failures.append("fuzz on a full disk left a line cut in the middle before the last one")
r = subprocess.run([RMDF, "fuzz", "--cases", "60", "--seed", "3", "--jobs", "2", "--out", shard, "--resume"], capture_output=True, timeout=300)
r2 = subprocess.run([RMDF, "fuzz-report", shard], capture_output=True, timeout=300)
count += 1
if r.returncode != 0 or r2.returncode != 0:
    failures.append(f"--resume after a full disk: exit {r.returncode} ({r.stderr.decode().strip()[:200]}), fuzz-report exit {r2.returncode} "
                    f"({r2.stderr.decode().strip()[:200]})")

# ---- the README's exit-code table holds every documented code
codes_hpp = open(os.path.join(SRC, "cli/include/rmdf/cli/exit_codes.hpp")).read()
codes = sorted(int(c) for c in re.findall(r"exit_\w+ = (\d+),", codes_hpp))
readme = open(os.path.join(SRC, "README.md")).read()
table = readme[readme.index("### Exit codes"):]
table = table[:table.index("\n\n", table.index("| code |"))]
listed = sorted(int(c) for c in re.findall(r"^\| (\d+) \|", table, re.M))
if listed != codes:
    failures.append("README's exit-code table lists %s; cli/include/rmdf/cli/exit_codes.hpp defines %s" % (listed, codes))

os.chmod(unreadable, 0o644)
print("%d cases, %d failures" % (count, len(failures)))
for f in failures:
    print("FAIL " + f)
sys.exit(1 if failures else 0)
