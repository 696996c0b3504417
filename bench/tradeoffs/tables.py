#!/usr/bin/env python3
"""The tables of docs/performance.md's "Run time against error", from the CSV files bench/tradeoffs/run.sh wrote.

usage: tables.py CSV_DIR OUT_DIR   writes OUT_DIR/rolling_tradeoffs.md and OUT_DIR/impact_tradeoffs.md"""
import csv
import os
import sys

HISTORIES = {"elastic": "elastic", "monotonic": "monotonic", "cyclic": "cyclic", "random": "random walk"}


def rows(path):
    with open(path, encoding="utf-8") as f:
        return list(csv.DictReader(f))


def sci(text):
    return f"{float(text):.1e}" if float(text) < 1e-2 else f"{float(text):.2g}"


def machine(csv_dir):
    with open(os.path.join(csv_dir, "machine.txt"), encoding="utf-8") as f:
        return "```\n" + f.read().rstrip("\n") + "\n```\n\n"


def rolling(csv_dir):
    out = ["| history | Eq. 11 ns/update | Eq. 9 ns/update | cost ratio Eq. 9 / Eq. 11 | moment error | "
           "dissipation error, RMS / E_b | at the end / E_b |", "|---|---|---|---|---|---|---|"]
    for r in rows(os.path.join(csv_dir, "rolling.csv")):
        kind, _, load = r["history"].partition("_fn_")
        name = f"{HISTORIES.get(kind, kind)}, F_n {load}"
        out.append(f"| {name} | {float(r['ns_simplified']):.2f} | {float(r['ns_nonlinear']):.2f} | "
                   f"{float(r['cost_ratio']):.2f} | {sci(r['moment_error'])} | {sci(r['dissipation_error'])} | "
                   f"{sci(r['final_dissipation_error'])} |")
    return "\n".join(out) + "\n"


def impact(csv_dir):
    out = ["| zeta | dt / dt_c | dt / t_c | steps | us per impact | error of e | error of t_c |",
           "|---|---|---|---|---|---|---|"]
    for r in rows(os.path.join(csv_dir, "impact.csv")):
        out.append(f"| {float(r['zeta']):g} | {float(r['fraction']):g} | {float(r['dt_over_tc']):.2g} | {r['steps']} | "
                   f"{float(r['us_per_impact']):.2f} | {sci(r['e_error'])} | {sci(r['tc_error'])} |")
    return "\n".join(out) + "\n"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    csv_dir, out_dir = sys.argv[1:]
    os.makedirs(out_dir, exist_ok=True)
    for name, table in (("rolling_tradeoffs", rolling), ("impact_tradeoffs", impact)):
        with open(os.path.join(out_dir, name + ".md"), "w", encoding="utf-8") as f:
            f.write(machine(csv_dir) + table(csv_dir))


if __name__ == "__main__":
    main()
