#!/usr/bin/env python3
"""The folders are the layers: every include of a project header goes downward.

Each library layer is a folder with its headers in <layer>/include/rmdf/<layer>/, included as
"rmdf/<layer>/x.hpp".  A file may include headers of its own layer and of the layers below it
in ORDER, never above; a quoted include that is not "rmdf/<layer>/..." must name a file of the
same folder (a private header).  The front ends above every layer (python, fuzz, bench, tests)
may include any layer.  Prints each violation; exit 1 if there is one.

usage: layers.py SOURCE_DIR
"""
import os
import re
import sys

ORDER = ["platform", "numeric", "input", "exact", "verify", "exact_core", "proofs", "io", "reports", "campaign", "api", "cli"]
FRONT_ENDS = ["python", "fuzz", "bench", "tests"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def main(src):
    bad, seen = [], 0
    for top in ORDER + FRONT_ENDS:
        for root, _, files in os.walk(os.path.join(src, top)):
            for name in files:
                if not name.endswith((".cpp", ".hpp", ".h")):
                    continue
                path = os.path.join(root, name)
                rel = os.path.relpath(path, src)
                text = open(path, encoding="utf-8").read()
                for inc in INCLUDE.findall(text):
                    seen += 1
                    m = re.match(r"rmdf/([a-z_]+)/[A-Za-z0-9_]+\.hpp$", inc)
                    if m:
                        layer = m.group(1)
                        if layer not in ORDER:
                            bad.append(f"{rel}: includes \"{inc}\": no such layer")
                        elif not os.path.exists(os.path.join(src, layer, "include", inc)):
                            bad.append(f"{rel}: includes \"{inc}\": no such header")
                        elif top in ORDER and ORDER.index(layer) > ORDER.index(top):
                            bad.append(f"{rel}: includes \"{inc}\": {layer} is above {top} ({' < '.join(ORDER)})")
                    elif not os.path.exists(os.path.join(root, inc)):
                        bad.append(f"{rel}: includes \"{inc}\": neither rmdf/<layer>/x.hpp nor a file beside it")
    for b in bad:
        print("FAIL", b)
    print(f"{seen} includes checked against the order {' < '.join(ORDER)}: {len(bad)} violations")
    return 1 if bad or seen == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
