#!/usr/bin/env bash
# biaxial_restart.sh LMP BIAXIAL WORK: in.biaxial.lmp on the --quick sample of examples/apps/biaxial sheared to 0.06 %
# strain, paused at 0.05 % (a second run) with a restart file written there; a run from that file to 0.06 % gives
# the same forces and torques, stress, strains and energies within 1e-9: the walls' positions, speeds, forces and work and the damping's tally go through the restart file
# with the contact histories. All on 1 process: on 2, the rounding differences of the sums grow in the dense
# packing (3.6e-6 of the mean force after 550 steps), as they do between 1 and 2 processes without a restart.
set -euo pipefail
lmp=$1 biaxial=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
input=$here/../../examples/hosts/lammps/in.biaxial.lmp
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$biaxial" --quick --seed 1 --strain-end 0.001 --out seed1 --export-lammps sample 2>seed1.log
common=(-var sample sample -screen none)
"$lmp" -in "$input" "${common[@]}" -var stop 0.0006 -var pause 0.0005 -var restart paused.restart -var csv whole.csv \
  -var dump whole.dump -log whole.log
"$lmp" -in "$input" "${common[@]}" -var stop 0.0006 -var resume paused.restart -var csv resumed.csv \
  -var dump resumed.dump -log resumed.log
echo "== to 0.05 %, restart, to 0.06 %, against 0.06 % in one go"
python3 "$here/compare_dumps.py" whole.dump resumed.dump 1e-9
python3 - whole.csv resumed.csv <<'PY'
import csv, sys
a, b = (list(csv.DictReader(open(p)))[-1] for p in sys.argv[1:3])
ok = True
for key in ("axial_strain", "deviatoric_stress_mpa", "volumetric_strain", "e_boundary", "e_strain", "e_damping"):
    x, y = float(a[key]), float(b[key])
    bad = abs(x - y) > 1e-9 * max(abs(x), 1e-12)
    print(f"{key}: {x:.12g} {y:.12g}{'  DIFFERENT' if bad else ''}")
    ok = ok and not bad
sys.exit(0 if ok else 1)
PY
