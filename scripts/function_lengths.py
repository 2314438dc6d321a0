#!/usr/bin/env python3
"""Lists C++ function bodies longer than a limit (default 150 lines), and classes longer than
another (default 300 lines: a class or struct definition, from its head to its closing brace).

A small, dependency-free scanner: comments, string and character literals are
blanked out, then every top-level brace block that follows a parameter list
`) ... {` (a function or lambda at namespace/class scope, not a struct, class,
namespace, enum or initializer) is measured from the line of its signature to
its closing brace.  Used by the test `no_function_over_150_lines_no_class_over_300`.

usage: function_lengths.py [--limit N] [--class-limit M] DIR_OR_FILE...   (exit 1 if any is longer)
"""
import os
import re
import sys


def strip(src):
    out, i, n = [], 0, len(src)
    while i < n:
        c = src[i]
        if src.startswith("//", i):
            j = src.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i)); i = j
        elif src.startswith("/*", i):
            j = src.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", src[i:j])); i = j
        elif src.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', src[i:])
            end = src.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", src[i:j])); i = j
        elif c in "\"'":
            j = i + 1
            while j < n and src[j] != c:
                j += 2 if src[j] == "\\" else 1
            j = min(j + 1, n)
            # a digit separator (1'000) is not a literal
            if c == "'" and i > 0 and src[i - 1].isalnum() and j - i > 3:
                out.append(c); i += 1; continue
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else c); i = j
        else:
            out.append(c); i += 1
    return "".join(out)


def functions(path):
    src = strip(open(path, encoding="utf-8", errors="replace").read())
    line_of = []
    ln = 1
    for ch in src:
        line_of.append(ln)
        if ch == "\n":
            ln += 1
    stack = []  # (index of '{', is_function, signature line)
    found = []
    for i, ch in enumerate(src):
        if ch == "{":
            head = src[max(0, i - 400):i]
            # the text since the previous ; { or }
            k = max(head.rfind(";"), head.rfind("{"), head.rfind("}"))
            stmt = head[k + 1:]
            s = stmt.strip()
            is_func = bool(re.search(r"\)\s*(const|noexcept|override|final|mutable|->[^{]*|\s)*$", s)) and \
                not re.match(r"^(if|for|while|switch|catch|else|do)\b", s) and \
                not re.search(r"\b(if|for|while|switch|catch)\s*\(", s.split("\n")[-1] if s else "")
            if is_func and any(f[1] == "function" for f in stack):
                is_func = False  # nested blocks (lambdas, local classes) count towards the enclosing function
            cls = None if is_func else re.match(r"^(?:template\s*<[^{]*>\s*)?(?:class|struct)\s+(?:\[\[[^\]]*\]\]\s*)?(\w+)[^;(){]*$", s)
            start = line_of[i - len(head) + k + 1 + (len(stmt) - len(stmt.lstrip()))] if s else line_of[i]
            kind = "function" if is_func else ("class" if cls else "")
            name = (s.split("(")[0].split()[-1] if s.split("(")[0].split() else "?") if is_func else (cls.group(1) if cls else "?")
            stack.append((i, kind, start, name))
        elif ch == "}" and stack:
            j, kind, start, name = stack.pop()
            if kind:
                found.append((start, line_of[i], name, kind))
    return found


def main(argv):
    limit, class_limit = 150, 300
    while len(argv) > 2 and argv[1] in ("--limit", "--class-limit"):
        if argv[1] == "--limit":
            limit = int(argv[2])
        else:
            class_limit = int(argv[2])
        argv = argv[2:]
    paths = []
    for a in argv[1:]:
        if os.path.isdir(a):
            for root, _, files in os.walk(a):
                paths += [os.path.join(root, f) for f in files if f.endswith((".cpp", ".hpp", ".h", ".cc"))]
        else:
            paths.append(a)
    bad = 0
    for p in sorted(paths):
        for start, end, name, kind in functions(p):
            lim = limit if kind == "function" else class_limit
            if end - start + 1 > lim:
                print(f"{p}:{start}: {kind} {name}: {end - start + 1} lines (limit {lim})")
                bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
