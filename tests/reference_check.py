#!/usr/bin/env python3
"""Cross-checks `rmdf certify` against the independent reference (tests/reference/rmdf_reference.py)
on campaign cases near o_f = +-i with eps in [1e-16, 1e-1]: the same admissible branches, the same
least degree k of rho (an integer of any size), and every reference value of mu inside the
certificate's enclosure.  Cases where (35) is within 1e-60 of zero for a branch (an exact zero of
the data, which the certificate decides exactly and the reference, in floating point, cannot) are
skipped and counted.

usage: reference_check.py RMDF CASES_PER_POLE"""
import json
import subprocess
import sys
import tempfile
import os

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "reference"))
from rmdf_reference import reference  # noqa: E402
from mpmath import mpf  # noqa: E402


def interval(text):
    lo, hi = text.strip("[]").split(",")
    return mpf(lo), mpf(hi)


def main():
    rmdf, n = sys.argv[1], int(sys.argv[2])
    checked = skipped = 0
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for pole in ("+i", "-i"):
            for case in range(n):
                path = os.path.join(tmp, "case.json")
                args = [rmdf, "fuzz", "--near", pole, "--seed", "29", "--eps-min", "1e-16", "--eps-max", "1e-1", "--write-case", str(case)]
                seg = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
                with open(path, "w") as f:
                    json.dump(seg, f)
                cert = json.loads(subprocess.run([rmdf, "certify", path, "--json"], capture_output=True, text=True).stdout)
                ref = reference(seg)
                if any(abs(mpf(v)) < mpf("1e-60") for v in ref.get("w_dot_f", {}).values()):
                    skipped += 1
                    continue
                checked += 1
                where = f"{pole} case {case}"
                got = {c["branch"]: c for c in cert["witness"]["curves"]}
                want = {s["branch"]: s for s in ref["solutions"]}
                if sorted(got) != sorted(want):
                    failures.append(f"{where}: certified branches {sorted(got)}, reference {sorted(want)}")
                    continue
                enc = {e["branch"]: e for e in cert["annotations"]["enclosures"]}
                for b, s in want.items():
                    if got[b]["rho"]["k"] != s["k"]:
                        failures.append(f"{where} branch {b}: k {got[b]['rho']['k']} against the reference's {s['k']}")
                    lo, hi = interval(enc[b]["mu"])
                    if not (lo <= mpf(s["mu"]) <= hi):
                        failures.append(f"{where} branch {b}: mu {s['mu']} outside the enclosure {enc[b]['mu']}")
    print(f"checked {checked} cases against the reference, skipped {skipped} (an exact zero of (35))")
    for f in failures:
        print("FAILED:", f)
    sys.exit(1 if failures or checked < n else 0)


if __name__ == "__main__":
    main()
