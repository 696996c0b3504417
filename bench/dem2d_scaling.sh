#!/usr/bin/env bash
# dem2d's cost per contact per step and heap bytes per disk from 1e3 to 1e6 disks (docs/performance.md,
# "dem2d: scaling"): runs dem2d_bench's scaling/<order>/<disks> benchmarks with repetitions and writes
# docs/img/performance/dem2d_scaling.csv (medians), dem2d_scaling.md (the table) and dem2d_scaling.svg (the plot).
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
"${pin[@]}" "$build/bench/dem2d/dem2d_bench" --benchmark_filter='^scaling/' \
  --benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true --benchmark_min_time=0.5 \
  --benchmark_out="$json" --benchmark_out_format=json >&2

python3 - "$json" "$out" "$root/examples/tools/plot" <<'EOF'
import json, math, os, sys

sys.path.insert(0, sys.argv[3])
import plot  # noqa: E402

runs = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"]
rows = []
for b in runs:
    _, order, disks = b["run_name"].split("/")
    rows.append((order, int(b["disks"]), int(b["contacts"]), b["ns_per_contact_step"],
                 b["ns_per_disk_step"], b["bytes_per_disk"], b["bytes_per_contact"]))
rows.sort()
out = sys.argv[2]
with open(os.path.join(out, "dem2d_scaling.csv"), "w") as f:
    f.write("order,disks,contacts,ns_per_contact_step,ns_per_disk_step,heap_bytes_per_disk,bytes_per_contact\n")
    for r in rows:
        f.write("%s,%d,%d,%.2f,%.2f,%.0f,%d\n" % r)
shuffled = {r[1]: r for r in rows if r[0] == "shuffled"}
with open(os.path.join(out, "dem2d_scaling.md"), "w") as f:
    f.write("| disks | contacts | lattice: ns per contact per step | shuffled: ns per contact per step | shuffled / lattice "
            "| ns per disk per step (lattice, shuffled) | heap bytes per disk | bytes per contact (list entry) |\n"
            "|---:|---:|---:|---:|---:|---:|---:|---:|\n")
    for r in (r for r in rows if r[0] == "lattice"):
        s = shuffled[r[1]]
        f.write(f"| {r[1]:,} | {r[2]:,} | {r[3]:.2f} | {s[3]:.2f} | {s[3] / r[3]:.2f} | {r[4]:.2f}, {s[4]:.2f} | "
                f"{r[5]:.0f} | {r[6]:.0f} |\n")
series = [(order, colour, [math.log10(r[1]) for r in rows if r[0] == order], [r[3] for r in rows if r[0] == order],
           None, None, None) for order, colour in (("lattice", "#1f77b4"), ("shuffled", "#d62728"))]
plot.line_plot(os.path.join(out, "dem2d_scaling.svg"), "dem2d: cost per contact against the number of disks",
               "log10 of the disks", "ns per contact per step", series, xscale=1.0)
EOF
echo "wrote $out/dem2d_scaling.{csv,md,svg}" >&2
