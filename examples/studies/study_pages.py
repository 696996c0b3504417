"""What the studies of one question over seeds share (softening.py, boundary.py): running their runs, keeping each
finished run's summary.json, its arguments, the stress_strain.csv columns its page reads and its crack picture in
docs/img/FOLDER/, and writing (or, with --check, comparing) the page and its figures from those committed files
alone. A run in OUT, or committed in docs/img/FOLDER/runs/, with the same arguments is not run again."""
import argparse
import concurrent.futures as futures
import csv
import difflib
import json
import os
import shutil
import sys
import tempfile
import xml.dom.minidom
import xml.parsers.expat

from runs import run_one

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools", "plot"))
import plot  # noqa: E402 (examples/tools/plot: CSV tables)


class Study:
    """A study: `tag` names it in messages, `page` is its file under docs/, `folder` its images under docs/img/,
    `runs` name -> biaxial arguments, `columns` the CSV columns kept, `pictured` the runs whose crack picture at
    15 % is kept; write_page(data) gives the page's text and write_figures(data, folder) draws its figures."""

    def __init__(self, tag, page, folder, runs, columns, pictured, write_page, write_figures):
        self.tag, self.page, self.folder, self.runs, self.columns = tag, page, folder, runs, columns
        self.pictured, self.write_page, self.write_figures = pictured, write_page, write_figures


def run_all(biaxial, out, runs, jobs, tag):
    """Runs (or reuses) every run, `jobs` at a time, in the order given; a run that fails is reported and the
    others go on. Returns the names of the runs that failed."""
    failed = []
    with futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        jobs_ = {pool.submit(run_one, biaxial, out, k, v): k for k, v in runs.items()}
        for j in futures.as_completed(jobs_):
            try:
                k, took = j.result()
                print(f"{tag}: {k} {'ran in %.0f s' % took if took else 'already there'}", file=sys.stderr)
            except RuntimeError as e:
                failed.append(jobs_[j])
                print(f"{tag}: {e}", file=sys.stderr)
    return failed


def thin(src, dst, columns):
    """Copies a run's stress_strain.csv keeping `columns`, each value as the run wrote it."""
    with open(src) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    with open(dst, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(columns)
        for r in rows:
            w.writerow([r[c] for c in columns])


def copy_runs(study, out, docs):
    """Copies each finished run's summary, thinned CSV and (the pictured ones) crack picture at 15 % into DOCS."""
    img = os.path.join(docs, "img", study.folder)
    for k in study.runs:
        src = os.path.join(out, k)
        if not os.path.isfile(os.path.join(src, "summary.json")):
            continue
        dst = os.path.join(img, "runs", k)
        os.makedirs(dst, exist_ok=True)
        for kept in ("summary.json", "arguments.json"):
            shutil.copyfile(os.path.join(src, kept), os.path.join(dst, kept))
        thin(os.path.join(src, "stress_strain.csv"), os.path.join(dst, "stress_strain.csv"), study.columns)
        if k in study.pictured:
            shutil.copyfile(os.path.join(src, "microcracks_15.svg"), os.path.join(img, f"cracks_15_{k}.svg"))


def committed(study, docs, run):
    """Whether docs/img/FOLDER/runs/ holds the run `run`'s files, made with its arguments."""
    d = os.path.join(docs, "img", study.folder, "runs", run)
    if not (os.path.isfile(os.path.join(d, "arguments.json")) and os.path.isfile(os.path.join(d, "summary.json"))):
        return False
    with open(os.path.join(d, "arguments.json")) as f:
        return json.load(f) == study.runs[run]


def load(study, docs):
    """name -> {"summary", "table"} for every committed run."""
    data = {}
    for k in study.runs:
        d = os.path.join(docs, "img", study.folder, "runs", k)
        if os.path.isfile(os.path.join(d, "summary.json")):
            with open(os.path.join(d, "summary.json")) as f:
                data[k] = {"summary": json.load(f), "table": plot.read_table(os.path.join(d, "stress_strain.csv"))}
    return data


def write(study, docs):
    """The page and figures from the committed runs, as {path: text}."""
    data = load(study, docs)
    if not data:
        sys.exit(f"{study.tag}: no run under {os.path.join(docs, 'img', study.folder, 'runs')}")
    img = os.path.join(docs, "img", study.folder)
    written = {os.path.join(docs, study.page): study.write_page(data) + "\n"}
    with tempfile.TemporaryDirectory() as t:
        study.write_figures(data, t)
        for f in sorted(os.listdir(t)):
            with open(os.path.join(t, f)) as h:
                written[os.path.join(img, f)] = h.read()
    return written


def check(study, docs):
    """Exits naming the first difference unless the page and its figures are what the committed files give, or
    naming a figure that is not well-formed SVG."""
    for path, text in write(study, docs).items():
        if path.endswith(".svg"):
            try:
                xml.dom.minidom.parseString(text)
            except xml.parsers.expat.ExpatError as e:
                sys.exit(f"{study.tag}: {path} is not well-formed SVG: {e}")
        now = open(path).read() if os.path.isfile(path) else ""
        if now != text:
            diff = list(difflib.unified_diff(now.splitlines(), text.splitlines(), path, "written", lineterm="", n=1))
            sys.exit(f"{study.tag}: {path} is not what the committed runs give:\n" + "\n".join(diff[:30]))


def main(study, description):
    """The command line of a study: BIAXIAL OUT DOCS [--jobs N] runs it and writes its page; --check DOCS checks."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("paths", nargs="+", help="BIAXIAL OUT DOCS, or DOCS with --check")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--check", action="store_true")
    o = ap.parse_args()
    if o.check:
        if len(o.paths) != 1:
            sys.exit(f"{study.tag}: --check takes DOCS alone")
        check(study, o.paths[0])
        return
    if len(o.paths) != 3:
        sys.exit(f"{study.tag}: usage: {study.tag} BIAXIAL OUT DOCS [--jobs N]")
    biaxial, out, docs = o.paths
    os.makedirs(out, exist_ok=True)
    runs = {k: v for k, v in study.runs.items() if not committed(study, docs, k)}
    failed = run_all(biaxial, out, runs, o.jobs, study.tag)
    copy_runs(study, out, docs)
    for path, text in write(study, docs).items():
        with open(path, "w") as f:
            f.write(text)
    if failed:
        sys.exit(f"{study.tag}: these runs failed (the page names them missing): {', '.join(failed)}")
