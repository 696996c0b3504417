#!/usr/bin/env bash
# Regenerates every table and plot of docs/stability.md and of the section "Run time against error"
# of docs/performance.md: builds the sweeps in Release, runs them, writes CSV + SVG to OUT_DIR.
#   bench/tradeoffs/run.sh [OUT_DIR] [BUILD_DIR]
# OUT_DIR defaults to docs/img/tradeoffs (the committed results). Environment: BENCH_CPU (core to pin
# to with taskset, default 1; empty: no pinning), BENCH_REPETITIONS (default 10), BENCH_MIN_TIME
# (seconds per repetition, default 0.2), DRIFT_STEPS (longest drift run, default 1e7).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mkdir -p "${1:-$root/docs/img/tradeoffs}" && cd "${1:-$root/docs/img/tradeoffs}" && pwd)
build=${2:-${TMPDIR:-/tmp}/microcontact-tradeoffs}
cpu=${BENCH_CPU-1}
repetitions=${BENCH_REPETITIONS:-10}
min_time=${BENCH_MIN_TIME:-0.2}
drift_steps=${DRIFT_STEPS:-10000000}

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DMICROCONTACT_BUILD_TESTS=OFF -DMICROCONTACT_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$build" --target rolling_tradeoffs impact_tradeoffs stability_sweep -j 2 >/dev/null

pin=()
if [[ -n $cpu ]] && command -v taskset >/dev/null && taskset -c "$cpu" true 2>/dev/null; then
  pin=(taskset -c "$cpu")
fi
flags=(--benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true
  --benchmark_enable_random_interleaving=true --benchmark_min_time="$min_time")
bin="$build/bench/tradeoffs"
{
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "compiler: $("$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")" --version | head -n 1), -O3 -DNDEBUG, no -march"
  echo "benchmarks: medians of $repetitions repetitions, ${pin[*]:-unpinned}; date $(date -u +%F)"
} | tee "$out/machine.txt" >&2
set -x
"${pin[@]}" "$bin/rolling_tradeoffs" "${flags[@]}" "$out" >&2
"${pin[@]}" "$bin/impact_tradeoffs" "${flags[@]}" "$out" >&2
"${pin[@]}" "$bin/stability_sweep" "$out" "$drift_steps" >&2
set +x
# The tables of docs/performance.md's "Run time against error" (bench/performance_page.py puts them in).
python3 "$root/bench/tradeoffs/tables.py" "$out" "$out"
for f in "$out"/*.csv; do
  echo "== $(basename "$f")"
  column -s, -t <"$f"
done
