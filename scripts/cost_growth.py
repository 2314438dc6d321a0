#!/usr/bin/env python3
"""The cost-growth tables of docs/benchmarks.md, printed from the benchmark's JSON (never typed).

usage: cost_growth.py BUILD_DIR [--readme docs/benchmarks.md] [--json OUT.json] [--min-time S]

Writes the inputs into a temporary folder and runs build/bench/rmdf_bench_certify --growth-dir on
them (BM_growth_certify: `rmdf certify`'s work in process, the certifier and its self-check;
BM_growth_verify: the checker alone on that certificate), then prints how the time grows with
  - the distance eps from each pole (o_f near +i and -i; the first case of seed 1 at that eps that
    certify proves, `rmdf fuzz --write-case`), in both parametrizations, with the degree k of rho it needs;
  - the digits of the input (Example 2's data, whose exact numbers hold sqrt(21) and sqrt(14),
    written as decimals of n significant digits);
  - the length of a spline (n keys on a rising orbit, the first pose level, the rolls and the
    initial direction free: rmdf chooses them).
--readme rewrites the block between <!-- growth:begin --> and <!-- growth:end --> of that file."""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
from decimal import Decimal, getcontext

POLE_DECADES = [1, 2, 4, 8, 16, 32, 64, 150, 300]
DIGITS = [8, 16, 32, 64, 128, 256, 512]
KEYS = [2, 4, 8, 16, 32]  # (rmdf chooses free rolls on at most 32 nodes: motion_choice.hpp)


def example2(n):
    """Example 2's data as decimals of n significant digits (its frames then orthonormal to ~10^-n)."""
    getcontext().prec = n + 10
    r21, r14 = Decimal(21).sqrt(), Decimal(14).sqrt()
    D = lambda x: format(x, "." + str(n - 1) + "e")
    data = {
        "p_i": [1.5, 0, 0], "u_i": [0, -1, 0], "v_i": [0, 0, -1],
        "p_f": [-2 / r21, -4 / r21, -8 / r21],
        "u_f": [-2 * r21 / 21, Decimal(-4) / 5 + r21 / 105, Decimal(2) / 5 + 2 * r21 / 105],
        "v_f": [-4 * r21 / 21, Decimal(2) / 5 + 2 * r21 / 105, Decimal(-1) / 5 + 4 * r21 / 105],
        "t_i": [1 / r14, -2 / r14, -3 / r14],
    }
    out = {}
    for k, v in data.items():
        out[k] = [x if isinstance(x, (int, float)) else D(x) for x in v]
    return out


def orbit(n):
    """n keys on a rising orbit around the origin; the first level (p only), the rest free."""
    nodes = []
    for j in range(n):
        a = 2 * math.pi * j / 7
        nodes.append({"p": [round(6 * math.cos(a), 6), round(6 * math.sin(a), 6), round(2 + 0.25 * j, 6)]})
    return {"nodes": nodes}


def write_inputs(rmdf, d):
    names = {}
    for pole in ["+i", "-i"]:
        for e in POLE_DECADES:
            eps = "1e-%d" % e
            # the first case of seed 1 whose data admit an interpolant that certify proves (a refuted one measures less)
            for case in range(20):
                r = subprocess.run([rmdf, "fuzz", "--near", pole, "--eps-min", eps, "--eps-max", eps, "--seed", "1", "--write-case", str(case)],
                                   capture_output=True, text=True, check=True)
                probe = os.path.join(d, "probe.json")
                open(probe, "w").write(r.stdout)
                if subprocess.run([rmdf, "certify", probe], capture_output=True).returncode == 0:
                    break
            os.remove(probe)
            for par in ["", ".balanced"]:
                name = f"pole{pole}_eps{eps}{par}"
                open(os.path.join(d, name + ".json"), "w").write(r.stdout)
                names[name] = ("pole", pole, e, par or ".paper")
    for n in DIGITS:
        name = "digits_%03d" % n
        json.dump(example2(n), open(os.path.join(d, name + ".json"), "w"))
        names[name] = ("digits", n)
    for n in KEYS:
        name = "spline_keys_%03d" % n
        json.dump(orbit(n), open(os.path.join(d, name + ".json"), "w"))
        names[name] = ("keys", n)
    return names


def fmt_us(b):
    if b is None:
        return "n/a"
    if b.get("error_occurred"):
        return "cannot verify" if "verify" in b["name"] else "fails"
    t = b["real_time"]
    return f"{t:,.0f} µs" if t < 10000 else f"{t / 1000:,.1f} ms"


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):  # (a traceback before: the eleventh run-through's F21)
        print(__doc__)
        sys.exit(0 if len(sys.argv) >= 2 else 2)
    build = sys.argv[1]
    args = sys.argv[2:]
    readme = args[args.index("--readme") + 1] if "--readme" in args else None
    keep = args[args.index("--json") + 1] if "--json" in args else None
    min_time = args[args.index("--min-time") + 1] if "--min-time" in args else "0.2"
    rmdf = os.path.join(build, "rmdf")
    with tempfile.TemporaryDirectory() as d:
        names = write_inputs(rmdf, d)
        r = subprocess.run([os.path.join(build, "bench", "rmdf_bench_certify"), "--growth-dir=" + d, "--benchmark_filter=BM_growth",
                            "--benchmark_min_time=" + min_time, "--benchmark_format=json"], capture_output=True, text=True, check=True)
        benches = json.loads(r.stdout)["benchmarks"]
        skipped = [l for l in r.stderr.splitlines() if l.startswith("growth:")]
    if keep:
        json.dump(benches, open(keep, "w"), indent=1)
    by = {}
    for b in benches:
        m = re.match(r"BM_growth_(certify|verify)/(.+)$", b["name"])
        if m:
            by[(m.group(1), m.group(2))] = b
    k = lambda b: "/".join(str(int(b[c])) for c in ("k_A", "k_B") if b and c in b) or "-"
    lines = ["| near | eps | k (paper) | certify (paper) | verify (paper) | k (balanced) | certify (balanced) | verify (balanced) |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for pole in ["+i", "-i"]:
        for e in POLE_DECADES:
            row = [f"o_f = {pole}", f"1e-{e}"]
            for par in ["", ".balanced"]:
                name = f"pole{pole}_eps1e-{e}{par}"
                c, v = by.get(("certify", name)), by.get(("verify", name))
                row += [k(c), fmt_us(c), fmt_us(v)]
            lines.append("| " + " | ".join(row) + " |")
    # the digits of the input and the keys of a spline: certify, verify and the certificate's size per row
    for title, values, pattern in [("input digits (Example 2)", DIGITS, "digits_%03d"), ("spline keys (orbit, rolls free)", KEYS, "spline_keys_%03d")]:
        lines += ["", f"| {title} | certify | verify | certificate |", "| ---: | ---: | ---: | ---: |"]
        for n in values:
            c, v = by.get(("certify", pattern % n)), by.get(("verify", pattern % n))
            size = f"{c['bytes'] / 1024:,.0f} KiB" if c and "bytes" in c else "-"
            lines.append(f"| {n} | {fmt_us(c)} | {fmt_us(v)} | {size} |")
    for s in skipped:
        lines.append("")
        lines.append("Not certified: " + s[len("growth: "):])
    table = "\n".join(lines)
    print(table)
    if readme:
        text = open(readme, encoding="utf-8").read()
        if "<!-- growth:begin -->" not in text or "<!-- growth:end -->" not in text:
            sys.exit("cost_growth: no <!-- growth:begin --> ... <!-- growth:end --> block in " + readme)
        new = re.sub(r"(<!-- growth:begin -->\n).*?(<!-- growth:end -->)", lambda m: m.group(1) + table + "\n" + m.group(2), text, flags=re.S)
        open(readme, "w", encoding="utf-8").write(new)


if __name__ == "__main__":
    main()
