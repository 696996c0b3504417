#!/usr/bin/env python3
"""The search over the inputs the paper leaves open (docs/search.md says what and why): a 2^(5-2)
fractional factorial design on the disk count, the stiffness convention, the compaction friction, the
floater rule and the local damping, each point on several seeds to 15 % strain, judged on everything
the paper states at once. Writes docs/search.md and docs/img/reproduction/search.json.

usage: search.py BIAXIAL OUT DOCS [--jobs N] [--seeds N]"""
import argparse
import concurrent.futures as futures
import json
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from measures import band_ratio  # noqa: E402 (the study's measures, runner and loader)
from runs import load, run_one  # noqa: E402

# Factor -> (option, low level, high level). The design's generators: floaters = disks x stiffness,
# damping = disks x compaction (resolution III: main effects aliased with two-factor interactions only).
FACTORS = {
    "disks": ("--particles", "3000", "6000"),
    "stiffness": ("--stiffness", "particle", "contact"),
    "compaction": ("--compaction-friction", "0", "0.3"),
    "floaters": ("--floaters", "delete", "keep"),
    "damping": ("--damping", "0.3", "0.7"),
}

# What the paper states, and how a point is judged on it (docs/search.md).
PAPER = {"peak": 6.7, "cracks_04": 232, "cracks_09": 1405, "cracks_15": 1940}
PEAK_STRAIN = (0.055, 0.075)  # Eq. 12 changes dramatically near its poles, 6.2-7.1 % (held windows)
RESIDUAL_SHARE = 0.5  # "little change of residual stress": at least half the peak over 12-15 %
LARGEST_DROP = 0.3  # gradual softening: no fall of more than 30 % of the peak within 1 % of strain
BONDS = 2 * 1940  # twice the paper's cracks at 15 %


def design():
    """The 8 points: levels (0 low, 1 high) of the first three factors, the other two by the generators."""
    points = []
    for a in (0, 1):
        for b in (0, 1):
            for c in (0, 1):
                levels = {"disks": a, "stiffness": b, "compaction": c, "floaters": a ^ b ^ 1, "damping": a ^ c ^ 1}
                points.append(levels)
    return points


def arguments(levels, seed):
    args = ["--seed", str(seed)]
    for factor, level in levels.items():
        option, low, high = FACTORS[factor]
        args += [option, high if level else low]
    return args


def point_name(levels):
    return "search_" + "_".join(f"{f}{FACTORS[f][2 if v else 1]}" for f, v in levels.items())


def measures(run):
    s = run["summary"]
    b = s["behaviour"]
    cracks = s["microcracks_at_strain_percent"]
    return {
        "peak": s["peak_deviatoric_stress_mpa"],
        "peak_strain": s["axial_strain_at_peak"],
        "cracks_04": cracks.get("04", float("nan")),
        "cracks_09": cracks.get("09", float("nan")),
        "cracks_15": cracks.get("15", float("nan")),
        "residual_share": b["residual_share_12_15"],
        "largest_drop": b["largest_drop_within_1pct"],
        "band_ratio": band_ratio(run),
        "bonds": s["contacts_bonded_initial"],
        "removed_share": s["floating_removed"] / s["particles_generated"],
        "porosity": s["porosity"],
        "coordination": s["coordination_number"],
        "volumetric_material": b["volumetric_strain_material"],
        "volumetric_box": b["volumetric_strain_box"],
    }


def paper_preparation(levels):
    """The paper's "a few floating particles are eliminated": a dense packing, its floaters removed or grown."""
    return float(levels["compaction"]) == 0 and levels["floaters"] != "keep"


def judge(m):
    """The targets met by a point's means, and its mean relative distance to the paper's numbers."""
    met = {
        "peak within 15 %": abs(m["peak"] / PAPER["peak"] - 1) <= 0.15,
        "peak strain 5.5-7.5 %": PEAK_STRAIN[0] <= m["peak_strain"] <= PEAK_STRAIN[1],
        "cracks 4 % within a third": abs(m["cracks_04"] / PAPER["cracks_04"] - 1) <= 1 / 3,
        "cracks 9 % within a third": abs(m["cracks_09"] / PAPER["cracks_09"] - 1) <= 1 / 3,
        "cracks 15 % within a third": abs(m["cracks_15"] / PAPER["cracks_15"] - 1) <= 1 / 3,
        f"residual >= {RESIDUAL_SHARE:g} of peak": m["residual_share"] >= RESIDUAL_SHARE,
        f"largest drop <= {LARGEST_DROP:g} of peak": m["largest_drop"] <= LARGEST_DROP,
        f"bonds >= {BONDS}": m["bonds"] >= BONDS,
        "at most 5 % deleted": m["removed_share"] <= 0.05,
    }
    distance = statistics.mean([abs(m[k] / v - 1) for k, v in PAPER.items()] +
                               [abs(m["peak_strain"] / statistics.mean(PEAK_STRAIN) - 1)])
    return met, distance


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("biaxial")
    ap.add_argument("out")
    ap.add_argument("docs")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--seeds", type=int, default=3)
    o = ap.parse_args()
    os.makedirs(o.out, exist_ok=True)
    points = design()
    runs = {f"{point_name(p)}_s{s}": arguments(p, s) for p in points for s in range(1, o.seeds + 1)}
    start = time.time()
    with futures.ThreadPoolExecutor(o.jobs) as pool:
        for name, seconds in pool.map(lambda kv: run_one(o.biaxial, o.out, *kv), runs.items()):
            print(f"search: {name} {'reused' if seconds == 0 else f'{seconds:.0f} s'}", file=sys.stderr)
    wall = time.time() - start
    table = []
    for p in points:
        per_seed = [measures(load(o.out, f"{point_name(p)}_s{s}")) for s in range(1, o.seeds + 1)]
        mean = {k: statistics.mean(m[k] for m in per_seed) for k in per_seed[0]}
        met, distance = judge(mean)
        table.append({"levels": {f: FACTORS[f][2 if v else 1] for f, v in p.items()}, "mean": mean,
                      "seeds": per_seed, "met": met, "distance": distance})
    # The paper's preparation first: floaters few because the packing is dense (a frictionless compaction) and
    # eliminated (not kept), then the targets met, then the distance.
    table.sort(key=lambda t: (not paper_preparation(t["levels"]), -sum(t["met"].values()), t["distance"]))
    os.makedirs(os.path.join(o.docs, "img", "reproduction"), exist_ok=True)
    with open(os.path.join(o.docs, "img", "reproduction", "search.json"), "w") as f:
        json.dump({"seeds": o.seeds, "wall_seconds": wall, "points": table}, f, indent=1)
    write_page(os.path.join(o.docs, "search.md"), table, o.seeds, effects(table))


def effects(table):
    """Main effect of each factor on each measure: mean at its high level minus mean at its low level."""
    out = {}
    for f, (_, low, high) in FACTORS.items():
        hi = [t["mean"] for t in table if t["levels"][f] == high]
        lo = [t["mean"] for t in table if t["levels"][f] == low]
        out[f] = {k: statistics.mean(m[k] for m in hi) - statistics.mean(m[k] for m in lo) for k in hi[0]}
    return out


def write_page(path, table, seeds, main_effects):
    targets = list(table[0]["met"])
    lines = [
        "# The search over the inputs the paper leaves open",
        "",
        "Generated by `./examples/studies/search.sh` (do not edit by hand; the runs are kept in",
        "`out/search/`, one folder each, with their `summary.json`). What the search is and how the defaults",
        "were chosen from it: [reproduction.md](reproduction.md#the-open-inputs-chosen-by-search).",
        "",
        f"A 2^(5-2) fractional factorial design, 8 points, each on seeds 1-{seeds} sheared to 15 %; every",
        "other input at its default. Generators: floaters = disks x stiffness, damping = disks x compaction",
        "(a main effect is aliased with two-factor interactions only). Each point is judged on its means",
        "over the seeds. Points whose preparation is the paper's come first: \"a few floating particles are",
        "eliminated\", so a packing dense enough to have few (a frictionless compaction) and its floaters",
        "deleted, not kept; then points are ordered by the targets met, then by the mean relative distance to",
        "the paper's peak, cracks at 4, 9 and 15 % and the middle of the peak-strain window.",
        "",
        "| disks | stiffness | compaction mu | floaters | damping | bonds | peak (MPa) | peak strain (%) | cracks 4 / 9 / 15 % "
        "| residual / peak | largest drop / peak | band / uniform | deleted | porosity | targets met | distance |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for t in table:
        lv, m = t["levels"], t["mean"]
        lines.append(
            f"| {lv['disks']} | {lv['stiffness']} | {lv['compaction']} | {lv['floaters']} | {lv['damping']} "
            f"| {m['bonds']:.0f} | {m['peak']:.2f} | {100 * m['peak_strain']:.2f} "
            f"| {m['cracks_04']:.0f} / {m['cracks_09']:.0f} / {m['cracks_15']:.0f} | {m['residual_share']:.2f} "
            f"| {m['largest_drop']:.2f} | {m['band_ratio']:.1f} | {100 * m['removed_share']:.1f} % "
            f"| {m['porosity']:.3f} | {sum(t['met'].values())} of {len(targets)} "
            f"| {100 * t['distance']:.0f} % |")
    lines += ["", "The paper: peak 6.7 MPa; cracks 232 / 1405 / 1940; the targets, each on the means:", ""]
    lines += [f"- {name}" for name in targets]
    lines += ["", "Targets met by the first point:", ""]
    lines += [f"- {name}: {'yes' if ok else 'no'}" for name, ok in table[0]["met"].items()]
    lines += ["", "## Main effects", "", "Mean at the high level minus mean at the low level, over the 8 points.", "",
              "| factor (low -> high) | peak (MPa) | peak strain (%) | cracks 15 % | residual / peak "
              "| largest drop / peak | bonds |", "|---|---|---|---|---|---|---|"]
    for f, e in main_effects.items():
        _, low, high = FACTORS[f]
        lines.append(f"| {f} ({low} -> {high}) | {e['peak']:+.2f} | {100 * e['peak_strain']:+.2f} "
                     f"| {e['cracks_15']:+.0f} | {e['residual_share']:+.2f} | {e['largest_drop']:+.2f} "
                     f"| {e['bonds']:+.0f} |")
    lines += ["", "## Every run", "", "| point | seed | peak (MPa) | peak strain (%) | cracks 4 / 9 / 15 % "
              "| residual / peak | largest drop / peak | deleted | porosity |", "|---|---|---|---|---|---|---|---|---|"]
    for t in table:
        lv = t["levels"]
        label = " ".join(f"{v}" for v in lv.values())
        for s, m in enumerate(t["seeds"], 1):
            lines.append(f"| {label} | {s} | {m['peak']:.2f} | {100 * m['peak_strain']:.2f} "
                         f"| {m['cracks_04']:.0f} / {m['cracks_09']:.0f} / {m['cracks_15']:.0f} "
                         f"| {m['residual_share']:.2f} | {m['largest_drop']:.2f} | {100 * m['removed_share']:.1f} % "
                         f"| {m['porosity']:.3f} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
