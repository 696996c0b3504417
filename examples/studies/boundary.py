#!/usr/bin/env python3
"""The boundary study: the default sample sheared between the paper's rigid side walls and between segmented ones
(biaxial --side-walls segmented), seeds 1-3, and docs/boundary_study.md with its figures written from the runs'
committed files (docs/img/boundary/runs/NAME/: summary.json and the stress_strain.csv columns the page reads).

usage: boundary.py BIAXIAL OUT DOCS [--jobs N]   run (or reuse: a run in OUT with the same arguments is not run
                                                again), copy each finished run's files into DOCS, write the page
       boundary.py --check DOCS                  exit 1 (naming the first difference) unless the page and its
                                                figures are what the committed files give

A run that is missing or failed is named on the page; the page is written from the runs that finished."""
import statistics

from boundary_runs import BOUNDARIES, SEEDS, boundary_runs, name
from figures import group_plot
from measures import plus_minus, seed_groups
from study_pages import Study, main

COLUMNS = ("axial_strain", "deviatoric_stress_mpa", "volumetric_strain", "microcracks", "sigma_3_mpa")
PAGE = "boundary_study.md"


def sigma_3_departure(run):
    """The largest departure of sigma_3 from the confining stress after the peak, over the confining stress."""
    s, t = run["summary"], run["table"]
    target = s["parameters"]["confining"]
    after = [q for x, q in zip(t["axial_strain"], t["sigma_3_mpa"]) if x > s["axial_strain_at_peak"]]
    return max(abs(q - target) for q in after) / target if after else 0.0


def measures(run):
    s, b = run["summary"], run["summary"]["behaviour"]
    c = s["microcracks_at_strain_percent"]
    return {"peak": s["peak_deviatoric_stress_mpa"], "peak_strain": 100 * s["axial_strain_at_peak"],
            "drop": b["largest_drop_within_1pct"], "drop_from": 100 * b["largest_drop_from_strain"],
            "residual": b["residual_share_12_15"], "c04": c["04"], "c09": c["09"], "c15": c["15"],
            "band": b["crack_band_share"], "band_uniform": b["crack_band_share_if_uniform"],
            "angle": b["crack_band_angle_deg"], "box": b["volumetric_strain_box"],
            "material": b["volumetric_strain_material"],
            "gap": b["volumetric_strain_box"] - b["volumetric_strain_material"],
            "touching": b["side_wall_contacts"], "sigma_3": sigma_3_departure(run),
            "e_residual": s["energy_residual_relative"], "cpu": s["ns_per_particle_step_cpu"]}


def summary_segments(summary):
    """The segments a side of the segmented runs (the same for every run: the option's default unless given)."""
    return summary["parameters"]["side_segments"]


def group_row(what, names, g):
    """The results table's row of one boundary: mean ± sd of its seeds' measures g (columns of them)."""
    pm, mean = plus_minus, statistics.fmean
    return (f"| {what} | {len(names)} | {pm(g['peak'], '.2f')} | {pm(g['peak_strain'], '.2f')} | "
            f"{pm(g['drop'], '.3f')} | {pm(g['residual'], '.3f')} | "
            f"{mean(g['c04']):.0f} / {mean(g['c09']):.0f} / {mean(g['c15']):.0f} | {pm(g['band'], '.2f')} | "
            f"{pm(g['box'], '.3f')} | {pm(g['material'], '.3f')} | {mean(g['touching']):.0f} | "
            f"{max(g['sigma_3']):.3f} (max) |")


def run_row(k, m):
    """The table's row of the run k, from its measures m."""
    return (f"| {k} | {m['peak']:.2f} | {m['peak_strain']:.2f} | {m['drop']:.3f} ({m['drop_from']:.1f}) | "
            f"{m['residual']:.3f} | {m['c04']} / {m['c09']} / {m['c15']} | {m['band']:.2f} ({m['angle']:.0f}°) | "
            f"{m['box']:.3f} / {m['material']:.3f} | {m['touching']} | {m['sigma_3']:.3f} | {m['e_residual']:.1e} | "
            f"{m['cpu']:.1f} |")


def label(boundary):
    return "rigid side walls (paper)" if boundary == "rigid" else "segmented side walls"


def figures(data, img):
    """The deviatoric stress, the box's volumetric strain and sigma_3 against strain, mean and range of the seeds."""
    groups = [(label(b), [data[name(b, s)] for s in SEEDS if name(b, s) in data]) for b in BOUNDARIES]
    groups = [(k, g) for k, g in groups if g]
    for column, file, title, ylabel in (
            ("deviatoric_stress_mpa", "stress_strain.svg", "Deviatoric stress, mean and range of the seeds",
             "sigma_1 - sigma_3 (MPa)"),
            ("volumetric_strain", "volumetric_strain.svg", "Volumetric strain of the box (compression positive)",
             "1 - A / A_0"),
            ("sigma_3_mpa", "sigma_3.svg", "sigma_3 on the side walls (the segments' mean)", "sigma_3 (MPa)"),
            ("microcracks", "microcracks.svg", "Microcracks, mean and range of the seeds", "broken bonds")):
        group_plot(f"{img}/{file}", title, ylabel, groups, column)


def page(data):
    lines = []
    add = lines.append
    ran = {k: measures(v) for k, v in data.items()}
    missing = [k for k in boundary_runs() if k not in data]
    first = next(iter(data.values()))["summary"]
    n = summary_segments(first)
    height = first["sample_height_m"]
    add("<!-- Written by examples/studies/boundary.py from the runs' files under docs/img/boundary/runs: "
        "run ./examples/studies/boundary.sh, do not edit. -->")
    add("# The lateral boundary: rigid against segmented side walls")
    add("")
    add("What the side walls do to the failure of the default biaxial sample ([biaxial.md](biaxial.md): "
        f"{first['particles_generated']} disks generated, {first['particles']} kept on seed 1, confining "
        f"{first['parameters']['confining']:g} MPa, sheared to {100 * first['parameters']['strain_end']:g} %): "
        "`biaxial --seed S` between the paper's rigid full-height side walls, against `biaxial --seed S "
        f"--side-walls segmented`, each side cut into {n} segments "
        f"({1000 * height / n:.0f} mm, about {height / n / (2 * first['mean_radius_m']):.0f} mean diameters, at "
        "the start) each held at sigma_3 by its own servo, seeds "
        f"{', '.join(map(str, SEEDS))}. Why segments and not a bonded membrane, and how a segment's ends behave: "
        "[biaxial.md](biaxial.md#side-walls-rigid-or-segmented). Both prepare the sample between the rigid "
        "walls; the segments take over at the start of shearing, at the walls' place. Every number and figure "
        "here is written by one command, `./examples/studies/boundary.sh` (the runs go to `out/boundary/`, "
        "two at a time under `nice`; a finished run is not run again), from each run's `summary.json` and the "
        "columns of its `stress_strain.csv` kept under `img/boundary/runs/`; the test `boundary.study.page` "
        "checks that this page is what those files give.")
    add("")
    if missing:
        add(f"**Missing runs** (not finished when the page was written): {', '.join(missing)}. Their groups are "
            "averaged over the seeds that ran.")
        add("")
    add("## Results, mean ± sd of the seeds")
    add("")
    add("Largest fall: the largest fall of the deviatoric stress within 1 % of axial strain anywhere after the "
        "peak, over the peak. Residual: the mean deviatoric stress over 12-15 %, over the peak. Cracks: broken "
        "bonds at 4 / 9 / 15 %. Band: the share of the cracks in their densest band 4 mean diameters wide "
        "(`behaviour.crack_band_share`; spread like the disks they would put about "
        f"{statistics.fmean(m['band_uniform'] for m in ran.values()):.2f} there), and its angle. Box: the box's "
        "volumetric strain at 15 %, 1 - A / A_0 with the segments' mean places (negative: dilation); material: "
        "that of the area the disks occupy (`behaviour.volumetric_strain_material`). Touching: disks on the side "
        "walls at the end. sigma_3: the largest departure of the side walls' mean stress from the confining "
        "stress after the peak, over it.")
    add("")
    add("| side walls | runs | peak (MPa) | at (%) | largest fall | residual 12-15 % | cracks 4 / 9 / 15 % | band "
        "| box vol. strain | material vol. strain | touching | sigma_3 departure |")
    add("|---|---|---|---|---|---|---|---|---|---|---|---|")
    groups = list(seed_groups(ran, BOUNDARIES, name, SEEDS))
    summary = {b: {k: statistics.fmean(v) for k, v in g.items()} for b, _, g in groups if g}
    for b, names, g in groups:
        add(group_row(label(b), names, g) if g else f"| {label(b)} | 0 | | | | | | | | | | |")
    add("")
    add("Every run, one row each:")
    add("")
    add("| run | peak (MPa) | at (%) | largest fall (from %) | residual 12-15 % | cracks 4 / 9 / 15 % | band (angle) | "
        "box / material vol. strain | touching | sigma_3 departure | energy residual | CPU ns / particle step |")
    add("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for k in sorted(boundary_runs()):
        add(run_row(k, ran[k]) if k in ran else f"| {k} | missing | | | | | | | | | | |")
    add("")
    angles = {b: [f"{ran[name(b, s)]['angle']:.0f}°" for s in SEEDS if name(b, s) in ran] for b in BOUNDARIES}
    verdict(add, summary, first, angles)
    add("")
    add("## Figures")
    add("")
    for file, what in (("stress_strain", "deviatoric stress against axial strain"),
                       ("volumetric_strain", "the box's volumetric strain against axial strain"),
                       ("sigma_3", "sigma_3 against axial strain"),
                       ("microcracks", "microcracks against axial strain")):
        add(f"![{what}](img/boundary/{file}.svg)")
        add("")
    add("Crack pattern at 15 % axial strain (the biaxial's own picture, `microcracks_15.svg`; the box drawn at the "
        "side walls' mean places):")
    add("")
    for s in SEEDS:
        for b in BOUNDARIES:
            if name(b, s) in data:
                add(f"{label(b)}, seed {s}:")
                add("")
                add(f"![cracks at 15 %, {label(b)}, seed {s}](img/boundary/cracks_15_{name(b, s)}.svg)")
                add("")
    return "\n".join(lines).rstrip()


def verdict(add, summary, first, angles):
    """What the segments change, in the measures' own terms. `first`: a run's summary, for the sample's size;
    `angles`: boundary -> the densest band's angle on each seed."""
    if set(summary) != set(BOUNDARIES):
        return
    r, g = summary["rigid"], summary["segmented"]
    # The material's measure counts whole grid cells 2 mean diameters wide that hold a disk centre
    # (biaxial.md, behaviour): one column of them along each side is this share of the box.
    column = 2 * 2 * (2 * first["mean_radius_m"]) / first["sample_width_m"]
    add("## What the segments change")
    add("")
    add(f"- **Box against material.** Between rigid walls the box dilates {-r['box']:.3f} while the material "
        f"dilates {-r['material']:.3f} (a gap of {-r['gap']:.3f}: the walls follow the first bulge and the box "
        f"holds voids the disks do not fill); between segments the box dilates {-g['box']:.3f} and the material "
        f"{-g['material']:.3f} (a gap of {-g['gap']:.3f}). "
        + ("The segments close most of the gap: each follows the material beside it."
           if abs(g["gap"]) < 0.5 * abs(r["gap"]) else
           "The gap stays: the segments follow the bulge too, each at its own height.")
        + f" The material's measure resolves the boundary to a column of its cells along each side, {column:.3f} of "
        "the box's area: a gap smaller than that is within what it can tell.")
    add(f"- **Contact with the sample.** At 15 % {g['touching']:.0f} disks touch the segments, against "
        f"{r['touching']:.0f} on the rigid walls.")
    add(f"- **Residual and fall.** The residual at 12-15 % is {g['residual']:.3f} of the peak between segments, "
        f"{r['residual']:.3f} between rigid walls; the largest fall within 1 % {g['drop']:.3f} against "
        f"{r['drop']:.3f}; the peak {g['peak']:.2f} MPa against {r['peak']:.2f} MPa "
        f"({100 * (g['peak'] / r['peak'] - 1):+.1f} %), at {g['peak_strain']:.2f} % against {r['peak_strain']:.2f} %.")
    add(f"- **Cracks.** {g['c15']:.0f} at 15 % between segments, {r['c15']:.0f} between rigid walls; "
        f"{g['band']:.2f} of them in the densest band against {r['band']:.2f}, at {', '.join(angles['segmented'])} "
        f"from the horizontal on seeds {', '.join(map(str, SEEDS))} between segments, {', '.join(angles['rigid'])} "
        "between rigid walls (the pictures below).")
    add(f"- **sigma_3.** The segments' mean stays within {g['sigma_3']:.3f} of the confining stress after the "
        f"peak (mean of the seeds' largest departures), the rigid walls within {r['sigma_3']:.3f}.")
    add(f"- **Cost.** The shearing's CPU time per particle step is {g['cpu'] / r['cpu']:.2f} times the rigid walls' "
        "(means of the seeds; whole-process timing on a shared machine, two runs at a time: a rough ratio). The "
        f"segments add {2 * summary_segments(first) - 2} walls to the 4; which part of the step they cost was not "
        "profiled.")
    add(f"- **Calibration.** The grain scale was calibrated between rigid walls (the mean peak of seeds 1-3 within "
        f"5 % of the paper's 6.7 MPa: {r['peak']:.2f} MPa here); "
        f"between segments the mean peak is {g['peak']:.2f} MPa, {100 * (g['peak'] / 6.7 - 1):+.1f} % from the "
        f"paper's (the rigid walls' {100 * (r['peak'] / 6.7 - 1):+.1f} %); the calibration was not redone for the "
        "segments.")


STUDY = Study("boundary.py", PAGE, "boundary", boundary_runs(), COLUMNS,
              {name(b, s) for b in BOUNDARIES for s in SEEDS}, page, figures)

if __name__ == "__main__":
    main(STUDY, __doc__.split("\n")[0])
