"""docs/reproduction.md: the page's prose around the study's numbers, table and figures."""
import json
import os
import statistics

from measures import (at_strain, band_ratio, behaviour, broken_share, cracks, drop_anatomy, over_seeds, peak,
                      peak_strain, size_invariant)
from runs import RATE_CHECK_CRACKS, RATE_CHECK_END


def grain_scale(o, study, add):
    """The calibration of the grain scale (docs/img/reproduction/calibration.json, calibrate.py) and the true size."""
    with open(os.path.join(o.docs, "img", "reproduction", "calibration.json")) as f:
        cal = json.load(f)
    m = over_seeds
    base, true = study.base, study.truesize
    add("## The grain scale")
    add("")
    add("Table 1's C_u and C_c fix the grading's shape, not its size, and the paper's Fig. 10 is not given; yet "
        "the size sets the peak. Bonds have fixed strengths, so on one packing peak x d_mean / R_nb(0) is about "
        f"constant: {m(base, size_invariant)[0]:.2f} ± {m(base, size_invariant)[1]:.2f} on the default sample, "
        f"{m(true, size_invariant)[0]:.2f} ± {m(true, size_invariant)[1]:.2f} at the true size (`--particles "
        "auto`, the grading at Fujian sand's own size), and the peak goes as the square root of the disks "
        "generated. It is the one input the paper leaves open that sets the peak; it is calibrated once, at eta 1 "
        "and mu 0.3, by `./examples/studies/calibrate.sh` (each point seeds 1-3, every run stopped 1 % of "
        "strain past its peak; the next count from the square-root rule fitted to every point; "
        f"`img/reproduction/calibration.json`), until the mean peak is within {100 * cal['tolerance']:g} % of "
        f"{cal['target_mpa']:g} MPa:")
    add("")
    add("| disks generated | kept (mean) | peaks of seeds 1-3 (MPa) | mean ± sd (MPa) | strain at the peak (mean) |")
    add("|---|---|---|---|---|")
    for q in cal["points"]:
        add(f"| {q['particles_generated']} | {q['particles_kept_mean']:.0f} | "
            f"{', '.join(f'{x:.2f}' for x in q['peaks_mpa'])} | {q['peak_mean_mpa']:.2f} ± {q['peak_sd_mpa']:.2f} | "
            f"{100 * q['strain_at_peak_mean']:.2f} % |")
    add("")
    t0 = true[0]["summary"]
    add(f"The default, `calibrated_particles` in `examples/apps/biaxial/options.hpp`, is {cal['calibrated_particles']} "
        f"disks generated ({'converged' if cal['converged'] else 'NOT converged: the nearest point'}). Sheared to "
        f"15 %, seeds 1-3 peak at {m(base, peak)[0]:.2f} ± {m(base, peak)[1]:.2f} MPa at "
        f"{100 * m(base, peak_strain)[0]:.2f} ± {100 * m(base, peak_strain)[1]:.2f} %. The true size, one option "
        f"away (`--particles auto`: {t0['particles_generated']} disks generated, {m(true, lambda r: r['summary']['particles'])[0]:.0f} kept), "
        f"peaks at {m(true, peak)[0]:.2f} ± {m(true, peak)[1]:.2f} MPa at "
        f"{100 * m(true, peak_strain)[0]:.2f} ± {100 * m(true, peak_strain)[1]:.2f} % (seed 1's mean radius "
        f"{1e3 * t0['mean_radius_m']:.3f} mm, against {1e3 * base[0]['summary']['mean_radius_m']:.3f} mm on the "
        "calibrated sample): with these laws the paper's peak needs grains scaled up from the true size, as PFC "
        "practice does; the paper does not say whether its grains were.")
    add("")


def cannot_reach(study, add):
    """What the model cannot reach, with the default's numbers over the seeds, and why."""
    m = over_seeds
    base, data = study.base, study.data
    share = m(base, broken_share)
    bonds = m(base, lambda r: r["summary"]["contacts_bonded_initial"])[0]
    band = m(base, band_ratio)
    drop = m(base, behaviour("largest_drop_within_1pct"))
    resid = m(base, behaviour("residual_share_12_15"))
    box = m(base, behaviour("volumetric_strain_box"))
    mat = m(base, behaviour("volumetric_strain_material"))
    walls = m(base, behaviour("side_wall_contacts"))
    c = {k: m(base, cracks(k)) for k in ("04", "09", "15")}
    add("## What this model cannot reach, and why")
    add("")
    add(f"- **The crack counts.** The laws break {100 * share[0]:.1f} ± {100 * share[1]:.1f} % of the bonds by 15 % "
        f"({c['04'][0]:.0f} / {c['09'][0]:.0f} / {c['15'][0]:.0f} cracks at 4 / 9 / 15 %, of {bonds:.0f} bonds), "
        f"against the paper's 232 / 1405 / 1940: its 1940 would be {100 * 1940 / bonds:.0f} % of this sample's "
        "bonds. The cracks localise: once a band of broken bonds crosses the sample the blocks on either side "
        f"unload and slide on it (the densest band holds {band[0]:.1f} ± {band[1]:.1f} times the cracks it would "
        "if they were spread like the disks), and no further bond needs to break; the paper's counts need bonds "
        "breaking through the whole sample, which brittle bonds of fixed strength on this packing do not do.")
    add(f"- **The fall after the peak.** The deviatoric stress falls by {drop[0]:.2f} ± {drop[1]:.2f} of the peak "
        f"within 1 % of strain, and keeps {resid[0]:.2f} ± {resid[1]:.2f} of it over 12-15 %, where the paper's "
        "curve softens gradually: the bonds release their energy when they break and take none "
        "([below](#why-the-sample-snaps)).")
    add(f"- **The rigid side walls.** The box's volumetric strain at 15 % is {box[0]:+.3f} ± {box[1]:.3f} (dilation "
        f"negative), the material's {mat[0]:+.3f} ± {mat[1]:.3f} (from the cells that hold a disk): the material "
        "barely dilates; the box does because blocks slide apart against the stress-controlled walls, which, rigid "
        "and full-height, follow the first bulge and leave voids beside the rest "
        f"({walls[0]:.0f} ± {walls[1]:.0f} disks still press on them at 15 %). The walls now hold sigma_3 at 0.2 MPa "
        "after the peak (`sigma_3_mpa` in the CSV). Segmented side walls, each segment on its own servo, are "
        "offered beside them (`--side-walls segmented`, [biaxial.md](biaxial.md#side-walls-rigid-or-segmented)); "
        "what each boundary gives on this sample over three seeds: [boundary_study.md](boundary_study.md).")
    pr, ca = data["eq12_printed_s1"], data["eq12_cancelled_s1"]
    b1 = data["base_s1"]

    def crack_text(r):
        k = r["summary"]["microcracks_at_strain_percent"]
        return f"{k.get('09', '-')} / {k.get('15', '-')} cracks at 9 / 15 % of {r['summary']['contacts_bonded_initial']} bonds"

    add("- **Eq. 12's forms.** The paper's text (R_nb \"does not vary greatly before the peak ... varies "
        "dramatically ... then gradually increases\") describes the printed curve, which dives to about 0 near "
        f"6.6 % strain. Seed 1: printed (`--rnb eq12/printed`), peak {peak(pr):.2f} MPa and {crack_text(pr)}: the "
        f"cracks go from {at_strain(pr, 'microcracks', 0.065):.0f} at 6.5 % to {at_strain(pr, 'microcracks', 0.067):.0f} "
        "at 6.7 %, essentially every bond breaks at the dive and the sample becomes an unbonded packing, so no "
        "growth of the cracks from 1405 at 9 % to 1940 at 15 % can follow; cancelled (its two "
        f"pole-zero pairs removed, a smooth rising R_nb), peak {peak(ca):.2f} MPa and {crack_text(ca)}; held "
        f"(the default: the printed curve, with R_nb(0) across the pole windows), peak {peak(b1):.2f} MPa and "
        f"{crack_text(b1)}. Held is a repair of ours, not the paper's equation; it is the default because it is "
        "the printed curve wherever the coefficients are away from a pole and the only reading that leaves a "
        "bonded sample to compare with the paper's figures after 6.6 %. Nothing in the paper says Fig. 13 is a "
        "smooth curve.")
    add("")


def write_page(o, study, rows, rate, whole, seconds, same):
    """o: the command line (seeds, jobs, docs); whole: the wall time of the last invocation that ran every run;
    seconds: each run's own wall time; rate: the rate check (judging.rate_check); same: whether docs/img/biaxial holds
    base_s1's pictures."""
    data, base, linear = study.data, study.base, study.linear
    m = over_seeds
    # The conventions.
    b1 = data["base_s1"]
    p1 = b1["summary"]["parameters"]
    conventions = [(f"default ({b1['summary']['particles_generated']} disks, {p1['stiffness']} stiffness, compaction "
                    f"friction {p1['compaction_friction']:g}, floaters {p1['floaters']}, Eq. 12 held)", b1),
                   ("`--floaters grow`", data["floaters_grow_s1"]),
                   ("`--rolling nonlinear` (Eq. 9, softening bond moment)", data["rolling_nonlinear_s1"]),
                   ("`--eta 1.5 --eta-holds kn` (K_n held, K_s = K_n/1.5)", data["eta1.5_holds_kn_s1"]),
                   ("`--eta 1.5` (K_s held, the default)", data["eta1.5_s1"]),
                   ("`--rnb eq12/printed`", data["eq12_printed_s1"]),
                   ("`--rnb eq12/cancelled`", data["eq12_cancelled_s1"])]
    cpu = sum(d["summary"]["shearing_cpu_seconds"] for d in data.values())
    lines = []
    add = lines.append
    add("# Reproduction of the paper's biaxial studies")
    add("")
    add("<!-- Generated by examples/studies/run.sh from its runs; edit the script, not this page. -->")
    add("")
    add("An et al. (2018) calibrate the bonded model on one frozen-sand specimen and then vary eta = K_n/K_s and mu. "
        "This page puts every number and trend the paper states beside what the biaxial example gives "
        f"(`examples/apps/biaxial`, its defaults unless a row says otherwise), on {o.seeds} seeds each: mean ± standard "
        "deviation over the seeds; the bands of the figures are the range over the seeds. The paper's numbers and "
        "their inconsistencies are in [paper.md](paper.md#5-the-biaxial-test-of-section-24-and-the-papers-numbers).")
    add("")
    add(f"One command regenerates this page, its figures and the runs behind them: `./examples/studies/run.sh` "
        f"({len(data)} runs, {o.jobs} at a time; a run already in `out/reproduction/` with the same arguments is "
        f"reused). The runs' own wall times add up to {sum(seconds.values()) / 60:.1f} min, and their CPU time in "
        f"the shearing to {cpu / 60:.1f} min: {cpu / 60 / o.jobs:.1f} min on {o.jobs} idle cores, plus the "
        "preparations" + (f" (the last invocation that ran all {whole['runs']}, {whole['jobs']} at a time: "
                          f"{whole['wall_s'] / 60:.1f} min of wall time)." if whole else "."))
    add("")
    add("Verdicts: *within 10 %* for a number; *trend right* when the sign of a change is the paper's (a change "
        "below the row's tolerance counts as none); *wrong* otherwise, with the measured cause.")
    add("")
    add("| what the paper states | paper | ours | verdict | cause where wrong |")
    add("|---|---|---|---|---|")
    for r in rows:
        add("| " + " | ".join(r) + " |")
    add("")
    add("## The sample and the rate")
    add("")
    s = b1["summary"]
    add(f"Seed 1, default run: {s['particles_generated']} disks generated, compacted at friction "
        f"{p1['compaction_friction']:g} to porosity {s['porosity_compacted']:.3f} with {s['floating_compacted']} "
        f"floating, then at Table 3's friction: {s['floating']} floating, {s['floating_removed']} deleted, "
        f"{s['floating_grown']} grown ({p1['floaters']}); {s['particles']} disks, {s['contacts_bonded_initial']} "
        f"bonds, porosity {s['porosity']:.3f}, coordination {s['coordination_number']:.2f}; every wall within "
        f"{s['confinement_stress_error']:.1e} of 0.2 MPa over the last window, unbalanced-force ratio "
        f"{s['confinement_unbalanced_ratio']:.1e}.")
    add("")
    grain_scale(o, study, add)
    add("Behaviour at 15 %, mean ± standard deviation over the seeds (`summary.json`'s `behaviour`):")
    add("")
    add("| measure | default | linear model |")
    add("|---|---|---|")
    for what, f, form in (("strain at the peak (%)", lambda r: 100 * peak_strain(r), "%.2f"),
                          ("residual over 12-15 % / peak", behaviour("residual_share_12_15"), "%.2f"),
                          ("largest fall within 1 % of strain / peak", behaviour("largest_drop_within_1pct"), "%.2f"),
                          ("cracks in the densest band / if spread like the disks", band_ratio, "%.1f"),
                          ("volumetric strain of the box (compression +)", behaviour("volumetric_strain_box"), "%.3f"),
                          ("volumetric strain of the material (cells holding a disk)",
                           behaviour("volumetric_strain_material"), "%.3f"),
                          ("disks touching the side walls", behaviour("side_wall_contacts"), "%.0f")):
        cells = [f"{form % m(g, f)[0]} ± {form % m(g, f)[1]}" for g in (base, linear)]
        add(f"| {what} | {cells[0]} | {cells[1]} |")
    add("")
    add("## Why the sample snaps")
    add("")
    add("Each seed's largest drop, from the peak to 1 % of strain after it (the energies are the changes of the "
        "ledger's tallies over that interval, J):")
    add("")
    add("| seed | strain energy at the peak | released in the drop | held by the bonds that break | to friction "
        "| to rolling | to damping | cracks in the drop (share of those at 15 %) |")
    add("|---|---|---|---|---|---|---|---|")
    anatomy = [drop_anatomy(r) for r in base]
    for k, a in enumerate(anatomy, 1):
        add(f"| {k} | {a['strain_energy_at_peak']:.0f} | {a['strain_energy_released']:.0f} | "
            f"{a['bond_energy_released']:.0f} | {a['friction']:.0f} | {a['rolling']:.0f} | {a['damping']:.0f} | "
            f"{a['cracks']:.0f} ({100 * a['cracks_share']:.0f} %) |")
    ratio = statistics.fmean(a["strain_energy_released"] / max(a["bond_energy_released"], 1e-9) for a in anatomy)
    per_bond = statistics.fmean(a["strain_energy_released"] / max(a["cracks"], 1) for a in anatomy)
    held = statistics.fmean(a["bond_energy_released"] / max(a["cracks"], 1) for a in anatomy)
    rn = data["rolling_nonlinear_s1"]["summary"]["behaviour"]["largest_drop_within_1pct"]
    rn_modes = data["rolling_nonlinear_s1"]["summary"]["microcracks_by_mode"]
    half_drop = m(study.halfrate, behaviour("largest_drop_within_1pct"))[0]
    b1_drop = b1["summary"]["behaviour"]["largest_drop_within_1pct"]
    add("")
    add(f"The elastic energy the sample stores at its peak is released within 1 % of strain, {ratio:.0f} times what "
        f"the bonds that break in the drop held: {per_bond:.1f} J per broken bond against the {held:.2f} J a bond "
        "holds when it breaks (about R^2 / 2K). Table 3's bonds are brittle: they break at their strength and "
        "release what they hold, with no softening branch that would take energy out of the crack's path. Once "
        "a band of broken bonds crosses the sample, the intact blocks on either side unload elastically and "
        "their energy goes into friction and damping on the band, which needs no further work from the "
        "platens: the failure feeds itself (a class II failure, in rock mechanics' words). The rigid "
        "platens, which move at a fixed speed, cannot hold it back, and it is not the rate: at half the rate "
        f"the largest fall is {half_drop:.2f} of the peak (mean over the seeds). The damping coefficient and the disk "
        "count move it by less than a tenth of the peak, and every point of the search falls by more than half "
        "of its peak within 1 % (the search's main effects, [search.md](search.md#main-effects)); "
        f"Eq. 9's softening bond moment (`--rolling nonlinear`), the one part of the model whose breaking takes "
        f"energy, lowers the largest fall on seed 1 to {rn:.2f} of the peak, against {b1_drop:.2f} with Eq. 11: the "
        "direction a fracture energy goes, but only for the moment; its bonds still break mostly at once in shear "
        f"and tension ({rn_modes['shear']} in shear, {rn_modes['tension']} in tension, {rn_modes['rolling']} in "
        "rolling).")
    add("")
    add("What a host would need for the paper's gradual softening: bonds whose breaking takes energy "
        "(a softening branch in tension and shear with a fracture energy of the order of the energy per broken "
        "bond above, as cohesive-zone bonds have), or a loading that follows the sample down (a platen servo "
        "on the lateral strain, as laboratories use for brittle rock); a larger confining pressure would also "
        "carry more residual stress by friction. None of these is in the paper's model or Table 3.")
    add("")
    add(f"Rate: the default inertial number {rate['inertial_number']:g} (largest over seed 1's run: "
        f"{s['inertial_number_max']:.2g}) against half of it, on every seed (the half-rate runs stop at "
        f"{float(RATE_CHECK_END) * 100:g} %; `img/reproduction/rate_check.json`). The targets: the peak within 2 %, "
        f"the microcracks at {100 * RATE_CHECK_CRACKS:g} % (past the peak's burst) within 5 %.")
    add("")
    add(f"| seed | peak (MPa) | at half the rate | change | microcracks at {100 * RATE_CHECK_CRACKS:g} % | at half the rate "
        "| change |")
    add("|---|---|---|---|---|---|---|")
    for r in rate["seeds"]:
        add(f"| {r['seed']} | {r['peak_mpa'][0]:.3f} | {r['peak_mpa'][1]:.3f} | {100 * r['peak_change']:+.1f} % | "
            f"{r['cracks'][0]:.0f} | {r['cracks'][1]:.0f} | {100 * r['cracks_change']:+.1f} % |")
    add(f"| mean | {rate['peak_mpa'][0]:.3f} | {rate['peak_mpa'][1]:.3f} | **{100 * rate['peak_change']:+.1f} %** | "
        f"{rate['cracks'][0]:.0f} | {rate['cracks'][1]:.0f} | **{100 * rate['cracks_change']:+.1f} %** |")
    add("")
    changes = [100 * r["peak_change"] for r in rate["seeds"]]
    add(f"Seed by seed the peak moves by {min(changes):+.1f} to {max(changes):+.1f} %; the crack count of one "
        f"seed moves by up to {100 * max(abs(r['cracks_change']) for r in rate['seeds']):.0f} % either way, as the "
        "burst that follows the peak starts a little sooner or later, so the check is made on the mean over the "
        f"seeds (standard error of its change: {100 * rate['cracks_change_standard_error']:.1f} %, the resolution "
        "three seeds give; [biaxial.md](biaxial.md#strain-rate-inertial-number-and-time-step) says what a second "
        "halving and a change of the time step alone gave on an earlier preparation). Verdict: "
        f"**{'within both bounds' if rate['converged'] else 'outside the bounds'}** on the mean over the seeds.")
    add("")
    cannot_reach(study, add)
    add("## The conventions the paper leaves open (seed 1)")
    add("")
    add("Each row is one run of seed 1; the last column is the mean of |ours / paper - 1| over the paper's "
        "numbers the run reaches (peak 6.7 MPa, 8.5 MPa at eta 1.5; microcracks 232, 1405, 1940 at 4, 9, 15 %).")
    add("")
    add("| convention | peak (MPa) | strain at peak (%) | microcracks at 4 % | at 9 % | at 15 % | off the paper |")
    add("|---|---|---|---|---|---|---|")
    paper_numbers = (("04", 232), ("09", 1405), ("15", 1940))
    distance = {}
    for name, r in conventions:
        c = r["summary"]["microcracks_at_strain_percent"]
        paper_peak = 8.5 if "eta 1.5" in name else 6.7  # Fig. 17's peak of the run's eta
        off = [abs(peak(r) / paper_peak - 1)] + [abs(c[k] / v - 1) for k, v in paper_numbers if k in c]
        distance[name] = sum(off) / len(off)
        add(f"| {name} | {peak(r):.2f} | {100 * peak_strain(r):.2f} | {c.get('04', '-')} | {c.get('09', '-')} | "
            f"{c.get('15', '-')} | {100 * distance[name]:.0f} % |")
    add("")
    full = [n for n, r in conventions if "09" in r["summary"]["microcracks_at_strain_percent"]]
    nearest = min(full, key=lambda n: distance[n])
    add(f"Of the runs to 15 %, the nearest to the paper's numbers is the row \"{nearest}\". The preparation is "
        "the paper's as written and the disk count calibrated ([above](#the-grain-scale)); the stiffness convention "
        "and the damping come from the search ([search.md](search.md), [below](#the-open-inputs-chosen-by-search)); "
        "eta is applied by holding K_s (the sample stiffens with eta, as the paper says), and Eq. 12 is held at "
        "R_nb(0) across its two pole windows ([above](#what-this-model-cannot-reach-and-why) for why).")
    add("")
    add("## The open inputs, chosen by search")
    add("")
    with open(os.path.join(o.docs, "img", "reproduction", "search.json")) as f:
        search = json.load(f)
    first = search["points"][0]
    levels = ", ".join(f"{k} {v}" for k, v in first["levels"].items())
    met = [k for k, v in first["met"].items() if v]
    missed = [k for k, v in first["met"].items() if not v]
    add(f"[search.md](search.md) ({len(search['points'])} points of a fractional factorial design over the disk "
        "count, the stiffness convention, the compaction friction, the floater rule and the damping, "
        f"{search['seeds']} seeds each, every run to 15 %) ranks its points on the paper's statements at once. "
        f"Its first point, {levels}, meets {len(met)} of {len(first['met'])} targets ({'; '.join(met)}) and "
        f"misses {'; '.join(missed) if missed else 'none'}. The defaults keep that point's stiffness convention "
        "and damping; its disk count (6000), frictionless compaction and floater rule were replaced by the paper's "
        "preparation as written and the calibrated grain scale, which the search did not have.")
    add("")
    add("## Where the paper contradicts itself")
    add("")
    most = max(d["table"]["e_boundary"][-1] for d in data.values() if "09" in
               d["summary"]["microcracks_at_strain_percent"])
    add(f"- Its bond energies at 15 %, 4522 J (eta 1) and 6311 J (eta 1.5), exceed the boundary work any of these "
        f"runs received (at most {most:.0f} J), and the largest the platens could do on this sample at the peak "
        "stress, about 3-4 kJ ([paper.md](paper.md#5-the-biaxial-test-of-section-24-and-the-papers-numbers)); by "
        "Eq. 18, E_b <= E_w.")
    add("- The eta study's baseline (eta 1, mu 0.3) has 4522 J of bond energy; the mu study, whose bond energy rises "
        "with mu from 2333 to 2839 J, should contain the same run between them.")
    add("- The bond energy is said to be hardly influenced by eta, yet changes by 40 % from eta 1 to 1.5.")
    add("")
    add("## Figures")
    add("")
    for name, caption in (("fig12_stress_strain", "Fig. 12: the linear and nonlinear models"),
                          ("fig13_bond_strength", "Fig. 13: R_nb as the laws receive it"),
                          ("fig16_microcracks", "Fig. 16: microcracks against strain, with the yield point"),
                          ("fig17_eta", "Fig. 17: eta"), ("fig18_mu", "Fig. 18: mu"),
                          ("fig19_energy_eta", "Fig. 19: energies against eta"),
                          ("fig20_energy_mu", "Fig. 20: energies against mu")):
        add(f"![{caption}](img/reproduction/{name}.svg)")
        add("")
    add("Figs. 14-15, seed 1: force chains and microcracks at 1, 4, 9 and 15 %, the pictures of the default run "
        "([biaxial.md](biaxial.md#pictures))" + ("" if same else " **(of another build: they differ from this "
                                                                  "page's default run)**") + ":")
    add("")
    add("| | 1 % | 4 % | 9 % | 15 % |")
    add("|---|---|---|---|---|")
    for kind, fig in (("force_chains", "force chains (Fig. 14)"), ("microcracks", "microcracks (Fig. 15)")):
        add(f"| {fig} | " + " | ".join(f"![](img/biaxial/{kind}_{p}.svg)" for p in ("01", "04", "09", "15")) + " |")
    add("")
    with open(os.path.join(o.docs, "reproduction.md"), "w") as f:
        f.write("\n".join(lines))
