#!/usr/bin/env bash
# Regenerates every measured table and plot of docs/performance.md and docs/stability.md, one
# after the other on this machine (about 20-40 minutes on 2 cores; run it on a quiet machine):
#   1. per-contact update cost of each composition   bench/run_contact_bench.sh
#   2. run time against error, stability sweeps      bench/tradeoffs/run.sh
#   3. the LAMMPS pair style and its scaling       bench/lammps/run.sh
#   4. the biaxial test: run time against error      bench/biaxial_sweep/run.sh
# Each prints its table (markdown) and writes its CSV and SVG files; copy the tables into the docs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
"$here/../examples/install-debian-deps.sh"
for step in run_contact_bench.sh tradeoffs/run.sh lammps/run.sh biaxial_sweep/run.sh; do
  echo "== bench/$step" >&2
  "$here/$step"
done
