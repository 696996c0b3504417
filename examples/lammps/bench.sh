#!/usr/bin/env bash
# bench.sh BUILD [RUNS] [BASE]: pair_style microcontact against pair granular inside LAMMPS, both through
# lmp_microcontact on the 21,000-disk packing of bench/lammps (1000 steps of prescribed motion, the mapping of
# docs/performance.md, slip lammps), on 1 and 2 processes; microcontact also with a compute microcontact defined,
# which makes it book the energies. The runs are interleaved (each repetition runs every case once), so that a busy
# machine slows all alike. Prints the medians of RUNS (default 5) of LAMMPS's Pair time and Loop time in ns per
# contact per step (the contacts of the packing at the start), and granular over microcontact. A measurement, not
# a test: the forces agree (tests/lammps/granular_agreement.sh). BUILD is a build folder configured with
# -DMICROCONTACT_BUILD_LAMMPS=ON -DMICROCONTACT_BUILD_BENCH=ON; BASE, another one (an older version, say), whose
# microcontact joins the interleaved runs as a last column.
set -euo pipefail
build=$(cd "$1" && pwd) runs=${2:-5} base=${3:+$(cd "$3" && pwd)} steps=1000
here=$(cd "$(dirname "$0")" && pwd)
tests=$here/../../tests/lammps
work=$build/lammps-bench
rm -rf "$work" && mkdir -p "$work" && cd "$work"
contacts=$("$build/bench/lammps/lammps_packing" generate . | awk '$1 == "contacts" { print $2 }')
printf 'include %s\ncompute energy all microcontact\n' "$tests/rolling_friction.lmp" >ledger.lmp
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
for run in $(seq "$runs"); do
  for np in 1 2; do
    for pair in granular rolling_friction ledger ${base:+base}; do
      file=$tests/$pair.lmp lmp=$build/examples/lammps/lmp_microcontact
      [ $pair = ledger ] && file=ledger.lmp
      [ $pair = base ] && file=$tests/rolling_friction.lmp lmp=$base/examples/lammps/lmp_microcontact
      mpirun -np $np "$lmp" -in "$tests/in.packing.lmp" -var dir . \
        -var pair "$file" -var steps $steps -var dump out.dump -log $pair.$np.$run.log -screen none
      # Pair: the average over processes; Loop time: wall time of the run, both s for all steps
      awk '$1 == "Pair" { print $5 }' $pair.$np.$run.log >>$pair.$np.pair
      awk '$1 == "Loop" && $2 == "time" { print $4 }' $pair.$np.$run.log >>$pair.$np.loop
    done
  done
done
median() { sort -g "$1" | awk -v s=$((steps * contacts)) '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] / s * 1e9 }'; }
echo "$contacts contacts, $steps steps, medians of $runs runs, ns per contact per step"
for timer in pair loop; do
  echo
  echo "| $timer: processes | granular | microcontact | ratio | microcontact with compute | ratio |${base:+ BASE | ratio |}"
  echo "|---|---|---|---|---|---|${base:+---|---|}"
  for np in 1 2; do
    awk -v np=$np -v g="$(median granular.$np.$timer)" -v m="$(median rolling_friction.$np.$timer)" \
      -v l="$(median ledger.$np.$timer)" -v b="${base:+$(median base.$np.$timer)}" \
      'BEGIN { printf "| %d | %.1f | %.1f | %.2f | %.1f | %.2f |", np, g, m, g / m, l, g / l
               if (b != "") printf " %.1f | %.2f |", b, g / b
               printf "\n" }'
  done
done
