"""The runs of the boundary study (docs/boundary_study.md): the default sample sheared between the paper's rigid
side walls and between segmented ones (--side-walls segmented, the default number of segments), each on seeds
1-3."""
BOUNDARIES = ("rigid", "segmented")
SEEDS = (1, 2, 3)


def name(boundary, seed):
    return f"{boundary}_s{seed}"


def boundary_runs():
    """name -> biaxial arguments, seed by seed (seed 1 first, so that a study cut short has whole seeds)."""
    return {name(b, s): ["--seed", str(s)] + ([] if b == "rigid" else ["--side-walls", b])
            for s in SEEDS for b in BOUNDARIES}
