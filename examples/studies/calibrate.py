#!/usr/bin/env python3
"""The grain scale, calibrated (docs/reproduction.md, "The grain scale"): the one input the paper leaves open
that sets the peak. On one packing, peak x d_mean / R_nb is about constant, and d_mean goes as 1 / sqrt(N) for
N disks generated in the paper's box, so the peak goes about as sqrt(N). Each point is N disks on seeds 1-3,
sheared until 1 % of axial strain past the peak (--stop-past-peak); the next N is found by the square-root
rule fitted to every point so far (next_count), until the fit has settled (the next count within --settle of
the last) on a point whose seeds' mean peak is within --tolerance of the paper's 6.7 MPa: the seeds' spread,
0.2-0.7 MPa at one count, is larger than any finer tolerance could resolve. Writes RECORD (JSON: every point, the value found) and prints the table and the value for
examples/apps/biaxial/options.hpp (calibrated_particles).

usage: calibrate.py BIAXIAL OUT RECORD [--start N] [--target MPa] [--tolerance X] [--settle X] [--seeds N]
                    [--jobs N] [--points N]"""
import argparse
import concurrent.futures as futures
import json
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from runs import run_one  # noqa: E402 (a run already in OUT with the same arguments is reused)

PAPER_PEAK = 6.7  # MPa, An et al. (2018), Fig. 12
PAST_PEAK = "0.01"  # axial strain sheared past the peak: enough to know it is the peak, a third of a full run


def next_count(points, target):
    """The next disk count from the points so far [(N, mean peak), ...]: the square-root rule, peak = c sqrt(N),
    with c fitted by least squares to every point (a secant through the origin; with one point, through it).
    The seeds' spread, about 0.3-0.7 MPa, would send a secant through the last two points anywhere: the fit to
    all of them averages it."""
    c = sum(p * math.sqrt(n) for n, p in points) / sum(n for n, _ in points)
    return max(50, round((target / c) ** 2))


def settled(n, following, mean, target, tolerance, settle):
    """Whether the count n is the answer: the fit's next count within `settle` of it, and its mean peak within
    `tolerance` of the target."""
    return abs(following / n - 1) <= settle and abs(mean / target - 1) <= tolerance


def run_point(biaxial, out, n, seeds, jobs):
    args = {f"n{n}_s{s}": ["--particles", str(n), "--seed", str(s), "--stop-past-peak", PAST_PEAK]
            for s in range(1, seeds + 1)}
    with futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        list(pool.map(lambda k: run_one(biaxial, out, k, args[k]), args))
    peaks, strains, kept = [], [], []
    for k in args:
        with open(os.path.join(out, k, "summary.json")) as f:
            s = json.load(f)
        peaks.append(s["peak_deviatoric_stress_mpa"])
        strains.append(s["axial_strain_at_peak"])
        kept.append(s["particles"])
    return {"particles_generated": n, "peaks_mpa": peaks, "peak_mean_mpa": statistics.mean(peaks),
            "peak_sd_mpa": statistics.stdev(peaks) if len(peaks) > 1 else 0.0,
            "strain_at_peak_mean": statistics.mean(strains), "particles_kept_mean": statistics.mean(kept)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("biaxial")
    ap.add_argument("out")
    ap.add_argument("record")
    ap.add_argument("--start", type=int, default=3000, help="disks generated at the first point")
    ap.add_argument("--target", type=float, default=PAPER_PEAK, help="mean peak sought, MPa")
    ap.add_argument("--tolerance", type=float, default=0.05, help="of the mean peak, relative")
    ap.add_argument("--settle", type=float, default=0.01, help="of the fitted count, relative")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--points", type=int, default=6, help="most points tried")
    a = ap.parse_args()
    if (a.start < 50 or a.target <= 0 or not 0 < a.tolerance < 1 or not 0 < a.settle < 1 or a.seeds < 1 or
            a.jobs < 1 or a.points < 1):
        sys.exit("calibrate.py: --start must be >= 50, --target > 0, --tolerance and --settle in (0, 1), "
                 "--seeds, --jobs and --points >= 1")
    os.makedirs(a.out, exist_ok=True)
    points, found, n = [], None, a.start
    for _ in range(a.points):
        p = run_point(a.biaxial, a.out, n, a.seeds, a.jobs)
        points.append(p)
        print(f"calibrate.py: {n} disks generated ({p['particles_kept_mean']:.0f} kept): peak "
              f"{p['peak_mean_mpa']:.2f} +- {p['peak_sd_mpa']:.2f} MPa at {100 * p['strain_at_peak_mean']:.2f} %",
              file=sys.stderr)
        following = next_count([(q["particles_generated"], q["peak_mean_mpa"]) for q in points], a.target)
        if settled(n, following, p["peak_mean_mpa"], a.target, a.tolerance, a.settle):
            found = n
            break
        if any(q["particles_generated"] == following for q in points):
            break  # the fit returns to a point already run and it misses: the nearest is the answer
        n = following
    best = next(q for q in points if q["particles_generated"] == found) if found is not None else min(
        points, key=lambda q: abs(q["peak_mean_mpa"] / a.target - 1))
    result = {"target_mpa": a.target, "tolerance": a.tolerance, "settle": a.settle, "seeds": a.seeds, "stop_past_peak": float(PAST_PEAK),
              "converged": found is not None, "calibrated_particles": best["particles_generated"], "points": points}
    os.makedirs(os.path.dirname(os.path.abspath(a.record)), exist_ok=True)
    with open(a.record, "w") as f:
        json.dump(result, f, indent=1)
    print("| disks generated | kept (mean) | peak, MPa (seeds) | mean +- sd | strain at peak |")
    print("|---|---|---|---|---|")
    for q in points:
        print(f"| {q['particles_generated']} | {q['particles_kept_mean']:.0f} | "
              f"{', '.join(f'{x:.2f}' for x in q['peaks_mpa'])} | {q['peak_mean_mpa']:.2f} +- {q['peak_sd_mpa']:.2f} | "
              f"{100 * q['strain_at_peak_mean']:.2f} % |")
    verdict = "within" if found is not None else "NOT within"
    print(f"calibrated_particles = {best['particles_generated']} (mean peak {best['peak_mean_mpa']:.2f} MPa, "
          f"{verdict} {100 * a.tolerance:g} % of {a.target:g} MPa); set it in examples/apps/biaxial/options.hpp")
    return 0 if found is not None else 1


if __name__ == "__main__":
    sys.exit(main())
