#!/usr/bin/env bash
# restart_equivalence.sh LMP PACKING WORK: the paper's bonded law on the packing of examples/hosts/lammps,
# drifting at 5 m/s, bonds installed at the start: 500 steps on 2 processes, a restart file, 500 more steps on 1
# process from it give the forces, torques and compute vector of 1000 uninterrupted steps within 1e-9; likewise 400
# steps from the restart file written at step 600 of a run on 2 processes (restart 300).
set -euo pipefail
lmp=$1 packing=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$packing" generate . >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
common=(-var dir . -var pair "$here/bonded.lmp" -screen none)
"$lmp" -in "$here/in.packing.lmp" "${common[@]}" -var steps 1000 -var drift 5 -var bond yes -var dump whole.dump \
  -log whole.log
mpirun -np 2 "$lmp" -in "$here/in.packing.lmp" "${common[@]}" -var steps 500 -var drift 5 -var bond yes \
  -var restart yes -var dump first.dump -log first.log
"$lmp" -in "$here/in.resume.lmp" "${common[@]}" -var steps 500 -var dump resumed.dump -log resumed.log
echo "== 500 steps on 2 processes, restart, 500 on 1, against 1000 on 1"
python3 "$here/compare_dumps.py" whole.dump resumed.dump 1e-9
python3 "$here/compare_energy.py" whole.log resumed.log 1e-9
rm -f packing.restart
mpirun -np 2 "$lmp" -in "$here/in.packing.lmp" "${common[@]}" -var steps 700 -var drift 5 -var bond yes \
  -var every 300 -var dump during.dump -log during.log
mv mid.600.restart packing.restart
"$lmp" -in "$here/in.resume.lmp" "${common[@]}" -var steps 400 -var dump resumed_during.dump -log resumed_during.log
echo "== 600 steps on 2 processes, the restart file written during that run, 400 on 1, against 1000 on 1"
python3 "$here/compare_dumps.py" whole.dump resumed_during.dump 1e-9
python3 "$here/compare_energy.py" whole.log resumed_during.log 1e-9
