#!/usr/bin/env python3
"""README tables from `rmdf fuzz` campaigns: by pole and band of eps, for one or more files
(e.g. before.jsonl paper.jsonl balanced.jsonl), the rates of undecided certificates, of double
results proved wrong (by coefficients and as a camera), of those where one ulp of the data
does not change the answer (well conditioned), the degree k of rho and the median errors.

usage: campaign_tables.py NAME=FILE.jsonl ...   (Markdown on stdout)"""
import json
import math
import statistics
import sys

BANDS = [(-17, -13, "1e-16 .. 1e-13"), (-13, -9, "1e-12 .. 1e-9"), (-9, -5, "1e-8 .. 1e-5"), (-5, 0, "1e-4 .. 1e-1")]


def band(eps):
    d = math.floor(math.log10(eps))
    for lo, hi, name in BANDS:
        if lo < d <= hi - 1 or (lo <= d < hi):
            return name
    return None


def rows(path):
    out = {}
    for line in open(path):
        x = json.loads(line)
        key = (x.get("near"), band(x["eps"]))
        out.setdefault(key, []).append(x)
    return out


def pct(a, n):
    return f"{100.0 * a / n:.2f}%" if n else "-"


def med(v):
    v = [a for a in v if a is not None]
    return f"{statistics.median(v):.1e}" if v else "-"


def summary(cases):
    n = len(cases)
    und = sum(1 for x in cases if x.get("verdict") in ("undecided", "error"))
    wrong = sum(1 for x in cases if x.get("double_disagrees", x.get("verdicts", {}).get("double-agreement") == "refuted"))
    refuted_curve = sum(1 for x in cases if x.get("verdicts", {}).get("interpolation") == "refuted")
    cam = well = cam_well = 0
    coef, frames, ks = [], [], []
    for x in cases:
        c, d = x.get("certified", {}), x.get("double", {})
        de = x.get("double_errors", {})
        f = de.get("frames")
        camera = x.get("verdict") not in ("undecided", "error") and (c.get("count") != d.get("count") or (f is not None and f > 1e-6))
        cam += camera
        cond = x.get("conditioning", {})
        if c.get("k"):
            ks.append(max(int(k) for k in c["k"]))
        if cond.get("double_coefficients") is not None and not cond.get("count_changes"):
            coef.append(cond["double_coefficients"])
        if cond.get("double_frames") is not None and not cond.get("count_changes"):
            frames.append(cond["double_frames"])
        if c.get("count", 0) > 0 and "forced_coefficients" in cond and not cond.get("count_changes"):
            w = x.get("double_disagrees", x.get("verdicts", {}).get("double-agreement") == "refuted")
            if w and cond["forced_coefficients"] < 1e-8 and not cond.get("degree_changes"):
                well += 1
            if camera and cond.get("forced_frames") is not None and cond["forced_frames"] < 1e-8:
                cam_well += 1
    ks.sort()
    return {
        "n": n, "undecided": pct(und, n), "curve refuted": pct(refuted_curve, n), "wrong": pct(wrong, n), "camera": pct(cam, n),
        "wrong w.c.": pct(well, n), "camera w.c.": pct(cam_well, n), "k med": str(ks[len(ks) // 2]) if ks else "-",
        "k max": (f"{ks[-1]:.1e}" if ks[-1] > 10 ** 6 else str(ks[-1])) if ks else "-", "double coef med": med(coef),
        "double frames med": med(frames),
    }


def main():
    named = [a.split("=", 1) for a in sys.argv[1:]]
    data = [(name, rows(path)) for name, path in named]
    cols = ["undecided", "curve refuted", "wrong", "camera", "wrong w.c.", "camera w.c.", "k med", "k max", "double coef med", "double frames med"]
    print("| pole | eps | campaign | cases | " + " | ".join(cols) + " |")
    print("| --- " * (4 + len(cols)) + "|")
    for pole in ("+i", "-i"):
        for _, _, b in BANDS:
            for name, r in data:
                cases = r.get((pole, b), [])
                if not cases:
                    continue
                s = summary(cases)
                print(f"| {pole} | {b} | {name} | {s['n']} | " + " | ".join(s[c] for c in cols) + " |")


if __name__ == "__main__":
    main()
