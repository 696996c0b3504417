#!/usr/bin/env bash
# biaxial_agreement.sh LMP BIAXIAL WORK: the bonded biaxial test in LAMMPS (examples/hosts/lammps/in.biaxial.lmp, 2 MPI
# processes) against examples/apps/biaxial, on the small sample of --quick sheared to 15 %: examples/apps/biaxial on seeds 1-3
# gives the seed-to-seed spread, seed 1's sample is exported (--export-lammps) and sheared in LAMMPS; the curves
# are compared by compare_biaxial.py (docs/lammps.md).
set -euo pipefail
lmp=$1 biaxial=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
for seed in 1 2 3; do
  export_option=()
  ((seed == 1)) && export_option=(--export-lammps sample)
  # Both hosts shear at one rate, 4 times the default (the comparison needs no rate convergence).
  "$biaxial" --quick --seed $seed --inertial-number 1e-3 --out seed$seed "${export_option[@]}" 2>seed$seed.log
done
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpirun -np 2 "$lmp" -in "$here/../../examples/hosts/lammps/in.biaxial.lmp" -var sample sample -var csv lammps.csv \
  -log lammps.log -screen none
python3 "$here/compare_biaxial.py" lammps.csv seed1/stress_strain.csv seed2/stress_strain.csv seed3/stress_strain.csv
