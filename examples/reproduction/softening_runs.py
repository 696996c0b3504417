"""The runs of the softening study (docs/softening_study.md): the default sample with the paper's brittle bond
and with softening bonds over a range of fracture energies, each on seeds 1-3, and running them (a run already in
OUT with the same arguments is reused: study_pages.run_all)."""
FRACTURE_ENERGIES = ("0.3", "1", "3", "10")  # G_f^n = G_f^s, J (1 m thickness)
SEEDS = (1, 2, 3)


def name(gf, seed):
    """A run's folder: brittle_sS for the paper's bond (gf None), gfG_sS for a softening bond with G_f = G."""
    return f"brittle_s{seed}" if gf is None else f"gf{gf}_s{seed}"


def softening_runs():
    """name -> biaxial arguments, seed by seed (seed 1 first, so that a study cut short has whole seeds)."""
    runs = {}
    for s in SEEDS:
        runs[name(None, s)] = ["--seed", str(s)]
        for gf in FRACTURE_ENERGIES:
            runs[name(gf, s)] = ["--seed", str(s), "--bond", "softening", "--gf_n", gf, "--gf_s", gf]
    return runs
