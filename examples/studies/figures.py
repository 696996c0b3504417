"""The figures of docs/reproduction.md, the paper's Figs. 12-13 and 16-20 from the study's runs: mean and range
over the seeds (Figs. 14-15 are the pictures of the default run, docs/img/biaxial)."""
import json
import os
import sys

from measures import band, over_seeds, peak_strain, yield_strain

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools", "plot"))
from plot import COLOURS, line_plot  # noqa: E402 (examples/tools/plot: SVG line plots)

ENERGIES = [("e_boundary", "E_w boundary"), ("e_strain", "E_s strain"), ("e_friction", "E_f friction"),
            ("e_rolling", "E_r rolling"), ("e_bond_eq18", "E_b Eq. 18")]


def group_plot(path, title, ylabel, groups, column, marks=()):
    series = []
    for k, (label, runs) in enumerate(groups):
        x, m, lo, hi = band(runs, column)
        series.append((label, COLOURS[k], x, m, lo, hi, ""))
    line_plot(path, title, "axial strain (%)", ylabel, series, marks=marks)


def energy_plot(path, title, groups):
    series = []
    dashes = ["", "6,4", "2,2"]
    for g, (label, runs) in enumerate(groups):
        for k, (column, name) in enumerate(ENERGIES):
            x, m, _, _ = band(runs, column)
            series.append((f"{name}, {label}", COLOURS[k], x, m, None, None, dashes[g % 3]))
    line_plot(path, title, "axial strain (%)", "energy (J, 1 m thickness)", series)


def write_figures(study, img):
    data, base = study.data, study.base
    group_plot(os.path.join(img, "fig12_stress_strain.svg"), "Fig. 12: linear and nonlinear models",
               "deviatoric stress (MPa)", [("nonlinear (Eq. 12)", base), ("linear (10 kN)", study.linear)],
               "deviatoric_stress_mpa")
    # R_nb as each run handed it to the laws (stress_strain.csv's rnb), seed 1.
    forms = (("held (default)", "base_s1", ""), ("printed, clamped", "eq12_printed_s1", "6,4"),
             ("cancelled", "eq12_cancelled_s1", "2,2"))
    line_plot(os.path.join(img, "fig13_bond_strength.svg"), "Fig. 13: R_nb against axial strain", "axial strain (%)",
              "R_nb (N)", [(label, COLOURS[k], data[run]["table"]["axial_strain"],
                            data[run]["table"]["rnb"], None, None, dash)
                           for k, (label, run, dash) in enumerate(forms)],
              marks=[(over_seeds(base, peak_strain)[0], "mean peak")])
    group_plot(os.path.join(img, "fig16_microcracks.svg"), "Fig. 16: microcracks against strain",
               "number of microcracks", [("nonlinear", base), ("linear", study.linear)], "microcracks",
               marks=[(over_seeds(base, yield_strain)[0], "yield (1 % of bonds)")])
    group_plot(os.path.join(img, "fig17_eta.svg"), "Fig. 17: stress-strain against eta = K_n/K_s",
               "deviatoric stress (MPa)", [(f"eta = {k}", v) for k, v in study.eta.items()], "deviatoric_stress_mpa")
    group_plot(os.path.join(img, "fig18_mu.svg"), "Fig. 18: stress-strain against mu", "deviatoric stress (MPa)",
               [(f"mu = {k}", v) for k, v in study.mu.items()], "deviatoric_stress_mpa")
    energy_plot(os.path.join(img, "fig19_energy_eta.svg"), "Fig. 19: energies against eta (mean of seeds)",
                [(f"eta {k}", v) for k, v in study.eta.items()])
    energy_plot(os.path.join(img, "fig20_energy_mu.svg"), "Fig. 20: energies against mu (mean of seeds)",
                [(f"mu {k}", v) for k, v in study.mu.items()])


def pictures_match(docs, study):
    """Whether docs/img/biaxial holds the pictures of base_s1's run (Figs. 14-15): the same peak, cracks and bonds."""
    with open(os.path.join(docs, "img", "biaxial", "summary.json")) as f:
        pictured = json.load(f)
    same = all(pictured[k] == study.data["base_s1"]["summary"][k]
               for k in ("peak_deviatoric_stress_mpa", "microcracks_final", "contacts_bonded_initial"))
    if not same:
        print("reproduce.py: docs/img/biaxial is not the default run of this build (its peak, cracks or bonds "
              "differ from base_s1's): run biaxial --out docs/img/biaxial again", file=sys.stderr)
    return same
