#!/usr/bin/env bash
# packing_3d.sh LMP WORK: a small 3D packing of bonded spheres (in.packing_3d.lmp) from one data file, under its
# prescribed motion (drifting at 25 m/s, neighbour lists rebuilt, atoms moving between the processes and through the
# periodic boundary, their contact histories with them): on 2 MPI processes the forces and torques after 400 steps
# are those of 1 process within 1e-9 (relative to the largest), and the compute microcontact vector too; so are
# those of 200 steps on 2 processes, write_restart, 200 more on 1 process from it (the contact histories carried).
# The bonds all hold.
set -euo pipefail
lmp=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
run() { "$lmp" -in "$here/in.packing_3d.lmp" -screen none "$@"; }
run -var mode make -log make.log
for np in 1 2; do
  mpirun -np $np "$lmp" -in "$here/in.packing_3d.lmp" -screen none -var mode run -var steps 400 -var dump full.$np \
    -log full.$np.log
done
mpirun -np 2 "$lmp" -in "$here/in.packing_3d.lmp" -screen none -var mode run -var steps 200 -var dump half -log half.log
run -var mode restart -var restart half.restart -var install no -var steps 200 -var dump restart -log restart.log
python3 - <<'PY'
import sys
def atoms(path):
    lines = open(path).read().splitlines()
    return [line.split() for line in lines[lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1:]]
def energy(path):
    lines = open(path).read().splitlines()
    header = max(k for k, line in enumerate(lines) if line.split()[:2] == ["Step", "c_energy[1]"])
    return [r.split() for r in lines[header + 1:] if r.split() and r.split()[0].isdigit()][-1][1:]
one = atoms("full.1")
scale = max(abs(float(x)) for row in one for x in row[4:])
e1 = [float(x) for x in energy("full.1.log")]
ok = len(one) == 216 and e1[11] > 0
for name in ("full.2", "restart"):
    other = atoms(name)
    place = max(abs(float(a) - float(b)) for r, s in zip(one, other) for a, b in zip(r[1:4], s[1:4]))
    gap = max(abs(float(a) - float(b)) for r, s in zip(one, other) for a, b in zip(r[4:], s[4:]))
    e = [float(x) for x in energy(name + ".log")]
    egap = max(abs(a - b) for a, b in zip(e1, e)) / max(abs(x) for x in e1)
    print(f"{name} against 1 process uninterrupted: positions {place:.3g} m, loads {gap:.3g} (up to {scale:.3g}), "
          f"energies {egap:.3g}; bonds {e[11]:.0f} of {e1[11]:.0f}")
    ok = ok and len(other) == len(one) and place <= 1e-15 and gap <= 1e-9 * scale and egap <= 1e-9
sys.exit(0 if ok else 1)
PY
