"""The study's runs of the biaxial example: what each is, running them (a run already in OUT with the same
arguments is reused) and loading what they wrote (docs/reproduction.md)."""
import concurrent.futures as futures
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools", "plot"))
import plot  # noqa: E402 (examples/tools/plot: CSV tables)

RATE_CHECK_END = "0.08"  # past the peak (about 6 %) and its drop
RATE_CHECK_CRACKS = 0.075  # the crack count is compared here, once the burst after the peak is over
HALF = "HALF"  # stands for half the default inertial number, known once base_s1 has run


def study_runs(seeds):
    """name -> biaxial arguments. Base: the defaults (nonlinear model, eta 1, mu 0.3)."""
    runs = {}
    for s in range(1, seeds + 1):
        runs[f"base_s{s}"] = ["--seed", str(s)]
        runs[f"linear_s{s}"] = ["--seed", str(s), "--rnb", "10000"]
        for eta in ("1.3", "1.5"):
            runs[f"eta{eta}_s{s}"] = ["--seed", str(s), "--eta", eta]
        for mu in ("0.1", "0.5"):
            runs[f"mu{mu}_s{s}"] = ["--seed", str(s), "--mu", mu]
    # The rate check: the default rate halved, on every seed, to past the peak and its drop (a run's rows do not
    # depend on where it stops, for any --strain-end of 1 % or more: the half-rate runs are the first part of full ones).
    for s in range(1, seeds + 1):
        runs[f"halfrate_s{s}"] = ["--seed", str(s), "--inertial-number", HALF, "--strain-end", RATE_CHECK_END]
    # The conventions the paper leaves open that the search (search.py) does not vary, each against base_s1.
    runs["eta1.5_holds_kn_s1"] = ["--seed", "1", "--eta", "1.5", "--eta-holds", "kn", "--strain-end", "0.08"]
    runs["floaters_grow_s1"] = ["--seed", "1", "--floaters", "grow"]
    runs["rolling_nonlinear_s1"] = ["--seed", "1", "--rolling", "nonlinear"]
    runs["eq12_printed_s1"] = ["--seed", "1", "--rnb", "eq12/printed"]
    runs["eq12_cancelled_s1"] = ["--seed", "1", "--rnb", "eq12/cancelled"]
    # The true size of the grains (--particles auto) beside the calibrated grain scale, to 1 % past the peak.
    for s in range(1, seeds + 1):
        runs[f"truesize_s{s}"] = ["--seed", str(s), "--particles", "auto", "--stop-past-peak", "0.01"]
    return runs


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


def default_rate(out, name):
    """The inertial number the run `name` sheared at, as its summary.json states it."""
    with open(os.path.join(out, name, "summary.json")) as f:
        return json.load(f)["parameters"]["inertial_number"]


def run_all(biaxial, out, runs, jobs):
    """Runs (or reuses) every run, `jobs` at a time, the long ones first; a HALF in a run's arguments becomes half
    the inertial number of base_s1, which has none of its own, so those runs start once it is done. Returns the
    runs' arguments as run, base_s1's inertial number and whether every run ran (none reused)."""
    os.makedirs(out, exist_ok=True)
    start = time.time()
    order = sorted(runs, key=lambda k: ("strain-end" in " ".join(runs[k]), "halfrate" not in k))  # long ones first
    waiting = [k for k in order if HALF in runs[k]]
    seconds, inertial = {}, None
    with futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        pending = {pool.submit(run_one, biaxial, out, k, runs[k]) for k in order if k not in waiting}
        while pending:
            done, pending = futures.wait(pending, return_when=futures.FIRST_COMPLETED)
            for j in done:
                name, took = j.result()
                seconds[name] = took
                print(f"reproduce.py: {name} {'ran in %.0f s' % took if took else 'already there'}", file=sys.stderr)
                if name == "base_s1":
                    inertial = default_rate(out, name)
                    for k in waiting:
                        runs[k] = [f"{inertial / 2:g}" if a == HALF else a for a in runs[k]]
                        pending.add(pool.submit(run_one, biaxial, out, k, runs[k]))
    # The wall time of the last invocation that ran every run (kept in OUT, so that a page regenerated from
    # reused runs still states it).
    record = os.path.join(out, "study_wall_time.json")
    if all(seconds.values()):
        with open(record, "w") as f:
            json.dump({"wall_s": time.time() - start, "runs": len(runs), "jobs": jobs}, f)
    whole = None
    if os.path.isfile(record):
        with open(record) as f:
            whole = json.load(f)
    return runs, inertial, whole


def load(out, name):
    folder = os.path.join(out, name)
    with open(os.path.join(folder, "summary.json")) as f:
        s = json.load(f)
    table = plot.read_table(os.path.join(folder, "stress_strain.csv"))
    e0 = s["energies_final_j"]["e_initial"]
    # Eq. 18, the paper's bond energy: E_b = E_w + E_0 - E_s - E_f - E_r - E_k.
    table["e_bond_eq18"] = [w + e0 - st - f - r - k for w, st, f, r, k in zip(
        table["e_boundary"], table["e_strain"], table["e_friction"], table["e_rolling"], table["e_kinetic"])]
    return {"summary": s, "table": table, "folder": folder}
