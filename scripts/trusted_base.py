#!/usr/bin/env python3
"""The checker's trusted base, as the build made it: the project objects the program rmdf-verify
links (from its link map), the project sources and headers they were compiled from (from the
compiler's dependency files), with their line counts; and the system libraries it loads.

usage: trusted_base.py BUILD_DIR SOURCE_DIR [--markdown]
Prints one line per file ("  lines path"), then the total, and the libraries.  Exit 1 when the map
or a dependency file is missing (the program is not built)."""
import os
import re
import subprocess
import sys


def objects(build):
    """The project archive members the link pulled in, as object file paths."""
    text = open(os.path.join(build, "rmdf-verify.map"), encoding="utf-8", errors="replace").read()
    members = set(re.findall(r"(librmdf_[a-z_]+\.a)\(([^)]+\.o)\)", text))
    out = []
    for archive, member in sorted(members):
        target = archive[3:-2]  # rmdf_verify
        # the object's path under CMakeFiles/<target>.dir/<folder>/<name>.cpp.o (the newest, should an
        # older layout have left one behind)
        found = [os.path.join(root, member) for root, _, files in os.walk(os.path.join(build, "CMakeFiles", target + ".dir")) if member in files]
        if found:
            out.append(max(found, key=os.path.getmtime))
    out.append(os.path.join(build, "CMakeFiles", "rmdf-verify.dir", "verify", "tool", "rmdf-verify.cpp.o"))
    return out


def sources(build, src, objs):
    files = set()
    for o in objs:
        d = o + ".d"
        if not os.path.exists(d):
            raise SystemExit(f"no dependency file {d}: build rmdf-verify first")
        for tok in open(d).read().replace("\\\n", " ").split():
            if tok.endswith(":"):
                continue
            p = os.path.realpath(tok if os.path.isabs(tok) else os.path.join(build, tok))
            if p.startswith(os.path.realpath(src) + os.sep) and not p.startswith(os.path.realpath(build)):
                files.add(os.path.relpath(p, src))
    return sorted(files)


def main():
    build, src = sys.argv[1], sys.argv[2]
    md = "--markdown" in sys.argv
    files = sources(build, src, objects(build))
    total = 0
    rows = []
    for f in files:
        n = sum(1 for _ in open(os.path.join(src, f), encoding="utf-8"))
        total += n
        rows.append((n, f))
    libs = []
    try:
        ldd = subprocess.run(["ldd", os.path.join(build, "rmdf-verify")], capture_output=True, text=True).stdout
        libs = sorted({line.split()[0] for line in ldd.splitlines() if "=>" in line})
    except OSError:
        pass
    if md:
        print("| lines | file |\n| ---: | --- |")
        for n, f in rows:
            print(f"| {n} | `{f}` |")
        print(f"| **{total}** | {len(rows)} files |")
        print("\nSystem libraries: " + ", ".join(f"`{l}`" for l in libs) + ".")
    else:
        for n, f in rows:
            print(f"{n:7d} {f}")
        print(f"{total:7d} in {len(rows)} files")
        print("libraries: " + " ".join(libs))


if __name__ == "__main__":
    main()
