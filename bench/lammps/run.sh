#!/usr/bin/env bash
# The LAMMPS benchmark (docs/performance.md, "pair_style microcontact in LAMMPS"): the pair styles inside one LAMMPS,
# the driver lmp_microcontact of examples/hosts/lammps, on the packing of examples/hosts/lammps (lammps_packing) under 1000 steps
# of prescribed motion, newton off, on 1 and 2 processes:
#   1. against LAMMPS's own styles on the 21,000-disk packing: pair granular (granular.lmp) against
#      microcontact.lmp, the same with a compute microcontact defined (microcontact_compute.lmp), and
#      gran/hooke/history (hooke.lmp) against microcontact_no_rolling.lmp, the same physics; RUNS rounds, each running
#      every case once (interleaved, so that a busy machine slows all alike); the medians of LAMMPS's Pair time (the
#      average over processes) and Loop time, ns per contact per step, and each ratio within this run;
#   2. scaling: microcontact.lmp on packings of about each of SIZES disks, SCALING_RUNS interleaved rounds, 10^7 / N
#      steps (at least 10): Pair ns per contact per step, LAMMPS's memory per disk and per contact (all processes),
#      as a table and OUT_DIR/scaling.svg.
#   bench/lammps/run.sh [BUILD]   (RUNS=5 SCALING_RUNS=3 SIZES="1000 10000 100000 1000000" OUT_DIR=out/lammps)
# BUILD: a build folder of the repository with -DMICROCONTACT_BUILD_LAMMPS=ON, configured here (Release, g++) when it
# has no lmp_microcontact; default build/lammps-bench. Writes OUT_DIR/summary.md. A measurement, not a test: the
# forces agree (tests/lammps/granular_agreement.sh).
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
here=$repo/bench/lammps
build=$(realpath -m "${1:-$repo/build/lammps-bench}")
runs=${RUNS:-5} scaling_runs=${SCALING_RUNS:-3} sizes=${SIZES:-1000 10000 100000 1000000}
out=${OUT_DIR:-$repo/out/lammps}
if [[ ! -f $build/build.ninja ]]; then
  cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++ \
    -DMICROCONTACT_BUILD_LAMMPS=ON >/dev/null
fi
nice cmake --build "$build" --target lmp_microcontact lammps_packing -j2 >/dev/null
lmp=$build/examples/hosts/lammps/lmp_microcontact packing=$build/examples/hosts/lammps/lammps_packing
mkdir -p "$out"
out=$(cd "$out" && pwd)
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

bench() {  # bench DIR CASE PROCESSES STEPS LOG
  mpirun -np "$3" "$lmp" -in "$here/in.bench.lmp" -var dir "$1" -var here "$here" -var pair "$here/$2.lmp" \
    -var steps "$4" -log "$5" -screen none
}

echo "== 1. against LAMMPS's styles: $runs interleaved rounds" >&2
mkdir -p "$out/styles" && cd "$out/styles"
"$packing" generate . >packing.txt
cases="granular microcontact microcontact_compute hooke microcontact_no_rolling"
for run in $(seq "$runs"); do
  for np in 1 2; do
    for case in $cases; do bench . $case $np 1000 $case.$np.$run.log; done
  done
done

echo "== 2. scaling: $scaling_runs interleaved rounds of $sizes disks" >&2
for n in $sizes; do
  side=$(python3 -c "import math; print(max(4, 2 * round(math.sqrt($n) / 2)))")
  mkdir -p "$out/scaling/$n" && (cd "$out/scaling/$n" && "$packing" generate . $side $side >packing.txt)
done
for run in $(seq "$scaling_runs"); do
  for n in $sizes; do
    for np in 1 2; do
      (cd "$out/scaling/$n" && bench . microcontact $np $((10000000 / n > 10 ? 10000000 / n : 10)) $np.$run.log)
    done
  done
done

python3 "$here/summary.py" "$out" "$runs" "$scaling_runs" $sizes | tee "$out/summary.md"
# The parts of docs/performance.md (bench/performance_page.py): the two tables' sections, their plot, the targets.
img=${IMG_DIR:-$repo/docs/img/lammps}
mkdir -p "$img"
awk -v dir="$img" '/^## 1\./ { f = dir "/styles.md"; next } /^## 2\./ { f = dir "/scaling.md"; next }
  f { print > f }' "$out/summary.md"
cp "$out/scaling.svg" "$img/scaling.svg"
cp "$out/styles.targets.md" "$img/styles.targets.md"
