#!/usr/bin/env bash
# granular_agreement.sh LMP PACKING WORK: pair_style microcontact against LAMMPS's pair granular (hooke,
# linear_history, rolling sds) on the packing of examples/hosts/lammps, static (run 0) and after 1000 steps
# of prescribed motion: with LAMMPS's slip kinematics the forces and torques agree within 1e-9 (relative to the
# mean); with the default objective kinematics they agree within 1e-9 with the library's own host (ForceLoop).
set -euo pipefail
lmp=$1 packing=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$packing" generate . >/dev/null
run() {  # pair file, steps, dump
  "$lmp" -in "$here/in.packing.lmp" -var dir . -var pair "$1" -var steps "$2" -var dump "$3" -log none -screen none
}
for steps in 0 1000; do
  echo "== $steps steps: pair granular against microcontact slip lammps"
  run "$here/granular.lmp" $steps granular.dump
  run "$here/rolling_friction.lmp" $steps microcontact.dump
  python3 "$here/compare_dumps.py" granular.dump microcontact.dump 1e-9
done
echo "== 1000 steps: microcontact slip objective against the library's ForceLoop"
run "$here/objective.lmp" 1000 objective.dump
"$packing" compare packing.data 1000 objective.dump | awk '
  { for (k = 1; k < NF; k += 2) v[$k] = $(k + 1); print }
  v["kinematics"] == "library" { checked = 1; ok = v["force_max_rel"] <= 1e-9 && v["torque_max_rel"] <= 1e-9 }
  END { exit !(checked && ok) }'
