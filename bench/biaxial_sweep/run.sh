#!/usr/bin/env bash
# The biaxial test's run time against error (docs/performance.md, "Biaxial test: run time against
# error"): one mid-size sample (same seed, same preparation step), sheared to 5 % strain with
# time-step fraction x rolling law x scalar x ledger, each curve compared with a fine-step double
# reference of the same rolling law. Writes sweep.csv, sweep.md and sweep.svg to OUT_DIR.
#   bench/biaxial_sweep/run.sh [OUT_DIR] [BUILD_DIR] [RUN_DIR]
# OUT_DIR defaults to docs/img/biaxial_sweep (the committed results), RUN_DIR (each run's own
# outputs) to $TMPDIR/microcontact-biaxial-sweep. Environment: SWEEP_JOBS (runs at a time, default 2),
# SWEEP_PARTICLES (2000), SWEEP_STRAIN_END (0.05), SWEEP_FRACTIONS ("0.05 0.1 0.2 0.3"),
# SWEEP_REFERENCE_FRACTION (0.02).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mkdir -p "${1:-$root/docs/img/biaxial_sweep}" && cd "${1:-$root/docs/img/biaxial_sweep}" && pwd)
build=${2:-${TMPDIR:-/tmp}/microcontact-biaxial-sweep-build}
runs=$(mkdir -p "${3:-${TMPDIR:-/tmp}/microcontact-biaxial-sweep}" && cd "${3:-${TMPDIR:-/tmp}/microcontact-biaxial-sweep}" && pwd)
jobs=${SWEEP_JOBS:-2}
particles=${SWEEP_PARTICLES:-2000}
strain_end=${SWEEP_STRAIN_END:-0.05}
fractions=${SWEEP_FRACTIONS:-0.05 0.1 0.2 0.3}
reference=${SWEEP_REFERENCE_FRACTION:-0.02}

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DMICROCONTACT_BUILD_TESTS=OFF -DMICROCONTACT_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --target biaxial -j 2 >/dev/null
biaxial="$build/examples/apps/biaxial/biaxial"
{
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load average before $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "compiler: $("$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")" --version | head -n 1), -O3 -DNDEBUG"
  echo "sweep: $particles disks, seed 1, strain end $strain_end, preparation at dt fraction 0.2, $jobs runs at a time; date $(date -u '+%F %H:%M') UTC"
} | tee "$out/machine.txt" >&2

# One line per run: name and options. The preparation step is held at 0.2 (the default) so that
# every double run of one rolling law shears the same packing.
common="--particles $particles --seed 1 --strain-end $strain_end --prepare-dt-fraction 0.2"
{
  for rolling in simplified nonlinear; do
    echo "ref_${rolling} --rolling $rolling --dt-fraction $reference --scalar double --ledger on"
  done
  for rolling in simplified nonlinear; do
    for f in $fractions; do
      for scalar in double float; do
        for ledger in on off; do
          # float at these rates is below its spacing (feasibility.hpp): run anyway, to measure what it costs
          force=""
          [ "$scalar" = float ] && force="--force"
          echo "${rolling}_${f}_${scalar}_${ledger} --rolling $rolling --dt-fraction $f --scalar $scalar --ledger $ledger $force"
        done
      done
    done
  done
} >"$runs/runs.txt"
# The references first (the longest runs), then the rest, $jobs at a time; each run: name, options.
export biaxial runs common
# shellcheck disable=SC2016,SC2086
xargs -P "$jobs" -L 1 sh -c 'name=$1; shift; "$biaxial" $common "$@" --out "$runs/$name" >"$runs/$name.log" 2>&1 ||
  echo "run $name failed, see $runs/$name.log" >&2' run <"$runs/runs.txt"
python3 "$root/bench/biaxial_sweep/analyse.py" "$runs" "$out" "$reference"
cat "$out/sweep.md"
