#!/usr/bin/env python3
"""The docs name only what exists: every command-line option (`--name`), scenario key (`key:`) and
file path that README.md or docs/*.md names in backticks, and every local link target.

usage: check_references.py ROOT WPG [--self-test]

Options: `wpg COMMAND --help` lists each command's (the help is made from the declarations);
a span starting with `wpg` or `tools/wpg COMMAND` must use that command's, one starting with a
project script (`tools/test --cluster`, `wpg-view`) an option that script's text contains, one starting with
another program (cmake, ctest, pip, ...) is not checked; a bare `--name` must be some command's
or some script's under tools/. Keys: what the config parser (config/src/*.cpp) reads or accepts.
Paths: relative to the root or the doc, or the end of a file git tracks (or of its configure_file
template NAME.in), or another project's (OTHER_PROJECTS); outputs (build/,
placeholders such as DIR or FILE, data files by bare name) are not checked. --self-test checks
that a doc with a wrong option, key, path and link is refused. Exit 1 listing every problem.
"""
import glob
import os
import re
import subprocess
import sys
import tempfile

COMMANDS = ("plan", "sim", "snapshot", "compare", "report", "sweep", "check", "study")
EXTERNAL = {"cmake", "ctest", "pip", "git", "taskset", "valgrind", "perf", "sbatch", "srun", "ffmpeg", "ffprobe",
            "unshare", "python", "python3", "callgrind_annotate", "apt-get", "sudo", "mount", "/usr/bin/cmake",
            "/usr/bin/ctest", "/usr/bin/python3", "docker", "nproc", "sinfo", "squeue", "munge"}
SOURCE_EXTENSIONS = (".yaml", ".xml", ".py", ".cpp", ".h", ".md", ".sh", ".cmake", ".supp", ".in", ".txt")
OUTPUT_EXTENSIONS = (".csv", ".png", ".mp4", ".html", ".partial", ".log", ".json")
# Files of other projects the docs name (MuJoCo's source build and release tarball).
OTHER_PROJECTS = {"mujocoConfig.cmake", "include/mujoco/mujoco.h", "lib/cmake/mujoco/mujocoConfig.cmake"}


def wpg_options(wpg):
    """Each command's options, from its help, and those of `wpg` itself."""
    options = {"": {"--help", "--version"}}
    for command in COMMANDS:
        text = subprocess.run([wpg, command, "--help"], capture_output=True, text=True).stdout
        options[command] = set(re.findall(r"^\s+(?:-h,)?(--[a-z][a-z0-9-]*)", text, re.M))
        if "--help" not in options[command]:
            sys.exit(f"check_references.py: {wpg} {command} --help lists no options")
    return options


def config_keys(root):
    """The keys the config parser reads or accepts."""
    keys = set()
    for path in glob.glob(os.path.join(root, "config", "src", "*.cpp")):
        text = open(path).read()
        keys |= set(re.findall(r'\[\s*"([a-z][a-z0-9_]*)"\s*\]', text))
        keys |= set(re.findall(r'\.has\(\s*"([a-z][a-z0-9_]*)"\s*\)', text))
        for group in re.findall(r"onlyKeys\(\s*\{([^}]*)\}", text):
            keys |= set(re.findall(r'"([a-z][a-z0-9_]*)"', group))
        for group in re.findall(r"kExpectationUnits|units = \{(.*?)\};", text, re.S):
            keys |= set(re.findall(r'\{"([a-z][a-z0-9_]*)",', group))
    header = os.path.join(root, "sim", "include", "wpg", "sim", "parameters.h")
    keys |= set(re.findall(r'\{"([a-z][a-z0-9_]*)", "', open(header).read()))  # kExpectationUnits
    return keys


def tracked_files(root):
    listed = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True).stdout.split()
    return listed or [os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "**", "*"), recursive=True)]


def is_placeholder(path):
    return any(part.isupper() and len(part) > 1 or re.search(r"[<>*$%{}]|\.\.\.", part) for part in
               re.split(r"[/.]", path) if part) or re.search(r"_[A-Z]{2,}|[A-Z]{2,}_", path)


class Checker:
    def __init__(self, root, wpg):
        self.root = root
        self.options = wpg_options(wpg)
        self.all_options = set().union(*self.options.values())
        self.keys = config_keys(root)
        self.files = tracked_files(root)
        self.dirs = {os.path.dirname(f) for f in self.files}
        self.dirs |= {d.rsplit("/", k)[0] for d in list(self.dirs) for k in range(1, d.count("/") + 1)}
        scripts = [f for f in self.files if f.startswith("tools/") and not f.endswith((".cpp", ".h"))]
        self.script_text = {f: open(os.path.join(root, f), errors="replace").read() for f in scripts}
        view = os.path.join(root, "python", "wpg", "view.py")  # the console script wpg-view
        if os.path.exists(view):
            self.script_text["wpg-view"] = open(view).read()
        self.problems = []

    def exists(self, path, doc):
        path = path.rstrip("/")
        if path in OTHER_PROJECTS or path + ".in" in self.files or "cmake/" + path + ".in" in self.files:
            return True  # another project's, or made by configure_file from a template
        for base in (self.root, os.path.dirname(doc)):
            if os.path.exists(os.path.join(base, path)):
                return True
        return any(f == path or f.endswith("/" + path) for f in self.files) or \
            any(d == path or d.endswith("/" + path) for d in self.dirs)

    def check_options(self, span, where):
        words = span.split()
        tokens = re.findall(r"(?<![\w-])(--[a-z][a-z0-9_-]*)", span)
        if not tokens or not words:
            return
        first = words[0]
        if first in EXTERNAL or first.startswith(("--benchmark_", "--gtest_")):
            return
        if first in ("wpg", "tools/wpg"):
            command = words[1] if len(words) > 1 and words[1] in COMMANDS else ""
            allowed = self.options[command] | (self.options[""] if command else set())
            for t in tokens:
                if t not in allowed:
                    self.problems.append(f"{where}: `{span}`: {t} is no option of wpg {command}".rstrip())
            return
        if first in self.script_text:
            for t in tokens:
                if t not in self.script_text[first]:
                    self.problems.append(f"{where}: `{span}`: {first} has no option {t}")
            return
        for t in tokens:
            if t.startswith(("--benchmark_", "--gtest_")):
                continue
            if t not in self.all_options and not any(t in text for text in self.script_text.values()):
                self.problems.append(f"{where}: `{span}`: {t} is no option of wpg or of a script in tools/")

    def check_path(self, span, doc, where):
        if " " in span or span.startswith(("-", "http", "../", "~", "/")) or is_placeholder(span):
            return
        looks_like_path = "/" in span or span.endswith(SOURCE_EXTENSIONS + OUTPUT_EXTENSIONS)
        if not looks_like_path or re.search(r"[=:(),;\"'|\\]", span) or span.startswith(("build", ".venv")):
            return
        if "/" not in span and span.endswith(OUTPUT_EXTENSIONS):
            return  # an output named by its file name
        if span.startswith(("wpg::", "mujoco/")) or span.endswith("/"):
            if span.endswith("/") and not self.exists(span, doc):
                self.problems.append(f"{where}: `{span}`: no such folder")
            return
        if not self.exists(span, doc):
            self.problems.append(f"{where}: `{span}`: no such file")

    def check_doc(self, doc):
        text = open(doc).read()
        name = os.path.relpath(doc, self.root)
        prose = re.sub(r"^```.*?^```", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S | re.M)
        for number, line in enumerate(prose.split("\n"), 1):
            where = f"{name}:{number}"
            for span in re.findall(r"`([^`]+)`", line):
                span = span.strip()
                self.check_options(span, where)
                if re.fullmatch(r"[a-z][a-z0-9_]*:", span) and span[:-1] not in self.keys:
                    self.problems.append(f"{where}: `{span}`: no such key in any wpg file format")
                self.check_path(span, doc, where)
            for target in re.findall(r"\]\(([^)\s]+)\)", line):
                target = target.split("#")[0]
                if target and not target.startswith(("http", "mailto")) and not self.exists(target, doc):
                    self.problems.append(f"{where}: link to {target}: no such file")


def docs_of(root):
    return [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md")))


def self_test(checker):
    """A doc with one wrong option, key, path and link each gives exactly those four problems."""
    with tempfile.TemporaryDirectory() as scratch:
        doc = os.path.join(scratch, "bad.md")
        with open(doc, "w") as f:
            f.write("Run `wpg sim scenarios/flat_10_steps.yaml --collocation cubic --fastest` and see the\n"
                    "`expect:` and `expected_speed:` keys of `scenarios/flat_10_steps.yaml` and\n"
                    "`scenarios/flat_11_steps.yaml`; [more](nowhere.md), [this](bad.md).\n")
        checker.check_doc(doc)
    wanted = ["--fastest", "`expected_speed:`", "flat_11_steps.yaml", "nowhere.md"]
    found = [w for w in wanted if any(w in p for p in checker.problems)]
    if found != wanted or len(checker.problems) != len(wanted):
        sys.exit("self-test failed: expected problems naming " + ", ".join(wanted) + "; got:\n  " +
                 "\n  ".join(checker.problems))
    print(f"self-test: a bad doc gives its {len(wanted)} problems")


def main(argv):
    if len(argv) not in (2, 3) or (len(argv) == 3 and argv[2] != "--self-test"):
        sys.exit(__doc__)
    checker = Checker(os.path.abspath(argv[0]), argv[1])
    if len(argv) == 3:
        return self_test(checker)
    docs = docs_of(checker.root)
    for doc in docs:
        checker.check_doc(doc)
    if checker.problems:
        print("\n".join(checker.problems))
        print(f"{len(checker.problems)} reference(s) to nothing in {len(docs)} docs")
        return 1
    print(f"{len(docs)} docs: every option, key, path and link they name exists")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
