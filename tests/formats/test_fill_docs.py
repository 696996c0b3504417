#!/usr/bin/env python3
"""Checks examples/tools/formats/fill_docs.py: it fills markers from a summary, is idempotent, --check finds a
stale number, and an unknown key, a bad format or an unclosed marker fails naming the line and leaves
the document as it was. Usage: test_fill_docs.py FILL_DOCS.py WORK_DIR"""
import json
import os
import subprocess
import sys

problems = []


def check(ok, message):
    if not ok:
        problems.append(message)


def main(script, work):
    os.makedirs(work, exist_ok=True)
    summary = os.path.join(work, "summary.json")
    with open(summary, "w") as f:
        json.dump({"peak": 8.042971582, "strain": 0.02800023644, "steps": 136901, "residual": 7.141e-05,
                   "modes": {"shear": 98}, "model": "nonlinear", "converged": False}, f)
    doc = os.path.join(work, "doc.md")
    text = ("peak <!-- summary:peak|.2f -->?<!-- /summary --> MPa at <!-- summary:strain|x100:.2f -->?"
            "<!-- /summary --> %, <!-- summary:steps|,d -->?<!-- /summary --> steps\n"
            "| <!-- summary:residual|.1e -->?<!-- /summary --> | <!-- summary:modes.shear -->?<!-- /summary --> | "
            "<!-- summary:model -->?<!-- /summary --> <!-- summary:converged -->?<!-- /summary --> |\n"
            "other run: <!-- other:peak -->7.99<!-- /other -->\n")
    want = ("peak <!-- summary:peak|.2f -->8.04<!-- /summary --> MPa at <!-- summary:strain|x100:.2f -->2.80"
            "<!-- /summary --> %, <!-- summary:steps|,d -->136,901<!-- /summary --> steps\n"
            "| <!-- summary:residual|.1e -->7.1e-5<!-- /summary --> | <!-- summary:modes.shear -->98<!-- /summary --> | "
            "<!-- summary:model -->nonlinear<!-- /summary --> <!-- summary:converged -->false<!-- /summary --> |\n"
            "other run: <!-- other:peak -->7.99<!-- /other -->\n")

    def call(*args):
        p = subprocess.run([sys.executable, script, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        return p.returncode, p.stderr

    def content():
        with open(doc) as f:
            return f.read()

    def write(t):
        with open(doc, "w") as f:
            f.write(t)

    write(text)
    rc, err = call("--check", summary, doc)
    check(rc == 1 and "line(s) [1, 2]" in err, f"--check of an unfilled document: {rc} {err}")
    rc, err = call(summary, doc)
    check(rc == 0 and content() == want, f"fill: {rc} {err}\n{content()}")
    rc, err = call(summary, doc)
    check(rc == 0 and content() == want, "a second fill changed the document")
    rc, err = call("--check", summary, doc)
    check(rc == 0, f"--check of a filled document: {rc} {err}")
    rc, err = call("--name", "other", "--check", summary, doc)
    check(rc == 1 and "line(s) [3]" in err, f"--name other --check: {rc} {err}")
    for bad, why in ((want + "x <!-- summary:peek -->1<!-- /summary -->\n", "doc.md:4: unknown key 'peek'"),
                     (want + "x <!-- summary:peak|.2q -->1<!-- /summary -->\n", "doc.md:4: bad format '.2q'"),
                     (want + "x <!-- summary:model|.2f -->1<!-- /summary -->\n", "doc.md:4: a format"),
                     (want + "x <!-- summary:modes -->1<!-- /summary -->\n", "doc.md:4: key 'modes' is an object"),
                     (want + "x <!-- summary:peak -->1\n", "doc.md:4: a summary marker without")):
        write(bad)
        rc, err = call(summary, doc)
        check(rc == 2 and why in err, f"expected exit 2 and '{why}': {rc} {err}")
        check(content() == bad, f"'{why}': the document was changed")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
    for p in problems:
        print("FAIL:", p)
    print("fill_docs:", "OK" if not problems else f"{len(problems)} problem(s)")
    sys.exit(1 if problems else 0)
