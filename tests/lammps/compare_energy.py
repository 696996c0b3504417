#!/usr/bin/env python3
"""compare_energy.py A B TOLERANCE: the vectors of compute microcontact in the last thermo line of two LAMMPS logs
(thermo_style custom step c_energy[*]) agree when every
entry differs by at most TOLERANCE times the largest stored or dissipated energy (entries 1-8) or exactly (counts,
entries 9-12); exit status 1 otherwise."""
import sys

def last_thermo(path):
    lines = open(path).read().splitlines()
    header = max(k for k, line in enumerate(lines) if line.split()[:2] == ["Step", "c_energy[1]"])
    rows = [line.split() for line in lines[header + 1:]]
    return [float(x) for x in [r for r in rows if r and r[0].isdigit()][-1][1:]]


a, b = last_thermo(sys.argv[1]), last_thermo(sys.argv[2])
tolerance = float(sys.argv[3])
if len(a) != 12 or len(b) != 12:
    sys.exit("expected 12 numbers in each file")
scale = max(abs(x) for x in a[:8])
if scale == 0:
    sys.exit("no energy at all: nothing compared")
names = "stored slip rolling damping bond_tension bond_shear bond_rolling exchange " \
        "broken_tension broken_shear broken_rolling bonds".split()
ok = True
for k, (name, x, y) in enumerate(zip(names, a, b)):
    bad = abs(x - y) > tolerance * scale if k < 8 else x != y
    print(f"{name}: {x:.10g} {y:.10g}{'  DIFFERENT' if bad else ''}")
    ok = ok and not bad
sys.exit(0 if ok else 1)
