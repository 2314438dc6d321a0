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


# The budgets of the checker (and of the certifier's exact stage), read from the headers that define
# them: (file, constant, what it bounds).  Past any of them the answer is "cannot verify" (exit 10) or a
# rejection naming the field, within seconds and far below 1 GB (tests/verify/test_resources.cpp measures it).
BUDGETS = [
    ("verify/include/rmdf/verify/json.hpp", "max_bytes", "bytes of a certificate"),
    ("verify/include/rmdf/verify/json.hpp", "max_depth", "nesting of JSON values"),
    ("verify/include/rmdf/verify/json.hpp", "max_string", "bytes of one string"),
    ("verify/include/rmdf/verify/json.hpp", "max_members", "members of one object"),
    ("verify/include/rmdf/verify/json.hpp", "max_values", "JSON values in a certificate"),
    ("verify/reader.hpp", "max_witness_bits", "bits of one rational of a witness"),
    ("verify/include/rmdf/verify/format.hpp", "max_spline_witness_bytes", "bytes of numbers in a spline's witness curves, all segments"),
    ("verify/include/rmdf/verify/format.hpp", "max_degree_digits", "digits of a degree k of rho"),
    ("verify/include/rmdf/verify/audit_curve.hpp", "max_number_bits", "bits of one number of an audited curve (numerator and denominator)"),
    ("verify/include/rmdf/verify/audit_curve.hpp", "max_integer_bits",
     "bits of an audited curve's A, W and rotation as integers over one denominator each, in all"),
    ("verify/include/rmdf/verify/audit_curve.hpp", "max_total_bits",
     "bits of all the numbers of an audited curve's A, W and rotation (numerators and denominators), in all"),
    ("verify/include/rmdf/verify/data_facts.hpp", "max_moebius_log2", "|log2 a^2| of the Moebius factor an audit compares under (past it: matches-interpolant undecided)"),
    ("verify/include/rmdf/verify/data_facts.hpp", "max_rho_elevation_degree", "degree to which an audited rho of another degree and the interpolant's are elevated to be compared (past it: undecided)"),
    ("verify/include/rmdf/verify/data_facts.hpp", "max_rho_elevation_work", "(n + 1)(m + 1) of the elevation of an audited rho from degree m to n"),
    ("input/include/rmdf/input/expr.hpp", "max_length", "characters of one input expression"),
    ("input/include/rmdf/input/expr.hpp", "max_depth", "nesting of an input expression"),
    ("input/include/rmdf/input/expr.hpp", "max_digits", "digits of one input number"),
    ("input/include/rmdf/input/expr.hpp", "max_exponent", "decimal exponent of one input number, in absolute value"),
    ("input/include/rmdf/input/exact_input.hpp", "max_rational_bits", "bits of an input value formed exactly (a rational expression)"),
    ("exact/include/rmdf/exact/precision.hpp", "filter", "decimal digits of the enclosures tried before exact arithmetic"),
    ("exact/include/rmdf/exact/precision.hpp", "deep", "decimal digits tried after the filter, before the exact tower (a nonzero sign far below its operands)"),
    ("exact/include/rmdf/exact/precision.hpp", "max_digits", "decimal digits of any enclosure (a floor or a sign among large operands)"),
    ("exact/include/rmdf/exact/polynomial.hpp", "max_exact_bits", "bits of one coefficient of a Sturm sequence (positivity on [0, 1])"),
    ("exact/include/rmdf/exact/polynomial.hpp", "max_subdivision_depth", "depth of the subdivision of a Bernstein form past the Sturm bound"),
    ("exact/include/rmdf/exact/polynomial.hpp", "max_subdivision_bits", "bits of one coefficient of that subdivision"),
    ("exact/include/rmdf/exact/polynomial.hpp", "max_subdivision_work", "work of that subdivision, in word operations (about 0.1 s)"),
    ("exact/include/rmdf/exact/quadratic_tower.hpp", "max_generators", "distinct square roots in the exact tower"),
    ("exact/include/rmdf/exact/quadratic_tower.hpp", "max_terms", "terms of one number of the tower"),
    ("exact/include/rmdf/exact/quadratic_tower.hpp", "max_work", "work of one tower, in limb products (a product, a sum, a copy of a term; measured 0.3-0.7 s)"),
    ("exact/include/rmdf/exact/quadratic_tower.hpp", "max_run_work", "work of all the towers of one run (a segment's certification; a certificate's check, each spline segment apart), in limb products"),
    ("exact/include/rmdf/exact/quadratic_tower.hpp", "max_certifier_run_work", "the same for a segment's certification: the checker's and half again, its first try (one tower of the whole expressions) capped at that half"),
    ("exact/include/rmdf/exact/quadratic_tower.hpp", "max_coefficient_limbs", "64-bit limbs of one coefficient of the tower"),
    ("exact/include/rmdf/exact/quadratic_tower.hpp", "max_number_limbs", "64-bit limbs of one number of the tower"),
    ("platform/include/rmdf/platform/child_process.hpp", "child_address_space", "bytes of address space of the certifier's CORE stage (a child process; not the checker's)"),
]


def budget_value(src, path, name):
    text = open(os.path.join(src, path), encoding="utf-8").read()
    m = re.search(r"\b" + re.escape(name) + r"(?:\[\])?\s*=\s*([^;]+);", text)
    if not m:
        raise SystemExit(f"{path}: no constant {name}")
    v = " ".join(m.group(1).split())
    shift = re.fullmatch(r"(?:std::size_t\((\d+)\)|(\d+)(?:ull|u)?) << (\d+)", v)
    if shift:
        base = int(shift.group(1) or shift.group(2))
        return f"{base << int(shift.group(3)):,}"
    return v.replace("std::size_t(", "(")


def main():
    args = [a for a in sys.argv[1:] if a != "--markdown"]
    if len(args) != 2 or any(a in ("-h", "--help") for a in sys.argv[1:]):
        print("usage: trusted_base.py BUILD_DIR SOURCE_DIR [--markdown]  (e.g. python3 scripts/trusted_base.py build . --markdown)",
              file=sys.stderr if len(args) != 2 else sys.stdout)
        sys.exit(0 if any(a in ("-h", "--help") for a in sys.argv[1:]) else 2)
    build, src = args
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
        print("# The checker's trusted base\n\nThe source files whose code rmdf-verify links (read from its link map), and the "
              "budgets that bound its work.\n")
        print("| lines | file |\n| ---: | --- |")
        for n, f in rows:
            print(f"| {n} | `{f}` |")
        print(f"| **{total}** | {len(rows)} files |")
        print("\nSystem libraries: " + ", ".join(f"`{l}`" for l in libs) + "."
              + (" (`libtcmalloc_minimal` is gperftools' allocator, which GMP, MPFR and MPFI allocate through: "
                 "CMake's RMDF_TCMALLOC, off under the sanitizers.)" if any("tcmalloc" in l for l in libs) else ""))
        print("\n## Budgets\n\nWhat bounds the checker's time and memory whatever the certificate (and the certifier's exact stage "
              "whatever the input), read from the headers that define it. Past one of them the answer is a rejection naming the "
              "field, or *cannot verify* (exit 10), within seconds and below 1 GB (`tests/verify/test_resources.cpp` runs hostile inputs "
              "under 5 s of CPU and 1 GB). The certifier's CORE stage has a time budget of its own, `--exact-seconds` (3 s in all, "
              "counted from the start of a segment's certification).\n")
        print("| bound | value | where |\n| --- | ---: | --- |")
        for path, name, what in BUDGETS:
            cell = what.replace("|", "\\|")  # (|log2 a^2| in a cell would split its row)
            print(f"| {cell} | {budget_value(src, path, name)} | `{os.path.basename(path)}`: `{name}` |")
    else:
        for n, f in rows:
            print(f"{n:7d} {f}")
        print(f"{total:7d} in {len(rows)} files")
        print("libraries: " + " ".join(libs))


if __name__ == "__main__":
    main()
