#!/usr/bin/env python3
"""Golden responses of the 3D laws: contact_path --dimension 3 with every composition of the 3D parts its --help
offers, along every bundled 3D path (a path whose header names us_x), compared with the stored files of
spatial/ here. A regression guard like golden.cpp, but of the tool's own output: after a deliberate change of
behaviour, regenerate the files (`golden_spatial.py write CONTACT_PATH PATHS DIR`), look at the diff, and say
why in the commit.
  golden_spatial.py check CONTACT_PATH PATHS DIR   compare with DIR/<path>.csv; fails on any mismatch
  golden_spatial.py write CONTACT_PATH PATHS DIR   write DIR/<path>.csv
A file holds contact_path's output for each composition in turn, a first column `law` added
(normal/tangential/rolling/twisting on a composition's first row, empty on the others). Numbers must agree to
1e-8 of the larger magnitude (the tool prints 10 significant digits) or by 1e-15 (the rounding of a zero), the
other fields exactly."""
import itertools
import pathlib
import re
import subprocess
import sys

TOLERANCE = 1e-8
FLOOR = 1e-15  # rounding left where a result is zero (an exchange of 7e-18 J), far below any value of the paths
SLOTS = ("normal", "tangential", "rolling", "twisting")


def compositions(exe):
    """The 3D compositions the tool offers, in the order of its lists: a twisting part needs a tangential part."""
    help_text = subprocess.run([exe, "--help"], check=True, capture_output=True, text=True).stdout
    block = help_text.split("\n3D parts")[1].split("\nParameters")[0]
    slots = dict(re.findall(r"^  --(\w+) +(\S+)$", block, re.M))
    lists = [slots[s].split("|") for s in SLOTS]
    return [c for c in itertools.product(*lists) if c[1] != "none" or c[3] == "none"]


def responses(exe, path, laws):
    """The rows of the stored file: a header, then each law's output rows."""
    rows = []
    for law in laws:
        command = [exe, "--dimension", "3"]
        for slot, name in zip(SLOTS, law):
            command += ["--" + slot, name]
        out = subprocess.run(command + [str(path)], check=True, capture_output=True, text=True).stdout.splitlines()
        if not rows:
            rows.append("law," + out[0])
        rows += [("/".join(law) if k == 0 else "") + "," + line for k, line in enumerate(out[1:])]
    return rows


def same(stored, now):
    if stored == now:
        return True
    try:
        a, b = float(stored), float(now)
    except ValueError:
        return False
    return abs(a - b) <= TOLERANCE * max(abs(a), abs(b)) + FLOOR


def main():
    if len(sys.argv) != 5 or sys.argv[1] not in ("check", "write"):
        sys.exit("usage: golden_spatial.py check|write CONTACT_PATH PATHS DIR")
    mode, exe, paths, folder = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3]), pathlib.Path(sys.argv[4])
    laws = compositions(exe)
    spatial = sorted(p for p in paths.glob("*.csv") if "us_x" in p.read_text().splitlines()[0].split(","))
    failed = 0
    for path in spatial:
        rows = responses(exe, path, laws)
        file = folder / path.name
        if mode == "write":
            file.write_text("\n".join(rows) + "\n")
            print(f"wrote {file}")
            continue
        stored = file.read_text().splitlines() if file.exists() else []
        differ = [k for k in range(max(len(rows), len(stored)))
                  if k >= len(rows) or k >= len(stored) or len(rows[k].split(",")) != len(stored[k].split(","))
                  or not all(map(same, stored[k].split(","), rows[k].split(",")))]
        for k in differ[:5]:
            print(f"{file}:{k + 1}: stored {stored[k] if k < len(stored) else '(none)'}\n"
                  f"{' ' * len(str(file))}  now    {rows[k] if k < len(rows) else '(none)'}", file=sys.stderr)
        print(f"{path.stem}: {'FAILED' if differ else 'passed'} ({len(differ)} of {len(rows) - 1} rows differ)")
        failed += bool(differ)
    if mode == "check":
        print(f"{len(spatial) - failed} passed, {failed} failed")
    sys.exit(1 if failed or not spatial else 0)


if __name__ == "__main__":
    main()
