#!/usr/bin/env python3
"""summary.py OUT RUNS SCALING_RUNS SIZES...: the tables of bench/lammps/run.sh from its LAMMPS logs (markdown on
stdout), and OUT/scaling.svg."""
import math
import re
import statistics
import sys

out, runs, scaling_runs, sizes = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
median = statistics.median


def contacts(folder):
    return int(re.search(r"^contacts (\d+)$", open(f"{folder}/packing.txt").read(), re.M).group(1))


def log(path):
    """Pair (average over processes) and Loop time, s; steps; atoms; LAMMPS's memory of all processes, bytes."""
    text = open(path).read()
    loop = re.search(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text, re.M)
    pair = re.search(r"^Pair\s*\|\s*\S+\s*\|\s*(\S+)\s*\|", text, re.M)
    memory = re.search(r"^Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \| \S+ Mbytes", text, re.M)
    if not (loop and pair and memory):
        sys.exit(f"summary.py: {path} has no timing breakdown (did the run fail?)")
    procs = int(loop.group(2))
    return dict(pair=float(pair.group(1)), loop=float(loop.group(1)), steps=int(loop.group(3)),
                atoms=int(loop.group(4)), memory=float(memory.group(1)) * procs * 2**20)


styles = f"{out}/styles"
n_contacts = contacts(styles)
cases = ["granular", "microcontact", "microcontact_compute", "hooke", "microcontact_no_rolling"]
ns = {}  # (case, np, timer) -> ns per contact per step, one per round
for np in (1, 2):
    for case in cases:
        logs = [log(f"{styles}/{case}.{np}.{k}.log") for k in range(1, runs + 1)]
        for timer in ("pair", "loop"):
            ns[case, np, timer] = [x[timer] / x["steps"] / n_contacts * 1e9 for x in logs]
atoms = log(f"{styles}/granular.1.1.log")["atoms"]
print(f"## 1. Against LAMMPS's styles\n\n{atoms} disks, {n_contacts} contacts, 1000 steps; medians of {runs} "
      "interleaved rounds, ns per contact per step; each ratio is baseline over microcontact, of the medians.\n")
pairs = [("granular", "microcontact"), ("granular", "microcontact_compute"), ("hooke", "microcontact_no_rolling")]
for timer in ("pair", "loop"):
    print(f"| {timer.capitalize()} | granular | microcontact | ratio | with compute | ratio "
          "| gran/hooke/history | microcontact, no rolling | ratio |")
    print("|---|---|---|---|---|---|---|---|---|")
    for np in (1, 2):
        m = {case: median(ns[case, np, timer]) for case in cases}
        print(f"| {np} process{'es' if np > 1 else ''} | {m['granular']:.1f} | {m['microcontact']:.1f} "
              f"| **{m['granular'] / m['microcontact']:.2f}** | {m['microcontact_compute']:.1f} "
              f"| **{m['granular'] / m['microcontact_compute']:.2f}** | {m['hooke']:.1f} "
              f"| {m['microcontact_no_rolling']:.1f} | **{m['hooke'] / m['microcontact_no_rolling']:.2f}** |")
    print()
print("Per-round Pair ratios (baseline over microcontact, each round on its own):\n")
for np in (1, 2):
    for base, ours in pairs:
        r = [a / b for a, b in zip(ns[base, np, "pair"], ns[ours, np, "pair"])]
        print(f"- {np} process{'es' if np > 1 else ''}, {base} / {ours}: " + " ".join(f"{x:.2f}" for x in r))
print()

rows = []
for n in sizes:
    folder = f"{out}/scaling/{n}"
    c = contacts(folder)
    for np in (1, 2):
        logs = [log(f"{folder}/{np}.{k}.log") for k in range(1, scaling_runs + 1)]
        pair = median(x["pair"] / x["steps"] / c * 1e9 for x in logs)
        memory = logs[0]["memory"]
        rows.append(dict(n=logs[0]["atoms"], contacts=c, np=np, steps=logs[0]["steps"], pair=pair,
                         per_disk=memory / logs[0]["atoms"], per_contact=memory / c))
print(f"## 2. Scaling\n\nmicrocontact.lmp, medians of {scaling_runs} interleaved rounds; memory: LAMMPS's own count "
      "(Per MPI rank memory allocation, summed over processes: atoms, neighbour list, ghosts, the history fix).\n")
print("| disks | contacts | processes | steps | Pair, ns per contact per step | memory per disk, bytes "
      "| memory per contact, bytes |")
print("|---|---|---|---|---|---|---|")
for r in rows:
    print(f"| {r['n']} | {r['contacts']} | {r['np']} | {r['steps']} | {r['pair']:.1f} | {r['per_disk']:.0f} "
          f"| {r['per_contact']:.0f} |")

# The plot: Pair ns per contact per step against the disks (log scale), one line per process count.
width, height, left, bottom, top, right = 420, 260, 50, 40, 15, 110
xs = [math.log10(r["n"]) for r in rows]
ymax = max(r["pair"] for r in rows) * 1.15
x0, x1 = math.floor(min(xs)), math.ceil(max(xs))
X = lambda v: left + (v - x0) / max(x1 - x0, 1) * (width - left - right)
Y = lambda v: height - bottom - v / ymax * (height - bottom - top)
svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" '
       'font-size="11">',
       f'<line x1="{left}" y1="{Y(0)}" x2="{width - right}" y2="{Y(0)}" stroke="black"/>',
       f'<line x1="{left}" y1="{Y(0)}" x2="{left}" y2="{top}" stroke="black"/>']
for e in range(x0, x1 + 1):
    svg.append(f'<text x="{X(e)}" y="{Y(0) + 15}" text-anchor="middle">1e{e}</text>')
step = 10 if ymax > 40 else 5
for v in range(0, int(ymax) + 1, step):
    svg.append(f'<text x="{left - 5}" y="{Y(v) + 4}" text-anchor="end">{v}</text>')
svg.append(f'<text x="{(left + width - right) / 2}" y="{height - 8}" text-anchor="middle">disks</text>')
svg.append(f'<text x="12" y="{(top + height - bottom) / 2}" transform="rotate(-90 12 {(top + height - bottom) / 2})" '
           'text-anchor="middle">Pair, ns per contact per step</text>')
for np, colour in ((1, "#1f77b4"), (2, "#d62728")):
    points = [(X(math.log10(r["n"])), Y(r["pair"])) for r in rows if r["np"] == np]
    svg.append(f'<polyline fill="none" stroke="{colour}" stroke-width="2" points="'
               + " ".join(f"{x:.1f},{y:.1f}" for x, y in points) + '"/>')
    svg += [f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3" fill="{colour}"/>' for x, y in points]
    ly = top + 15 * np
    svg.append(f'<text x="{width - right + 10}" y="{ly}" fill="{colour}">{np} process{"es" if np > 1 else ""}</text>')
svg.append("</svg>")
open(f"{out}/scaling.svg", "w").write("\n".join(svg) + "\n")
