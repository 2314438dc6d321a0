#!/usr/bin/env python3
"""Every kind of certificate rmdf writes (segments, a spline, a refuted segment, audits by
quaternions, by rotation matrix, by control points, a refuted audit, one without A) validates
against reports/certificate-v4.schema.json (its shape; the checker, rmdf-verify, derives the rest)."""
import json
import subprocess
import sys
import tempfile

import jsonschema

rmdf, src = sys.argv[1], sys.argv[2]
schema = json.load(open(f"{src}/reports/certificate-v4.schema.json"))
validator = jsonschema.Draft202012Validator(schema)
jobs = [["certify", f"{src}/examples/example{n}.json"] for n in (1, 2, 3)]
jobs += [["certify", f"{src}/examples/orbit_free.json"], ["certify", f"{src}/examples/helix4_quarter.json"], ["certify", f"{src}/tests/data/rho1_zero_at_k.json"], ["certify", f"{src}/tests/data/no_interpolant.json"],
         ["certify", f"{src}/tests/data/spline_first_fails.json"]]
jobs += [["audit", f"{src}/examples/example1.json", f"{src}/examples/audit/example1_{kind}.json"]
         for kind in ("quaternion", "matrix", "control_points")]
jobs += [["audit", f"{src}/examples/example2.json", f"{src}/examples/audit/example1_quaternion.json"]]  # refuted
failed = 0
with tempfile.TemporaryDirectory() as tmp:
    bad = json.load(open(f"{src}/examples/audit/example1_control_points.json"))
    bad["control_points"][2][1] += " + 1/1000"  # not a P quartic: the certificate has no curve
    json.dump(bad, open(f"{tmp}/not_p.json", "w"))
    jobs.append(["audit", f"{src}/examples/example1.json", f"{tmp}/not_p.json"])
    for n, job in enumerate(jobs):
        out = f"{tmp}/c{n}.json"
        rc = subprocess.run([rmdf, *job, "-o", out], stdout=subprocess.DEVNULL).returncode
        if rc not in (0, 5):
            print("FAIL", job, "exit", rc)
            failed += 1
            continue
        errors = sorted(validator.iter_errors(json.load(open(out))), key=lambda e: list(e.path))
        for e in errors[:5]:
            print("FAIL", " ".join(job[1:]), "/".join(map(str, e.path)), e.message[:200])
        failed += bool(errors)
        if not errors:
            print("ok", job[0], " ".join(p.rsplit("/", 1)[-1] for p in job[1:]))
sys.exit(1 if failed else 0)
