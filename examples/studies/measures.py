"""What the study measures on a run (a loaded run: runs.load) or on a group of runs, one per seed
(docs/reproduction.md)."""
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools", "plot"))
import plot  # noqa: E402 (examples/tools/plot: interpolation)


def at_strain(run, column, strain):
    """Linear interpolation of a column at an axial strain."""
    return plot.interpolate(run["table"]["axial_strain"], run["table"][column], strain)


def peak(run):
    return run["summary"]["peak_deviatoric_stress_mpa"]


def peak_strain(run):
    return run["summary"]["axial_strain_at_peak"]


def residual(run):
    """Residual strength: the mean deviatoric stress over the last 2 % of strain, MPa."""
    x, q = run["table"]["axial_strain"], run["table"]["deviatoric_stress_mpa"]
    tail = [v for s, v in zip(x, q) if s >= x[-1] - 0.02]
    return sum(tail) / len(tail)


def modulus(run):
    """Initial modulus: deviatoric stress at 0.5 % strain over 0.5 %, MPa."""
    return at_strain(run, "deviatoric_stress_mpa", 0.005) / 0.005


def final(column):
    return lambda run: run["table"][column][-1]


def cracks(percent):
    """The microcracks at a strain of summary.json's microcracks_at_strain_percent ("04", "09", "15")."""
    return lambda run: run["summary"]["microcracks_at_strain_percent"][percent]


def yield_strain(run):
    """The yield point of the crack curve: the strain at which the cracks pass 1 % of the bonds."""
    bonds = run["summary"]["contacts_bonded_initial"]
    for s, n in zip(run["table"]["axial_strain"], run["table"]["microcracks"]):
        if n >= 0.01 * bonds:
            return s
    return float("nan")


def size_invariant(run, rnb0=10410.0):
    """peak x d_mean / R_nb(0) (1 m thickness): about constant on one packing, whatever the grain size."""
    s = run["summary"]
    return s["peak_deviatoric_stress_mpa"] * 1e6 * 2 * s["mean_radius_m"] * s["thickness_m"] / rnb0


def broken_share(run):
    """The share of the bonds broken at the end of the run."""
    s = run["summary"]
    return s["microcracks_final"] / s["contacts_bonded_initial"]


def behaviour(key):
    return lambda run: run["summary"]["behaviour"][key]


def band_ratio(run):
    """How much denser the cracks' densest band is than if they were spread like the disks."""
    b = run["summary"]["behaviour"]
    return b["crack_band_share"] / max(b["crack_band_share_if_uniform"], 1e-12)


def drop_anatomy(run):
    """Where the energy goes in the largest drop after the peak: from the peak row to 1 % of strain after it."""
    t = run["table"]
    x = t["axial_strain"]
    i = max(range(len(x)), key=lambda k: t["deviatoric_stress_mpa"][k])
    j = max(k for k in range(len(x)) if x[k] <= x[i] + 0.01 + 1e-9)
    d = lambda c: t[c][j] - t[c][i]
    return {"strain_energy_at_peak": t["e_strain"][i], "strain_energy_released": -d("e_strain"),
            "bond_energy_released": d("e_bond"), "friction": d("e_friction"), "rolling": d("e_rolling"),
            "damping": d("e_damping"), "boundary": d("e_boundary"), "cracks": d("microcracks"),
            "cracks_share": d("microcracks") / max(t["microcracks"][-1], 1)}


def stats(values):
    m = statistics.fmean(values)
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return m, sd


def plus_minus(values, fmt):
    """"mean ± sd" of the values, each as format(v, fmt)."""
    return "{} ± {}".format(*(format(v, fmt) for v in stats(values)))


def columns(measured, names):
    """measure -> its values over the named runs, from name -> {measure: value}."""
    return {k: [measured[n][k] for n in names] for k in measured[names[0]]}


def seed_groups(measured, groups, name, seeds):
    """For each group: the group, the names of its runs that ran (name(group, seed)) and their measures as
    columns() gives them, or None where none ran."""
    for group in groups:
        names = [name(group, s) for s in seeds if name(group, s) in measured]
        yield group, names, (columns(measured, names) if names else None)


def over_seeds(runs, f):
    """Mean and standard deviation of a measure over the runs of a group."""
    return stats([f(r) for r in runs])


def band(runs, column):
    """Mean and range over the seeds of a column, on the first run's strains (interpolated)."""
    x = runs[0]["table"]["axial_strain"]
    values = [[at_strain(r, column, s) for r in runs] for s in x]
    return x, [statistics.fmean(v) for v in values], [min(v) for v in values], [max(v) for v in values]


class Study:
    """The loaded runs by name and their groups over the seeds."""

    def __init__(self, data, seeds):
        self.data = data
        self.seeds = seeds
        self.base, self.linear = self.group("base"), self.group("linear")
        self.eta = {"1": self.base, "1.3": self.group("eta1.3"), "1.5": self.group("eta1.5")}
        self.mu = {"0.1": self.group("mu0.1"), "0.3": self.base, "0.5": self.group("mu0.5")}
        self.halfrate = self.group("halfrate")
        self.truesize = self.group("truesize")

    def group(self, prefix):
        return [self.data[f"{prefix}_s{s}"] for s in range(1, self.seeds + 1)]
