"""The Python module against the mathematics, and its binding against the command.

The tests named test_the_binding_* compare the module with `rmdf` on the same input: both call the
same library function (api::), so they check the binding (arguments, file names, arrays, numbers
passed through bit for bit), not the mathematics; the others check values computed independently
(the paper's table, exact fractions, orthonormality, containments).

Run under ctest (python_module_pytest) with PYTHONPATH pointing at the build tree's python/,
RMDF_BINARY at the command and RMDF_SOURCE_DIR at the sources.
"""
import json
import sys
import math
import os
import subprocess
import warnings
from fractions import Fraction

import numpy as np
import pytest

import rmdf

SRC = os.environ.get("RMDF_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.environ.get("RMDF_BINARY", "rmdf")
EX1 = os.path.join(SRC, "examples", "example1.json")
EX2 = os.path.join(SRC, "examples", "example2.json")


def load(path):
    with open(path) as f:
        return json.load(f)


def command(*args):
    r = subprocess.run([BIN, *args], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def test_version_matches_the_command():
    code, out, _ = command("--version")
    assert code == 0 and out.strip() == "rmdf " + rmdf.__version__


@pytest.mark.parametrize("example", ["example1.json", "example2.json", "example3.json"])
def test_the_binding_returns_the_commands_json_for_construct(example):
    path = os.path.join(SRC, "examples", example)
    code, out, _ = command("construct", path)
    assert code == 0
    assert rmdf.construct(load(path)) == json.loads(out)
    assert rmdf.construct(path) == json.loads(out)  # a file name works as well


def test_example1_reproduces_the_papers_table():
    # the paper's Example 1: phi = (0, 0.519146, 3.605240), mu = 10.301575, k = 3, branch B
    r = rmdf.construct(EX1)
    assert len(r["solutions"]) == 1
    s = r["solutions"][0]
    assert s["branch"] == "B" and s["k"] == 3
    assert s["phi"][1] == pytest.approx(0.519146, abs=5e-7)
    assert s["phi"][2] == pytest.approx(3.605240, abs=5e-7)
    assert s["mu"] == pytest.approx(10.301575, abs=5e-7)


def test_mpfr_and_exact_arithmetic():
    d = rmdf.construct(EX1)["solutions"][0]
    m = rmdf.construct(EX1, arith="mpfr", digits=60)["solutions"][0]
    assert abs(float(m["mu"]) - d["mu"]) <= 1e-12 * abs(d["mu"])
    e = rmdf.construct(EX1, arith="exact")["solutions"][0]
    # the emitted curve is rational, every number "p/q" text: A0 = i in the standard frame (docs/derivations.md, 7),
    # and its A1 is the double run's to the rounding of the emission (40 bits, and the projection's factor
    # rounded to 40 bits too: within a few units of 2^-40, relative)
    assert [Fraction(x) for x in e["A"][0]] == [0, 1, 0, 0]
    for x, y in zip(e["A"][1], d["A"][1]):
        assert abs(float(Fraction(x)) - y) <= 4 * 2.0**-40 * max(1.0, abs(y))


def test_sample_arrays_interpolate_and_are_orthonormal():
    data = load(EX1)
    s = rmdf.sample(data, 101)
    assert len(s) == 1 and s[0]["branch"] == "B"
    p, o, u, v = (s[0][k] for k in ("position", "o", "u", "v"))
    for a in (p, o, u, v):
        assert isinstance(a, np.ndarray) and a.shape == (101, 3) and a.dtype == np.float64
    assert s[0]["t"].shape == (101,) and s[0]["t"][0] == 0 and s[0]["t"][-1] == 1
    np.testing.assert_allclose(p[0], [3, 0, 0], atol=1e-12)
    np.testing.assert_allclose(p[-1], [0, 2, 0], atol=1e-12)
    np.testing.assert_allclose(o, p / np.linalg.norm(p, axis=1)[:, None], atol=1e-12)  # o = rho/|rho|
    np.testing.assert_allclose(np.einsum("ij,ij->i", u, v), 0, atol=1e-12)
    np.testing.assert_allclose(np.cross(u, v), o, atol=1e-12)
    np.testing.assert_allclose(u[0], [0, -1, 0], atol=1e-12)
    np.testing.assert_allclose(v[-1], [-1, 0, 0], atol=1e-12)


def test_the_binding_passes_the_commands_samples_through_bit_for_bit():
    code, out, _ = command("sample", EX1, "--n", "7")
    assert code == 0
    want = json.loads(out)["solutions"][0]["samples"]
    got = rmdf.sample(EX1, 7)[0]
    for j, w in enumerate(want):
        for k in ("position", "o", "u", "v"):
            assert list(got[k][j]) == w[k]  # the same doubles, bit for bit


def test_sample_exact_matches_double():
    d = rmdf.sample(EX1, 5)[0]
    e = rmdf.sample(EX1, 5, arith="exact")[0]
    np.testing.assert_allclose(e["position"], d["position"], atol=1e-9)


def test_certify_then_verify_and_a_tampered_certificate_is_rejected():
    cert = rmdf.certify(EX1)
    assert cert["verdict"] == "proved"
    code, out, _ = command("certify", EX1, "--json")
    assert code == 0 and json.loads(out) == cert
    v = rmdf.verify(cert)
    assert v["valid"] and v["failures"] == [] and v["checked"]
    bad = json.loads(json.dumps(cert))
    bad["witness"]["curves"][0]["A"][1][0] = "12345/7"
    v = rmdf.verify(bad)
    assert not v["valid"] and v["status"] == "invalid" and any("curves[0]" in f or "digest" in f for f in v["failures"])


def test_audit_of_the_emitted_curve():
    curve = os.path.join(SRC, "examples", "audit", "example1_quaternion.json")
    a = rmdf.audit(EX1, curve)
    code, out, _ = command("audit", EX1, curve, "--json")
    assert code == 0 and json.loads(out)["verdict"] == a["verdict"] == "proved"  # the toolkit's own curve


def test_export_and_audit_track_round_trip(tmp_path):
    helix = os.path.join(SRC, "examples", "helix4_full.json")
    glb = rmdf.export(helix, tmp_path / "h.glb", format="glb", fps=30, duration=4)
    assert glb[:4] == b"glTF" and (tmp_path / "h.glb").read_bytes() == glb
    gltf = rmdf.export(helix, format="gltf", fps=30, duration=4)
    assert json.loads(gltf)["asset"]["version"] == "2.0"
    a = rmdf.audit_track(tmp_path / "h.glb")
    b = rmdf.audit_track(gltf, format="gltf")
    assert a["total_excess_roll"] == pytest.approx(b["total_excess_roll"], abs=1e-6)
    # rmdf's own motion is rotation-minimizing: its excess roll is float noise of the keys
    assert abs(a["total_excess_roll"]) < 1e-3


def test_spline_chooses_an_interpolant_per_segment():
    s = rmdf.spline(os.path.join(SRC, "examples", "helix4_full.json"))
    assert len(s["segments"]) == 3
    assert all(g["chosen"] in ("A", "B") for g in s["segments"])


def test_free_rolls_give_a_short_motion_and_the_certificate_records_the_choice():
    free = os.path.join(SRC, "examples", "orbit_free.json")
    s = rmdf.spline(free)
    assert len(s["choice"]["frames"]) == 3 and s["choice"]["t_i"] is not None
    assert 1.0 <= s["shape"]["length_over_chord"] < 1.2
    keyed = rmdf.spline(os.path.join(SRC, "examples", "orbit_keyed.json"))
    assert keyed["shape"]["length_over_chord"] > 3 and keyed["choice"]["frames"] == []
    c = rmdf.certify(free)
    assert c["verdict"] == "proved" and c["witness"]["choice"]["frames"] == s["choice"]["frames"]
    assert rmdf.verify(c)["status"] == "valid"


def quaternion_of(m):
    """The unit quaternion (w, x, y, z) of a rotation matrix (Shepperd: the largest pivot)."""
    t = [m[0, 0] + m[1, 1] + m[2, 2], m[0, 0], m[1, 1], m[2, 2]]
    k = int(np.argmax(t))
    if k == 0:
        w = math.sqrt(1 + t[0]) / 2
        return [w, (m[2, 1] - m[1, 2]) / (4 * w), (m[0, 2] - m[2, 0]) / (4 * w), (m[1, 0] - m[0, 1]) / (4 * w)]
    i, j, l = [(0, 1, 2), (1, 2, 0), (2, 0, 1)][k - 1]
    r = math.sqrt(1 + m[i, i] - m[j, j] - m[l, l]) / 2
    q = [0.0] * 4
    q[0] = (m[l, j] - m[j, l]) / (4 * r)
    q[1 + i], q[1 + j], q[1 + l] = r, (m[j, i] + m[i, j]) / (4 * r), (m[l, i] + m[i, l]) / (4 * r)
    return q


def test_numpy_arrays_and_scalars_are_numbers_and_bad_text_is_an_input_error():
    d = json.load(open(EX1))
    d["p_i"] = np.array([3.0, 0.0, 0.0])
    d["p_f"] = [np.int64(0), np.float32(2), 0]
    assert rmdf.construct(d)["solutions"][0]["k"] == rmdf.construct(EX1)["solutions"][0]["k"]
    with pytest.raises(rmdf.InputError) as e:
        rmdf.construct(b"\xff\xfe not text")
    assert e.value.field == "data"


def test_wrong_arguments_are_input_errors_naming_them(tmp_path):
    for call, field in [(lambda: rmdf.sample(EX1, "5"), "n"), (lambda: rmdf.sample(EX1, 2.5), "n"),
                        (lambda: rmdf.construct(EX1, tolerance="x"), "tolerance"), (lambda: rmdf.export(EX1, fps="30"), "fps")]:
        with pytest.raises(rmdf.InputError) as e:
            call()
        assert e.value.field == field
    with pytest.raises(rmdf.WriteError) as e:  # (a folder that is not there: the output's failure, not the input's)
        rmdf.export(EX1, tmp_path / "no" / "such" / "dir.glb")
    assert e.value.field == "path" and not isinstance(e.value, rmdf.InputError)
    assert len(rmdf.sample(EX1, np.int64(3))[0]["t"]) == 3


def test_every_public_function_is_annotated():
    import inspect
    for name in rmdf.__all__:
        f = getattr(rmdf, name)
        if not inspect.isfunction(f):
            continue
        sig = inspect.signature(f)
        missing = [p for p, v in sig.parameters.items() if v.annotation is inspect.Parameter.empty]
        assert not missing and sig.return_annotation is not inspect.Signature.empty, (name, missing)


def test_report_writes_html_and_markdown(tmp_path):
    c = rmdf.certify(EX1)
    html = rmdf.report(c, tmp_path / "r.html")
    assert html.startswith("<!DOCTYPE html>") or "<html" in html[:200]
    assert (tmp_path / "r.html").read_text() == html
    md = rmdf.report(c, tmp_path / "r.md")
    assert md.startswith("#") and "proved" in md
    # its figures are SVG files beside it, linked by name (Markdown viewers show images, not inline SVG)
    assert "<svg" not in md and "![Figure 2a](r.figure-2a.svg)" in md
    for f in ("1a", "2a", "3a"):
        assert (tmp_path / f"r.figure-{f}.svg").read_text().startswith("<?xml")
    # a name that says neither: refused, nothing written, unless the format is given
    with pytest.raises(rmdf.InputError) as e:
        rmdf.report(c, tmp_path / "r.txt")
    assert e.value.field == "path" and not (tmp_path / "r.txt").exists()
    assert rmdf.report(c, tmp_path / "r.txt", format="md") == md
    with pytest.raises(rmdf.InputError) as e:
        rmdf.report(c, tmp_path / "r.html", format="pdf")
    assert e.value.field == "format"


def test_audit_track_about_a_target(tmp_path):
    # a level orbit at 30 degrees around (1, 0.5, 0.5): on axis about it, pi of excess roll over the turn
    c, e, rows = np.array([1.0, 0.5, 0.5]), math.pi / 6, ["t,x,y,z,qw,qx,qy,qz"]
    for k in range(2001):
        az = 2 * math.pi * k / 2000
        d = np.array([math.cos(e) * math.cos(az), math.cos(e) * math.sin(az), math.sin(e)])
        y = np.array([0, 0, 1.0]) - d[2] * d
        y /= np.linalg.norm(y)
        x = np.cross(y, d)
        m = np.column_stack([x, y, d])
        q = quaternion_of(m)
        p = c + 6 * d
        rows.append(",".join(repr(float(v)) for v in [k / 200, *p, *q]))
    (tmp_path / "orbit.csv").write_text("\n".join(rows) + "\n")
    a = rmdf.audit_track(tmp_path / "orbit.csv", target=c)
    assert a["max_off_axis_angle"] < 1e-6
    assert a["total_excess_roll"] == pytest.approx(math.pi, abs=1e-3)
    assert rmdf.audit_track(tmp_path / "orbit.csv")["max_off_axis_angle"] > 0.1  # about the origin
    with pytest.raises(rmdf.InputError):
        rmdf.audit_track(tmp_path / "orbit.csv", target=(1, 2))


def test_numbers_of_any_magnitude_are_exact(tmp_path):
    # a JSON number literal beyond double range is read exactly (10^400), not as malformed JSON
    text = open(EX1).read().replace('"p_f": [0, 2, 0]', '"p_f": [0, 1e400, 0]')
    assert "1e400" in text
    (tmp_path / "big.json").write_text(text)
    r = rmdf.construct(tmp_path / "big.json", arith="exact")
    near = rmdf.construct(EX1, arith="exact")
    assert [s["k"] for s in r["solutions"]] == [s["k"] for s in near["solutions"]]  # k depends on o_f only
    with pytest.raises(rmdf.DoubleLimit) as e:  # the double run says why it cannot (valid data: not an InputError)
        rmdf.construct(tmp_path / "big.json")
    assert e.value.field == "p_f[1]" and "beyond the range of double" in str(e.value) and e.value.exit_code == 12
    assert not isinstance(e.value, rmdf.InputError)


def test_errors_carry_the_field_and_the_exit_code():
    data = load(EX1)
    data["u_i"] = [0, 0, 0]
    with pytest.raises(rmdf.InputError) as e:
        rmdf.construct(data)
    assert e.value.field == "u_i" and e.value.exit_code == 3
    with pytest.raises(rmdf.InputError) as e:
        rmdf.construct({**load(EX1), "p_f": [float("nan"), 0, 0]})
    assert e.value.exit_code == 3
    with pytest.raises(rmdf.InputError) as e:
        rmdf.construct(EX1, arith="quad")
    assert e.value.field == "arith"
    with pytest.raises(rmdf.InputError) as e:
        rmdf.construct(os.path.join(SRC, "no such file.json"))
    assert e.value.field == "file"
    assert str(e.value).startswith('file: cannot open "') and "No such file" in str(e.value)  # (the CLI's words)


def test_messages_name_the_keyword_not_the_cli_option():
    # Example 1's interpolant needs k = 3: refused by max_degree=2, and the message says max_degree, as the call did
    with pytest.raises(rmdf.NoInterpolant) as e:
        rmdf.construct(EX1, max_degree=2)
    assert "max_degree 2" in str(e.value) and "--" not in str(e.value)


def test_no_interpolant_is_its_own_class():
    # Proposition 4 with v_f = k2: (35) is exactly 0 for both beta
    data = {"p_i": [1, 0, 0], "u_i": [0, -1, 0], "v_i": [0, 0, -1], "p_f": [0, 0, 2], "u_f": [0, -1, 0], "v_f": [1, 0, 0], "t_i": [0, 1, 0]}
    with pytest.raises(rmdf.NoInterpolant) as e:
        rmdf.construct(data)
    assert e.value.exit_code == 4 and "(35)" in str(e.value)


def test_a_spline_undecided_after_a_choice_is_its_own_class():
    # segment 1's t_i is segment 0's final tangent; with max_degree 4 one branch needs more: no certificate
    keys = os.path.join(SRC, "tests", "data", "spline_undecided_after_a_curve.json")
    with pytest.raises(rmdf.UndecidedByChoice) as e:
        with pytest.warns(rmdf.RefusedWarning):
            rmdf.certify(keys, max_degree=4)
    assert e.value.exit_code == 6 and "segment 1 (nodes 1 -> 2) is not proved" in str(e.value)
    assert rmdf.certify(keys)["verdict"] == "proved"


def test_sample_of_a_spline_is_the_motion_in_time():
    spline = {"nodes": [{"p": [6, 0, 2], "time": 0}, {"p": [3, 5, 3], "time": 1}, {"p": [-6, -1, 4], "time": 2.5}]}
    s = rmdf.sample(spline, 6)
    assert list(s["key_times"]) == [0, 1, 2.5] and list(s["time"]) == [0, 0.5, 1, 1.5, 2, 2.5]
    assert list(s["segment"]) == [0, 0, 1, 1, 1, 1] and s["position"].shape == (6, 3)
    for row, key in ((0, [6, 0, 2]), (2, [3, 5, 3]), (5, [-6, -1, 4])):
        assert np.allclose(s["position"][row], key, rtol=0, atol=1e-9)
    # o looks from the target (o = p / |p|), the frame orthonormal
    p = s["position"]
    assert np.allclose(s["o"], p / np.linalg.norm(p, axis=1)[:, None], atol=1e-12)
    assert np.allclose(np.einsum("ij,ij->i", s["u"], s["v"]), 0, atol=1e-12)
    # the command's samples are the same numbers
    rc, out, err = command("sample", os.path.join(SRC, "examples", "orbit_free.json"), "--n", "7", "--duration", "3")
    assert rc == 0, err
    cli = json.loads(out)
    py = rmdf.sample(os.path.join(SRC, "examples", "orbit_free.json"), 7, duration=3)
    assert cli["kind"] == "spline" and cli["key_times"][-1] == 3.0
    assert np.array_equal(np.array([x["position"] for x in cli["samples"]]), py["position"])
    with pytest.raises(rmdf.InputError) as e:
        rmdf.sample(EX1, 5, duration=2)
    assert e.value.field == "duration"


def test_a_refused_branch_warns():
    near = rmdf.construct(EX1)
    k = int(near["solutions"][0]["k"])
    with pytest.warns(rmdf.RefusedWarning):
        with pytest.raises(rmdf.NoInterpolant):
            rmdf.construct(EX1, max_degree=max(2, k - 1))


def test_the_docstring_session_is_true():
    import doctest
    r = doctest.testmod(rmdf)
    assert r.attempted >= 5 and r.failed == 0


def test_a_failed_write_raises_write_error_and_leaves_nothing(tmp_path):
    # a full disk: the device is written in place and its ENOSPC is an error, not a success
    with pytest.raises(rmdf.WriteError) as e:
        rmdf.export(EX1, "/dev/full", format="csv")
    assert e.value.exit_code == 11 and e.value.path == "/dev/full" and "No space left" in str(e.value)
    cert = rmdf.certify(EX1)
    with pytest.raises(rmdf.WriteError):
        rmdf.report(cert, "/dev/full", format="html")
    # a missing folder: named, and nothing is left beside it
    missing = tmp_path / "no such folder" / "motion.gltf"
    with pytest.raises(rmdf.WriteError) as e:
        rmdf.export(EX1, missing)
    assert "no such folder" in str(e.value) and not missing.parent.exists()
    # an existing file is replaced whole: a failed write leaves the old one as it was (no temporary beside it)
    target = tmp_path / "motion.csv"
    target.write_text("old")
    rmdf.export(EX1, target, format="csv")
    assert target.read_text().startswith("t,x,y,z,qw,qx,qy,qz") and sorted(os.listdir(tmp_path)) == ["motion.csv"]
    (tmp_path / "folder").mkdir()
    with pytest.raises(rmdf.WriteError):
        rmdf.export(EX1, tmp_path / "folder", format="csv")
    assert sorted(os.listdir(tmp_path)) == ["folder", "motion.csv"]


def test_double_within_rounding_of_zero_warns():
    # Example 2 turned by a rational rotation and t_i chosen so that o_f . f_i = 0: condition (35) is
    # exactly 0 for one branch (certify refutes it); double sees +-1e-16 and must say it cannot tell
    data = load(os.path.join(SRC, "tests/data/within_rounding.json"))
    with pytest.warns(rmdf.UnreliableWarning, match="within rounding error of 0"):
        rmdf.construct(data)


def test_inputs_as_a_user_gives_them():
    # a NaN is named by its place; a JSON text given as a str is read as JSON, not as a file name
    bad = load(EX1)
    bad["p_f"] = [0, float("nan"), 0]
    with pytest.raises(rmdf.InputError) as e:
        rmdf.construct(bad)
    assert e.value.field == "p_f[1]" and "finite" in str(e.value)
    bad["p_f"] = np.array([0.0, 2.0, np.inf])
    with pytest.raises(rmdf.InputError) as e:
        rmdf.construct(bad)
    assert e.value.field == "p_f[2]"
    # an integer longer than Python writes as text (the sixteenth red team's C5: field "data", "not a finite number")
    if hasattr(sys, "get_int_max_str_digits") and sys.get_int_max_str_digits() > 0:
        bad["p_f"] = [10**5000, 0, 0]
        with pytest.raises(rmdf.InputError) as e:
            rmdf.construct(bad)
        assert e.value.field == "p_f[0]" and "more digits" in str(e.value)
    text = open(EX1).read()
    assert rmdf.construct(text) == rmdf.construct(EX1)
    # a target given as text is an InputError naming target, not a bare ValueError
    csv = rmdf.export(EX1, format="csv")
    for target in ["0,0,0", (0, 0), (0, "x", 0)]:
        with pytest.raises(rmdf.InputError) as e:
            rmdf.audit_track(csv, format="csv", target=target)
        assert e.value.field == "target"


def test_a_certificate_the_checker_cannot_verify_is_not_returned():
    # Example 1 with p_i[0] = 3 + (a sum of 70 square roots) - (the same sum written backwards): exactly 3, but
    # the exact zero needs more square roots than the checker's tower holds (64): no certificate, CannotVerify (10)
    primes = [p for p in range(2, 400) if all(p % d for d in range(2, int(p ** 0.5) + 1))][:70]
    s1 = "+".join("sqrt(%d)" % p for p in primes)
    s2 = "+".join("sqrt(%d)" % p for p in reversed(primes))
    seg = json.load(open(os.path.join(SRC, "examples", "example1.json")))
    seg["p_i"] = ["3 + (%s) - (%s)" % (s1, s2), 0, 0]
    with pytest.raises(rmdf.CannotVerify) as e:
        rmdf.certify(seg, exact_seconds=5)
    assert e.value.exit_code == 10
    assert "the checker could not verify it" in str(e.value)


def test_a_written_file_has_the_commands_permissions(tmp_path):
    # files the module writes get 0666 less the umask, as `rmdf export -o` does (they were 0600: the temporary's mode)
    import stat
    umask = os.umask(0o022)
    try:
        p = tmp_path / "m.csv"
        rmdf.export(EX1, p, format="csv")
        code, _, _ = command("export", EX1, "--format", "csv", "-o", str(tmp_path / "c.csv"))
        assert code == 0
        assert stat.S_IMODE(p.stat().st_mode) == stat.S_IMODE((tmp_path / "c.csv").stat().st_mode) == 0o644
    finally:
        os.umask(umask)


def test_spline_and_export_warn_where_the_double_branch_is_roundings_pick():
    path = os.path.join(SRC, "tests", "data", "redteam", "J9_spline_double_run_within_rounding.json")
    with pytest.warns(rmdf.UnreliableWarning, match="may not be the one certify proves"):
        rmdf.spline(path)
    with pytest.warns(rmdf.UnreliableWarning, match="segment 0"):
        rmdf.export(path, format="csv")


# Arguments of the wrong type or range: rmdf.InputError naming the argument, exit_code 3, as docs/library.md promises
# (the eighth red team: 10**30 was "internal error: Unable to cast Python instance to C++ type", 10**400 a raw
# OverflowError, format=5 pybind's TypeError, a long double array a RecursionError, a NUL in a file name a ValueError)
ORBIT_FREE = os.path.join(SRC, "examples", "orbit_free.json")


def _track_csv(tmp_path):
    path = tmp_path / "track.csv"
    rmdf.export(ORBIT_FREE, path, format="csv")
    return path


@pytest.mark.parametrize("name, call", [
    ("max_degree", lambda t: rmdf.construct(EX1, max_degree=10**30)),
    ("n", lambda t: rmdf.sample(EX1, 10**30)),
    ("digits", lambda t: rmdf.construct(EX1, arith="mpfr", digits=10**30)),
    ("tolerance", lambda t: rmdf.construct(EX1, tolerance=10**400)),
    ("exact_seconds", lambda t: rmdf.certify(EX1, exact_seconds=10**400)),
    ("fps", lambda t: rmdf.export(ORBIT_FREE, fps=10**400)),
    ("duration", lambda t: rmdf.export(ORBIT_FREE, duration=10**400)),
    ("format", lambda t: rmdf.export(ORBIT_FREE, format=5)),
    ("by", lambda t: rmdf.export(ORBIT_FREE, by=5)),
    ("path", lambda t: rmdf.export(ORBIT_FREE, path=5)),
    ("path", lambda t: rmdf.export(ORBIT_FREE, path=str(t / "x\0.gltf"))),
    ("target", lambda t: rmdf.audit_track(_track_csv(t), target=(10**400, 0, 0))),
    ("camera", lambda t: rmdf.audit_track(_track_csv(t), camera=5)),
    ("format", lambda t: rmdf.audit_track(_track_csv(t), format=5)),
    ("target_node", lambda t: rmdf.audit_track(_track_csv(t), target_node=5)),
    ("half_fov", lambda t: rmdf.audit_track(_track_csv(t), half_fov="x")),
    ("half_fov", lambda t: rmdf.audit_track(_track_csv(t), half_fov=10**400)),
    ("track", lambda t: rmdf.audit_track(5)),
    ("track", lambda t: rmdf.audit_track(str(t / "a\0b.csv"))),
    ("file", lambda t: rmdf.construct("abc\0def")),
    ("sign", lambda t: rmdf.certify(EX1, sign="key\0.pem")),
    ("trust", lambda t: rmdf.verify({"a": 1}, trust=5)),
    ("arith", lambda t: rmdf.construct(EX1, arith=5)),
])
def test_arguments_of_the_wrong_type_raise_input_error_naming_them(tmp_path, name, call):
    with pytest.raises(rmdf.InputError) as e:
        call(tmp_path)
    assert e.value.exit_code == 3
    assert e.value.field == name
    assert str(e.value).startswith(name + ":")


def test_a_long_double_array_is_read_as_its_exact_value():
    # (np.longdouble's item() is itself: json's default was asked again without end, RecursionError)
    seg = load(EX1)
    as_long = rmdf.construct({**seg, "p_i": np.array(seg["p_i"], dtype=np.longdouble)})
    assert as_long == rmdf.construct(seg)
    with pytest.raises(rmdf.InputError) as e:
        rmdf.construct({**seg, "p_i": np.array([np.inf, 0, 0], dtype=np.longdouble)})
    assert e.value.field == "p_i[0]"


def _deep(n):
    x = {}
    for _ in range(n):
        x = {"a": x}
    return x


def _holding_itself():
    # (the twelfth red team: a dict that contains itself raised RecursionError)
    with open(EX1) as f:
        d = json.load(f)
    d["p_i"] = d
    return d


@pytest.mark.parametrize("call, field", [
    (lambda: rmdf.verify({"a": object()}), "certificate"),
    (lambda tmp: rmdf.report({"a": {1, 2}}, tmp / "r.html"), "certificate"),
    (lambda: rmdf.verify(_deep(100000)), "certificate"),
    (lambda: rmdf.certify(_deep(100000)), "data"),
    (lambda: rmdf.construct(_holding_itself()), "data"),
])
def test_a_dict_that_is_not_json_data_is_input_error(call, field, tmp_path):
    # (the ninth red team: json.dumps raised a bare TypeError or RecursionError)
    with pytest.raises(rmdf.InputError) as e:
        call(tmp_path) if call.__code__.co_argcount else call()
    assert e.value.field == field
    assert e.value.exit_code == 3


@pytest.mark.parametrize("call, field", [
    (lambda p: rmdf.construct(p + ".json"), "file"),
    (lambda p: rmdf.verify(p + ".json"), "file"),
    (lambda p: rmdf.audit_track(p + ".csv"), "track"),
    (lambda p: rmdf.report(rmdf.certify(EX1), p + ".html"), "path"),
])
def test_a_file_name_that_is_not_utf8_is_input_error(call, field, tmp_path):
    # (the eleventh red team: a lone surrogate raised UnicodeEncodeError, a name of non-UTF-8 bytes a TypeError)
    for name in (str(tmp_path / "x\ud800"), os.fsdecode(os.fsencode(str(tmp_path)) + b"/t\xff")):
        with pytest.raises(rmdf.InputError) as e:
            call(name)
        assert e.value.field == field


def test_certify_warns_of_a_refused_interpolant():
    # Example 1's only interpolant needs k = 3: max_degree=2 leaves it out, the verdict undecided, and says so
    with pytest.warns(rmdf.RefusedWarning, match="max_degree 2"):
        c = rmdf.certify(EX1, max_degree=2)
    assert c["verdict"] == "undecided"
