#!/usr/bin/env python3
"""compare_biaxial.py LAMMPS_CSV REF_CSV [REF_CSV ...]: the stress-strain curve of in.biaxial.lmp against those of
examples/apps/biaxial (the first on the same sample, the others on other seeds), stress_strain.csv columns; exit status 1
when a check fails (docs/lammps.md, "What is tested").

- Spread: at each strain of STRAINS, at the peak and, after it, averaged over each strain window of WINDOWS (where
  the curves of a failing sample jump from event to event, a point says little), the LAMMPS deviatoric stress lies
  within mean +- K s of the references (s their sample standard deviation). The residual window REPORTED is printed,
  not judged: there LAMMPS holds more stress than examples/apps/biaxial on every sample measured (docs/lammps.md).
- Same sample: up to the first bond break (in either run) the LAMMPS curve follows the first reference within
  SAME_SAMPLE times its largest stress there, and the two peaks agree within PEAK."""
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "tools", "plot"))
import plot  # noqa: E402  (the examples' CSV tables and interpolation)

STRAINS = [0.005, 0.01]
WINDOWS = [(0.02, 0.05), (0.05, 0.10)]
REPORTED = [(0.10, 0.145)]
K = 3.0  # see docs/lammps.md: seed 1's own curve lies within 1.15 s of the mean (3 runs), K leaves room beyond it
SAME_SAMPLE = 0.01  # measured 6e-4
PEAK = 0.03  # measured 1.2 %


def load(path):
    """The table's rows, as dicts of the columns (plot.read_table skips examples/apps/biaxial's "# run_id" line)."""
    try:
        table = plot.read_table(path)
    except ValueError as e:
        sys.exit(str(e))
    rows = [dict(zip(table, values)) for values in zip(*table.values())]
    if len(rows) < 2:
        sys.exit(f"{path}: fewer than two rows")
    return rows


def at(rows, strain, key="deviatoric_stress_mpa"):
    """The column `key` at `strain`, linear between the rows; None beyond the curve (plot.interpolate would hold
    the end values there)."""
    xs = [r["axial_strain"] for r in rows]
    if strain < xs[0] or strain > xs[-1]:
        return None
    return plot.interpolate(xs, [r[key] for r in rows], strain)


def window(rows, low, high, points=100):
    """The mean of the deviatoric stress over [low, high], sampled evenly (the rows' own spacing may differ)."""
    values = [at(rows, low + (high - low) * (k + 0.5) / points) for k in range(points)]
    return None if None in values else sum(values) / points


def peak(rows):
    return max(r["deviatoric_stress_mpa"] for r in rows)


lammps, refs = load(sys.argv[1]), [load(p) for p in sys.argv[2:]]
if len(refs) < 3:
    sys.exit("needs at least three reference curves for a spread")
ok = True


def check(name, value, low, high):
    global ok
    bad = value is None or not low <= value <= high
    print(f"{name}: {value if value is None else round(value, 4)} in [{low:.4f}, {high:.4f}]{'  OUTSIDE' if bad else ''}")
    ok = ok and not bad


print(f"== spread of {len(refs)} runs of examples/apps/biaxial, mean +- {K} s (MPa)")
measures = [(f"strain {e}", lambda rows, e=e: at(rows, e)) for e in STRAINS] + [("peak", peak)]
measures += [(f"mean over strain {a}-{b}", lambda rows, a=a, b=b: window(rows, a, b)) for a, b in WINDOWS]
for name, measure in measures:
    values = [measure(r) for r in refs]
    if None in values:
        sys.exit(f"a reference curve does not reach the {name}")
    mean, s = statistics.mean(values), statistics.stdev(values)
    check(name, measure(lammps), mean - K * s, mean + K * s)

for a, b in REPORTED:
    values = [window(r, a, b) for r in refs]
    print(f"mean over strain {a}-{b}: {window(lammps, a, b):.4f}; examples/apps/biaxial {statistics.mean(values):.4f} "
          f"+- {statistics.stdev(values):.4f} (reported, not judged)")

same = refs[0]
first_break = min(next((r["axial_strain"] for r in rows if r["microcracks"] > 0), 1.0) for rows in (lammps, same))
pre = [r for r in lammps if 0.001 <= r["axial_strain"] < first_break - 0.001]
if len(pre) < 3:
    sys.exit(f"fewer than three rows before the first bond break (at strain {first_break})")
scale = max(abs(at(same, r["axial_strain"])) for r in pre)
worst = max(abs(r["deviatoric_stress_mpa"] - at(same, r["axial_strain"])) for r in pre)
print(f"== same sample, {len(pre)} rows before the first bond break at strain {first_break:.4f}")
check("largest stress difference / largest stress", worst / scale, 0.0, SAME_SAMPLE)
check("peak difference / peak", abs(peak(lammps) - peak(same)) / peak(same), 0.0, PEAK)
sys.exit(0 if ok else 1)
