#!/usr/bin/env python3
"""The documentation is true: what README.md and docs/*.md name exists, and their snippets run.

  - every repository path they name (in backticks, in Markdown links, and the paths of their shell
    blocks) exists: `build/...` in the build directory, `<id>`-style placeholders and globs match at
    least one file, `a_{x,y}.json` every alternative; a bare file name of source code (`emit.cpp`)
    names some file of the tree;
  - every `rmdf <command>` (in backticks and code blocks) is a subcommand of `rmdf --help`;
  - every header `rmdf/<layer>/x.hpp` (an `#include` or in backticks) is under some */include/;
  - every CMake target `rmdf::x` is one the installed package exports (cmake/install.cmake), every
    `RMDF_*` name occurs in a file of the tree, every "test `name`" is a ctest test;
  - every link to a Markdown file and its #anchor resolves;
  - the README's exit-code table lists the codes of cli/include/rmdf/cli/exit_codes.hpp, the README states
    the trusted base as "<N> lines in <M> files", and the generated blocks keep their markers;
  - unless --static: the README's C++ program ("As a library") is built against an installed prefix
    (`cmake --install BUILD --prefix WORK/prefix`) with its own CMake lines (find_package(rmdf)) and with its
    own pkg-config command line, and both builds run and print what the snippet's last comment says; every
    ```python block of README.md and docs/*.md runs (PYTHONPATH: the build's module) in a scratch folder
    that holds the examples.
Before all that it checks itself: deliberately wrong names in a made-up page must each be reported.

usage: check_docs.py SOURCE_DIR BUILD_DIR WORK_DIR RMDF [--static]     (exit 1 on any failure)
"""
import glob
import os
import re
import shutil
import subprocess
import sys

SOURCE_EXT = (".cpp", ".hpp", ".py", ".sh", ".cmake", ".in", ".json", ".md", ".toml", ".txt", ".js",
              ".html", ".png", ".sbatch")
# folders the documentation names that a build, an install or a run makes, not the repository
MADE = ("P/", "out/", "app/", "lib/", "env/", "camp/", "build-asan", "build-fuzz", "build-pip", "tools/gltf",
        "/", "$", "~")
# bare file names the documentation uses for what a reader writes (the README's consumer) or a run makes
MADE_NAMES = {"app.cpp"}
PATH = re.compile(r"^[A-Za-z0-9_.{},<>*/+-]+$")
HEADER = re.compile(r"\brmdf/[a-z_]+/[A-Za-z0-9_]+\.hpp\b")
INCLUDE = re.compile(r'#\s*include\s+"([^"]+)"')
TARGET = re.compile(r"\brmdf::([a-z_]+)\b(?!::|\()")
OPTION = re.compile(r"\bRMDF_[A-Z0-9_]+\b")
TEST_NAME = re.compile(r"\btests? `([a-z0-9_]+)`")
LINK = re.compile(r"\]\(([^)\s]+)\)")


def blocks(text):
    """(language, body) of each fenced block, and the text outside them."""
    out, prose, lang, body = [], [], None, []
    for line in text.split("\n"):
        m = re.match(r"^\s*```\s*([A-Za-z0-9+-]*)\s*$", line)
        if m and lang is None:
            lang, body = m.group(1) or "text", []
        elif m and lang is not None and not m.group(1):
            out.append((lang, "\n".join(body)))
            lang = None
        elif lang is not None:
            body.append(line)
        else:
            prose.append(line)
    return out, "\n".join(prose)


def spans(prose):
    return re.findall(r"`([^`\n]+)`", prose)


def expand(path):
    m = re.search(r"\{([^{}]*)\}", path)
    if not m:
        return [path]
    return [q for alt in m.group(1).split(",") for q in expand(path[:m.start()] + alt + path[m.end():])]


class Checker:
    def __init__(self, src, build, rmdf):
        self.src, self.build = src, build
        self.failures = []
        helptext = subprocess.run([rmdf, "--help"], capture_output=True, text=True).stdout
        sub = helptext[helptext.index("Subcommands:"):]
        self.commands = set(re.findall(r"^  ([a-z][a-z0-9-]*)\s", sub, re.M))
        install = open(os.path.join(src, "cmake", "install.cmake")).read()
        self.targets = set(re.search(r"set\(RMDF_LAYERS ([a-z_ ]+)\)", install).group(1).split())
        self.headers = {os.path.relpath(h, d) for d in glob.glob(os.path.join(src, "*", "include"))
                        for h in glob.glob(os.path.join(d, "rmdf", "*", "*.hpp"))}
        files = subprocess.run(["git", "-C", src, "ls-files"], capture_output=True, text=True).stdout.split()
        files += [os.path.relpath(os.path.join(r, f), src) for r, _, fs in os.walk(src)
                  if not os.path.relpath(r, src).startswith(("build", ".git", "out", "tools")) for f in fs]
        self.files = set(files)
        self.basenames = {os.path.basename(f) for f in self.files}
        corpus = []
        for f in self.files:
            if f.endswith((".md",)) and (f == "README.md" or f.startswith("docs/")) or f.startswith("tests/docs/"):
                continue
            if f.endswith(SOURCE_EXT + (".txt",)) or "CMakeLists" in f or f.startswith(".ci/"):
                try:
                    corpus.append(open(os.path.join(src, f), encoding="utf-8", errors="replace").read())
                except OSError:
                    pass
        self.corpus = "\n".join(corpus)
        ctest = subprocess.run(["ctest", "--test-dir", build, "-N"], capture_output=True, text=True).stdout
        self.tests = set(re.findall(r"Test\s+#\d+: (\S+)", ctest))
        self.anchors = {}

    def fail(self, where, what):
        self.failures.append(f"{where}: {what}")

    def path_exists(self, p):
        p = p.rstrip("/").rstrip(".,;:")
        if p.startswith("./"):
            p = p[2:]
        root = self.src
        if p == "build" or p.startswith("build/"):
            root, p = self.build, p[len("build/"):] if p.startswith("build/") else ""
        for q in expand(p):
            q = re.sub(r"<[^<>]*>", "*", q)
            if not glob.glob(os.path.join(root, q)):
                return False
        return True

    def check_path(self, where, token, strict):
        token = token.strip().rstrip(".,;:")
        if not token or not PATH.match(token) or token.startswith(("-", "rmdf/", "rmdf::", "http")):
            return
        if token.startswith(MADE) or token in MADE_NAMES or token in ("+", "-", "/", "..."):
            return
        if "/" in token:
            if not re.search(r"[A-Za-z]", token) or token.count("/") == 1 and re.match(r"^[A-Za-z0-9]+/[A-Za-z0-9]+$", token) and not strict:
                # (a ratio such as p/q, or a pair such as mpfr/interval: only a known top folder makes it a path)
                if token.split("/")[0] not in {f.split("/")[0] for f in self.files} and not token.startswith("build/"):
                    return
            if not self.path_exists(token):
                self.fail(where, f"names `{token}`, which does not exist")
        elif token.endswith((".cpp", ".hpp", ".py", ".sh")):
            if token not in self.basenames and not self.path_exists(token):
                self.fail(where, f"names the file `{token}`, which is nowhere in the tree")

    def heading_anchors(self, path):
        if path not in self.anchors:
            try:
                text = open(path, encoding="utf-8").read()
            except OSError:
                return None
            self.anchors[path] = self.slugs(blocks(text)[1])
        return self.anchors[path]

    @staticmethod
    def slugs(prose):
        """GitHub's anchors of the headings: lower case, punctuation dropped, spaces as '-'."""
        return {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-") for h in re.findall(r"^#+\s+(.*)$", prose, re.M)}

    def check_page(self, name, text, base):
        code, prose = blocks(text)
        for s in spans(prose):
            where = f"{name}: `{s}`"
            for tok in re.split(r"\s+", s):
                self.check_path(name, tok.strip("()[],;"), strict=False)
            # (a span that starts with the command names one; in a message such as `... lets rmdf choose it` it is a word)
            self.check_names(where, s, commands=bool(re.match(r"^(\S*/)?rmdf ", s)))
        for lang, body in code:
            for line in body.split("\n"):
                if lang in ("sh", "bash", "console"):
                    for tok in re.split(r"\s+", line.split("#")[0]):
                        tok = tok.strip("'\"()")
                        if re.match(r"^(build|examples|scripts|tests|docs|fuzz|bench|blender|python|cmake|reports)/", tok):
                            self.check_path(name, tok, strict=True)
                    self.check_names(f"{name}: {line.strip()[:60]}", line.split("#")[0])
                if lang in ("cpp", "c++"):
                    for inc in INCLUDE.findall(line):
                        if inc.startswith("rmdf/") and inc not in self.headers:
                            self.fail(name, f'#include "{inc}": no such header under */include/')
                if lang == "cmake":
                    self.check_names(f"{name}: {line.strip()[:60]}", line)
        for m in TARGET.finditer(prose):
            if m.group(1) not in self.targets:
                self.fail(name, f"names the CMake target rmdf::{m.group(1)}, which the package does not export")
        for m in OPTION.finditer(text):
            if m.group(0) not in self.corpus:
                self.fail(name, f"names {m.group(0)}, which no file of the tree uses")
        for m in TEST_NAME.finditer(prose):
            if m.group(1) not in self.tests:
                self.fail(name, f"names the test `{m.group(1)}`, which ctest does not list")
        for m in LINK.finditer(prose):
            target = m.group(1)
            if target.startswith(("http://", "https://", "mailto:")):
                continue
            file, _, anchor = target.partition("#")
            path = os.path.normpath(os.path.join(base, file)) if file else None
            if path and not os.path.exists(path):
                self.fail(name, f"links to {target}, which does not exist")
            elif anchor and not path and anchor not in self.slugs(prose):
                self.fail(name, f"links to {target}: no heading with that anchor")
            elif anchor and path and path.endswith(".md") and anchor not in (self.heading_anchors(path) or set()):
                self.fail(name, f"links to {target}: no heading with that anchor")

    def check_names(self, where, text, commands=True):
        toks = text.split() if commands else []
        for i, tok in enumerate(toks[:-1]):
            tok = tok.strip("`(")  # (a quoted "rmdf camera" is a name, not a command)
            nxt = toks[i + 1].strip("`'\"),;:")
            if (tok == "rmdf" or tok.endswith("/rmdf")) and "=" not in tok and re.match(r"^[a-z][a-z0-9-]*$", nxt):
                if nxt not in self.commands:
                    self.fail(where, f"`rmdf {nxt}` is not a subcommand of rmdf (rmdf --help: {' '.join(sorted(self.commands))})")
        for h in HEADER.findall(text):
            if h not in self.headers:
                self.fail(where, f"names the header {h}, which is under no */include/")
        for m in TARGET.finditer(text):
            if m.group(1) not in self.targets:
                self.fail(where, f"names the CMake target rmdf::{m.group(1)}, which the package does not export")


def self_test(src, build, rmdf):
    """Wrong names in a made-up page: each must be reported, else the checks could not tell."""
    c = Checker(src, build, rmdf)
    page = ("# t\n\n## Real heading\n\nSee `examples/no_such_orbit.json`, `scripts/quickstart.sh`, `rmdf frobnicate FILE`,\n"
            "`rmdf/api/no_such.hpp`, `rmdf::no_such_layer`, `RMDF_NO_SUCH_OPTION`, the test `no_such_test`,\n"
            "`no_such_file.cpp`, `docs/no_such_{a,b}.md`, [x](no_such.md), [y](#real-heading), [z](#no-heading).\n\n"
            "```sh\nbuild/rmdf construct examples/also_missing.json\nbuild/rmdf spline examples/orbit_free.json\n```\n\n"
            '```cpp\n#include "rmdf/nope/nope.hpp"\n#include "rmdf/api/api.hpp"\n```\n')
    c.check_page("self-test.md", page, os.path.join(src, "docs"))
    wanted = ["no_such_orbit.json", "frobnicate", "rmdf/api/no_such.hpp", "rmdf::no_such_layer", "RMDF_NO_SUCH_OPTION",
              "no_such_test", "no_such_file.cpp", "no_such_{a,b}", "no_such.md", "#no-heading", "also_missing.json",
              "rmdf/nope/nope.hpp"]
    unwanted = ["quickstart.sh", "orbit_free.json", "rmdf/api/api.hpp", "#real-heading", "`rmdf construct`", "`rmdf spline`"]
    text = "\n".join(c.failures)
    bad = [f"self-test: a wrong name was not reported: {w}" for w in wanted if w not in text]
    bad += [f"self-test: a right name was reported: {u}" for u in unwanted if u in text]
    return bad


def run_snippets(src, build, work, readme):
    failures = []
    code, _ = blocks(readme)
    cpp = [b for lang, b in code if lang in ("cpp", "c++")]
    cmake = [b for lang, b in code if lang == "cmake"]
    pc = re.search(r"`(c\+\+ [^`]*pkg-config[^`]*)`", readme)
    if len(cpp) != 1 or len(cmake) != 1 or not pc:
        return [f"README: expected one C++ program, one CMake block and one pkg-config command line "
                f"(found {len(cpp)}, {len(cmake)}, {1 if pc else 0})"]
    # what the program prints is the snippet's last comment that reads like its output ("// k = 3, proved, valid")
    said = [w for w in re.findall(r"//\s*(.+?)\s*$", cpp[0], re.M) if re.match(r"^k = ", w)]
    expected = said[-1] if said else None
    if not expected:
        failures.append("README: the C++ program has no comment saying what it prints (// k = ...)")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    prefix = os.path.join(work, "prefix")
    run = os.path.join(work, "run")
    os.makedirs(run)
    os.symlink(os.path.join(src, "examples"), os.path.join(run, "examples"))

    def sh(cmd, cwd, env=None, what=""):
        r = subprocess.run(cmd, cwd=cwd, env=env, shell=isinstance(cmd, str), capture_output=True, text=True, timeout=900)
        if r.returncode != 0:
            failures.append(f"{what}: exit {r.returncode}: {(r.stdout + r.stderr).strip()[-1500:]}")
        return r

    r = sh(["cmake", "--install", build, "--prefix", prefix], work, what="cmake --install")
    if r.returncode != 0:
        return failures
    app = os.path.join(work, "app")
    os.makedirs(app)
    open(os.path.join(app, "app.cpp"), "w").write(cpp[0] + "\n")
    open(os.path.join(app, "CMakeLists.txt"), "w").write(cmake[0] + "\n")  # (the README's whole file, as a user copies it)
    r = sh(["cmake", "-S", app, "-B", os.path.join(app, "build"), "-DCMAKE_PREFIX_PATH=" + prefix,
            "-DCMAKE_BUILD_TYPE=Release"], work, what="the README's CMake lines: configure")
    if r.returncode == 0:
        r = sh(["cmake", "--build", os.path.join(app, "build")], work, what="the README's CMake lines: build")
    binaries = [("find_package(rmdf)", os.path.join(app, "build", "app"))] if r.returncode == 0 else []
    env = dict(os.environ, PKG_CONFIG_PATH=os.path.join(prefix, "lib", "pkgconfig"))
    line = re.sub(r"\s-o\s+\S+", "", pc.group(1))  # (its own output name replaced by ours)
    r = sh(line + " -o app-pc", app, env=env, what=f"the README's pkg-config line ({pc.group(1)})")
    if r.returncode == 0:
        binaries.append(("pkg-config", os.path.join(app, "app-pc")))
    for how, exe in binaries:
        r = sh([exe], run, what=f"the README's C++ program built with {how}")
        if r.returncode == 0 and expected and r.stdout.strip() != expected:
            failures.append(f"the README's C++ program built with {how} printed {r.stdout.strip()!r}; its comment says {expected!r}")
        elif r.returncode == 0:
            print(f"ok   the README's C++ program, built with {how} against {prefix}: {r.stdout.strip()}")
    return failures


def run_python(pages, build, work, python):
    failures = []
    # the build's module first (as the README says: PYTHONPATH=build/python), then what the caller gave, made absolute
    given = [os.path.abspath(p) for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([os.path.join(build, "python")] + given))
    run = os.path.join(work, "python")
    shutil.rmtree(run, ignore_errors=True)
    os.makedirs(run)
    src = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    os.symlink(os.path.join(src, "examples"), os.path.join(run, "examples"))
    os.makedirs(os.path.join(run, "out"))  # (the README's snippets write into out/, which the quick start makes)
    n = 0
    for name, text in pages:
        for i, (lang, body) in enumerate(b for b in blocks(text)[0] if b[0] == "python"):
            n += 1
            r = subprocess.run([python, "-c", body], cwd=run, env=env, capture_output=True, text=True, timeout=600)
            if r.returncode != 0:
                failures.append(f"{name}: python block {i + 1} fails: {r.stderr.strip()[-1500:]}")
            else:
                print(f"ok   {name}: python block {i + 1} runs")
    if n == 0:
        failures.append("no ```python block in README.md or docs/*.md")
    return failures


def main(argv):
    static = "--static" in argv
    argv = [a for a in argv if a != "--static"]
    src, build, work, rmdf = [os.path.abspath(a) for a in argv[1:5]]
    failures = self_test(src, build, rmdf)
    c = Checker(src, build, rmdf)
    pages = [("README.md", open(os.path.join(src, "README.md"), encoding="utf-8").read())]
    for p in sorted(glob.glob(os.path.join(src, "docs", "*.md"))):
        pages.append(("docs/" + os.path.basename(p), open(p, encoding="utf-8").read()))
    for name, text in pages:
        c.check_page(name, text, os.path.dirname(os.path.join(src, name)))
    failures += c.failures
    readme = pages[0][1]
    everything = "\n".join(t for _, t in pages)
    # the README's exit-code table: every code of the command (tests/bad_input.py reads the same table)
    hpp = open(os.path.join(src, "cli", "include", "rmdf", "cli", "exit_codes.hpp")).read()
    codes = sorted(int(x) for x in re.findall(r"exit_\w+ = (\d+),", hpp))
    table = readme[readme.index("### Exit codes"):] if "### Exit codes" in readme else ""
    listed = sorted(int(x) for x in re.findall(r"^\| (\d+) \|", table.split("\n\n", 2)[1] if table.count("\n\n") >= 2 else "", re.M))
    if listed != codes:
        failures.append(f"README's exit-code table lists {listed}; exit_codes.hpp defines {codes}")
    if not re.search(r"\d+ lines in \d+ files", readme):
        failures.append('README.md does not state the trusted base as "<N> lines in <M> files" (tests/verify_links.sh)')
    for begin, end in (("<!-- bench:begin -->", "<!-- bench:end -->"), ("<!-- growth:begin -->", "<!-- growth:end -->")):
        if everything.count(begin) != 1 or everything.count(end) != 1:
            failures.append(f"the generated block {begin} ... {end} is not in exactly one page")
    m = re.search(r"^200 scenes \(seed 7;.*?^keyed\+chord: \d+ without a motion", everything, re.M | re.S)
    if not m:
        failures.append("the natural-keys table (scripts/natural_keys.py) is not in one piece in any page")
    if not static:
        failures += run_snippets(src, build, os.path.join(work, "cpp"), readme)
        python = os.environ.get("RMDF_DOCS_PYTHON", sys.executable)
        failures += run_python(pages, build, work, python)
    n_pages = len(pages)
    for f in failures:
        print("FAIL " + f)
    print(f"{n_pages} pages checked ({'names only' if static else 'names, the C++ program and the Python snippets'}): "
          f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
