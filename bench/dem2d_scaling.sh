#!/usr/bin/env bash
# dem2d's cost per contact per step and heap bytes per disk from 1e3 to 1e6 disks (docs/performance.md,
# "dem2d: scaling"): runs dem2d_bench's scaling/<order>/<disks> benchmarks with repetitions and writes
# docs/img/performance/dem2d_scaling.csv (medians) and dem2d_scaling.svg (the plot).
#   bench/dem2d_scaling.sh [BUILD_DIR]
# Environment: BENCH_CPU (core to pin to, default 1; empty: no pinning), BENCH_REPETITIONS (default 5).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-${TMPDIR:-/tmp}/microcontact-bench}
cpu=${BENCH_CPU-1}
repetitions=${BENCH_REPETITIONS:-5}
out="$root/docs/img/performance"
mkdir -p "$out"

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMICROCONTACT_BUILD_BENCH=ON >/dev/null
cmake --build "$build" --target dem2d_bench -j 2 >/dev/null
pin=()
if [[ -n $cpu ]] && command -v taskset >/dev/null && taskset -c "$cpu" true 2>/dev/null; then
  pin=(taskset -c "$cpu")
fi
json="$build/dem2d_scaling.json"
"${pin[@]}" "$build/examples/dem2d/dem2d_bench" --benchmark_filter='^scaling/' \
  --benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true --benchmark_min_time=0.5 \
  --benchmark_out="$json" --benchmark_out_format=json >&2

python3 - "$json" "$out/dem2d_scaling.csv" "$out/dem2d_scaling.svg" <<'EOF'
import json, math, sys

runs = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"]
rows = []
for b in runs:
    _, order, disks = b["run_name"].split("/")
    rows.append((order, int(b["disks"]), int(b["contacts"]), b["ns_per_contact_step"],
                 b["ns_per_disk_step"], b["bytes_per_disk"], b["bytes_per_contact"]))
rows.sort()
with open(sys.argv[2], "w") as f:
    f.write("order,disks,contacts,ns_per_contact_step,ns_per_disk_step,heap_bytes_per_disk,bytes_per_contact\n")
    for r in rows:
        f.write("%s,%d,%d,%.2f,%.2f,%.0f,%d\n" % r)

# Cost per contact per step against disks, log-log, one line per order.
w, h, left, bottom, top, right = 480, 300, 60, 40, 20, 110
xs = [math.log10(r[1]) for r in rows]
ys = [math.log10(r[3]) for r in rows]
x0, x1 = math.floor(min(xs)), math.ceil(max(xs))
y0, y1 = math.floor(min(ys) * 2) / 2, math.ceil(max(ys) * 2) / 2
px = lambda x: left + (x - x0) / (x1 - x0) * (w - left - right)
py = lambda y: h - bottom - (y - y0) / (y1 - y0) * (h - bottom - top)
svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">' % (w, h),
       '<rect width="100%" height="100%" fill="white"/>']
for e in range(x0, x1 + 1):
    svg.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/>' % (px(e), top, px(e), h - bottom))
    svg.append('<text x="%.1f" y="%d" text-anchor="middle">1e%d</text>' % (px(e), h - bottom + 14, e))
v = 10 ** y0
while v <= 10 ** y1 * 1.0001:
    svg.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (left, py(math.log10(v)), w - right, py(math.log10(v))))
    svg.append('<text x="%d" y="%.1f" text-anchor="end">%g</text>' % (left - 4, py(math.log10(v)) + 4, round(v, 1)))
    v *= 2
svg.append('<text x="%d" y="%d" text-anchor="middle">disks</text>' % ((left + w - right) / 2, h - 6))
svg.append('<text x="14" y="%d" transform="rotate(-90 14 %d)" text-anchor="middle">ns per contact per step</text>'
           % ((top + h - bottom) / 2, (top + h - bottom) / 2))
for order, colour in (("lattice", "#1f77b4"), ("shuffled", "#d62728")):
    pts = [(px(math.log10(r[1])), py(math.log10(r[3]))) for r in rows if r[0] == order]
    if not pts:
        continue
    svg.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>'
               % (colour, " ".join("%.1f,%.1f" % p for p in pts)))
    svg += ['<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (x, y, colour) for x, y in pts]
    svg.append('<text x="%.1f" y="%.1f" fill="%s">%s</text>' % (pts[-1][0] + 6, pts[-1][1] + 4, colour, order))
svg.append("</svg>")
open(sys.argv[3], "w").write("\n".join(svg) + "\n")
EOF
echo "wrote $out/dem2d_scaling.csv and $out/dem2d_scaling.svg" >&2
