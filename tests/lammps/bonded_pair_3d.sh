#!/usr/bin/env bash
# bonded_pair_3d.sh LMP WORK: one bonded pair of spheres in dimension 3 (in.bonded_pair_3d.lmp) pulled apart, bent and
# twisted: each breaks once, in its mode, at the strength of docs/laws/spatial.md, and the energy budget closes
# (bonded_pair_3d.py).
set -euo pipefail
lmp=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
for mode in tension rolling twisting; do
  "$lmp" -in "$here/in.bonded_pair_3d.lmp" -var mode $mode -var steps 3000 -log $mode.log -screen none
  python3 "$here/bonded_pair_3d.py" $mode.log $mode
done
