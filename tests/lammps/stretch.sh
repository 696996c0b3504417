#!/usr/bin/env bash
# stretch.sh LMP WORK: a bonded pair pulled out of the neighbour list range (in.stretch.lmp) breaks in tension: at
# the step it leaves, one tension break is counted, no bond is left, and the energy its spring stored the step
# before, 1/2 K_n g^2 with g its gap then, is booked as released in tension (compute microcontact [5]).
set -euo pipefail
lmp=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$lmp" -in "$here/in.stretch.lmp" -log stretch.log -screen none
python3 - stretch.log <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
header = next(k for k, line in enumerate(lines) if line.split()[:2] == ["Step", "v_x2"])
rows = []
for line in lines[header + 1:]:
    f = line.split()
    if len(f) != 6 or not f[0].isdigit():
        break
    rows.append([float(x) for x in f])
kn, r = 6.2e8, 1e-3  # Table 3's K_n (the pair style's default), the radius
left = next((k for k, row in enumerate(rows) if row[4] > 0), None)
if left is None or left == 0:
    sys.exit("the pair never broke: it left the neighbour list without a break counted")
before, after = rows[left - 1], rows[left]
gap = before[1] - 2 * r
spring = 0.5 * kn * gap * gap
print(f"left the list at step {after[0]:.0f}, gap {gap:.6g} m the step before; stored then {before[2]:.10g} J, "
      f"1/2 K_n g^2 = {spring:.10g} J; booked as released in tension {after[3]:.10g} J; breaks {after[4]:.0f}, "
      f"bonds {after[5]:.0f}")
ok = gap > 1e-5 and abs(before[2] - spring) <= 1e-6 * spring and abs(after[3] - before[2]) <= 1e-12 * before[2]
ok = ok and after[4] == 1 and after[5] == 0 and after[2] == 0 and before[5] == 1
sys.exit(0 if ok else 1)
PY
