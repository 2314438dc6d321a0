#!/usr/bin/env python3
"""The benchmark tables of docs/benchmarks.md, printed from the benchmarks' own JSON (never typed).

usage: bench_table.py BUILD_DIR [--readme docs/benchmarks.md] [--json OUT.json] [--campaign-cases N]

Runs build/bench/rmdf_bench_certify (certify and verify of Examples 1-3 with their per-stage
breakdown, Stage_clock), build/bench/rmdf_bench (the double construction) and a campaign
(`rmdf fuzz --near both --jobs 2`, its printed rate), all in one run, and prints Markdown tables:
each figure beside its target.  --readme rewrites the block between the markers
<!-- bench:begin --> and <!-- bench:end --> of that file; --json keeps the raw results."""
import json
import os
import re
import subprocess
import sys
import tempfile

TARGETS_US = {"certify": {1: 100, 2: 200, 3: 200}, "verify": {1: 500, 2: 500, 3: 500}}


def run_json(cmd):
    out = subprocess.run(cmd + ["--benchmark_format=json"], capture_output=True, text=True, check=True).stdout
    return json.loads(out)["benchmarks"]


def stages_table(kind, benches):
    rows = []
    for b in benches:
        m = re.match(r"BM_%s_stages/(\d+)$" % kind, b["name"])
        if not m:
            continue
        n = int(m.group(1))
        stages = sorted(((k.split(": ", 1)[1], v) for k, v in b.items() if k.startswith(kind + ": ")), key=lambda x: -x[1])
        top = ", ".join(f"{name} {v:.0f}" for name, v in stages if not name.startswith("annotations (") and v >= 5)
        rows.append(f"| {kind} Example {n} | {b['real_time']:.0f} µs | {TARGETS_US[kind][n]} µs | {top} |")
    return rows


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):  # (a traceback before: the eleventh run-through's F21)
        print(__doc__)
        sys.exit(0 if len(sys.argv) >= 2 else 2)
    build = sys.argv[1]
    args = sys.argv[2:]
    readme = args[args.index("--readme") + 1] if "--readme" in args else None
    keep = args[args.index("--json") + 1] if "--json" in args else None
    cases = int(args[args.index("--campaign-cases") + 1]) if "--campaign-cases" in args else 1000
    certify = run_json([os.path.join(build, "bench", "rmdf_bench_certify"), "--benchmark_filter=stages", "--benchmark_min_time=0.5"])
    construct = run_json([os.path.join(build, "bench", "rmdf_bench"), "--benchmark_min_time=0.3"])
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "c.jsonl")
        r = subprocess.run([os.path.join(build, "rmdf"), "fuzz", "--near", "both", "--cases", str(cases), "--jobs", "2", "--out", out],
                           capture_output=True, text=True, check=True)
        rate = re.search(r"([0-9]+) certified and self-checked cases a minute", r.stderr)
    lines = ["| figure | measured | target | where the time goes (µs, per stage; a stage holds its substages) |", "| --- | ---: | ---: | --- |"]
    lines += stages_table("certify", certify)
    lines += stages_table("verify", certify)
    what = {"BM_construct<double>": "the construction, both branches, double", "BM_construct<Mpfr>": "the same in MPFR",
            "BM_segment<double>": "validation + step 1 + construction, double", "BM_segment<Mpfr>": "the same in MPFR",
            "BM_frame<double>": "one frame (13) with derivatives at a t, double", "BM_frame<Mpfr>": "the same in MPFR"}
    ns = lambda b: b["real_time"] if b.get("time_unit") == "ns" else b["real_time"] * 1000
    # the straight-line peer of the same run (bench/peer/straight_line.hpp), per example
    peer = {m.group(1): ns(b) for b in construct for m in [re.match(r"BM_construct_peer/(\d+)$", b["name"])] if m}
    for b in construct:
        m = re.match(r"(BM_[a-z]+<[A-Za-z]+>)/(\d+)/(\d+)", b["name"])
        if not m or m.group(1) not in what:
            continue
        t = ns(b)
        digits = "" if "double" in m.group(1) else f", {m.group(3)} digits"
        target, where = "", ""
        if m.group(1) == "BM_construct<double>":
            p = peer.get(m.group(2))
            target = f"1.25x the straight-line peer ({p:.0f} ns)" if p else "1.25x a straight-line peer (not measured)"
            where = f"{t / p:.2f}x the peer" if p else ""
        lines.append(f"| {what[m.group(1)]}, Example {m.group(2)}{digits} | {t / 1000:.2f} µs | {target} | {where} |")
    if rate:
        lines.append(f"| campaign, both poles, --jobs 2, {cases} cases | {int(rate.group(1)):,} cases/min | 30,000 cases/min | "
                     "certify, its self-check, the frames against the double run, the conditioning on every 4th case |")
    table = "\n".join(lines)
    if keep:
        with open(keep, "w") as f:
            json.dump({"certify_and_verify": certify, "construct": construct, "campaign_rate": rate.group(1) if rate else None}, f, indent=1)
    if readme:
        text = open(readme, encoding="utf-8").read()
        begin, end = "<!-- bench:begin -->", "<!-- bench:end -->"
        if begin not in text or end not in text:
            raise SystemExit(f"{readme}: no {begin} ... {end} block")
        head, rest = text.split(begin, 1)
        _, tail = rest.split(end, 1)
        open(readme, "w", encoding="utf-8").write(head + begin + "\n" + table + "\n" + end + tail)
    print(table)


if __name__ == "__main__":
    main()
