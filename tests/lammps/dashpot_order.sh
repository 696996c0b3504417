#!/usr/bin/env bash
# dashpot_order.sh LMP WORK: the energy budget with dashpots closes to second order in the time step. The colliding
# disks of in.dashpot.lmp over the same 0.8 ms at dt = 4e-7, 2e-7, 1e-7 s: the residual (kinetic + stored +
# dissipated, less the kinetic energy given) falls about fourfold each time the step halves (at least 3x asked;
# booked to first order it halves), and the dashpots have dissipated a good share of what was given.
set -euo pipefail
lmp=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
for dt in 4e-7 2e-7 1e-7; do
  "$lmp" -in "$here/in.dashpot.lmp" -var dt $dt -log dt$dt.log -screen none
done
python3 - dt4e-7.log dt2e-7.log dt1e-7.log <<'PY'
import sys

def rows(path):
    lines = open(path).read().splitlines()
    header = next(k for k, line in enumerate(lines) if line.split()[:2] == ["Step", "v_kinetic"])
    out = []
    for line in lines[header + 1:]:
        f = line.split()
        if len(f) != 5 or not f[0].isdigit():
            break
        out.append([float(x) for x in f])
    return out

residuals = []
for path in sys.argv[1:]:
    first, last = rows(path)[0], rows(path)[-1]
    given = first[1] + first[2] + first[3]
    residual = last[1] + last[2] + last[3] - given
    residuals.append(residual)
    print(f"{path}: given {given:.8g} J, dashpots {last[4]:.6g} J, residual {residual:.4g} J "
          f"({100 * residual / last[4]:.4g} % of the dashpots')")
ratios = [abs(residuals[k] / residuals[k + 1]) for k in range(2)]
print("residual ratios for each halving:", " ".join(f"{r:.3g}" for r in ratios))
dashpots_share = last[4] / given
ok = all(r >= 3 for r in ratios) and dashpots_share > 0.05
sys.exit(0 if ok else 1)
PY
