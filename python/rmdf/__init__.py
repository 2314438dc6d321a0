"""rmdf: rational rotation-minimizing directed frames for camera motion, certified.

The functions take and return what the command ``rmdf`` reads and prints: a segment or spline
is a dict (the input file's JSON), or a str / os.PathLike naming such a file; results are dicts
equal to the command's JSON output.  Numbers may also be given as strings ("1/3", "sqrt(2)/2",
"1e400"): they are read exactly from their text, as from a file.

    >>> import rmdf
    >>> seg = {"p_i": [3, 0, 0], "u_i": [0, -1, 0], "v_i": [0, 0, -1], "p_f": [0, 2, 0],
    ...        "u_f": [0, 0, -1], "v_f": [-1, 0, 0], "t_i": ["-1/sqrt(14)", "-2/sqrt(14)", "3/sqrt(14)"]}
    >>> [(s["branch"], s["k"]) for s in rmdf.construct(seg)["solutions"]]   # the paper's Example 1
    [('B', 3)]
    >>> rmdf.sample(seg, 50)[0]["position"].shape      # numpy arrays, one dict per interpolant
    (50, 3)
    >>> cert = rmdf.certify(seg); cert["verdict"], rmdf.verify(cert)["valid"]
    ('proved', True)

Errors raise rmdf.InputError (``field`` names the input field, ``exit_code`` 3),
rmdf.NoInterpolant (4) or rmdf.Error (1: a bug), the exit codes of the command.
"""

import json as _json
import os as _os
import warnings as _warnings

__all__ = ["construct", "sample", "certify", "verify", "audit", "audit_track", "export", "spline",
           "version", "__version__", "Error", "InputError", "NoInterpolant", "RefusedWarning"]


class Error(Exception):
    """An error of rmdf; ``exit_code`` is the command's exit code for it (1: a bug)."""
    exit_code = 1
    kind = "internal"

    def __init__(self, message, field=None):
        super().__init__(message)
        self.field = field


class InputError(Error, ValueError):
    """Bad input: ``field`` names it ("p_f[2]", "u_i", "arith", ...).  Exit code 3."""
    exit_code = 3
    kind = "bad_input"


class NoInterpolant(Error):
    """Valid data that admit no interpolant; the message says which condition failed.  Exit code 4."""
    exit_code = 4
    kind = "no_interpolant"


class RefusedWarning(UserWarning):
    """An admissible interpolant left out because its rho needs a degree above max_degree."""


from . import _rmdf  # noqa: E402  (the classes above must exist before the extension raises them)

__version__ = _rmdf.version()


def version():
    """The library's version."""
    return _rmdf.version()


def _text(x, what):
    """JSON text of a dict, or the text of the file a str / PathLike names, or bytes as text."""
    if isinstance(x, dict):
        try:
            return _json.dumps(x, allow_nan=False)
        except ValueError as e:  # NaN or infinity
            raise InputError(f"{what}: {e} (numbers must be finite)", what) from None
        except TypeError as e:
            raise InputError(f"{what}: {e}", what) from None
    if isinstance(x, (bytes, bytearray)):
        return bytes(x).decode("utf-8")
    if isinstance(x, (str, _os.PathLike)):
        try:
            with open(x, "rb") as f:
                return f.read(1 << 26).decode("utf-8")
        except OSError as e:
            raise InputError(f"file: cannot read {x!r}: {e.strerror}", "file") from None
    raise InputError(f"{what}: expected a dict or a file name, got {type(x).__name__}", what)


def _options(arith=None, digits=None, tolerance=None, max_degree=None, parametrization=None, n=None, exact_seconds=None):
    return {k: v for k, v in dict(arith=arith, digits=digits, tolerance=tolerance, max_degree=max_degree,
                                   parametrization=parametrization, n=n, exact_seconds=exact_seconds).items() if v is not None}


def _warn(message):
    _warnings.warn(message, RefusedWarning, stacklevel=3)


def construct(data, arith="double", digits=None, tolerance=None, max_degree=None, parametrization=None, exact_seconds=None):
    """Every admissible interpolant of a segment (``rmdf construct``): a dict with "solutions"
    (branch, beta, phi, lambda, mu, k, rho, A, W, control_points, rotation, final_tangent),
    "branches", "refused", "standard_frame" and "frame_defect".  arith: "double", "mpfr"
    (digits), "interval" (certified enclosures) or "exact" (the emitted rational curves)."""
    o = _options(arith, digits, tolerance, max_degree, parametrization, None, exact_seconds)
    return _json.loads(_rmdf.construct(_text(data, "data"), o, _warn))


def sample(data, n, arith="double", digits=None, tolerance=None, max_degree=None, parametrization=None, exact_seconds=None):
    """n samples at t = j/(n-1) of each interpolant: a list (branch A before B) of dicts with
    "branch", "t" (shape (n,)) and numpy arrays "position", "o", "u", "v" of shape (n, 3) in the
    user's coordinates.  arith "mpfr" and "exact" give the nearest doubles of their values."""
    o = _options(arith, digits, tolerance, max_degree, parametrization, n, exact_seconds)
    return _rmdf.sample(_text(data, "data"), o, _warn)


def certify(data, tolerance=None, max_degree=None, parametrization=None, exact_seconds=None, sign=None):
    """The certificate of a segment or spline (``rmdf certify``): every claim proved, refuted or
    undecided; its "verdict" is the overall one.  sign: an Ed25519 private key PEM file."""
    o = _options(None, None, tolerance, max_degree, parametrization, None, exact_seconds)
    return _json.loads(_rmdf.certify(_text(data, "data"), o, _os.fspath(sign) if sign else ""))


def verify(certificate, trust=None):
    """The checker (the program rmdf-verify) on a certificate (dict, or its file): a dict with
    "status" ("valid", "invalid" or "cannot-verify"), "valid", "kind", "verdict", "failures"
    (each naming its field), "checked", "annotations" (recorded, checked for consistency),
    "undecidable" (why it cannot verify) and "signer".
    trust: accept only a certificate signed by the Ed25519 public key of this PEM file."""
    if isinstance(certificate, dict):
        text = _json.dumps(certificate, indent=2) + "\n"
    else:
        text = _text(certificate, "certificate")
    return _json.loads(_rmdf.verify(text, _os.fspath(trust) if trust else ""))


def audit(data, curve, tolerance=None, exact_seconds=None):
    """Certified verdicts on a curve computed elsewhere (``rmdf audit``)."""
    o = _options(None, None, tolerance, None, None, None, exact_seconds)
    return _json.loads(_rmdf.audit(_text(data, "data"), _text(curve, "curve"), o))


def audit_track(track, format=None, half_fov=0.4, camera=None):
    """The roll of a camera track beyond the rotation-minimizing minimum (``rmdf audit-track``).
    track: a file name (.gltf with embedded or separate buffers, .glb, .csv, .json) or bytes
    (then give format).  camera: the camera's name in a glTF file with several."""
    if isinstance(track, (bytes, bytearray)):
        if not format:
            format = "gltf"
        return _rmdf.audit_track_bytes(bytes(track), format, half_fov, camera or "")
    return _rmdf.audit_track_file(_os.fspath(track), format or "", half_fov, camera or "")


def export(data, path=None, format="gltf", fps=30, duration=5, by="t", tolerance=None, max_degree=None, parametrization=None):
    """The camera motion of a spline or segment as glTF 2.0 (.gltf, buffer embedded), .glb or CSV
    keys (``rmdf export``).  Returns the bytes; with path, also writes them there."""
    if by not in ("t", "arclength"):
        raise InputError("by: must be t or arclength", "by")
    o = _options(None, None, tolerance, max_degree, parametrization)
    out = _rmdf.export(_text(data, "data"), o, format, float(fps), float(duration), by == "arclength")
    if path is not None:
        tmp = _os.fspath(path) + ".tmp"
        with open(tmp, "wb") as f:
            f.write(out)
        _os.replace(tmp, path)
    return out


def spline(data, tolerance=None, max_degree=None, parametrization=None):
    """Every segment of a G1 spline, the interpolant chosen and why (``rmdf spline``)."""
    o = _options(None, None, tolerance, max_degree, parametrization)
    return _json.loads(_rmdf.spline(_text(data, "data"), o))
