#!/usr/bin/env python3
"""The paper's studies (An et al. 2018, section 3) with the biaxial example, each on several seeds, and
docs/reproduction.md with its figures regenerated from the runs (docs/reproduction.md says what each
study is and how it is judged). The parts: runs.py (running and caching the runs), measures.py (what is
measured on them), figures.py (the figures), judging.py (the verdicts against the paper, the rate check),
page.py (the page); CSV, interpolation and SVG come from examples/tools/plot/plot.py.

usage: reproduce.py BIAXIAL OUT DOCS [--jobs N] [--seeds N]

BIAXIAL the biaxial program; OUT the folder of the runs (a run whose summary.json is there with the same
arguments is not run again); DOCS the docs folder to write reproduction.md and img/reproduction/ into."""
import argparse
import json
import os
import sys

from figures import pictures_match, write_figures
from judging import paper_rows, rate_check
from measures import Study
from page import write_page
from runs import load, run_all, study_runs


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
    # Each run's own arguments last, so that they win over those of --args.
    runs = {k: o.args.split() + v for k, v in study_runs(o.seeds).items()}
    runs, inertial, whole = run_all(o.biaxial, o.out, runs, o.jobs)
    study = Study({k: load(o.out, k) for k in runs}, o.seeds)
    seconds = {k: d["summary"]["wall_seconds"] for k, d in study.data.items()}  # each run's own, reused or not
    img = os.path.join(o.docs, "img", "reproduction")
    os.makedirs(img, exist_ok=True)
    write_figures(study, img)
    rate = rate_check(study.base, study.halfrate, inertial)
    with open(os.path.join(img, "rate_check.json"), "w") as f:
        json.dump(rate, f, indent=2)
    write_page(o, study, paper_rows(study), rate, whole, seconds, pictures_match(o.docs, study))


if __name__ == "__main__":
    main()
