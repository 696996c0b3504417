#!/usr/bin/env bash
# bench.sh BUILD [RUNS]: pair_style microcontact against pair granular inside LAMMPS, both through
# lmp_microcontact on the 21,000-disk packing of bench/lammps (1000 steps of prescribed motion, the mapping of
# docs/performance.md, slip lammps), on 1 and 2 processes; prints the Pair time per step (median of RUNS, default
# 3) in ms. A measurement, not a test: the forces agree (tests/lammps/granular_agreement.sh). BUILD is a build
# folder configured with -DMICROCONTACT_BUILD_LAMMPS=ON -DMICROCONTACT_BUILD_BENCH=ON.
set -euo pipefail
build=$(cd "$1" && pwd) runs=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
tests=$here/../../tests/lammps
work=$build/lammps-bench
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$build/bench/lammps/lammps_packing" generate . >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
echo "| processes | pair granular, ms per step | pair microcontact, ms per step | ratio |"
echo "|---|---|---|---|"
for np in 1 2; do
  for pair in granular rolling_friction; do
    for run in $(seq "$runs"); do
      mpirun -np $np "$build/examples/lammps/lmp_microcontact" -in "$tests/in.packing.lmp" -var dir . \
        -var pair "$tests/$pair.lmp" -var steps 1000 -var dump out.dump -log $pair.$np.$run.log -screen none
      awk '$1 == "Pair" { print $5 }' $pair.$np.$run.log  # average over processes, s for 1000 steps
    done | median >$pair.$np.median
  done
  awk -v np=$np -v g="$(cat granular.$np.median)" -v m="$(cat rolling_friction.$np.median)" \
    'BEGIN { printf "| %d | %.2f | %.2f | %.2f |\n", np, g, m, g / m }'
done
