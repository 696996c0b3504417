"""What the Python scripts of the examples, tests and benchmarks share: tables read from CSV, linear
interpolation along a column, and line plots as SVG with no plotting dependency (docs/README.md, folders).

A script elsewhere imports it with examples/tools/plot on its path:
    sys.path.insert(0, os.path.join(ROOT, "examples", "tools", "plot")); import plot"""
import bisect
import csv
import math


def read_table(path):
    """A CSV table as {column: [float, ...]}; lines that start with '#' (a run id, say) are skipped."""
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    if not rows:
        raise ValueError(f"{path}: no rows under the header")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def interpolate(xs, ys, x):
    """ys at x, linear between the points of increasing xs; the first or last value outside them."""
    if x <= xs[0]:
        return ys[0]
    k = bisect.bisect_left(xs, x)
    if k == len(xs):
        return ys[-1]
    t = (x - xs[k - 1]) / (xs[k] - xs[k - 1])
    return ys[k - 1] + t * (ys[k] - ys[k - 1])


COLOURS = ["#1b3a8c", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf"]


def nice_range(lo, hi):
    """An axis from lo to hi widened to multiples of a step of 1, 2 or 5 times a power of ten (about 5 steps)."""
    span = hi - lo or abs(hi) or 1.0
    raw = span / 5
    power = 10 ** math.floor(math.log10(raw))
    step = next(m * power for m in (1, 2, 5, 10) if m * power >= raw)
    return math.floor(lo / step) * step, math.ceil(hi / step) * step, step


def line_plot(path, title, xlabel, ylabel, series, xscale=100.0, marks=()):
    """Writes an SVG line plot. series: (label, colour, x, y_mean, y_low, y_high or None, dash), x scaled by
    xscale for display (strain to %), a band between y_low and y_high where both are given; marks: (x, label)
    as dashed vertical lines."""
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
