"""bonded_pair_3d.py LOG MODE: the 3D bonded pair of in.bonded_pair_3d.lmp breaks once, in MODE, at the strength of
docs/laws/spatial.md (the largest load before the break within one step's increment below it), and the energy budget
closes: the stored energy of the first step (the spring takes the overlap at install) + the work on the contact
(trapezoid rule over the prescribed motion) = stored energy + ledger, at every step, to 1e-5 of the largest."""
import math
import sys

log, mode = sys.argv[1], sys.argv[2]
lines = open(log).read().splitlines()
header = next(k for k, line in enumerate(lines) if line.split()[:1] == ["Step"] and "v_fx" in line)
names = lines[header].split()
rows = []
for line in lines[header + 1:]:
    f = line.split()
    if len(f) != len(names) or not f[0].isdigit():
        break
    rows.append(dict(zip(names, map(float, f))))
col = lambda k: f"c_energy[{k}]"  # noqa: E731
kn, ks, rnb, rtb, rb, dt = 6.2e8, 2e8, 5000.0, 3000.0, 2e-4, 1e-6
fn0 = kn * (2e-3 - 1.999e-3)  # the compression at install
# The load on sphere 2 that measures the mode, its strength, one step's increment, and the rate of the motion.
if mode == "tension":
    load, strength, step, rate = "v_fx", rnb, kn * 0.01 * dt, 0.01  # F on 2 along x: -F_n
    power = lambda r: r["v_fx"] * 0.01  # noqa: E731
elif mode == "rolling":
    kr = kn * rb * rb / 4
    load, strength, step = "v_ty", (math.sqrt(2) * rnb + fn0) * rb / 4, kr * 100 * dt
    power = lambda r: -r["v_ty"] * 50 * 2  # noqa: E731  (sphere 1 takes -M, spin +50; sphere 2 +M, spin -50)
else:
    kt = ks * rb * rb / 2
    load, strength, step = "v_tx", rtb * rb / math.sqrt(2), kt * 100 * dt
    power = lambda r: -r["v_tx"] * 50 * 2  # noqa: E731
broken = {"tension": col(9), "shear": col(10), "rolling": col(11), "twisting": col(15)}
at = next((k for k, r in enumerate(rows) if r[broken[mode]] > 0), None)
if at is None:
    sys.exit(f"the bond did not break in {mode}")
others = [m for m in broken if m != mode and rows[-1][broken[m]] != 0]
peak = max(abs(r[load]) for r in rows[:at])
print(f"{mode}: broke at step {rows[at]['Step']:.0f}, largest load before {peak:.10g}, strength {strength:.10g} "
      f"(one step's increment {step:.3g}); other modes broken: {others}")
ok = rows[-1][broken[mode]] == 1 and not others and strength - 1.5 * step < peak <= strength * (1 + 1e-12)
# Work on the contact by the motion: minus the loads' power on the bodies, trapezoid rule (exact for the springs).
work, gaps = rows[1][col(1)], []
ledger = [2, 3, 4, 5, 6, 7, 13, 14]  # slip, rolling, damping, bond (tension, shear, rolling), twisting, bond twisting
for k in range(2, len(rows)):
    # Over the breaking step the spring's trial load did the work, not the load after the break: use the one before.
    last = rows[k - 1]
    now = rows[k] if k != at else last
    work -= 0.5 * (power(last) + power(now)) * dt
    booked = rows[k][col(1)] + sum(rows[k][col(j)] for j in ledger) - rows[k][col(8)]
    gaps.append((abs(work - booked), abs(booked)))
worst = max(g for g, _ in gaps) / max(b for _, b in gaps)
print(f"energy budget: work {work:.10g} J, stored + ledger {booked:.10g} J, worst relative gap {worst:.3g}")
ok = ok and worst < 1e-5
sys.exit(0 if ok else 1)
