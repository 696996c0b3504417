#!/usr/bin/env python3
"""The softening study: the default sample with softening bonds (docs/laws/softening.md) over a range of fracture
energies against the paper's brittle bond, seeds 1-3, and docs/softening_study.md with its figures written from
the runs' committed files (docs/img/softening/runs/NAME/: summary.json, the stress_strain.csv columns the page
reads and the run's arguments).

usage: softening.py BIAXIAL OUT DOCS [--jobs N]   run (or reuse: a run in OUT or committed in DOCS with the same
                                                 arguments is not run again), copy each finished run's files into
                                                 DOCS, write the page
       softening.py --check DOCS                  exit 1 (naming the first difference) unless the page and its
                                                 figures are what the committed files give

A run that is missing or failed is named on the page; the page is written from the runs that finished. --check
also refuses a figure that is not well-formed SVG."""
import math
import os
import statistics
import sys

from figures import group_plot
from measures import at_strain, plus_minus, seed_groups
from softening_runs import (BRITTLE, CONFINED_GF, CONFINED_GROUPS, CONFINED_STRAIN_END, CONFINING, FRACTURE_ENERGIES,
                             GROUPS, ROLLING_ENERGIES, SEEDS, confined, name, softening_runs)
from study_pages import Study, main

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools", "plot"))
import plot  # noqa: E402 (examples/tools/plot: CSV tables, SVG line plots)

COLUMNS = ("axial_strain", "deviatoric_stress_mpa", "volumetric_strain", "microcracks", "e_boundary", "e_bond",
           "e_residual")  # the stress_strain.csv columns kept
GRADUAL_DROP = 0.3  # a gradual failure's largest fall within 1 % of strain is below 0.3 of the peak
MEASURED_BEFORE_END = 3  # % of strain: a group whose peak comes later has not shown its fall (softening.md: at 5 J)
GROWING_SHARE = 0.25  # cracks still growing: more than this share of the cracks at 15 % form after the largest fall
PAGE = "softening_study.md"
FAMILIES = ((False, FRACTURE_ENERGIES), (True, ROLLING_ENERGIES))  # (the rolling bond softens, its G_f)


def label(group):
    if confined(group):
        return f"{label(group[0])}, {group[1]} MPa"
    if group is BRITTLE:
        return "brittle (paper)"
    gf, rolls = group
    return f"G_f = {gf} J, rolling too" if rolls else f"G_f = {gf} J"


def growing_share(run):
    """The share of the cracks at the end that formed after the largest fall within 1 % of strain (from its start
    plus 1 %): 0 when every crack came in that fall or before it."""
    s = run["summary"]
    final = s["microcracks_final"]
    return (final - at_strain(run, "microcracks", s["behaviour"]["largest_drop_from_strain"] + 0.01)) / final if final else 0.0


def measures(run):
    s, b = run["summary"], run["summary"]["behaviour"]
    c, m = s["microcracks_at_strain_percent"], s["microcracks_by_mode"]
    return {"peak": s["peak_deviatoric_stress_mpa"], "peak_strain": 100 * s["axial_strain_at_peak"],
            "confining": s["parameters"]["confining"],
            "strain_end": 100 * s["parameters"]["strain_end"],
            "drop": b["largest_drop_within_1pct"], "drop_from": 100 * b["largest_drop_from_strain"],
            "residual": b["residual_share_12_15"], "c04": c["04"], "c09": c["09"], "c15": c["15"],
            "growing": growing_share(run), "tension": m["tension"], "shear": m["shear"], "rolling": m["rolling"],
            "e_bond": s["energies_final_j"]["e_bond"], "e_residual": s["energy_residual_relative"],
            "cpu": s["ns_per_particle_step_cpu"]}


def gradual(m):
    """A failure, and a gradual one: the peak more than 1 % of strain before the end of the test (a sample still
    hardening at the end has not failed), the largest fall after it below GRADUAL_DROP, the cracks still growing."""
    return m["peak_strain"] < m["strain_end"] - 1 and m["drop"] < GRADUAL_DROP and m["growing"] > GROWING_SHARE


def figures(data, img):
    """For each family against the brittle bond: the stress and the cracks against strain (mean and range of the
    seeds, figures.group_plot), and the failure measures against G_f."""
    for rolls, energies in FAMILIES:
        groups = [(label(gf), [data[name(gf, s)] for s in SEEDS if name(gf, s) in data])
                  for gf in (BRITTLE,) + tuple((g, rolls) for g in energies)]
        groups = [(k, g) for k, g in groups if g]
        for column, file, title, ylabel in (
                ("deviatoric_stress_mpa", "stress_strain", "Deviatoric stress", "sigma_1 - sigma_3 (MPa)"),
                ("microcracks", "microcracks", "Microcracks", "broken bonds")):
            group_plot(os.path.join(img, figure(file, rolls)), f"{title}, {family(rolls)} (seeds' mean, range)",
                       ylabel, groups, column)
        against_gf(data, img, rolls)
    groups = [(label(g), [data[name(g, s)] for s in SEEDS if name(g, s) in data]) for g in confinement_groups()]
    groups = [(k, g) for k, g in groups if g]
    if groups:
        group_plot(os.path.join(img, "stress_strain_confining.svg"), "Deviatoric stress against the confining stress "
                   "(seeds' mean, range)", "sigma_1 - sigma_3 (MPa)", groups, "deviatoric_stress_mpa")


def confinement_groups():
    """The brittle bond and every bond softening at CONFINED_GF, at the default sample's confining stress (the groups
    of the families) and at each of CONFINING."""
    bonds = (BRITTLE, (CONFINED_GF, True))
    return bonds + tuple(g for c in CONFINING for g in CONFINED_GROUPS if g[1] == c)


def resolved(gf, low, high):
    """Whether G_f resolves the softening slope (G_f >= R_nb^2 / K_n) over the R_nb range's [low, high] of it."""
    if gf >= high:
        return "resolves it at every R_nb"
    return "resolves it at no R_nb" if gf < low else f"resolves it only where R_nb^2 / K_n < {gf:g} J"


def figure(what, rolls):
    return f"{what}_rolling.svg" if rolls else f"{what}.svg"


def family(rolls):
    return "every bond softening" if rolls else "the normal and shear bonds softening"


def against_gf(data, img, rolls):
    """The largest fall, the residual and the growing share against log10 G_f (mean and range of the seeds) of one
    family, the brittle bond's means dashed, the gradual failure's 0.3 dotted."""
    ran = {k: measures(v) for k, v in data.items()}
    gfs = [(g, rolls) for g in dict(FAMILIES)[rolls] if any(name((g, rolls), s) in ran for s in SEEDS)]
    if not gfs:
        return
    x = [math.log10(float(g)) for g, _ in gfs]
    series = [(f"gradual: fall below {GRADUAL_DROP}", "#888888", [x[0], x[-1]], [GRADUAL_DROP] * 2, None, None, "2,3")]
    for k, (key, lab) in enumerate((("drop", "largest fall"), ("residual", "residual 12-15 %"),
                                    ("growing", "cracks after the fall"))):
        v = [[ran[name(g, s)][key] for s in SEEDS if name(g, s) in ran] for g in gfs]
        series.append((lab, plot.COLOURS[k], x, [statistics.fmean(a) for a in v], [min(a) for a in v],
                       [max(a) for a in v], ""))
        brittle = [ran[name(BRITTLE, s)][key] for s in SEEDS if name(BRITTLE, s) in ran]
        if brittle:
            series.append((f"{lab}, brittle", plot.COLOURS[k], [x[0], x[-1]], [statistics.fmean(brittle)] * 2,
                           None, None, "6,4"))
    plot.line_plot(os.path.join(img, figure("against_gf", rolls)), f"Failure against G_f, {family(rolls)} (seeds' "
                   "mean, range)", "log10 G_f (J)",
                   "fraction (of the peak; of the cracks)", series, xscale=1.0)


def verdict(add, ran, summary, rolls):
    """Whether some G_f of one family makes the sample fail gradually, and what the runs say about why (or why not)."""
    gfs = [(g, rolls) for g in dict(FAMILIES)[rolls] if (g, rolls) in summary]
    if not gfs or BRITTLE not in summary:
        return
    every = [g for g in gfs if all(gradual(ran[n]) for n in summary[g][1])]
    some = [g for g in gfs if any(gradual(ran[n]) for n in summary[g][1])]
    runs = sum(gradual(ran[n]) for g in gfs for n in summary[g][1])
    b, top = summary[BRITTLE][0], summary[gfs[-1]][0]
    # A group whose peak comes within 1 % of the end of the test has no measured fall after it.
    failing = [g for g in gfs if summary[g][0]["peak_strain"] < summary[g][0]["strain_end"] - 1] or gfs
    drops = [summary[g][0]["drop"] for g in failing]
    best = max(gfs, key=lambda g: summary[g][0]["residual"])
    lowest = min(failing, key=lambda g: summary[g][0]["drop"])
    if every:
        text = f"**Verdict**: {', '.join(label(g) for g in every)} makes the sample fail gradually on every seed"
    elif some:
        text = (f"**Verdict**: some runs fail gradually ({runs} of {sum(len(summary[g][1]) for g in gfs)}: "
                f"{', '.join(label(g) for g in some)}), no fracture energy on every seed")
    else:
        text = (f"**Verdict**: none of the fracture energies tried makes the sample fail gradually ({runs} of "
                f"{sum(len(summary[g][1]) for g in gfs)} runs are)")
    late = [g for g in gfs if g not in failing]
    add(text + f": the mean largest fall is {min(drops):.3f}-{max(drops):.3f} of the peak (lowest at "
        f"{label(lowest)}), against the brittle bond's {b['drop']:.3f}"
        + (f"; at {', '.join(label(g) for g in late)} the mean peak comes within 1 % of the end of the test, so no "
           "fall after it is measured" if late else "") + ".")
    add("")
    if not rolls:
        add("Why, as the modes say: the fall comes with bonds that fail in rolling. As G_f rises, fewer bonds fail in "
            "tension or shear "
            f"({b['tension'] + b['shear']:.0f} per run with the brittle bond, {top['tension'] + top['shear']:.0f} at "
            f"{label(gfs[-1])}) and more in rolling ({b['rolling']:.0f}, {top['rolling']:.0f}): the bonds that soften "
            "survive in tension and shear until their rolling strength (Eq. 11's theta_0', Eq. 9's M_0) is reached, "
            "and that break is brittle, as the paper's. What the softening does give: the residual stress at "
            f"12-15 % rises from {b['residual']:.3f} to {summary[best][0]['residual']:.3f} of the peak "
            f"({label(best)}), the peak from {b['peak']:.2f} to {top['peak']:.2f} MPa ({label(gfs[-1])}), and the "
            f"energy the bonds take from {b['e_bond']:.0f} J to {top['e_bond']:.0f} J. The next section softens the "
            "rolling bond too.")
    else:
        first = summary[gfs[0]][0]
        add("Why, as the runs say: with every bond softening, the fracture energy moves the sample from snapping to "
            f"hardening. At {label(gfs[0])} the peak is {first['peak']:.2f} MPa at {first['peak_strain']:.1f} % "
            f"and the largest fall {first['drop']:.3f} of it; at {label(gfs[-1])} the peak is {top['peak']:.2f} MPa "
            f"at {top['peak_strain']:.1f} %, {top['c15']:.0f} bonds broken at 15 % (the brittle bond: "
            f"{b['c15']:.0f}), and the bonds take E_b = {top['e_bond']:.0f} J against {b['e_bond']:.0f} J (most "
            "of it the damage of bonds that soften and do not break). A bond in rolling now needs a rotation of "
            "about 2 G_f^r / M_p to break instead of breaking at Eq. 11's theta_0', and the larger G_f^r the "
            "later the sample's band forms: the fall is traded for a higher and later peak, not removed, over "
            "the fracture energies tried.")
    add("")
    cpu = [c for g in gfs for c in summary[g][2]]
    text = "What it costs: "
    if cpu:
        text += (f"the shearing's CPU time per particle step is {statistics.fmean(cpu):.2f} times the brittle bond's "
                 f"({min(cpu):.2f}-{max(cpu):.2f} over the {len(cpu)} pairs of runs on one seed; whole-process timing "
                 "on a shared machine, two runs at a time, and the runs of a family not always beside the brittle "
                 "bond's: a rough ratio; the cost per contact alone is the contact "
                 "benchmark's, [performance.md](performance.md)); and ")
    add(text + f"the calibrated sample is no longer calibrated: its peak moves by "
        + ", ".join(f"{100 * (summary[g][0]['peak'] / b['peak'] - 1):+.1f} %" for g in gfs)
        + f" ({', '.join(label(g) for g in gfs)}), so a study with softening bonds would calibrate the grain scale "
        "again (`--particles`, [biaxial.md](biaxial.md#conventions-the-paper-leaves-open)).")


def confinement(add, ran):
    """The section on the confining stress: the brittle bond and every bond softening at each confining stress, and
    what decides the fall."""
    add("## What the fall depends on: the confining stress")
    add("")
    add("The same sample prepared and sheared under a higher confining stress (`--confining`, MPa), with the paper's "
        f"brittle bond and with every bond softening at G_f = {CONFINED_GF} J, seeds {', '.join(map(str, SEEDS))}, "
        f"sheared to {100 * float(CONFINED_STRAIN_END):g} % (the rows at the default sample's confining stress are "
        "the groups above, sheared to 15 %; the sample's grain scale is the one calibrated at the default's):")
    add("")
    add("| bond | confining (MPa) | runs | peak (MPa) | at strain (%) | largest fall | residual 12-15 % | "
        "cracks 4 / 9 / 15 % | growing | gradual |")
    add("|---|---|---|---|---|---|---|---|---|---|")
    rows = {}
    for group, names, g in seed_groups(ran, confinement_groups(), name, SEEDS):
        bond = group[0] if confined(group) else group
        if g is None:
            add(f"| {label(bond)} | {group[1] if confined(group) else ''} | 0 | | | | | | | |")
            continue
        confining = f"{statistics.fmean(g['confining']):g}"
        rows[group] = ({k: statistics.fmean(v) for k, v in g.items()}, sum(gradual(ran[n]) for n in names), len(names))
        add(f"| {label(bond)} | {confining} | {len(names)} | {plus_minus(g['peak'], '.2f')} | "
            f"{plus_minus(g['peak_strain'], '.2f')} | {plus_minus(g['drop'], '.3f')} | {plus_minus(g['residual'], '.3f')} | "
            f"{statistics.fmean(g['c04']):.0f} / {statistics.fmean(g['c09']):.0f} / {statistics.fmean(g['c15']):.0f} | "
            f"{plus_minus(g['growing'], '.2f')} | {rows[group][1]} of {len(names)} |")
    add("")
    said = []
    for c in CONFINING:
        pair = [g for g in CONFINED_GROUPS if g[1] == c and g in rows]
        if pair:
            said.append(f"at {c} MPa, " + " and ".join(f"{label(g[0])} {rows[g][0]['drop']:.3f} ({rows[g][1]} of "
                                                        f"{rows[g][2]} runs gradual)" for g in pair))
    low = [g for g in (BRITTLE, (CONFINED_GF, True)) if g in rows]
    if said and low:
        # How far each lever moves the mean largest fall: the confining stress (each bond over the confining stresses)
        # against the fracture energy (the default sample's family with every bond softening, brittle included).
        by_confining = [rows[g][0]["drop"] for g in rows if (g[0] if confined(g) else g) is BRITTLE]
        by_gf = [m["drop"] for m in gf_means(ran) if m["peak_strain"] < m["strain_end"] - MEASURED_BEFORE_END]
        spread = lambda v: max(v) - min(v) if v else 0.0
        add("What decides the fall: the mean largest fall, over the peak, is "
            + "; ".join(said) + "; at the default sample's confining stress, "
            + " and ".join(f"{label(g)} {rows[g][0]['drop']:.3f}" for g in low) + ". With the brittle bond the "
            f"confining stress moves the mean largest fall over {spread(by_confining):.3f} of the peak; over the "
            f"fracture energies tried with every bond softening (and the brittle bond; a group whose mean peak comes "
            f"within {MEASURED_BEFORE_END:g} % of strain of the end of its test left out, its fall not yet seen), "
            f"G_f moves it over {spread(by_gf):.3f}. "
            + ("The fall is the sample's more than the bonds': the bonded peak against the friction that holds once "
               "the band has formed, which the confining stress raises (the residual at 12-15 % in the table)."
               if spread(by_confining) > spread(by_gf) else
               "The fracture energy moves the fall as far as the confining stress does over the values tried."))
        add("")


def gf_means(ran):
    """The mean measures of the brittle bond and of each G_f of every bond softening, at the default sample's
    confining stress, over the seeds that ran."""
    means = []
    for g in (BRITTLE,) + tuple((e, True) for e in ROLLING_ENERGIES):
        names = [name(g, s) for s in SEEDS if name(g, s) in ran]
        if names:
            means.append({k: statistics.fmean(ran[n][k] for n in names)
                          for k in ("drop", "residual", "peak_strain", "strain_end")})
    return means


def page(data):
    lines = []
    add = lines.append
    ran = {k: measures(v) for k, v in data.items()}
    missing = [name(gf, s) for gf in GROUPS + CONFINED_GROUPS for s in SEEDS if name(gf, s) not in data]
    law = next(iter(data.values()))["summary"]["law"]
    kn = law["kn"]
    rnb = [v["summary"][k] for v in data.values() for k in ("rnb_min", "rnb_max")]
    e_peak = lambda r: r * r / (2 * kn)
    e_roll = lambda r: (3 ** 0.5 * r * law["width"] / 6) ** 2 / (2 * kn * law["width"] ** 2 / 12)
    add("<!-- Written by examples/studies/softening.py from the runs' files under docs/img/softening/runs: "
        "run ./examples/studies/softening.sh, do not edit. -->")
    add("# Softening bonds on the paper's sample")
    add("")
    first = next(iter(data.values()))["summary"]
    add("What the softening bonds ([laws/softening.md](laws/softening.md)) do to the default biaxial sample "
        f"([biaxial.md](biaxial.md): {first['particles_generated']} disks generated, confining "
        f"{first['parameters']['confining']:g} MPa, sheared to {100 * first['parameters']['strain_end']:g} %): "
        "`biaxial --seed S "
        "--bond softening --gf_n G --gf_s G` for G = " + ", ".join(f"{g} J" for g in FRACTURE_ENERGIES) +
        " (the same fracture energy in tension and shear, the paper's rolling bond), and `biaxial --seed S --bond "
        "softening --gf_n G --gf_s G --rolling softening --gf_r G` for G = "
        + ", ".join(f"{g} J" for g in ROLLING_ENERGIES) + " (every bond softening, rolling too), against the "
        f"paper's brittle bond (`biaxial --seed S`), seeds {', '.join(map(str, SEEDS))}; and both bonds (every bond "
        f"softening at G = {CONFINED_GF} J) under a confining stress of "
        + " and ".join(f"{c} MPa" for c in CONFINING) + f" (`--confining C --strain-end {CONFINED_STRAIN_END}`). "
        "Every number and figure here is written by one command, "
        "`./examples/studies/softening.sh` (the runs go to `out/softening/`, two at a time under `nice`; a "
        "finished run, there or committed here with the same arguments, is not run again), from each run's `summary.json` and the columns of its "
        "`stress_strain.csv` kept under `img/softening/runs/`; the test `softening.study.page` checks that this "
        "page is what those files give.")
    add("")
    if missing:
        add(f"**Missing runs** (not finished when the page was written): {', '.join(missing)}. Their groups are "
            "averaged over the seeds that ran.")
        add("")
    add(f"The biaxial's contacts take the particle convention ([biaxial.md](biaxial.md)): K_n = {kn / 1e6:g} MN/m "
        "per contact. A bond softens only if G_f^n exceeds the elastic energy at its strength, R_nb^2 / (2 K_n) "
        f"([laws/softening.md](laws/softening.md)); R_nb follows Eq. 12 from {min(rnb):.0f} N to {max(rnb):.0f} N "
        f"in these runs, so that energy is {e_peak(min(rnb)):.3f}-{e_peak(max(rnb)):.3f} J, and in shear "
        f"R_tb^2 / (2 K_s) = {law['rtb'] ** 2 / (2 * law['ks']):.3f} J. G_f = {FRACTURE_ENERGIES[0]} J is therefore "
        "brittle in tension wherever R_nb > "
        f"{(2 * kn * float(FRACTURE_ENERGIES[0])) ** 0.5:.0f} N, and softens elsewhere. In the first family the rolling "
        "bond is the paper's (Eq. 11): a bond that fails in rolling breaks as before. The softening slope is "
        "resolved by the contact's critical time step where G_f >= R_nb^2 / K_n "
        f"({2 * e_peak(min(rnb)):.3f}-{2 * e_peak(max(rnb)):.3f} J here; "
        "[laws/softening.md](laws/softening.md#validity-and-numerical-stability)): "
        + "; ".join(f"G_f = {g} J {resolved(float(g), 2 * e_peak(min(rnb)), 2 * e_peak(max(rnb)))}"
                    for g in FRACTURE_ENERGIES) + ". Where it is not, a bond snaps within a step or two while the "
        "energy still closes (the energy residual below). The rolling bond's elastic energy at its strength, "
        "(M_p - M_r)^2 / (2 K_r) with M_p - M_r = sqrt(3) R_nb B / 6 in compression and K_r = K_n B^2 / 12, is "
        f"{e_roll(min(rnb)):.3f}-{e_roll(max(rnb)):.3f} J here (B = {1e3 * law['width']:.3f} mm), so every G_f^r "
        "tried softens, and resolves its slope (G_f^r >= twice that) "
        + ("at every R_nb." if float(ROLLING_ENERGIES[0]) >= 2 * e_roll(max(rnb)) else "where R_nb is low enough."))
    add("")
    add("## Results, mean ± sd of the seeds")
    add("")
    add("Largest fall: the largest fall of the deviatoric stress within 1 % of axial strain anywhere after the "
        "peak, over the peak (`behaviour.largest_drop_within_1pct`). Residual: the mean deviatoric stress over "
        "12-15 %, over the peak. Cracks: broken bonds at 4 / 9 / 15 % (`microcracks_at_strain_percent`). Growing: "
        "the share of the cracks at 15 % that formed after the largest fall (later than 1 % of strain past its start). "
        "E_b: the bond energy "
        "the library booked (the stored energy released at the breaks, plus softening, Eq. 9), J. Residual energy: "
        "|e_residual| / e_boundary at the end. CPU: the shearing's CPU ns per particle step, over the brittle "
        "bond's on the same seed.")
    add("")
    add("| bond | runs | peak (MPa) | at strain (%) | largest fall | residual 12-15 % | cracks 4 / 9 / 15 % | growing "
        "| broken: tension / shear / rolling | E_b (J) | energy residual | CPU / brittle |")
    add("|---|---|---|---|---|---|---|---|---|---|---|---|")
    pm = plus_minus
    summary = {}
    for gf, names, g in seed_groups(ran, GROUPS, name, SEEDS):
        if g is None:
            add(f"| {label(gf)} | 0 | | | | | | | | | | |")
            continue
        cpu = [ran[name(gf, s)]["cpu"] / ran[name(BRITTLE, s)]["cpu"] for s in SEEDS
               if name(gf, s) in ran and name(BRITTLE, s) in ran]
        summary[gf] = ({k: statistics.fmean(v) for k, v in g.items()}, names, cpu)
        add(f"| {label(gf)} | {len(names)} | {pm(g['peak'], '.2f')} | {pm(g['peak_strain'], '.2f')} | "
            f"{pm(g['drop'], '.3f')} | {pm(g['residual'], '.3f')} | "
            f"{statistics.fmean(g['c04']):.0f} / {statistics.fmean(g['c09']):.0f} / {statistics.fmean(g['c15']):.0f}"
            f" | {pm(g['growing'], '.2f')} | {statistics.fmean(g['tension']):.0f} / "
            f"{statistics.fmean(g['shear']):.0f} / {statistics.fmean(g['rolling']):.0f} | {pm(g['e_bond'], '.1f')} | "
            f"{max(g['e_residual']):.1e} (max) | {(pm(cpu, '.2f') if cpu else 'n/a')} |")
    add("")
    add("Every run, one row each:")
    add("")
    add("| run | peak (MPa) | at (%) | largest fall (from %) | residual 12-15 % | cracks 4 / 9 / 15 % | growing | "
        "tension / shear / rolling | E_b (J) | energy residual | gradual |")
    add("|---|---|---|---|---|---|---|---|---|---|---|")
    for gf in GROUPS:
        for s in SEEDS:
            n = name(gf, s)
            if n not in ran:
                add(f"| {n} | missing | | | | | | | | | |")
                continue
            m = ran[n]
            add(f"| {n} | {m['peak']:.2f} | {m['peak_strain']:.2f} | {m['drop']:.3f} ({m['drop_from']:.1f}) | "
                f"{m['residual']:.3f} | {m['c04']} / {m['c09']} / {m['c15']} | {m['growing']:.2f} | "
                f"{m['tension']} / {m['shear']} / {m['rolling']} | {m['e_bond']:.1f} | {m['e_residual']:.1e} | "
                f"{'yes' if gradual(m) else 'no'} |")
    add("")
    add("## Does some fracture energy make the sample fail gradually?")
    add("")
    add(f"Gradual, in this study: a peak more than 1 % of strain before the end of the test (a sample still "
        f"hardening at 15 % has not failed), the largest fall within 1 % of strain after it below {GRADUAL_DROP} "
        f"of the peak, and the cracks still growing after the peak (here: more than {GROWING_SHARE} of the cracks at 15 % formed "
        "after the largest fall, not in it or before it), on every seed that ran.")
    add("")
    base = summary.get(BRITTLE)
    for rolls, energies in FAMILIES:
        add("### Every bond softening, rolling too" if rolls else "### The normal and shear bonds softening")
        add("")
        for gf in ((g, rolls) for g in energies):
            if gf not in summary:
                add(f"- {label(gf)}: no run finished.")
                continue
            mean, names, cpu = summary[gf]
            every = all(gradual(ran[n]) for n in names)
            text = (f"- {label(gf)}: {'**gradual** on every seed' if every else 'not gradual on every seed'} "
                    f"({sum(gradual(ran[n]) for n in names)} of {len(names)}): largest fall {mean['drop']:.3f} of the "
                    f"peak, growing {mean['growing']:.2f}, residual at 12-15 % {mean['residual']:.3f} of the peak")
            if base:
                b = base[0]
                text += (f"; against the brittle bond's {b['drop']:.3f}, {b['growing']:.2f} and {b['residual']:.3f}. "
                         f"The peak is {mean['peak']:.2f} MPa ({100 * (mean['peak'] / b['peak'] - 1):+.1f} %), at "
                         f"{mean['peak_strain']:.2f} % against {b['peak_strain']:.2f} %; {mean['c15']:.0f} cracks at "
                         f"15 % against {b['c15']:.0f}; the bonds take E_b = {mean['e_bond']:.1f} J against "
                         f"{b['e_bond']:.1f} J")
                if cpu:
                    text += f"; CPU per particle step {statistics.fmean(cpu):.2f} x the brittle bond's"
            add(text + ".")
        add("")
        shares = [(gf, summary[gf][0]["rolling"] / max(summary[gf][0]["c15"], 1))
                  for gf in (BRITTLE,) + tuple((g, rolls) for g in energies) if gf in summary]
        add("Which bonds fail: "
            + ("every bond softens, in tension, shear and rolling; " if rolls else
               "the softening parts here soften the normal and tangential bonds only; a bond that fails in rolling "
               "(Eq. 11) breaks as the paper's does, releasing what it holds at once; ")
            + "the rolling breaks are " + ", ".join(f"{100 * v:.0f} %" for _, v in shares)
            + " of the cracks at 15 % (" + ", ".join(label(gf) for gf, _ in shares) + ").")
        add("")
        verdict(add, ran, summary, rolls)
        add("")
    confinement(add, ran)
    add("## Figures")
    add("")
    for rolls, _ in FAMILIES:
        add(f"{family(rolls).capitalize()}:")
        add("")
        for what, alt in (("against_gf", "largest fall, residual and cracks after the fall against G_f"),
                          ("stress_strain", "deviatoric stress against axial strain"),
                          ("microcracks", "microcracks against axial strain")):
            add(f"![{alt}, {family(rolls)}](img/softening/{figure(what, rolls)})")
            add("")
    add("Against the confining stress:")
    add("")
    add("![deviatoric stress against axial strain, by confining stress](img/softening/stress_strain_confining.svg)")
    add("")
    add("Crack pattern at 15 % axial strain, seed 1 (the biaxial's own picture, `microcracks_15.svg`):")
    add("")
    for gf in GROUPS:
        if name(gf, 1) in data:
            add(f"{label(gf)}:")
            add("")
            add(f"![cracks at 15 %, {label(gf)}, seed 1](img/softening/cracks_15_{name(gf, 1)}.svg)")
            add("")
    return "\n".join(lines)


STUDY = Study("softening.py", PAGE, "softening", softening_runs(), COLUMNS, {name(gf, 1) for gf in GROUPS}, page,
              figures)

if __name__ == "__main__":
    main(STUDY, __doc__.split("\n")[0])
