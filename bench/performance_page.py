#!/usr/bin/env python3
"""Writes docs/performance.md whole: the prose of bench/performance_page.md.in with each measured part put
in from the files the benchmarks wrote under docs/img/performance/ (bench/regenerate.sh runs them all).

usage: performance_page.py [--check]
  <!-- include NAME --> on a line of its own is replaced by docs/img/performance/NAME.md;
  <!-- targets --> by one table of every docs/img/performance/*.targets.md row, in the order of the includes.
--check: exit 1 (naming the first difference) unless docs/performance.md is what this would write."""
import difflib
import os
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
TEMPLATE = os.path.join(ROOT, "bench", "performance_page.md.in")
PARTS = os.path.join(ROOT, "docs", "img", "performance")
PAGE = os.path.join(ROOT, "docs", "performance.md")
INCLUDE = re.compile(r"^<!-- include ([a-z0-9_]+) -->$")


def read(path):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError as e:
        sys.exit(f"performance_page.py: cannot read {os.path.relpath(path, ROOT)}: {e.strerror} "
                 "(bench/regenerate.sh writes it)")


def page():
    lines = read(TEMPLATE).splitlines()
    names = [m.group(1) for m in map(INCLUDE.match, lines) if m]
    out = []
    for line in lines:
        m = INCLUDE.match(line)
        if m:
            out.append(read(os.path.join(PARTS, m.group(1) + ".md")).rstrip("\n"))
        elif line == "<!-- targets -->":
            rows = []
            for name in names:
                path = os.path.join(PARTS, name + ".targets.md")
                if os.path.exists(path):
                    rows += [r for r in read(path).splitlines() if r.startswith("|")]
            out.append("| target | measured | met | section |\n|---|---|---|---|\n" + "\n".join(rows))
        else:
            out.append(line)
    return "<!-- Written by bench/performance_page.py from bench/performance_page.md.in and docs/img/performance/: " \
           "edit those, not this file. -->\n" + "\n".join(out) + "\n"


def main():
    text = page()
    if "--check" in sys.argv[1:]:
        now = read(PAGE)
        if now != text:
            diff = list(difflib.unified_diff(now.splitlines(), text.splitlines(), "docs/performance.md", "written",
                                             lineterm="", n=1))
            sys.exit("docs/performance.md is not what bench/performance_page.py writes:\n" + "\n".join(diff[:30]))
        return
    with open(PAGE, "w", encoding="utf-8") as f:
        f.write(text)


if __name__ == "__main__":
    main()
