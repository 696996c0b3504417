#!/usr/bin/env python3
"""check_prefix.py EXE FULL OUT: runs `EXE --quick --strain-end 0.02 --out OUT` and checks that its
stress_strain.csv rows are the first rows of FULL's (the same run sheared to 15 %, biaxial.quick.run),
digit for digit: where a run stops changes neither its rate nor its rows, so a shorter run answers the
same as the first part of a longer one (examples/studies relies on it). Exit 1 with the first
difference."""
import subprocess
import sys


def rows(folder):
    with open(f"{folder}/stress_strain.csv") as f:
        return [line for line in f if not line.startswith("#")]  # the run id line differs


def main(exe, full, out):
    run = subprocess.run([exe, "--quick", "--strain-end", "0.02", "--out", out], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"check_prefix.py: {exe} exited {run.returncode}: {run.stderr[-400:]}")
    short, long = rows(out), rows(full)
    if len(short) < 20:
        sys.exit(f"check_prefix.py: only {len(short)} rows to 2 %")
    for k, (a, b) in enumerate(zip(short, long)):
        if a != b:
            sys.exit(f"check_prefix.py: row {k} differs:\n  to 2 %:  {a.strip()}\n  to 15 %: {b.strip()}")
    print(f"check_prefix.py: the {len(short)} rows to 2 % are the first rows of the run to 15 %")


if __name__ == "__main__":
    main(*sys.argv[1:])
