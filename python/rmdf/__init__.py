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
rmdf.NoInterpolant (4), rmdf.UndecidedByChoice (6), rmdf.CannotVerify (10), rmdf.WriteError (11), rmdf.DoubleLimit (12) or rmdf.Error (1: a bug),
the exit codes of the command.
"""

import json as _json
import operator as _operator
import os as _os
import sys as _sys
import tempfile as _tempfile
import warnings as _warnings
from typing import Any, Dict, List, Optional, Sequence, Union

# the types of the annotations (editors complete the API from them)
PathLike = Union[str, _os.PathLike]
Json = Dict[str, Any]
Data = Union[Json, PathLike, bytes, bytearray]

__all__ = ["construct", "sample", "certify", "verify", "audit", "audit_track", "export", "spline", "report",
           "version", "__version__", "Error", "InputError", "NoInterpolant", "UndecidedByChoice", "CannotVerify", "DoubleLimit", "WriteError", "RefusedWarning", "UnreliableWarning"]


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


class UndecidedByChoice(Error):
    """A spline whose certificate would leave a segment unproved that its keys do not determine
    alone (its data rest on the curve before it, a branch or a free roll): no certificate is made;
    the message says which claim and what to change.  Exit code 6."""
    exit_code = 6
    kind = "undecided_by_choice"


class CannotVerify(Error):
    """certify or audit: the checker could not verify the certificate made for these data (a fact beyond
    its exact stage's limits, docs/trusted-base.md), so none is returned.  Exit code 10."""
    exit_code = 10
    kind = "cannot_verify"


class DoubleLimit(Error, ArithmeticError):
    """Valid data beyond what the double run can compute (a value beyond double's range, an overflow, a
    sign within rounding error): ``arith="mpfr"``, ``arith="interval"`` or ``certify`` compute it.  Exit code 12."""
    exit_code = 12
    kind = "double_limit"


class WriteError(Error, OSError):
    """An output that could not be written (a full disk, a missing folder, no permission): ``path``
    names it, ``strerror`` says why; nothing half-written is left.  Exit code 11."""
    exit_code = 11
    kind = "write_failed"

    def __init__(self, message, path=None, strerror=None):
        Error.__init__(self, message, "path")
        self.path = path
        self.strerror = strerror


class RefusedWarning(UserWarning):
    """An admissible interpolant left out because its rho needs a degree above max_degree."""


class UnreliableWarning(UserWarning):
    """The double (or MPFR) run decided condition (35) on a value within its rounding error of zero:
    whether that branch is admissible is rounding's decision; ``certify`` decides it exactly."""


try:
    import numpy as _numpy  # noqa: F401,E402  (sample's arrays: said at import, not in the middle of a call)
except ImportError:  # pragma: no cover
    raise ImportError("rmdf needs numpy for its sample arrays (Debian: apt-get install python3-numpy; or pip install numpy)") from None
from . import _rmdf  # noqa: E402  (the classes above must exist before the extension raises them)

__version__ = _rmdf.version()


def version() -> str:
    """The library's version."""
    return _rmdf.version()


def _plain(x):
    """numpy arrays and scalars (and anything with tolist / item) as JSON values."""
    if isinstance(x, _numpy.generic):
        v = x.item()
        if not isinstance(v, _numpy.generic):
            return v
        # a long double: no Python number holds it (its item() is itself, and json would ask again, without end):
        # its shortest exact text, read exactly as numbers given as strings are
        if isinstance(x, _numpy.floating):
            if not _numpy.isfinite(x):
                raise ValueError("not a finite number")
            return str(x)
        raise TypeError(f"Object of type {type(x).__name__} is not a number, a list or a dict")
    if hasattr(x, "tolist"):
        return x.tolist()
    if hasattr(x, "item"):
        return x.item()
    raise TypeError(f"Object of type {type(x).__name__} is not a number, a list or a dict")


def _decode(b, what):
    try:
        return b.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(f"{what}: not UTF-8 text (byte {e.start}: {e.reason})", what) from None


def _nonfinite(x, path):
    """The path of the first NaN or infinity, or integer too long for Python to write as text (more than
    sys.get_int_max_str_digits() digits), in a JSON-like value (numpy values too), or None."""
    if hasattr(x, "tolist") and not isinstance(x, (str, bytes)):
        x = x.tolist()
    elif hasattr(x, "item") and not isinstance(x, (str, bytes, dict, list, tuple)):
        x = x.item()
    if isinstance(x, _numpy.floating) and not isinstance(x, float):  # (a long double's item() is itself)
        return None if _numpy.isfinite(x) else path
    if isinstance(x, float):
        return path if x != x or x in (float("inf"), float("-inf")) else None
    if isinstance(x, int) and not isinstance(x, bool):
        return path if _too_long(x) else None
    if isinstance(x, dict):
        for k, v in x.items():
            if _too_long(k):
                return f"{path}.<key>" if path else "<key>"
            p = _nonfinite(v, f"{path}.{k}" if path else str(k))
            if p:
                return p
    if isinstance(x, (list, tuple)):
        for i, v in enumerate(x):
            p = _nonfinite(v, f"{path}[{i}]")
            if p:
                return p
    return None


def _too_long(x):
    """Whether x is an int (not a bool) of more digits than Python writes as text."""
    return isinstance(x, int) and not isinstance(x, bool) and x.bit_length() > 3.3219 * _max_int_digits()


def _max_int_digits():
    """The most digits Python writes of an int (3.11+: sys.get_int_max_str_digits(); 0 is no limit)."""
    n = getattr(_sys, "get_int_max_str_digits", lambda: 0)()
    return n if n > 0 else float("inf")


def _certificate_text(certificate):
    """The JSON text of a certificate given as a dict (as rmdf-verify reads a file), or InputError."""
    try:
        return _json.dumps(certificate, indent=2) + "\n"
    except (TypeError, ValueError) as e:  # (an object() or a set among its values: the ninth red team)
        raise InputError(f"certificate: not JSON data: {e}", "certificate") from None
    except RecursionError:
        raise InputError("certificate: nested too deeply to be JSON data", "certificate") from None


def _text(x, what):
    """JSON text of a dict (numbers may be numpy arrays and scalars), a JSON text given as a str that
    starts with "{", the text of the file a str / PathLike names, or bytes as text."""
    if isinstance(x, dict):
        try:
            return _json.dumps(x, allow_nan=False, default=_plain)
        except ValueError as e:  # NaN or infinity: named by its place
            if "ircular" in str(e):  # (a dict that holds itself: the twelfth red team)
                raise InputError(f"{what}: holds itself (a circular reference is no JSON data)", what) from None
            field = _nonfinite(x, "") or what
            if "integer string conversion" in str(e):  # (10**5000: the sixteenth red team's C5, field "data")
                raise InputError(f"{field}: an integer of more digits than Python writes as text ({_max_int_digits()}); "
                                 "give it as a string (\"1e5000\" or its digits)", field) from None
            raise InputError(f"{field}: not a finite number (NaN and infinities are not data)", field) from None
        except TypeError as e:
            raise InputError(f"{what}: {e}", what) from None
        except RecursionError:  # (a dict nested 100,000 deep: the ninth red team)
            raise InputError(f"{what}: nested too deeply to be JSON data", what) from None
    if isinstance(x, (bytes, bytearray)):
        return _decode(bytes(x), what)
    if isinstance(x, str) and x.lstrip().startswith("{"):
        return x  # (JSON text, not a file name)
    if isinstance(x, (str, _os.PathLike)):
        x = _path(x, "file")
        try:
            with open(x, "rb") as f:
                return _decode(f.read(1 << 26), what)
        except OSError as e:
            raise InputError(f"file: cannot open \"{x}\": {e.strerror}", "file") from None
    raise InputError(f"{what}: expected a dict or a file name, got {type(x).__name__}", what)


# The checks of the arguments, one per kind, that every public function makes before the library sees them (the
# eighth red team: 10**30 was "internal error: Unable to cast", 10**400 a raw OverflowError, format=5 pybind's
# TypeError, a file name with a NUL a ValueError).

def _short(x):
    """repr(x), at most 40 characters (10**400 is 401 digits; an int beyond Python's str limit by its size)."""
    if _too_long(x):
        return f"an integer of about {int(x.bit_length() * 0.30103)} digits"
    r = repr(x)
    return r if len(r) <= 40 else f"{r[:20]}...({len(r)} characters)"


def _integer(x, what, lo=-2**31, hi=2**31 - 1):
    """An integer (also numpy's) in [lo, hi] (the range of the library's int), else an InputError naming the argument."""
    if isinstance(x, bool):
        raise InputError(f"{what}: expected an integer, got bool", what)
    try:
        v = _operator.index(x)
    except TypeError:
        raise InputError(f"{what}: expected an integer, got {type(x).__name__} {_short(x)}", what) from None
    if not lo <= v <= hi:
        raise InputError(f"{what}: {_short(v)} is out of range (an integer in [{lo}, {hi}])", what)
    return v


def _number(x, what):
    """A finite real number (also numpy's), else an InputError naming the argument."""
    if isinstance(x, bool) or not hasattr(x, "__float__") or isinstance(x, (str, bytes)):
        raise InputError(f"{what}: expected a number, got {type(x).__name__}", what)
    try:
        v = float(x)
    except (OverflowError, ValueError, TypeError):  # (10**400: beyond double)
        raise InputError(f"{what}: {_short(x)} is not a finite number within the range of double", what) from None
    if v != v or v in (float("inf"), float("-inf")):
        raise InputError(f"{what}: expected a finite number, got {v}", what)
    return v


def _string(x, what, optional=False):
    """A str (None too when optional: then ""), else an InputError naming the argument."""
    if x is None and optional:
        return ""
    if not isinstance(x, str):
        raise InputError(f"{what}: expected a string, got {type(x).__name__}", what)
    if "\0" in x:
        raise InputError(f"{what}: holds a NUL character", what)
    return x


def _path(x, what):
    """A file name (str or os.PathLike; not empty), else an InputError naming the argument."""
    try:
        p = _os.fspath(x)
    except TypeError:
        raise InputError(f"{what}: expected a file name (str or os.PathLike), got {type(x).__name__}", what) from None
    if len(p) == 0:  # (sign="" and trust="" were no key: an unsigned certificate, one verified without its signer)
        raise InputError(f"{what}: an empty file name", what)
    if isinstance(p, bytes):
        p = _os.fsdecode(p)
    if "\0" in p:
        raise InputError(f"{what}: the file name {p!r} holds a NUL character", what)
    try:
        p.encode("utf-8")
    except UnicodeEncodeError:  # (a lone surrogate, or a name of bytes that are not UTF-8, decoded with surrogateescape)
        raise InputError(f"{what}: the file name {p!r} is not UTF-8 text (rmdf takes file names as UTF-8)", what) from None
    return p


def _options(arith=None, digits=None, tolerance=None, max_degree=None, parametrization=None, n=None, exact_seconds=None):
    o = {}
    for k, v in dict(arith=arith, parametrization=parametrization).items():
        if v is not None:
            o[k] = _string(v, k)
    # (the library's own ranges, so that 2**70 is told the range that holds, not the range of a C int: the
    # sixteenth red team's C5)
    ranges = dict(digits=(10, 10000), max_degree=(0, 2**31 - 1), n=(1, 10**8))
    for k, v in dict(digits=digits, max_degree=max_degree, n=n).items():
        if v is not None:
            o[k] = _integer(v, k, *ranges[k])
    for k, v in dict(tolerance=tolerance, exact_seconds=exact_seconds).items():
        if v is not None:
            o[k] = _number(v, k)
    return o


def _warn(message):
    kind = UnreliableWarning if "unreliable" in message else RefusedWarning
    _warnings.warn(message, kind, stacklevel=3)


def construct(data: Data, arith: str = "double", digits: Optional[int] = None, tolerance: Optional[float] = None,
              max_degree: Optional[int] = None, parametrization: Optional[str] = None, exact_seconds: Optional[float] = None) -> Json:
    """Every admissible interpolant of a segment (``rmdf construct``): a dict with "solutions"
    (branch, beta, phi, lambda, mu, k, rho, A, W, control_points, rotation, final_tangent),
    "branches", "refused", "standard_frame" and "frame_defect".  arith: "double", "mpfr"
    (digits), "interval" (certified enclosures) or "exact" (the emitted rational curves)."""
    o = _options(arith, digits, tolerance, max_degree, parametrization, None, exact_seconds)
    return _json.loads(_rmdf.construct(_text(data, "data"), o, _warn))


def sample(data: Data, n: int, arith: str = "double", digits: Optional[int] = None, tolerance: Optional[float] = None,
           max_degree: Optional[int] = None, parametrization: Optional[str] = None,
           exact_seconds: Optional[float] = None, duration: Optional[float] = None) -> Union[List[Dict[str, Any]], Dict[str, Any]]:
    """A segment: n samples at t = j/(n-1) of each interpolant, a list (branch A before B) of dicts
    with "branch", "t" (shape (n,)) and numpy arrays "position", "o", "u", "v" of shape (n, 3) in the
    user's coordinates; arith "mpfr" and "exact" give the nearest doubles of their values.
    A spline: its whole motion at n times spread evenly over the key times (the nodes' "time", else
    chord-length spacing over ``duration`` seconds, default 5), C1 at every key as exported: one dict
    with "key_times", "time", "segment" (the segment of each sample), "t" (its own parameter) and
    "position", "o", "u", "v" of shape (n, 3)."""
    o = _options(arith, digits, tolerance, max_degree, parametrization, n, exact_seconds)
    if duration is not None:
        o["duration"] = _number(duration, "duration")
    text = _text(data, "data")
    if _rmdf.is_spline_text(text):
        return _rmdf.sample_spline(text, o)
    if "duration" in o:
        raise InputError("duration: a segment's samples are by its parameter t (duration is for a spline)", "duration")
    return _rmdf.sample(text, o, _warn)


def certify(data: Data, tolerance: Optional[float] = None, max_degree: Optional[int] = None, parametrization: Optional[str] = None,
            exact_seconds: Optional[float] = None, sign: Optional[PathLike] = None) -> Json:
    """The certificate of a segment or spline (``rmdf certify``): every claim proved, refuted or
    undecided; its "verdict" is the overall one.  sign: an Ed25519 private key PEM file."""
    o = _options(None, None, tolerance, max_degree, parametrization, None, exact_seconds)
    c = _json.loads(_rmdf.certify(_text(data, "data"), o, _path(sign, "sign") if sign is not None else ""))
    # an admissible interpolant refused by max_degree is never left out silently (as construct warns, and the
    # command exits 6 on the undecided verdict it leaves)
    w = c.get("witness", {})
    refused = w.get("refused", []) if c.get("kind") == "segment" else [
        (j, r) for j, s in enumerate(w.get("segments", [])) for r in s.get("refused", [])]
    if refused:
        what = ", ".join(f"branch {r['branch']}" if c.get("kind") == "segment" else f"segment {r[0]} branch {r[1]['branch']}" for r in refused)
        _warnings.warn(f"{what}: admissible, but its rho needs a degree k above max_degree {max_degree}: left out; "
                       f"the certificate's verdict is {c.get('verdict')}", RefusedWarning, stacklevel=2)
    return c


def verify(certificate: Union[Json, PathLike, bytes], trust: Optional[PathLike] = None) -> Json:
    """The checker (the program rmdf-verify) on a certificate (dict, or its file): a dict with
    "status" ("valid", "invalid" or "cannot-verify"), "valid", "kind", "verdict", "failures"
    (each naming its field), "checked", "annotations" (recorded, checked for consistency),
    "undecidable" (why it cannot verify) and "signer".
    trust: accept only a certificate signed by the Ed25519 public key of this PEM file."""
    if isinstance(certificate, dict):
        text = _certificate_text(certificate)
    else:
        text = _text(certificate, "certificate")
    return _json.loads(_rmdf.verify(text, _path(trust, "trust") if trust is not None else ""))


def audit(data: Data, curve: Data, tolerance: Optional[float] = None, exact_seconds: Optional[float] = None) -> Json:
    """Certified verdicts on a curve computed elsewhere (``rmdf audit``)."""
    o = _options(None, None, tolerance, None, None, None, exact_seconds)
    return _json.loads(_rmdf.audit(_text(data, "data"), _text(curve, "curve"), o))


def audit_track(track: Union[PathLike, bytes, bytearray], format: Optional[str] = None, half_fov: float = 0.4, camera: Optional[str] = None,
                target: Sequence[float] = (0.0, 0.0, 0.0), target_node: Optional[str] = None) -> Json:
    """The roll of a camera track beyond the rotation-minimizing minimum (``rmdf audit-track``).
    track: a file name (.gltf with embedded or separate buffers, .glb, .csv, .json) or bytes
    (then give format).  camera: the camera's name in a glTF file with several.  target: the
    point the camera images (x, y, z), the origin unless given; target_node: in a glTF file, the
    node whose position at each sample is the target instead."""
    if isinstance(target, (str, bytes)):
        raise InputError(f"target: expected three numbers (x, y, z), got the text {target!r}", "target")
    try:
        target = tuple(_number(c, "target") for c in target)
    except TypeError:
        raise InputError(f"target: expected three numbers (x, y, z), got {type(target).__name__}", "target") from None
    if len(target) != 3:
        raise InputError(f"target: expected three numbers (x, y, z), got {len(target)}", "target")
    camera_given, target_node_given = camera is not None, target_node is not None
    format, camera, target_node = _string(format, "format", True), _string(camera, "camera", True), _string(target_node, "target_node", True)
    for name, v, given in (("camera", camera, camera_given), ("target_node", target_node, target_node_given)):
        if given and not v:
            raise InputError(f"{name}: an empty name (None: the file's one camera, the origin as target)", name)
    half_fov = _number(half_fov, "half_fov")
    if isinstance(track, (bytes, bytearray)):
        return _rmdf.audit_track_bytes(bytes(track), format or "gltf", half_fov, camera, target, target_node)
    return _rmdf.audit_track_file(_path(track, "track"), format, half_fov, camera, target, target_node)


def export(data: Data, path: Optional[PathLike] = None, format: str = "gltf", fps: float = 30, duration: float = 5, by: str = "keys",
           up: str = "z", tolerance: Optional[float] = None, max_degree: Optional[int] = None, parametrization: Optional[str] = None) -> bytes:
    """The camera motion of a spline or segment as glTF 2.0 (.gltf, buffer embedded), .glb or CSV
    keys (``rmdf export``).  ``by="keys"``: each node at its ``"time"`` (else spaced by chord length
    over ``duration``), the velocity continuous at every key; ``"t"``, ``"arclength"``: uniform over
    ``duration``.  glTF and GLB are +Y up (``up="z"`` converts +Z-up input).  Returns the bytes; with
    path, also writes them there."""
    format, by, up = _string(format, "format"), _string(by, "by"), _string(up, "up")
    if path is not None:
        _path(path, "path")  # (refused before the work)
        # (an output over the input replaced it, where rmdf export refuses: the nineteenth red team's P3)
        if isinstance(data, (str, _os.PathLike)) and not (isinstance(data, str) and data.lstrip().startswith("{")):
            try:
                same = _os.path.exists(path) and _os.path.samefile(_os.fspath(data), path)
            except OSError:
                same = False
            if same:
                raise InputError(f"path: {_os.fspath(path)!r} is the input file: the export would replace it", "path")
    if by not in ("keys", "t", "arclength"):
        raise InputError("by: must be keys, t or arclength", "by")
    if up not in ("z", "y"):
        raise InputError("up: must be z or y", "up")
    o = _options(None, None, tolerance, max_degree, parametrization)
    out = _rmdf.export(_text(data, "data"), o, format, _number(fps, "fps"), _number(duration, "duration"), by, up, _warn)
    if path is not None:
        _write(path, out)
    return out


def _write(path, data):
    """Writes bytes or text to path whole or not at all: a regular file through a temporary beside it
    (flushed, synced, renamed into place), a device or a pipe in place (never replaced by a rename); a
    WriteError naming the path and the cause when that fails."""
    p = _path(path, "path")
    payload = data if isinstance(data, (bytes, bytearray)) else data.encode("utf-8")
    try:
        special = _os.path.exists(p) and not _os.path.isfile(p)
    except (OSError, ValueError):
        special = False
    tmp = None
    try:
        if special:
            with open(p, "wb") as f:
                f.write(payload)
            return
        d = _os.path.dirname(p) or "."
        fd, tmp = _tempfile.mkstemp(prefix=_os.path.basename(p) + ".tmp-", dir=d)
        # (mkstemp makes the file 0600; a file written with open() gets 0666 less the umask, as the command's do)
        umask = _os.umask(0)
        _os.umask(umask)
        _os.fchmod(fd, 0o666 & ~umask)
        with _os.fdopen(fd, "wb") as f:
            f.write(payload)
            f.flush()
            _os.fsync(f.fileno())
        _os.replace(tmp, p)
        tmp = None
    except OSError as e:
        raise WriteError(f"{p}: cannot be written: {e.strerror}", p, e.strerror) from None
    finally:
        if tmp is not None:
            try:
                _os.remove(tmp)
            except OSError:
                pass


def report(certificate: Union[Json, PathLike], path: PathLike, format: Optional[str] = None) -> str:
    """Writes the report of a certificate (a dict, or its file) to path: HTML or Markdown
    (``rmdf certify --html / --md``), as format says ("html" or "md") or else as path ends
    (.html or .htm, .md; any other name is an InputError naming "path": give format).  A Markdown
    report's figures are SVG files beside it (PATH less its extension, then ".figure-1a.svg", ...; inline SVG
    when path is a device or a pipe).  Returns the report's text."""
    name = _path(path, "path")
    ext = _os.path.splitext(name)[1].lower()
    if format is None:
        if ext not in (".html", ".htm", ".md"):
            raise InputError(f"path: {name!r} ends in neither .html nor .md: give format=\"html\" or \"md\"", "path")
        format = "md" if ext == ".md" else "html"
    if format not in ("html", "md"):
        raise InputError(f"format: {format!r}: expected \"html\" or \"md\"", "format")
    if isinstance(certificate, dict):
        text = _certificate_text(certificate)
    else:
        text = _text(certificate, "certificate")
    special = _os.path.exists(name) and not _os.path.isfile(name)
    if format == "md" and not special:
        # the figures as SVG files beside it, PATH less its extension + ".figure-1a.svg", ... (as rmdf certify --md writes them)
        out, figures = _rmdf.markdown_report_files(text, _rmdf.figure_stem(name))
        for figure, svg in figures:
            _write(figure, svg)
    else:
        out = _rmdf.report(text, format == "md")
    _write(path, out)
    return out


def spline(data: Data, tolerance: Optional[float] = None, max_degree: Optional[int] = None, parametrization: Optional[str] = None) -> Json:
    """Every segment of a G1 spline, the interpolant chosen and why (``rmdf spline``)."""
    o = _options(None, None, tolerance, max_degree, parametrization)
    return _json.loads(_rmdf.spline(_text(data, "data"), o, _warn))

# (the typing names served the annotations above; they are not the module's: dir(rmdf) lists its own)
del Any, Dict, List, Optional, Sequence, Union
