#!/usr/bin/env python3
"""Writes the bundled contact_path example paths (docs/contact_path.md) into this folder.

Each row is the cumulative relative displacement since the bond was installed. With Table 3
(K_n = K_s = 6.2e8 N/m, R_nb = 10410 N, R_tb = 1e4 N, mu = 0.3) and B = 4e-4 m:
  tension break   u_n < -R_nb / K_n                         = -1.679e-5 m
  shear break     u_s >  R_tb / K_s                         =  1.613e-5 m
  rolling break   theta > 2 (sqrt(3) R_nb + F_n) / (K_n B)  =  0.1954 rad at F_n = 6200 N (Eq. 11)
"""
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
COMPRESSION = 1e-5  # m: F_n = 6200 N, Coulomb limit mu F_n = 1860 N, rolling limit F_n B / 6 = 0.413 N m


def write(name, header, rows):
    with open(HERE / name, "w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(f"{v:.10g}" for v in row) + "\n")


def ramp(start, end, steps):
    """steps values after start, ending exactly at end."""
    return [start + (end - start) * k / steps for k in range(1, steps + 1)]


def compress(steps=10):
    return [(un, 0.0, 0.0) for un in ramp(0.0, COMPRESSION, steps)]


# Eq. 1: pull apart at 1e-6 m per row; the bond breaks between rows 16 and 17, then no tension.
write("tension_to_break.csv", ["un", "us", "theta"], [(-1e-6 * k, 0.0, 0.0) for k in range(1, 26)])

# Eq. 2: compress, then shear at 1e-6 m per row to 3e-5 m; break between 16e-6 and 17e-6, then sliding.
write("shear_to_break.csv", ["un", "us", "theta"],
      compress() + [(COMPRESSION, us, 0.0) for us in ramp(0.0, 3e-5, 30)])

# Eq. 11 (the paper's Fig. 8): compress, rotate to 0.3 rad past the break at 0.1954 rad, rotate back to 0.
write("rolling_to_break.csv", ["un", "us", "theta"],
      compress() + [(COMPRESSION, 0.0, t) for t in ramp(0.0, 0.3, 60) + ramp(0.3, 0.0, 60)])

# Eq. 2 then Coulomb: compress, then three shear cycles of amplitude 2.5e-5 m (the first breaks the bond).
AMPLITUDE, QUARTER = 2.5e-5, 25
cycle = ramp(0.0, AMPLITUDE, QUARTER)
for _ in range(3):
    cycle_rows = ramp(AMPLITUDE, -AMPLITUDE, 2 * QUARTER) + ramp(-AMPLITUDE, AMPLITUDE, 2 * QUARTER)
    cycle += cycle_rows
write("cyclic_shear.csv", ["un", "us", "theta"], compress() + [(COMPRESSION, us, 0.0) for us in cycle])

# Eq. 12: a small constant tension (F_n = -3100 N) while the sample's strain goes 0 to 0.15 in steps of
# 0.001; the bond breaks in tension where R_nb(eps) first falls below 3100 N, near eps = 0.066.
write("eq12_strain_sweep.csv", ["un", "us", "theta", "eps"],
      [(-5e-6, 0.0, 0.0, k / 1000) for k in range(0, 151)])

# The demo: compression, shear and rotation together until the bond breaks in shear (row 41), then
# sliding at the Coulomb limit and plastic rolling at F_n B / 6.
write("demo.csv", ["un", "us", "theta"],
      [(COMPRESSION * min(1.0, k / 20), 4e-7 * k, 0.002 * k) for k in range(1, 81)])
