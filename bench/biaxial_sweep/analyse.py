#!/usr/bin/env python3
"""Tables and the Pareto plot of the biaxial sweep (bench/biaxial_sweep/run.sh, docs/performance.md).

analyse.py RUN_DIR OUT_DIR REFERENCE_FRACTION: reads RUN_DIR/runs.txt and each run's stress_strain.csv
and summary.json; writes OUT_DIR/sweep.csv, sweep.md and sweep.svg. The error of a curve is the
relative L2 difference to the reference of the same rolling law, both linearly interpolated on a
common strain grid (every 0.05 % of strain from 0 to the end), and the relative error of the peak."""
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "tools", "plot"))
from plot import interpolate, read_table  # noqa: E402 (examples/tools/plot: CSV tables, interpolation)


def curve(run_dir):
    table = read_table(os.path.join(run_dir, "stress_strain.csv"))
    return table["axial_strain"], table["deviatoric_stress_mpa"]


def options(words):
    return {words[i][2:]: words[i + 1] for i in range(0, len(words) - 1, 2)}


def main(run_root, out_dir, reference_fraction):
    runs = []
    with open(os.path.join(run_root, "runs.txt")) as f:
        for line in f:
            name, *words = line.split()
            d = os.path.join(run_root, name)
            if not os.path.exists(os.path.join(d, "summary.json")):
                print(f"analyse.py: {name} has no summary.json, left out", file=sys.stderr)
                continue
            with open(os.path.join(d, "summary.json")) as s:
                summary = json.load(s)
            runs.append({"name": name, "opt": options(words), "summary": summary, "curve": curve(d)})
    refs = {r["opt"]["rolling"]: r for r in runs if r["name"].startswith("ref_")}
    rows = []
    for r in runs:
        ref = refs.get(r["opt"]["rolling"])
        if ref is None:
            continue
        s, rs = r["summary"], ref["summary"]
        strain_end = min(r["curve"][0][-1], ref["curve"][0][-1])
        grid = [strain_end * k / round(strain_end / 0.0005) for k in range(round(strain_end / 0.0005) + 1)]
        q = [interpolate(*r["curve"], x) for x in grid]
        qr = [interpolate(*ref["curve"], x) for x in grid]
        l2 = math.sqrt(sum((a - b) ** 2 for a, b in zip(q, qr)) / sum(b * b for b in qr))
        rise = [k for k, x in enumerate(grid) if x <= rs["axial_strain_at_peak"]]  # up to the reference's peak
        l2_rise = math.sqrt(sum((q[k] - qr[k]) ** 2 for k in rise) / sum(qr[k] ** 2 for k in rise))
        peak, peak_ref = s["peak_deviatoric_stress_mpa"], rs["peak_deviatoric_stress_mpa"]
        ledger = r["opt"]["ledger"] == "on"
        rows.append({
            "run": "reference" if r is ref else "sweep",
            "rolling": r["opt"]["rolling"],
            "dt_fraction": float(r["opt"]["dt-fraction"]),
            "scalar": r["opt"]["scalar"],
            "ledger": r["opt"]["ledger"],
            "disks": s["particles"],
            "bonds": s["contacts_bonded_initial"],
            "steps": s["steps"],
            "l2_error": l2,
            "l2_error_to_peak": l2_rise,
            "peak_mpa": peak,
            "peak_error": abs(peak - peak_ref) / peak_ref,
            "strain_at_peak": s["axial_strain_at_peak"],
            "microcracks_final": s["microcracks_final"],
            "energy_residual_relative": s["energy_residual_relative"] if ledger else float("nan"),
            "shearing_wall_s": s["shearing_seconds"],
            "shearing_cpu_s": s["shearing_cpu_seconds"],
            "wall_s": s["wall_seconds"],
            "ns_per_particle_step_cpu": s["ns_per_particle_step_cpu"],
        })
    rows.sort(key=lambda r: (r["rolling"] != "simplified", r["run"] != "reference", r["dt_fraction"], r["scalar"],
                             r["ledger"] == "off"))
    with open(os.path.join(out_dir, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    with open(os.path.join(out_dir, "sweep.md"), "w") as f:
        f.write("| rolling | dt fraction | scalar | ledger | L2 error | L2 error to the peak | peak (MPa) | peak error | strain at peak | "
                "cracks at end | energy residual | shearing CPU (s) | shearing wall (s) | ns/disk/step (CPU) |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            res = "-" if math.isnan(r["energy_residual_relative"]) else f"{r['energy_residual_relative']:.1e}"
            tag = " (reference)" if r["run"] == "reference" else ""
            f.write(f"| {r['rolling']}{tag} | {r['dt_fraction']:g} | {r['scalar']} | {r['ledger']} | "
                    f"{r['l2_error']:.3f} | {r['l2_error_to_peak']:.4f} | {r['peak_mpa']:.3f} | {r['peak_error']:.3f} | "
                    f"{100 * r['strain_at_peak']:.2f} % | {r['microcracks_final']} | {res} | "
                    f"{r['shearing_cpu_s']:.1f} | {r['shearing_wall_s']:.1f} | {r['ns_per_particle_step_cpu']:.1f} |\n")
    sweep = [r for r in rows if r["run"] == "sweep"]
    write_svg(os.path.join(out_dir, "sweep.svg"), sweep, "l2_error",
              f"relative L2 error, 0-{100 * strain_end:.2g} % (vs dt fraction {reference_fraction:g})")
    write_svg(os.path.join(out_dir, "sweep_to_peak.svg"), sweep, "l2_error_to_peak",
              f"relative L2 error up to the peak (vs dt fraction {reference_fraction:g})")


def pareto(points):
    """The points no other point beats in both time and error, by increasing time."""
    front, best = [], float("inf")
    for p in sorted(points):
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def write_svg(path, rows, metric, label):
    """Shearing CPU time against `metric`, log-log, with the Pareto front of each rolling law."""
    width, height, left, right, top, bottom = 640, 420, 70, 170, 20, 50
    xs = [r["shearing_cpu_s"] for r in rows]
    ys = [max(r[metric], 1e-4) for r in rows]
    x0, x1 = math.floor(math.log10(min(xs))), math.ceil(math.log10(max(xs)))
    y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    px = lambda x: left + (math.log10(x) - x0) / (x1 - x0) * (width - left - right)
    py = lambda y: height - bottom - (math.log10(max(y, 1e-4)) - y0) / (y1 - y0) * (height - top - bottom)
    colour = {"simplified": "#1f77b4", "nonlinear": "#d62728"}
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" '
           f'font-size="12"><rect width="100%" height="100%" fill="white"/>']
    for e in range(x0, x1 + 1):
        out.append(f'<line x1="{px(10**e):.1f}" y1="{top}" x2="{px(10**e):.1f}" y2="{height - bottom}" stroke="#ddd"/>'
                   f'<text x="{px(10**e):.1f}" y="{height - bottom + 16}" text-anchor="middle">{10**e:g}</text>')
    for e in range(y0, y1 + 1):
        out.append(f'<line x1="{left}" y1="{py(10**e):.1f}" x2="{width - right}" y2="{py(10**e):.1f}" stroke="#ddd"/>'
                   f'<text x="{left - 6}" y="{py(10**e) + 4:.1f}" text-anchor="end">{10**e:g}</text>')
    out.append(f'<text x="{(left + width - right) / 2}" y="{height - 12}" text-anchor="middle">'
               f'CPU time of the shearing stage (s)</text>')
    out.append(f'<text transform="translate(16,{(top + height - bottom) / 2}) rotate(-90)" text-anchor="middle">'
               f'{label}</text>')
    for law, c in colour.items():
        front = pareto([(r["shearing_cpu_s"], max(r[metric], 1e-4)) for r in rows if r["rolling"] == law])
        pts = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in front)
        out.append(f'<polyline points="{pts}" fill="none" stroke="{c}" stroke-dasharray="4 3"/>')
    for r in rows:
        x, y, c = px(r["shearing_cpu_s"]), py(r[metric]), colour[r["rolling"]]
        fill = c if r["ledger"] == "on" else "white"
        shape = (f'<circle cx="{x:.1f}" cy="{y:.1f}" r="5"' if r["scalar"] == "double" else
                 f'<rect x="{x - 4.5:.1f}" y="{y - 4.5:.1f}" width="9" height="9"')
        out.append(f'{shape} fill="{fill}" stroke="{c}" stroke-width="1.5"><title>{r["rolling"]} '
                   f'{r["dt_fraction"]:g} {r["scalar"]} ledger {r["ledger"]}</title></{shape.split()[0][1:]}>')
        if r["scalar"] == "double" and r["ledger"] == "on":
            out.append(f'<text x="{x + 7:.1f}" y="{y - 6:.1f}" font-size="10" fill="{c}">{r["dt_fraction"]:g}</text>')
    legend = [("simplified (Eq. 11)", colour["simplified"], "circle", True),
              ("nonlinear (Eq. 9)", colour["nonlinear"], "circle", True), ("double", "#555", "circle", True),
              ("float", "#555", "rect", True), ("ledger off: hollow", "#555", "circle", False),
              ("- - Pareto front", "#555", None, True)]
    for i, (label, c, shape, filled) in enumerate(legend):
        y = top + 14 + 20 * i
        lx = width - right + 16
        if shape == "circle":
            out.append(f'<circle cx="{lx}" cy="{y - 4}" r="5" fill="{c if filled else "white"}" stroke="{c}"/>')
        elif shape == "rect":
            out.append(f'<rect x="{lx - 4.5}" y="{y - 8.5}" width="9" height="9" fill="{c}" stroke="{c}"/>')
        out.append(f'<text x="{lx + 12}" y="{y}">{label}</text>')
    out.append(f'<text x="{width - right + 16}" y="{top + 150}" font-size="10">labels: dt fraction</text>')
    out.append("</svg>\n")
    with open(path, "w") as f:
        f.write("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]))
