#!/usr/bin/env python3
"""summary.py OUT RUNS SCALING_RUNS SIZES...: the tables of bench/lammps/run.sh from its LAMMPS logs (markdown on
stdout), OUT/scaling.svg and OUT/styles.targets.md."""
import math
import os
import re
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "tools", "plot"))
import plot  # noqa: E402  (the examples' SVG line plots)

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
# The targets' rows of docs/performance.md (bench/performance_page.py), from the same Pair medians.
pair = {np: {case: median(ns[case, np, "pair"]) for case in cases} for np in (1, 2)}
targets = [("`pair_style microcontact` Pair time, 1 process: >= 5 x `pair granular`", 1, "granular", "microcontact", 5),
           ("the same, >= 3 x `gran/hooke/history` (no rolling, same physics)", 1, "hooke", "microcontact_no_rolling", 3),
           ("the same, 2 processes with `compute microcontact`: >= 4 x `pair granular`", 2, "granular",
            "microcontact_compute", 4)]
with open(f"{out}/styles.targets.md", "w") as f:
    for name, np, base, ours, target in targets:
        ratio = round(pair[np][base] / pair[np][ours], 2)  # as the table gives it
        f.write(f"| {name} | {ratio:.2f} x | {'yes' if ratio >= target else 'no'} | "
                "[LAMMPS](#pair_style-microcontact-in-lammps) |\n")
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
series = [(f"{np} process{'es' if np > 1 else ''}", colour, [math.log10(r["n"]) for r in rows if r["np"] == np],
           [r["pair"] for r in rows if r["np"] == np], None, None, None) for np, colour in ((1, "#1f77b4"), (2, "#d62728"))]
plot.line_plot(f"{out}/scaling.svg", "pair_style microcontact: Pair time against the disks", "log10 of the disks",
               "Pair, ns per contact per step", series, xscale=1.0)
