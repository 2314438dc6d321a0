#!/usr/bin/env bash
# `pip install --no-build-isolation .` into a fresh virtual environment made with
# --system-site-packages (Debian's numpy): the module imports from the environment, not the source
# tree, and works.  usage: pip_venv.sh SOURCE_DIR BUILD_DIR WORK_DIR PYTHON
set -euo pipefail
src=$1 build=$2 work=$3 py=${4:-/usr/bin/python3}
rm -rf "$work" && mkdir -p "$work"
"$py" -m venv --system-site-packages "$work/env"
# (the developer's configured build directory is reused: the extension is built as it is)
RMDF_BUILD_DIR="$build" "$work/env/bin/pip" install --no-build-isolation --no-deps --no-index -q "$src" > "$work/pip.log" 2>&1 || { cat "$work/pip.log"; exit 1; }
cd "$work"
"$work/env/bin/python" - "$src" <<'PY'
import os, sys
import rmdf
assert os.path.realpath(rmdf.__file__).startswith(os.path.realpath(sys.prefix)), rmdf.__file__
ex1 = os.path.join(sys.argv[1], "examples", "example1.json")
assert rmdf.construct(ex1)["solutions"][0]["k"] == 3
assert rmdf.sample(ex1, 5)[0]["position"].shape == (5, 3)
assert rmdf.certify(ex1)["verdict"] == "proved"
print("pip install: ok,", rmdf.__file__, rmdf.version())
PY
"$work/env/bin/pip" show rmdf | grep -E "^(Name|Version|Requires):"
