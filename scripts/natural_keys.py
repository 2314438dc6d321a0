#!/usr/bin/env python3
"""Natural camera keys: seeded scenes of 3-5 poses on a rough orbit around a target at the
origin (azimuth steps 30-90 deg, elevation 10-50 deg, distance 5-10), each looking at the target with a
level horizon (Blender: image x = camera X horizontal).  For each scene, three ways to fly it with rmdf:

  keyed+chord  every roll keyed, t_i the chord to the second key (what a user would type)
  keyed+free-t every roll keyed, t_i left to rmdf
  free         the first key as given, later keys by position only, t_i left to rmdf

and measures what a camera operator judges: whether a motion exists, path length over the chord
polyline, view sweep over the great-circle angles, the largest horizon tilt, whether the path dips below
the lowest key.  --certify also certifies and verifies every free motion.  --blender adds the peer:
Blender's own interpolation of the same keys (scripts/natural_keys_blender.py), its roll and aim
measured by `rmdf audit-track`.  Prints a Markdown table and writes the raw measures as JSON (--json).
  python3 scripts/natural_keys.py --rmdf build/rmdf --scenes 200 --seed 7 [--certify] [--blender] [--json OUT]
  python3 scripts/natural_keys.py --rmdf build/rmdf --scenes 200 --seeds 1,2,3   (the free row alone, per seed)
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile

PEER_TIMING = []


def level_pose(az, el, d):
    o = (math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el))
    p = tuple(d * c for c in o)
    u = (-o[1], o[0], 0.0)  # z x o, horizontal
    n = math.hypot(u[0], u[1])
    u = (u[0] / n, u[1] / n, 0.0)
    v = (o[1] * u[2] - o[2] * u[1], o[2] * u[0] - o[0] * u[2], o[0] * u[1] - o[1] * u[0])
    return p, u, v


def scene(rng, n):
    az = 2 * math.pi * rng.random()
    keys = []
    for k in range(n):
        if k:
            az += math.radians(30 + 60 * rng.random())
        el = math.radians(10 + 40 * rng.random())
        keys.append(level_pose(az, el, 5 + 5 * rng.random()))
    return keys


def dips(xs):
    """How many motions dip below the lowest key (a key's own height evaluated again an ulp lower is no
    dip: the shape measure's rule), deeper than 1e-4 and 1e-3 of the keys' mean distance from the
    target, and the deepest (per cent of that distance)."""
    rel = [x["below_relative"] for x in xs]
    n = max(1, len(rel))
    pc = lambda c: f"{100 * sum(1 for r in rel if r > c) / n:.1f}%"
    return f"{pc(0)} / {pc(1e-4)} / {pc(1e-3)} | {100 * max(rel, default=0):.2f}%"


def num(x):
    return repr(float(x))  # exact decimal text of the double


def spline_input(keys, mode):
    nodes = []
    for k, (p, u, v) in enumerate(keys):
        node = {"p": [num(c) for c in p]}
        if mode != "free" or k == 0:
            node["u"] = [num(c) for c in u]
            node["v"] = [num(c) for c in v]
        nodes.append(node)
    j = {"nodes": nodes}
    if mode == "keyed+chord":
        j["t_i"] = [num(keys[1][0][c] - keys[0][0][c]) for c in range(3)]
    return j


def run(rmdf, args, tmp):
    r = subprocess.run([rmdf] + args, capture_output=True, text=True, cwd=tmp)
    return r.returncode, r.stdout, r.stderr


def quantile(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, int(q * len(v)))] if v else float("nan")


KEY_SECONDS = 30 / 24  # the peer's keys: Blender frames 1, 31, 61, ... at its default 24 fps


def timing(rmdf, spline, tmp, by):
    """The motion in time, from its export at 240 fps with the keys KEY_SECONDS apart: the largest relative jump
    of the velocity at an interior key (one-sided second-order differences, whose own error is O(h^2)),
    and the speed range max/min over the motion.  by "keys": node times and rmdf's C1 timing; "t": each segment
    mapped linearly onto its span (the same key times: the keys are evenly spaced in time)."""
    n = len(spline["nodes"])
    data = json.loads(json.dumps(spline))
    if by == "keys":
        for k, node in enumerate(data["nodes"]):
            node["time"] = repr(KEY_SECONDS * k)
    path, out = os.path.join(tmp, "timed.json"), os.path.join(tmp, "timed.csv")
    json.dump(data, open(path, "w"))
    rc, _, se = run(rmdf, ["export", path, "--format", "csv", "--fps", "240", "--by", by, "--duration", repr(KEY_SECONDS * (n - 1)), "-o", out], tmp)
    if rc != 0:
        sys.exit(f"natural_keys: export failed: {se}")
    rows = [[float(x) for x in line.split(",")] for line in open(out).read().splitlines()[1:]]
    t = [r[0] for r in rows]
    P = [r[1:4] for r in rows]
    def d(i, j, h):
        return [(P[j][c] - P[i][c]) / h for c in range(3)]
    speeds = [math.dist(P[i + 1], P[i - 1]) / (t[i + 1] - t[i - 1]) for i in range(1, len(rows) - 1)]
    jump = 0.0
    for k in range(1, n - 1):
        i = min(range(len(t)), key=lambda r: abs(t[r] - KEY_SECONDS * k))
        h = t[i] - t[i - 1]
        left = [(3 * P[i][c] - 4 * P[i - 1][c] + P[i - 2][c]) / (2 * h) for c in range(3)]
        right = [(-3 * P[i][c] + 4 * P[i + 1][c] - P[i + 2][c]) / (2 * h) for c in range(3)]
        jump = max(jump, math.dist(left, right) / math.hypot(*right))
    return jump, max(speeds) / min(speeds)


def blender_peer(rmdf, scenes):
    """Blender's own interpolation of the keys, measured: a row of the table, and its excess roll and
    aim by audit-track (the rmdf motions are rotation-minimizing and on axis by construction)."""
    src = os.path.dirname(os.path.abspath(__file__))
    with tempfile.TemporaryDirectory() as tmp:
        kf = os.path.join(tmp, "keys.json")
        json.dump({"keys": scenes}, open(kf, "w"))
        r = subprocess.run(["blender", "-b", "--factory-startup", "--python-exit-code", "1", "--python",
                            os.path.join(src, "natural_keys_blender.py"), "--", kf, tmp], capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit("natural_keys: Blender failed: " + r.stdout[-2000:] + r.stderr[-2000:])
        m = json.load(open(os.path.join(tmp, "measures.json")))
        global PEER_TIMING
        PEER_TIMING = [(x["speed_jump"], x["speed_range"]) for x in m]
        roll, off = [], []
        for s in range(len(scenes)):
            rc, so, se = run(rmdf, ["audit-track", os.path.join(tmp, f"scene{s}.csv"), "--json"], tmp)
            if rc == 0:
                t = json.loads(so)
                roll.append(t["total_variation_of_excess_roll"])
                off.append(t["max_off_axis_angle"])
    lc = [x["length_over_chord"] for x in m]
    tilt = [math.degrees(x["horizon_tilt"]) for x in m]
    print(f"| Blender's interpolation (peer) | {len(m)}/{len(scenes)} | {quantile(lc, .5):.3f} | {quantile(lc, .9):.3f} | {max(lc):.3f} | - | - | "
          f"{dips(m)} | {quantile(tilt, .5):.1f} | {quantile(tilt, .9):.1f} |")
    print(f"\nBlender's interpolation, by rmdf audit-track ({len(roll)} tracks): roll beyond the rotation-minimizing one (total variation) "
          f"median {quantile(roll, .5):.3f} rad, p90 {quantile(roll, .9):.3f}; aim off the target median {quantile(off, .5):.3f} rad, p90 {quantile(off, .9):.3f} "
          f"(the rmdf motions: rotation-minimizing and on the target by construction)")


def seeds_table(rmdf, seeds, n):
    """The free row alone on many seeds (the dips are rare: one seed's 200 scenes say little of the worst),
    one line per seed and the whole; two rmdf processes at a time."""
    import concurrent.futures
    jobs = []
    for seed in seeds:
        rng = random.Random(seed)
        jobs += [(seed, spline_input(scene(rng, 3 + s % 3), "free")) for s in range(n)]

    def one(job):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "in.json")
            json.dump(job[1], open(path, "w"))
            rc, so, _ = run(rmdf, ["spline", path], tmp)
            return job[0], json.loads(so)["shape"] if rc == 0 else None

    with concurrent.futures.ThreadPoolExecutor(2) as ex:
        res = list(ex.map(one, jobs))
    print(f"The free row on {len(seeds)} seeds ({n} scenes each; 3, 4 and 5 keys in turn)\n")
    print("| seed | motion exists | dips below the lowest key / deeper than 1e-4 / 1e-3 of the keys' mean distance | deepest | "
          "deeper than 1% | length/chord median | p90 |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for seed in seeds + ["all"]:
        xs = [x for sd, x in res if seed == "all" or sd == seed]
        ok = [x for x in xs if x]
        lc = [x["length_over_chord"] for x in ok]
        print(f"| {seed} | {len(ok)}/{len(xs)} | {dips(ok)} | {sum(1 for x in ok if x['below_relative'] > 0.01)} | "
              f"{quantile(lc, .5):.3f} | {quantile(lc, .9):.3f} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rmdf", default="build/rmdf")
    ap.add_argument("--scenes", type=int, default=200)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--certify", action="store_true")
    ap.add_argument("--json")
    ap.add_argument("--blender", action="store_true")
    ap.add_argument("--seeds", help="comma-separated seeds: the free row alone on each, one table (no other output)")
    a = ap.parse_args()
    rmdf = os.path.abspath(a.rmdf)
    if a.seeds:
        seeds_table(rmdf, [int(x) for x in a.seeds.split(",")], a.scenes)
        return
    rng = random.Random(a.seed)
    modes = ["keyed+chord", "keyed+free-t", "free"]
    out = {m: [] for m in modes}
    failures = {m: [] for m in modes}
    certified = verified = 0
    scenes = []
    with tempfile.TemporaryDirectory() as tmp:
        for s in range(a.scenes):
            keys = scene(rng, 3 + s % 3)
            scenes.append(keys)
            for m in modes:
                path = os.path.join(tmp, "in.json")
                json.dump(spline_input(keys, m), open(path, "w"))
                rc, so, se = run(rmdf, ["spline", path], tmp)
                if rc != 0:
                    failures[m].append({"scene": s, "keys": len(keys), "exit": rc, "error": se.strip().splitlines()[-1] if se.strip() else ""})
                    out[m].append(None)
                    continue
                sh = json.loads(so)["shape"]
                sh["keys"] = len(keys)
                out[m].append(sh)
                if m == "free" and a.certify:
                    crc, _, _ = run(rmdf, ["certify", path, "-o", "c.json"], tmp)
                    certified += crc == 0
                    vrc, _, _ = run(rmdf, ["verify", "c.json"], tmp)
                    verified += vrc == 0
            if (s + 1) % 20 == 0:
                print(f"{s + 1}/{a.scenes} scenes", file=sys.stderr)
    print(f"{a.scenes} scenes (seed {a.seed}; 3, 4 and 5 keys in turn)\n")
    print("| rolls, t_i | motion exists | length/chord median | p90 | max | sweep/great-circle median | p90 | "
          "dips below the lowest key / deeper than 1e-4 / 1e-3 of the keys' mean distance | deepest | horizon tilt median (deg) | p90 |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for m in modes:
        ok = [x for x in out[m] if x]
        lc = [x["length_over_chord"] for x in ok]
        sw = [x["sweep_over_great_circle"] for x in ok]
        tilt = [math.degrees(x["horizon_tilt"]) for x in ok]
        four = [x for x, k in zip(out[m], scenes) if len(k) == 4]
        print(f"| {m} | {len(ok)}/{a.scenes} ({sum(1 for x in four if x)}/{len(four)} of 4 keys) | {quantile(lc, .5):.3f} | {quantile(lc, .9):.3f} | "
              f"{max(lc) if lc else float('nan'):.3f} | {quantile(sw, .5):.3f} | {quantile(sw, .9):.3f} | {dips(ok)} | "
              f"{quantile(tilt, .5):.1f} | {quantile(tilt, .9):.1f} |")
    if a.blender:
        blender_peer(rmdf, scenes)
    # the motion in time: the free motions with the peer's key times, C1 by rmdf's chained Moebius factors or
    # each segment mapped linearly onto its span; and the peer
    print(f"\nIn time (keys {KEY_SECONDS} s apart, as the peer's; exported at 240 fps): velocity jump at the keys "
          "(one-sided second-order differences, whose own error is O(h^2): rmdf's C1 jump is below 1e-6 analytically, by the tests) "
          "and speed range (max/min over the motion; Blender's default handles ease in and out, so its speed nears 0 at the ends)\n")
    print("| timing | scenes | speed jump at keys median | p90 | max | speed range median | p90 |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    rows = {"rmdf, C1 (export --by keys, the default)": "keys", "rmdf, each segment linear in time (--by t)": "t"}
    with tempfile.TemporaryDirectory() as tmp:
        for label, by in rows.items():
            meas = [timing(rmdf, spline_input(k, "free"), tmp, by) for k, x in zip(scenes, out["free"]) if x]
            jumps, ranges = [j for j, _ in meas], [r for _, r in meas]
            print(f"| {label} | {len(meas)} | {quantile(jumps, .5):.2e} | {quantile(jumps, .9):.2e} | {max(jumps):.2e} | "
                  f"{quantile(ranges, .5):.3f} | {quantile(ranges, .9):.3f} |")
    if a.blender:
        jumps, ranges = [j for j, _ in PEER_TIMING], [r for _, r in PEER_TIMING]
        print(f"| Blender's interpolation (peer: Bezier, auto-clamped handles) | {len(PEER_TIMING)} | {quantile(jumps, .5):.2e} | "
              f"{quantile(jumps, .9):.2e} | {max(jumps):.2e} | {quantile(ranges, .5):.3f} | {quantile(ranges, .9):.3f} |")
    if a.certify:
        print(f"\nfree rolls: {certified}/{a.scenes} certified (every claim proved), {verified}/{a.scenes} verified by rmdf verify")
    for m in modes:
        if failures[m]:
            print(f"\n{m}: {len(failures[m])} without a motion, e.g. scene {failures[m][0]['scene']}: {failures[m][0]['error']}")
    if a.json:
        json.dump({"scenes": a.scenes, "seed": a.seed, "shapes": out, "failures": failures, "certified": certified, "verified": verified,
                   "keys": scenes}, open(a.json, "w"))


if __name__ == "__main__":
    main()
