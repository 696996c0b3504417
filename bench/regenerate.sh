#!/usr/bin/env bash
# Regenerates every measured table and plot of docs/performance.md and docs/stability.md, one after the other on
# this machine (about an hour on 2 cores; run it on a quiet machine), then writes docs/performance.md:
#   1. per-contact update cost of each composition   bench/run_contact_bench.sh  -> docs/img/contact_bench/
#   2. run time against error, stability sweeps      bench/tradeoffs/run.sh      -> docs/img/tradeoffs/
#   3. the LAMMPS pair style and its scaling         bench/lammps/run.sh         -> docs/img/lammps/
#   4. dem2d: scaling, side by side, instructions    bench/dem2d_scaling.sh, dem2d_profile.sh -> docs/img/performance/
#   5. the biaxial test: run time against error      bench/biaxial_sweep/run.sh  -> docs/img/biaxial_sweep/
#   6. the page                                      bench/performance_page.py   -> docs/performance.md
#   bench/regenerate.sh [STEP ...]   (the steps' numbers; all by default)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
"$root/examples/install-debian-deps.sh"
steps=${*:-1 2 3 4 5 6}
for step in $steps; do
  echo "== step $step" >&2
  case $step in
    1) BENCH_OUT="$root/docs/img/contact_bench" "$here/run_contact_bench.sh" ;;
    2) "$here/tradeoffs/run.sh" ;;
    3) "$here/lammps/run.sh" ;;
    4) "$here/dem2d_scaling.sh" && "$here/dem2d_profile.sh" ;;
    5) SWEEP_STRAIN_END=${SWEEP_STRAIN_END:-0.08} "$here/biaxial_sweep/run.sh" ;;
    6) python3 "$here/performance_page.py" ;;
    *) echo "regenerate.sh: no step '$step' (1 to 6)" >&2; exit 2 ;;
  esac
done
