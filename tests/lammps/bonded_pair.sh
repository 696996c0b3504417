#!/usr/bin/env bash
# bonded_pair.sh LMP REFERENCE WORK: one bonded pair in LAMMPS (in.bonded_pair.lmp) and in the library alone
# (bonded_pair.cpp), pulled apart, sheared and rolled, before its bond breaks (1000 steps) and after (3000): the
# loads and the compute microcontact vector (ledger, stored energy, broken bonds by mode, intact bonds) agree
# within 1e-9, and each mode breaks the bond in its own mode; and with R_nb from an equal-style variable.
set -euo pipefail
lmp=$1 reference=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
for mode in tension shear rolling; do
  for steps in 1000 3000; do
    echo "== $mode, $steps steps"
    "$lmp" -in "$here/in.bonded_pair.lmp" -var mode $mode -var steps $steps -var dump lammps.dump -log lammps.log \
      -screen none
    "$reference" $mode $steps library.dump library.log
    # After a break in tension the disks are apart: no load on either side, nothing to compare but the ledger.
    [[ $mode == tension && $steps == 3000 ]] || python3 "$here/compare_dumps.py" library.dump lammps.dump 1e-9
    python3 "$here/compare_energy.py" library.log lammps.log 1e-9
  done
  declare -A column=([tension]=10 [shear]=11 [rolling]=12)  # step, then c_energy[9], [10], [11]
  broken=$(awk -v k=${column[$mode]} 'END { print $k }' library.log)
  [[ $broken == 1 ]] || { echo "the bond did not break in $mode" >&2; exit 1; }
done
# R_nb from an equal-style variable: half of Eq. 12's, so the bond breaks in tension within 1000 steps.
echo "== tension, 1000 steps, R_nb 5000 N from a variable"
"$lmp" -in "$here/in.bonded_pair.lmp" -var mode tension -var steps 1000 -var rnb 5000 -var dump lammps.dump \
  -log lammps.log -screen none
"$reference" tension 1000 library.dump library.log 5000
python3 "$here/compare_energy.py" library.log lammps.log 1e-9
[[ $(awk 'END { print $10 }' library.log) == 1 ]] || { echo "the weaker bond did not break" >&2; exit 1; }
