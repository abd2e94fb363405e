#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The docs do not rot: every repository path that a source, a build file or a document names
exists (or is one that the build or a run makes: ignored by git), and every `design.md §N`
citation names a section of docs/design.md that exists; a citation that also gives a heading
(`§6, "The compact stream and the parameter table"`) must find that heading inside §N.

Run by CTest as `docs_paths` (label unit): check_docs.py <source dir>. One line per problem,
`file:line: ...`, and a non-zero exit when there is any.
"""
import glob
import os
import re
import subprocess
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
FOLDERS = ("core", "paper", "cli", "golden", "hdl", "verilated", "tb", "workload", "host",
           "firmware", "cosim", "multicore", "evaluation", "tests", "bench", "waves", "docs",
           "synth", ".ci")
TEXT_SUFFIXES = (".cpp", ".hpp", ".h", ".c", ".sv", ".vlt", ".f", ".txt", ".cmake", ".sh",
                 ".py", ".md", ".gtkw", ".in", ".ys", ".tcl", ".inc")
TEXT_NAMES = ("Makefile", "CMakeLists.txt", "run")
# A path: one of the top folders, then path characters; it ends before punctuation that closes
# a sentence or a quotation.
PATH = re.compile(r"(?<![\w./$<{-])(?:%s)/[A-Za-z0-9_.+/<>-]*[A-Za-z0-9_/+>-]" %
                  "|".join(re.escape(f) for f in FOLDERS))
CITATION = re.compile(r"design\.md §(\d+)(?:,? \(?\"([^\"]+)\")?")


def tracked_files():
    out = subprocess.run(["git", "-C", ROOT, "ls-files"], capture_output=True, text=True)
    if out.returncode == 0:
        return out.stdout.split()
    found = []
    for base, dirs, files in os.walk(ROOT):
        dirs[:] = [d for d in dirs if not d.startswith(("build", ".git"))]
        found += [os.path.relpath(os.path.join(base, f), ROOT) for f in files]
    return found


def ignored(path):
    return subprocess.run(["git", "-C", ROOT, "check-ignore", "-q", "--no-index", path]).returncode == 0


def design_sections():
    """Section number -> what a citation may name in it: its title, its headings and the terms
    it sets in bold."""
    sections = {}
    current = None
    with open(os.path.join(ROOT, "docs/design.md"), encoding="utf-8") as f:
        for line in f:
            m = re.match(r"## §(\d+) (.*)", line)
            if m:
                current = int(m.group(1))
                sections[current] = [m.group(2).strip()]
            elif current is not None and line.startswith("### "):
                sections[current].append(line[4:].strip())
            if current is not None:
                sections[current] += re.findall(r"\*\*([^*]+)\*\*", line)
    return sections


def plain(text):
    text = text.lower()
    return text[4:] if text.startswith("the ") else text


def main():
    files = [f for f in tracked_files()
             if f.endswith(TEXT_SUFFIXES) or os.path.basename(f) in TEXT_NAMES]
    sections = design_sections()
    problems = []
    for rel in files:
        if rel.startswith(("paper/", "workload/trace/fuzz/corpus/")) and rel.endswith(".md"):
            continue
        try:
            with open(os.path.join(ROOT, rel), encoding="utf-8") as f:
                lines = f.read().split("\n")
        except (UnicodeDecodeError, FileNotFoundError):
            continue
        for number, line in enumerate(lines, 1):
            for m in PATH.finditer(line):
                path = m.group(0).rstrip(".")
                if any(c in path for c in "*<>"):
                    continue
                full = os.path.join(ROOT, path)
                # A module is named without its suffix (host/link_stream: its .hpp and .cpp).
                if os.path.exists(full) or glob.glob(glob.escape(full) + ".*"):
                    continue
                if ignored(path) or ignored(path + "/"):
                    continue
                problems.append(f"{rel}:{number}: names {path}, which does not exist")
            for m in CITATION.finditer(line):
                n, heading = int(m.group(1)), m.group(2)
                if n not in sections:
                    problems.append(f"{rel}:{number}: cites docs/design.md §{n}, which has no such section")
                elif heading and not any(plain(h).startswith(plain(heading)) for h in sections[n]):
                    problems.append(f"{rel}:{number}: cites docs/design.md §{n}, \"{heading}\", "
                                    f"which is not a heading of §{n}")
    for p in problems:
        print(p)
    print(f"check_docs: {len(files)} files, {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
