#!/usr/bin/env python3
"""The folder rule of docs/README.md for the benchmarks' scripts: a script under bench/ reaches into examples/ only
for what examples/ shares, its tools (examples/tools: plot, tables, documents filled from a summary), never into a
host's, an application's or a study's folder. Usage: check_folders.py ROOT"""
import os
import re
import sys

SHARED = "tools"
REACH = re.compile(r"""["']examples["']\s*,\s*["']([A-Za-z0-9_]+)["']|examples/([A-Za-z0-9_]+)/[A-Za-z0-9_/]+\.py""")


def main(root):
    problems = []
    for folder, _, files in os.walk(os.path.join(root, "bench")):
        for name in sorted(files):
            if not name.endswith(".py"):
                continue
            path = os.path.join(folder, name)
            with open(path, encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    if line.lstrip().startswith("#"):
                        continue
                    for m in REACH.finditer(line):
                        if (m.group(1) or m.group(2)) != SHARED:
                            problems.append(f"{os.path.relpath(path, root)}:{number}: reaches into "
                                            f"examples/{m.group(1) or m.group(2)} (only examples/tools is shared)")
    for p in problems:
        print(p, file=sys.stderr)
    print("bench folders:", "OK" if not problems else f"{len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
