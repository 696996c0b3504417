#!/usr/bin/env python3
"""Writes docs/performance.md whole, and the pages it links: the prose of bench/performance_page.md.in with each
measured part put in from the files the benchmarks wrote under docs/img/performance/ (bench/regenerate.sh runs
them all).

usage: performance_page.py [--check]
  The lines between <!-- page NAME --> and <!-- /page --> make docs/NAME.md, a page of its own (the profiles,
  the instruction tables, the LAMMPS and trade-off details), so that docs/performance.md stays the reader's page:
  the targets, the results and what bounds them. A link to #anchor whose heading went to another page is
  rewritten to that page.
  <!-- include PATH --> on a line of its own is replaced by docs/img/PATH.md, which a benchmark wrote;
  <!-- targets --> by the rows of each included PATH's PATH.targets.md, in the order of the includes, under one
  header (the template's rows that follow it continue the table). Then the numbers of the default biaxial run are
  filled in from docs/img/biaxial/summary.json (examples/tools/formats/fill_docs.py).
--check: exit 1 (naming the first difference) unless docs/performance.md is what this would write."""
import csv
import difflib
import json
import os
import statistics
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
TEMPLATE = os.path.join(ROOT, "bench", "performance_page.md.in")
PARTS = os.path.join(ROOT, "docs", "img")
SUMMARY = os.path.join(ROOT, "docs", "img", "biaxial", "summary.json")
INCLUDE = re.compile(r"^<!-- include ([a-z0-9_]+/[a-z0-9_]+) -->$")
PAGE_START = re.compile(r"^<!-- page ([a-z0-9_]+) -->$")
PAGE_END = "<!-- /page -->"
sys.path.insert(0, os.path.join(ROOT, "examples", "tools", "formats"))
import fill_docs  # noqa: E402  (the default run's numbers)


def read(path):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError as e:
        sys.exit(f"performance_page.py: cannot read {os.path.relpath(path, ROOT)}: {e.strerror} "
                 "(bench/regenerate.sh writes it)")


def biaxial_rows():
    """The default run's targets, from its summary.json, and dem2d's side by side with 3957a02 (its CSV)."""
    with open(SUMMARY, encoding="utf-8") as f:
        run = json.load(f)
    link = "[biaxial.md](biaxial.md#results-of-the-default-run)"
    yes = lambda ok: "yes" if ok else "no"
    rows = [f"| biaxial default run ({run['particles']} disks kept of {run['particles_generated']}): <= 5 min wall, "
            f"generation included | {run['wall_seconds']:.1f} s | {yes(run['wall_seconds'] <= 300)} | {link} |",
            f"| biaxial shearing stage: <= 60 ns per particle per step | {run['ns_per_particle_step']:.1f} ns (wall, "
            f"one core) | {yes(run['ns_per_particle_step'] <= 60)} | {link} |",
            f"| biaxial energy residual: <= 1 % at 15 % strain | {run['energy_residual_relative']:.1e} | "
            f"{yes(run['energy_residual_relative'] <= 0.01)} | {link} |",
            f"| biaxial peak resident memory | {run['peak_rss_mb']:.1f} MB; no allocation per step | reported | {link} |"]
    side = os.path.join(PARTS, "performance", "dem2d_side_by_side.csv")
    if os.path.exists(side):
        with open(side, encoding="utf-8") as f:
            table = list(csv.DictReader(f))
        median = lambda build: statistics.median(float(r["ns_per_particle_step_cpu"]) for r in table
                                                if r["build"] == build)
        ratio = median("3957a02") / median("this tree")
        rows.append(f"| dem2d: >= 1.8 x faster per particle per step than 3957a02 (the default run's first 2 %) | "
                    f"{ratio:.2f} x (medians of {len(table) // 2} interleaved runs each) | {yes(ratio >= 1.8)} | "
                    "[dem2d](#side-by-side-with-3957a02), [its bound](#instructions-of-a-step-and-what-bounds-it) |")
    return rows


def anchor(heading):
    """The anchor a markdown renderer gives a heading: lower case, punctuation dropped, spaces as hyphens."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower().replace("`", ""))
    return text.replace(" ", "-")


def split(lines):
    """{page name: its lines}, "performance" the main one, from the template's page markers."""
    pages, current = {"performance": []}, "performance"
    for line in lines:
        m = PAGE_START.match(line)
        if m:
            current = m.group(1)
            pages.setdefault(current, [])
        elif line == PAGE_END:
            current = "performance"
        else:
            pages[current].append(line)
    return pages


def relink(pages):
    """Each link to #anchor that names a heading of another page points there."""
    where = {}
    for name, text in pages.items():
        for line in text.splitlines():
            if line.startswith("#"):
                where.setdefault(anchor(line.lstrip("#")), name)

    def fix(name, m):
        target = where.get(m.group(1))
        return m.group(0) if target in (None, name) else f"]({target}.md#{m.group(1)})"

    return {name: re.sub(r"\]\(#([^)]+)\)", lambda m: fix(name, m), text) for name, text in pages.items()}


def pages():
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
            out.append("\n".join(["| target | measured | met | section |", "|---|---|---|---|"] + rows + biaxial_rows()))
        else:
            out.append(line)
    with open(SUMMARY, encoding="utf-8") as f:
        summary = json.load(f)
    written = {}
    for name, body in split("\n".join(out).splitlines()).items():
        text = "<!-- Written by bench/performance_page.py from bench/performance_page.md.in and the benchmarks' " \
               "files under docs/img: edit those, not this file. -->\n" + "\n".join(body) + "\n"
        try:
            written[name] = fill_docs.fill(summary, text, f"docs/{name}.md")
        except fill_docs.FillError as e:
            sys.exit(f"performance_page.py: {e}")
    return relink(written)


def main():
    for name, text in pages().items():
        path = os.path.join(ROOT, "docs", name + ".md")
        if "--check" in sys.argv[1:]:
            now = read(path)
            if now != text:
                diff = list(difflib.unified_diff(now.splitlines(), text.splitlines(), f"docs/{name}.md", "written",
                                                 lineterm="", n=1))
                sys.exit(f"docs/{name}.md is not what bench/performance_page.py writes:\n" + "\n".join(diff[:30]))
        else:
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)


if __name__ == "__main__":
    main()
