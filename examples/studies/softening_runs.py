"""The runs of the softening study (docs/softening_study.md): the default sample with the paper's brittle bond
and with softening bonds over a range of fracture energies, each on seeds 1-3, and running them (a run already in
OUT or committed under docs/ with the same arguments is reused: study_pages.main)."""

FRACTURE_ENERGIES = ("0.3", "1", "3", "10")  # G_f^n = G_f^s, J (1 m thickness): the normal and shear bonds soften
ROLLING_ENERGIES = ("1", "3", "5", "10")  # G_f^n = G_f^s = G_f^r, J: the rolling bond softens too
SEEDS = (1, 2, 3)
BRITTLE = None  # the paper's bond
# The groups of runs: the brittle bond, then (G, False) for the normal and shear bonds softening with G_f = G, then
# (G, True) for every bond softening (rolling too) with G.
GROUPS = (BRITTLE,) + tuple((g, False) for g in FRACTURE_ENERGIES) + tuple((g, True) for g in ROLLING_ENERGIES)
# What the fall depends on beyond G_f: the brittle bond and every bond softening at CONFINED_GF, each under the
# confining stresses CONFINING (MPa; the default sample's is 0.2), sheared to CONFINED_STRAIN_END (a later peak
# still has room to fall). A group: (bond, confining), bond BRITTLE or (G, True).
CONFINING = ("1", "3")
CONFINED_GF = "3"
CONFINED_STRAIN_END = "0.2"
CONFINED_GROUPS = tuple((bond, c) for c in CONFINING for bond in (BRITTLE, (CONFINED_GF, True)))


def confined(group):
    """Whether `group` is one of CONFINED_GROUPS: (bond, confining)."""
    return group is not BRITTLE and isinstance(group[1], str)


def name(group, seed):
    """A run's folder: brittle_sS, gfG_sS (the normal and shear bonds soften), gfrG_sS (the rolling bond too); under
    a confining stress C MPa of CONFINED_GROUPS, brittle_cC_sS and gfrG_cC_sS."""
    if confined(group):
        bond, c = group
        return name(bond, seed).replace("_s", f"_c{c}_s")
    if group is BRITTLE:
        return f"brittle_s{seed}"
    gf, rolls = group
    return f"gf{'r' if rolls else ''}{gf}_s{seed}"


def arguments(group, seed):
    if confined(group):
        bond, c = group
        return arguments(bond, seed) + ["--confining", c, "--strain-end", CONFINED_STRAIN_END]
    if group is BRITTLE:
        return ["--seed", str(seed)]
    gf, rolls = group
    args = ["--seed", str(seed), "--bond", "softening", "--gf_n", gf, "--gf_s", gf]
    return args + (["--rolling", "softening", "--gf_r", gf] if rolls else [])


def softening_runs():
    """name -> biaxial arguments, seed by seed (seed 1 first, so that a study cut short has whole seeds), the
    confinement's groups last."""
    runs = {name(g, s): arguments(g, s) for s in SEEDS for g in GROUPS}
    return runs | {name(g, s): arguments(g, s) for s in SEEDS for g in CONFINED_GROUPS}
