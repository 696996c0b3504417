#!/usr/bin/env python3
"""compare_dumps.py A B TOLERANCE: per-atom forces and torques of two dumps (id fx fy tqz) agree when
max over atoms |A - B| <= TOLERANCE * mean over atoms |A| (forces as 2D vectors); exit status 1 otherwise."""
import math
import sys


def read(path):
    with open(path) as f:
        lines = f.read().splitlines()
    start = lines.index("ITEM: ATOMS id fx fy tqz") + 1
    rows = {}
    for line in lines[start:]:
        i, fx, fy, tq = line.split()
        rows[int(i)] = (float(fx), float(fy), float(tq))
    return rows


a, b = read(sys.argv[1]), read(sys.argv[2])
tolerance = float(sys.argv[3])
if sorted(a) != sorted(b) or not a:
    sys.exit("the dumps hold different atoms")
ok = True
for name, value in (("force", lambda r: (r[0], r[1])), ("torque", lambda r: (r[2],))):
    def norm(v): return math.sqrt(sum(x * x for x in v))
    mean = sum(norm(value(a[i])) for i in a) / len(a)
    worst = max(norm([x - y for x, y in zip(value(a[i]), value(b[i]))]) for i in a)
    relative = worst / mean if mean > 0 else worst
    print(f"{name}: mean |A| {mean:.6g}, max |A - B| {worst:.3g}, relative {relative:.3g}")
    ok = ok and relative <= tolerance
if min(norm((a[i][0], a[i][1])) for i in a) == 0 and max(norm((a[i][0], a[i][1])) for i in a) == 0:
    sys.exit("no force at all: nothing compared")
sys.exit(0 if ok else 1)
