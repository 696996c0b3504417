#!/usr/bin/env python3
"""The paper's studies (An et al. 2018, section 3) with the biaxial example, each on several seeds, and
docs/reproduction.md with its figures regenerated from the runs (docs/reproduction.md says what each
study is and how it is judged).

usage: reproduce.py BIAXIAL OUT DOCS [--jobs N] [--seeds N]

BIAXIAL the biaxial program; OUT the folder of the runs (a run whose summary.json is there with the same
arguments is not run again); DOCS the docs folder to write reproduction.md and img/reproduction/ into."""
import argparse
import concurrent.futures as futures
import csv
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import time

# ---- the runs -----------------------------------------------------------------------------------------


RATE_CHECK_END = "0.08"  # past the peak (about 6 %) and its drop
RATE_CHECK_CRACKS = 0.075  # the crack count is compared here, once the burst after the peak is over


def study_runs(seeds):
    """name -> biaxial arguments. Base: the defaults (nonlinear model, eta 1, mu 0.3)."""
    runs = {}
    for s in range(1, seeds + 1):
        runs[f"base_s{s}"] = ["--seed", str(s)]
        runs[f"linear_s{s}"] = ["--seed", str(s), "--model", "linear"]
        for eta in ("1.3", "1.5"):
            runs[f"eta{eta}_s{s}"] = ["--seed", str(s), "--eta", eta]
        for mu in ("0.1", "0.5"):
            runs[f"mu{mu}_s{s}"] = ["--seed", str(s), "--mu", mu]
    # The rate check: the default rate halved, on every seed, to past the peak and its drop (a run's rows do not
    # depend on where it stops, for any --strain-end of 1 % or more: the half-rate runs are the first part of full ones).
    for s in range(1, seeds + 1):
        runs[f"halfrate_s{s}"] = ["--seed", str(s), "--inertial-number", "HALF", "--strain-end", RATE_CHECK_END]
    # The conventions the paper leaves open that the search (search.py) does not vary, each against base_s1.
    runs["eta1.5_holds_kn_s1"] = ["--seed", "1", "--eta", "1.5", "--eta-holds", "kn", "--strain-end", "0.08"]
    runs["floaters_grow_s1"] = ["--seed", "1", "--floaters", "grow"]
    runs["rolling_nonlinear_s1"] = ["--seed", "1", "--rolling", "nonlinear"]
    runs["eq12_printed_s1"] = ["--seed", "1", "--eq12", "printed"]
    runs["eq12_cancelled_s1"] = ["--seed", "1", "--eq12", "cancelled"]
    return runs


def inertial_number(biaxial, args):
    """The inertial number the runs shear at: that of --inertial-number in args, else of --quick (as biaxial --help
    states it) when args has it, else biaxial's default."""
    if "--inertial-number" in args:
        return float(args[args.index("--inertial-number") + 1])
    help_text = subprocess.run([biaxial, "--help"], capture_output=True, text=True).stdout
    where = "--quick (" if "--quick" in args else "[--inertial-number X (default "
    at = help_text.find(where)
    at = help_text.find("--inertial-number ", at) if at >= 0 else -1
    end = help_text.find(")", at)
    try:
        return float(help_text[at:end].split()[-1])
    except (ValueError, IndexError):
        sys.exit(f"reproduce.py: {biaxial} --help does not state the inertial number of '{where}'")


def run_one(biaxial, out, name, args):
    folder = os.path.join(out, name)
    stamp = os.path.join(folder, "arguments.json")
    summary = os.path.join(folder, "summary.json")
    if os.path.isfile(summary) and os.path.isfile(stamp):
        with open(stamp) as f:
            if json.load(f) == args:
                return name, 0.0
    shutil.rmtree(folder, ignore_errors=True)
    start = time.time()
    done = subprocess.run([biaxial, *args, "--out", folder], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True)
    if done.returncode != 0:
        raise RuntimeError(f"run {name} ({' '.join(args)}) failed with status {done.returncode}: "
                           f"{done.stderr.strip()[-500:]}")
    with open(stamp, "w") as f:
        json.dump(args, f)
    return name, time.time() - start


def load(out, name):
    folder = os.path.join(out, name)
    with open(os.path.join(folder, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(folder, "stress_strain.csv")) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))  # skips the run id line
    table = {k: [float(r[k]) for r in rows] for k in rows[0]}
    e0 = s["energies_final_j"]["e_initial"]
    # Eq. 18, the paper's bond energy: E_b = E_w + E_0 - E_s - E_f - E_r - E_k.
    table["e_bond_eq18"] = [w + e0 - st - f - r - k for w, st, f, r, k in zip(
        table["e_boundary"], table["e_strain"], table["e_friction"], table["e_rolling"], table["e_kinetic"])]
    return {"summary": s, "table": table, "folder": folder}


# ---- measures -----------------------------------------------------------------------------------------


def at_strain(run, column, strain):
    """Linear interpolation of a column at an axial strain."""
    x, y = run["table"]["axial_strain"], run["table"][column]
    for k in range(1, len(x)):
        if x[k] >= strain:
            t = (strain - x[k - 1]) / (x[k] - x[k - 1])
            return y[k - 1] + t * (y[k] - y[k - 1])
    return y[-1]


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


def yield_strain(run):
    """The yield point of the crack curve: the strain at which the cracks pass 1 % of the bonds."""
    bonds = run["summary"]["contacts_bonded_initial"]
    for s, n in zip(run["table"]["axial_strain"], run["table"]["microcracks"]):
        if n >= 0.01 * bonds:
            return s
    return float("nan")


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


# ---- SVG ----------------------------------------------------------------------------------------------

COLOURS = ["#1b3a8c", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf"]


def nice_range(lo, hi):
    """An axis from lo to hi widened to multiples of a step of 1, 2 or 5 times a power of ten (about 5 steps)."""
    span = hi - lo or abs(hi) or 1.0
    raw = span / 5
    power = 10 ** math.floor(math.log10(raw))
    step = next(m * power for m in (1, 2, 5, 10) if m * power >= raw)
    return math.floor(lo / step) * step, math.ceil(hi / step) * step, step


def svg_plot(path, title, xlabel, ylabel, series, xscale=100.0, marks=()):
    """series: (label, colour, x, y_mean, y_low, y_high or None, dash). x scaled by xscale (strain to %)."""
    w, h, left, right, top, bottom = 720, 440, 70, 190, 40, 50
    xs = [v * xscale for s in series for v in s[2]]
    ys = [v for s in series for v in (s[3] + (s[4] or []) + (s[5] or []))]
    x0, x1 = min(xs), max(xs)
    y0, y1, ystep = nice_range(min(0.0, min(ys)), max(ys))
    xs0, xs1, xstep = nice_range(x0, x1)
    if abs(xs0 - x0) < 1e-9 and abs(xs1 - x1) < 1e-9 * max(1.0, abs(x1)):
        x0, x1 = xs0, xs1
    sx = lambda v: left + (v * xscale - x0) / (x1 - x0 or 1) * (w - left - right)
    sy = lambda v: h - bottom - (v - y0) / (y1 - y0 or 1) * (h - top - bottom)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" '
           f'font-size="12"><rect width="{w}" height="{h}" fill="white"/>',
           f'<text x="{w / 2 - 100}" y="22" font-size="14">{title}</text>',
           f'<line x1="{left}" y1="{h - bottom}" x2="{w - right}" y2="{h - bottom}" stroke="black"/>',
           f'<line x1="{left}" y1="{top}" x2="{left}" y2="{h - bottom}" stroke="black"/>',
           f'<text x="{(left + w - right) / 2 - 40}" y="{h - 12}">{xlabel}</text>',
           f'<text x="14" y="{(top + h - bottom) / 2}" transform="rotate(-90 14 {(top + h - bottom) / 2})">'
           f'{ylabel}</text>']
    for k in range(6):
        xv = x0 + k * (x1 - x0) / 5
        px = left + k * (w - left - right) / 5
        out.append(f'<text x="{px - 10}" y="{h - bottom + 16}">{xv:.3g}</text>')
    yv = y0
    while yv <= y1 + 1e-9 * ystep:
        py = sy(yv)
        out.append(f'<text x="{left - 50}" y="{py + 4}">{yv:.4g}</text>')
        out.append(f'<line x1="{left}" y1="{py}" x2="{w - right}" y2="{py}" stroke="#eeeeee"/>')
        yv += ystep
    for k, (label, colour, x, y, lo, hi, dash) in enumerate(series):
        dashing = f' stroke-dasharray="{dash}"' if dash else ""
        if lo and hi:
            pts = [f"{sx(a):.1f},{sy(b):.1f}" for a, b in zip(x, hi)]
            pts += [f"{sx(a):.1f},{sy(b):.1f}" for a, b in reversed(list(zip(x, lo)))]
            out.append(f'<polygon points="{" ".join(pts)}" fill="{colour}" fill-opacity="0.2" stroke="none"/>')
        pts = " ".join(f"{sx(a):.1f},{sy(b):.1f}" for a, b in zip(x, y))
        out.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" stroke-width="1.5"'
                   f'{dashing}/>')
        out.append(f'<line x1="{w - right + 10}" y1="{top + 16 * k + 6}" x2="{w - right + 30}" '
                   f'y2="{top + 16 * k + 6}" stroke="{colour}" stroke-width="2"'
                   f'{dashing}/>')
        out.append(f'<text x="{w - right + 34}" y="{top + 16 * k + 10}">{label}</text>')
    for xv, label in marks:
        out.append(f'<line x1="{sx(xv):.1f}" y1="{top}" x2="{sx(xv):.1f}" y2="{h - bottom}" stroke="#888888" '
                   f'stroke-dasharray="3,3"/><text x="{sx(xv) + 3:.1f}" y="{top + 12}" fill="#555555">{label}</text>')
    out.append("</svg>\n")
    with open(path, "w") as f:
        f.write("\n".join(out))


def band(runs, column):
    """Mean and range over the seeds of a column, on the first run's strains (interpolated)."""
    x = runs[0]["table"]["axial_strain"]
    values = [[at_strain(r, column, s) for r in runs] for s in x]
    return x, [statistics.fmean(v) for v in values], [min(v) for v in values], [max(v) for v in values]


def group_plot(path, title, ylabel, groups, column, marks=()):
    series = []
    for k, (label, runs) in enumerate(groups):
        x, m, lo, hi = band(runs, column)
        series.append((label, COLOURS[k], x, m, lo, hi, ""))
    svg_plot(path, title, "axial strain (%)", ylabel, series, marks=marks)


ENERGIES = [("e_boundary", "E_w boundary"), ("e_strain", "E_s strain"), ("e_friction", "E_f friction"),
            ("e_rolling", "E_r rolling"), ("e_bond_eq18", "E_b Eq. 18")]


def energy_plot(path, title, groups):
    series = []
    dashes = ["", "6,4", "2,2"]
    for g, (label, runs) in enumerate(groups):
        for k, (column, name) in enumerate(ENERGIES):
            x, m, _, _ = band(runs, column)
            series.append((f"{name}, {label}", COLOURS[k], x, m, None, None, dashes[g % 3]))
    svg_plot(path, title, "axial strain (%)", "energy (J, 1 m thickness)", series)


# ---- the rate check -------------------------------------------------------------------------------------


def rate_check(base, half, inertial):
    """The default rate against half of it, seed by seed and on the mean over the seeds: the peak, and the crack
    count at RATE_CHECK_CRACKS."""
    count = lambda r: at_strain(r, "microcracks", RATE_CHECK_CRACKS)
    seeds = [{"seed": b["summary"]["parameters"]["seed"], "peak_mpa": [peak(b), peak(h)],
              "peak_change": peak(h) / peak(b) - 1, "cracks": [count(b), count(h)],
              "cracks_change": count(h) / count(b) - 1 if count(b) else float("nan")} for b, h in zip(base, half)]
    mean = lambda f, runs: statistics.fmean(f(r) for r in runs)
    peaks = [mean(peak, base), mean(peak, half)]
    cracks = [mean(count, base), mean(count, half)]
    differences = [count(h) - count(b) for b, h in zip(base, half)]
    out = {"inertial_number": inertial, "half": inertial / 2, "seeds": seeds, "peak_mpa": peaks,
           "peak_change": peaks[1] / peaks[0] - 1, "cracks_at_strain": RATE_CHECK_CRACKS, "cracks": cracks,
           "cracks_change": cracks[1] / cracks[0] - 1,
           "cracks_change_standard_error": statistics.stdev(differences) / math.sqrt(len(differences)) / cracks[0],
           "targets": {"peak_change": 0.02, "cracks_change": 0.05}}
    out["converged"] = abs(out["peak_change"]) < 0.02 and abs(out["cracks_change"]) < 0.05
    return out


# ---- the table ------------------------------------------------------------------------------------------


def verdict_value(ours, paper):
    return "within 10 %" if abs(ours / paper - 1) <= 0.10 else "wrong"


def verdict_trend(sign_ours, sign_paper):
    return "trend right" if sign_ours == sign_paper else "wrong"


def sign(v, tolerance=0.0):
    return 0 if abs(v) <= tolerance else (1 if v > 0 else -1)


def fmt(m, sd):
    return f"{m:.0f} ± {sd:.0f}" if abs(m) >= 100 else f"{m:.3g} ± {sd:.2g}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("biaxial")
    ap.add_argument("out")
    ap.add_argument("docs")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--args", default="", help="more biaxial arguments for every run (e.g. --quick, a smoke test)")
    o = ap.parse_args()
    if o.seeds < 3:
        sys.exit("reproduce.py: --seeds must be at least 3 (a spread needs them)")
    inertial = inertial_number(o.biaxial, o.args.split())
    runs = study_runs(o.seeds)
    # Each run's own arguments last, so that they win over those of --args.
    runs = {k: o.args.split() + [a if a != "HALF" else f"{inertial / 2:g}" for a in v] for k, v in runs.items()}
    os.makedirs(o.out, exist_ok=True)
    start = time.time()
    order = sorted(runs, key=lambda k: ("strain-end" in " ".join(runs[k]), "halfrate" not in k))  # long ones first
    seconds = {}
    with futures.ThreadPoolExecutor(max_workers=o.jobs) as pool:
        jobs = [pool.submit(run_one, o.biaxial, o.out, k, runs[k]) for k in order]
        for j in futures.as_completed(jobs):
            name, took = j.result()
            seconds[name] = took
            print(f"reproduce.py: {name} {'ran in %.0f s' % took if took else 'already there'}", file=sys.stderr)
    # The wall time of the last invocation that ran every run (kept in OUT, so that a page regenerated from
    # reused runs still states it).
    record = os.path.join(o.out, "study_wall_time.json")
    if all(seconds.values()):
        with open(record, "w") as f:
            json.dump({"wall_s": time.time() - start, "runs": len(runs), "jobs": o.jobs}, f)
    whole = None
    if os.path.isfile(record):
        with open(record) as f:
            whole = json.load(f)
    data = {k: load(o.out, k) for k in runs}
    seconds = {k: d["summary"]["wall_seconds"] for k, d in data.items()}  # each run's own, reused or not
    write_docs(o, data, whole, seconds, inertial)


def write_docs(o, data, whole, seconds, inertial):
    img = os.path.join(o.docs, "img", "reproduction")
    os.makedirs(img, exist_ok=True)
    seeds = range(1, o.seeds + 1)
    group = lambda prefix: [data[f"{prefix}_s{s}"] for s in seeds]
    base, linear = group("base"), group("linear")
    eta = {"1": base, "1.3": group("eta1.3"), "1.5": group("eta1.5")}
    mu = {"0.1": group("mu0.1"), "0.3": base, "0.5": group("mu0.5")}
    m = lambda runs, f: stats([f(r) for r in runs])

    # Figures.
    group_plot(os.path.join(img, "fig12_stress_strain.svg"), "Fig. 12: linear and nonlinear models",
               "deviatoric stress (MPa)", [("nonlinear (Eq. 12)", base), ("linear (10 kN)", linear)],
               "deviatoric_stress_mpa")
    # R_nb as each run handed it to the laws (stress_strain.csv's bond_strength_n), seed 1.
    forms = (("held (default)", "base_s1", ""), ("printed, clamped", "eq12_printed_s1", "6,4"),
             ("cancelled", "eq12_cancelled_s1", "2,2"))
    svg_plot(os.path.join(img, "fig13_bond_strength.svg"), "Fig. 13: R_nb against axial strain", "axial strain (%)",
             "R_nb (N)", [(label, COLOURS[k], data[run]["table"]["axial_strain"], data[run]["table"]["bond_strength_n"],
                           None, None, dash) for k, (label, run, dash) in enumerate(forms)],
             marks=[(m(base, peak_strain)[0], "mean peak")])
    ys = m(base, yield_strain)[0]
    group_plot(os.path.join(img, "fig16_microcracks.svg"), "Fig. 16: microcracks against strain",
               "number of microcracks", [("nonlinear", base), ("linear", linear)], "microcracks",
               marks=[(ys, "yield (1 % of bonds)")])
    group_plot(os.path.join(img, "fig17_eta.svg"), "Fig. 17: stress-strain against eta = K_n/K_s",
               "deviatoric stress (MPa)", [(f"eta = {k}", v) for k, v in eta.items()], "deviatoric_stress_mpa")
    group_plot(os.path.join(img, "fig18_mu.svg"), "Fig. 18: stress-strain against mu", "deviatoric stress (MPa)",
               [(f"mu = {k}", v) for k, v in mu.items()], "deviatoric_stress_mpa")
    energy_plot(os.path.join(img, "fig19_energy_eta.svg"), "Fig. 19: energies against eta (mean of seeds)",
                [(f"eta {k}", v) for k, v in eta.items()])
    energy_plot(os.path.join(img, "fig20_energy_mu.svg"), "Fig. 20: energies against mu (mean of seeds)",
                [(f"mu {k}", v) for k, v in mu.items()])
    # Figs. 14-15 are the pictures of the default run in img/biaxial/ (biaxial.md), base_s1's command.
    with open(os.path.join(o.docs, "img", "biaxial", "summary.json")) as f:
        pictured = json.load(f)
    same = all(pictured[k] == data["base_s1"]["summary"][k]
               for k in ("peak_deviatoric_stress_mpa", "microcracks_final", "contacts_bonded_initial"))
    if not same:
        print("reproduce.py: docs/img/biaxial is not the default run of this build (its peak, cracks or bonds "
              "differ from base_s1's): run biaxial --out docs/img/biaxial again", file=sys.stderr)

    # Numbers.
    cracks = lambda p: lambda r: r["summary"]["microcracks_at_strain_percent"][p]
    rows = []

    def value_row(what, paper, runs, f, unit, cause=""):
        mean, sd = m(runs, f)
        v = verdict_value(mean, paper)
        rows.append((what, f"{paper:g} {unit}", f"{fmt(mean, sd)} {unit}", v, cause if v == "wrong" else ""))

    def trend_row(what, paper_text, paper_sign, low, high, f, tolerance, cause=""):
        (a, sa), (b, sb) = m(low, f), m(high, f)
        change = b / a - 1 if a else float("nan")
        v = verdict_trend(sign(change, tolerance), paper_sign)
        # A change smaller than twice the standard error of the difference of the means is not established.
        noise = 2 * math.sqrt((sa * sa + sb * sb) / len(low))
        spread = ""
        if paper_sign == 0 and abs(b - a) < noise:
            v, spread = "trend right", " (within the seed spread)"
        elif v == "wrong" and abs(b - a) < noise:
            cause = (f"not established: the change, {b - a:+.3g}, is within twice the standard error of the "
                     f"difference over the seeds ({noise:.2g})")
        rows.append((what, paper_text, f"{change * 100:+.1f} %{spread}", v, cause if v == "wrong" else ""))

    n_base = data["base_s1"]["summary"]
    dense = ("the bonds' fixed strengths: the peak grows with the bonds per unit length of the sample, as the square "
             "root of the bond count at a given packing; no dense preparation of the search (a frictionless "
             "compaction, floaters eliminated) reaches 6.7 MPa with twice the paper's 1940 cracks in bonds, and the "
             "loose ones that come near delete 13-14 %% of their disks ([search.md](search.md); seed 1: %d bonds, "
             "%.2f contacts a disk)" % (n_base["contacts_bonded_initial"], n_base["coordination_number"]))
    value_row("peak deviatoric stress, eta 1, mu 0.3 (Fig. 17)", 6.7, base, peak, "MPa", dense)
    value_row("peak deviatoric stress, eta 1.5 (Fig. 17)", 8.5, eta["1.5"], peak, "MPa", dense)
    value_row("peak deviatoric stress, mu 0.1 (Fig. 18)", 6.2, mu["0.1"], peak, "MPa", dense)
    value_row("peak deviatoric stress, mu 0.5 (Fig. 18)", 6.9, mu["0.5"], peak, "MPa", dense)
    trend_row("peak against eta, 1 to 1.5", "+27 %", 1, base, eta["1.5"], peak, 0.02,
              "the peak is set by the bonds' fixed strengths more than by K_n (seed 1, eta 1.5: %.2f MPa holding "
              "K_s, %.2f MPa holding K_n)" % (peak(data["eta1.5_s1"]), peak(data["eta1.5_holds_kn_s1"])))
    intact = m(base, lambda r: 1 - at_strain(r, "microcracks", peak_strain(r)) /
               r["summary"]["contacts_bonded_initial"])[0]
    trend_row("peak against mu, 0.1 to 0.5", "+11 %", 1, mu["0.1"], mu["0.5"], peak, 0.02,
              "mu acts only where a bond has broken (Eq. 2: a bond holds F_s up to R_tb, whatever mu), and at the "
              "peak %.1f %% of the bonds are intact" % (100 * intact))
    trend_row("sample stiffness against eta, 1 to 1.5 (modulus at 0.5 %)", "rises", 1, base, eta["1.5"], modulus,
              0.02)
    broken = lambda runs: 100 * m(runs, lambda r: cracks("15")(r) / r["summary"]["contacts_bonded_initial"])[0]
    residual_cause = ("the residual is carried by the bonds left: %.0f %% of them are broken at 15 %% strain with "
                      "eta 1, %.0f %% with eta 1.5" % (broken(base), broken(eta["1.5"])))
    trend_row("residual stress against eta, 1 to 1.5", "little change", 0, base, eta["1.5"], residual, 0.10,
              residual_cause)
    z = lambda runs: m(runs, lambda r: r["summary"]["coordination_number"])[0]
    trend_row("initial modulus against mu, 0.1 to 0.5", "not significantly affected", 0, mu["0.1"], mu["0.5"],
              modulus, 0.05, "mu acts in the confinement too and makes another packing: coordination %.2f at mu "
              "0.1, %.2f at mu 0.5, and every contact of it is bonded" % (z(mu["0.1"]), z(mu["0.5"])))
    soft = all(residual(r) < peak(r) for g in (base, linear, *eta.values(), *mu.values()) for r in g)
    rows.append(("every sample softens after its peak (Figs. 17-18)", "yes", "yes" if soft else "no",
                 "trend right" if soft else "wrong", ""))
    trend_row("residual stress, linear to nonlinear (Fig. 12)", "nonlinear above linear", 1, linear, base, residual,
              0.02, "%.0f %% of the bonds are broken at 15 %% strain with the nonlinear model, %.0f %% with the "
              "linear one (R_nb 10 kN)" % (broken(base), broken(linear)))
    def behaviour_row(what, paper_text, runs, f, ok, text, cause=""):
        mean, sd = m(runs, f)
        good = ok(mean)
        rows.append((what, paper_text, text(mean, sd), "trend right" if good else "wrong", "" if good else cause))

    pct = lambda mean, sd: f"{100 * mean:.2f} ± {100 * sd:.2f} %"
    share = lambda mean, sd: f"{mean:.2f} ± {sd:.2f} of the peak"
    snap = ("a snap-through: the strain energy stored in the whole sample at the peak is released at once into "
            "the sliding bands, many times what the bonds that break hold ([below](#why-the-sample-snaps))")
    behaviour_row("strain at the peak", "where R_nb changes dramatically (Eq. 12's poles: 6.2-7.1 %)", base,
                  peak_strain, lambda v: 0.055 <= v <= 0.075, pct,
                  "the peak is set by the sample's stiffness and the bonds' strengths, not by Eq. 12, which is held")
    behaviour_row("residual stress over 12-15 %", "little change: a large share of the peak", base,
                  behaviour("residual_share_12_15"), lambda v: v >= 0.5, share, snap)
    behaviour_row("softening: largest fall within 1 % of strain after the peak", "gradual", base,
                  behaviour("largest_drop_within_1pct"), lambda v: v <= 0.3, share, snap)
    behaviour_row("shear bands at 15 % (Figs. 14-15): cracks in the densest band 4 mean diameters wide, over the "
                  "share if they were spread like the disks", "several bands, one thick", base, band_ratio,
                  lambda v: v >= 2, lambda mean, sd: f"{mean:.1f} ± {sd:.1f} times", "no band")
    before = m(base, lambda r: at_strain(r, "microcracks", 0.8 * peak_strain(r)))[0]
    value_row("microcracks at 4 % (Fig. 16)", 232, base, cracks("04"), "",
              "the peak comes at %.1f %% here; a bonded sample of Table 3's brittle bonds cracks little before it "
              "(%.0f cracks at 0.8 of the peak strain) and then bursts" % (100 * m(base, peak_strain)[0], before))
    printed = data["eq12_printed_s1"]["summary"]["microcracks_at_strain_percent"]
    window = ("most bonds never break: from 4 to 15 %% the count goes from %.0f to %.0f here, of %.0f bonds, and "
              "from 232 to 1940 in the paper; the burst at the peak ends the cracking, the blocks that stay "
              "intact slide ([why the sample snaps](#why-the-sample-snaps); with Eq. 12 as printed, which falls "
              "to 0 at 6.6 %% strain, seed 1 has %d at 9 %% and %d at 15 %%)" %
              (m(base, cracks("04"))[0], m(base, cracks("15"))[0],
               m(base, lambda r: r["summary"]["contacts_bonded_initial"])[0], printed["09"], printed["15"]))
    value_row("microcracks at 9 % (Fig. 16)", 1405, base, cracks("09"), "", window)
    value_row("microcracks at 15 % (Fig. 16)", 1940, base, cracks("15"), "", window)
    c4, c9 = m(base, cracks("04"))[0], m(base, cracks("09"))[0]
    if c4 >= 1:
        growth = c9 / c4 - 1
        rows.append(("microcracks, growth from 4 to 9 %", "+505 %", f"{growth * 100:+.0f} %",
                     verdict_value(growth, 5.05), "" if abs(growth / 5.05 - 1) <= 0.1 else
                     "the count at 4 % is already past the peak's burst" if m(base, peak_strain)[0] < 0.04 else
                     "the peak's burst comes between 4 and 9 %, and then the cracking stops"))
    else:
        rows.append(("microcracks, growth from 4 to 9 %", "+505 %", f"from {c4:.1f} to {c9:.0f}", "wrong",
                     "no crack before the peak at %.1f %%: the burst at the peak makes nearly all of them" %
                     (100 * m(base, peak_strain)[0])))
    eq18 = final("e_bond_eq18")
    most_work = max(d["table"]["e_boundary"][-1] for d in data.values()
                    if "09" in d["summary"]["microcracks_at_strain_percent"])
    beyond = ("the paper's value exceeds the boundary work of every run here (at most %.0f J) and what the platens "
              "can do on this sample (paper.md, section 5)" % most_work)
    damping = m(base, lambda r: r["summary"]["energies_final_j"]["e_damping_local"] / eq18(r))[0]
    folded = ("%.0f %% of Eq. 18's E_b is local damping here, which Eq. 18 folds in; the energy the breaks "
              "release is %.0f J" % (100 * damping, m(base, lambda r: r["summary"]["energies_final_j"]["e_bond"])[0]))
    value_row("bond energy E_b (Eq. 18) at 15 %, eta 1 (Fig. 19)", 4522, base, eq18, "J", beyond)
    value_row("bond energy E_b (Eq. 18) at 15 %, eta 1.5 (Fig. 19)", 6311, eta["1.5"], eq18, "J", beyond)
    value_row("bond energy E_b (Eq. 18) at 15 %, mu 0.1 (Fig. 20)", 2333, mu["0.1"], eq18, "J", folded)
    value_row("bond energy E_b (Eq. 18) at 15 %, mu 0.5 (Fig. 20)", 2839, mu["0.5"], eq18, "J", folded)
    sooner = ("the stiffer sample peaks sooner (at %.1f %% for eta 1.5, %.1f %% for eta 1) and loses its bonds "
              "sooner, so the walls do less work over the test" % (100 * m(eta["1.5"], peak_strain)[0],
                                                                    100 * m(base, peak_strain)[0]))
    trend_row("bond energy against eta, 1 to 1.5", "+40 %", 1, base, eta["1.5"], eq18, 0.02, sooner)
    trend_row("bond energy against mu, 0.1 to 0.5", "+22 %", 1, mu["0.1"], mu["0.5"], eq18, 0.02)
    for column, name in (("e_boundary", "boundary"), ("e_friction", "frictional"), ("e_rolling", "rolling")):
        trend_row(f"{name} energy against eta, 1 to 1.5", "rises", 1, base, eta["1.5"], final(column), 0.02, sooner)
    trend_row("boundary energy against mu, 0.1 to 0.5", "rises", 1, mu["0.1"], mu["0.5"], final("e_boundary"), 0.02)
    trend_row("frictional energy against mu, 0.3 to 0.5", "hardly changes", 0, base, mu["0.5"], final("e_friction"),
              0.10)
    ratio = m(base, lambda r: r["table"]["e_rolling"][-1] / r["table"]["e_friction"][-1])[0]
    rows.append(("rolling energy beside frictional, at 15 %", "low", f"{ratio:.2f} of it",
                 "trend right" if ratio < 0.5 else "wrong", "" if ratio < 0.5 else "rolling slides more here"))
    kin = m(base, lambda r: max(r["table"]["e_kinetic"]) / r["table"]["e_boundary"][-1])[0]
    rows.append(("kinetic energy", "negligible", f"at most {kin:.1e} of E_w", "trend right" if kin < 1e-2 else "wrong",
                 ""))

    # The rate check and the conventions.
    b1 = data["base_s1"]
    rate = rate_check(base, group("halfrate"), inertial)
    with open(os.path.join(img, "rate_check.json"), "w") as f:
        json.dump(rate, f, indent=2)
    p1 = b1["summary"]["parameters"]
    conventions = [(f"default ({b1['summary']['particles_generated']} disks, {p1['stiffness']} stiffness, compaction "
                    f"friction {p1['compaction_friction']:g}, floaters {p1['floaters']}, Eq. 12 held)", b1),
                   ("`--floaters grow`", data["floaters_grow_s1"]),
                   ("`--rolling nonlinear` (Eq. 9, softening bond moment)", data["rolling_nonlinear_s1"]),
                   ("`--eta 1.5 --eta-holds kn` (K_n held, K_s = K_n/1.5)", data["eta1.5_holds_kn_s1"]),
                   ("`--eta 1.5` (K_s held, the default)", data["eta1.5_s1"]),
                   ("`--eq12 printed`", data["eq12_printed_s1"]),
                   ("`--eq12 cancelled`", data["eq12_cancelled_s1"])]
    cpu = sum(d["summary"]["shearing_cpu_seconds"] for d in data.values())
    lines = []
    add = lines.append
    add("# Reproduction of the paper's biaxial studies")
    add("")
    add("<!-- Generated by examples/reproduction/run.sh from its runs; edit the script, not this page. -->")
    add("")
    add("An et al. (2018) calibrate the bonded model on one frozen-sand specimen and then vary eta = K_n/K_s and mu. "
        "This page puts every number and trend the paper states beside what the biaxial example gives "
        f"(`examples/biaxial`, its defaults unless a row says otherwise), on {o.seeds} seeds each: mean ± standard "
        "deviation over the seeds; the bands of the figures are the range over the seeds. The paper's numbers and "
        "their inconsistencies are in [paper.md](paper.md#5-the-biaxial-test-of-section-24-and-the-papers-numbers).")
    add("")
    add(f"One command regenerates this page, its figures and the runs behind them: `./examples/reproduction/run.sh` "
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
    half_drop = m(group("halfrate"), behaviour("largest_drop_within_1pct"))[0]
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
    add(f"Rate: the default inertial number {inertial:g} (largest over seed 1's run: "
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
    add(f"Of the runs to 15 %, the nearest to the paper's numbers is the row \"{nearest}\". The disk count, the "
        "stiffness convention, the compaction friction, the floater rule and the damping were chosen together by "
        "the search ([search.md](search.md), [below](#the-open-inputs-chosen-by-search)); eta is applied by holding "
        "K_s (the sample stiffens with eta, as the paper says), and Eq. 12 is held at R_nb(0) across its two pole "
        "windows: as printed, Eq. 12 falls to 0 near 6.6 % strain and breaks most bonds at once, which no figure "
        "of the paper shows (its Fig. 16 has 1405 cracks at 9 %); held, it is the printed curve everywhere else.")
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
        f"misses {'; '.join(missed) if missed else 'none'}; the defaults are that point.")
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


if __name__ == "__main__":
    main()
