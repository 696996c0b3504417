#!/usr/bin/env bash
# mpi_equivalence.sh LMP PACKING WORK: pair_style microcontact on 2 MPI processes gives the forces and torques of
# 1 process within 1e-9 (relative to the mean), on the packing of examples/hosts/lammps drifting at 5 m/s in x
# for 1000 steps (5 mm: the neighbour lists are rebuilt and atoms move between the processes and through the
# periodic boundary, their contact histories with them), for an unbonded and the paper's bonded law; so do the
# energies and bond counts of compute microcontact (a contact counted twice would show).
set -euo pipefail
lmp=$1 packing=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$packing" generate . >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
for law in objective bonded; do
  bond=no
  [[ $law == bonded ]] && bond=yes
  for np in 1 2; do
    mpirun -np $np "$lmp" -in "$here/in.packing.lmp" -var dir . -var pair "$here/$law.lmp" -var steps 1000 \
      -var drift 5 -var bond $bond -var dump $law.$np.dump -log $law.$np.log -screen none
  done
  builds=$(sed -n 's/^Neighbor list builds = \([0-9]*\)/\1/p' $law.2.log)
  echo "== $law: 2 processes against 1 ($builds neighbour-list builds)"
  ((builds > 0)) || { echo "no neighbour-list build: nothing migrated" >&2; exit 1; }
  python3 "$here/compare_dumps.py" $law.1.dump $law.2.dump 1e-9
  python3 "$here/compare_energy.py" $law.1.log $law.2.log 1e-9
done
