#!/usr/bin/env python3
"""Runs `EXE ARGS... --strain-end 0.001 --out OUT` (the preparation and a few shearing steps) and checks
the sample it prepared (docs/biaxial.md, "The procedure"): floating disks grown, not deleted (at most
1 % removed, the paper's "a few"), at most 1 % still floating when the bonds go in, every wall's stress
within 1 % of the confinement and the unbalanced-force ratio below 1 %, a jammed network (mean
coordination at least 3, porosity in [0.1, 0.3]). Exit 1 with the reasons."""
import json
import os
import subprocess
import sys


def main(exe, out, args):
    run = subprocess.run([exe, *args, "--strain-end", "0.001", "--out", out], capture_output=True, text=True)
    if run.returncode != 0:
        return [f"exit status {run.returncode}: {run.stderr.strip()[-400:]}"]
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    n = s["particles_generated"]
    problems = []

    def check(ok, message):
        if not ok:
            problems.append(message)

    check(s["floating_removed"] <= 0.01 * n, f"{s['floating_removed']} of {n} disks removed (more than 1 %)")
    check(s["floating_at_bonding"] <= 0.01 * s["particles"], f"{s['floating_at_bonding']} disks floating at bonding")
    check(s["floating_grown"] >= s["floating"] - s["floating_removed"], "floating disks neither grown nor removed")
    check(s["confinement_converged"] is True, "confinement_converged is not true")
    check(s["confinement_stress_error"] < 0.01, f"wall stress error {s['confinement_stress_error']}")
    check(s["confinement_unbalanced_ratio"] < 0.01, f"unbalanced ratio {s['confinement_unbalanced_ratio']}")
    check(s["coordination_number"] >= 3, f"coordination number {s['coordination_number']} below 3")
    check(0.1 <= s["porosity"] <= 0.3, f"porosity {s['porosity']}")
    return problems


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit("usage: check_preparation.py EXE OUT [ARGS...]")
    found = main(sys.argv[1], sys.argv[2], sys.argv[3:])
    for p in found:
        print("check_preparation:", p, file=sys.stderr)
    sys.exit(1 if found else 0)
