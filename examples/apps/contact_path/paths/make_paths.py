#!/usr/bin/env python3
"""Writes the bundled contact_path example paths (docs/contact_path.md) into this folder.

Each row is the cumulative relative displacement since the bond was installed. With Table 3
(K_n = K_s = 6.2e8 N/m, R_nb = 10410 N, R_tb = 1e4 N, mu = 0.3) and B = 4e-4 m:
  tension break   u_n < -R_nb / K_n                         = -1.679e-5 m
  shear break     u_s >  R_tb / K_s                         =  1.613e-5 m
  rolling break   theta > 2 (sqrt(3) R_nb + F_n) / (K_n B)  =  0.1954 rad at F_n = 6200 N (Eq. 11)
The 3D paths (contact_path --dimension 3; the normal along z) have the columns un, us_x, us_y (shear),
theta_x, theta_y (bending) and theta_z (twist). With R = 2e-4 m, K_r = K_n R^2 / 4 = 6.2 N m/rad and
K_t = K_s R^2 / 2 = 12.4 N m/rad (docs/laws/spatial.md), at F_n = 6200 N:
  rolling break   |theta_b| > (sqrt(2) R_nb + F_n) / (K_n R)        = 0.1687 rad
  twisting break  |theta_z| > R_tb R / (sqrt(2) K_t)                 = 0.1140 rad
  edge shear      K_s |u_s| + sqrt(2) K_t |theta_z| / R > R_tb
"""
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
COMPRESSION = 1e-5  # m: F_n = 6200 N, Coulomb limit mu F_n = 1860 N, rolling limit F_n B / 6 = 0.413 N m


SPATIAL = ["un", "us_x", "us_y", "theta_x", "theta_y", "theta_z"]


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

# 3D, the rolling break about an oblique axis (0.6, 0.8): compress, bend to 0.24 rad past the break at
# 0.1687 rad, bend back to 0; then plastic rolling at F_n R / 4 = 0.31 N m along the axis.
bend = ramp(0.0, 0.24, 12) + ramp(0.24, 0.0, 12)
write("bend_oblique_to_break.csv", SPATIAL,
      [(un, 0.0, 0.0, 0.0, 0.0, 0.0) for un in ramp(0.0, COMPRESSION, 5)] +
      [(COMPRESSION, 0.0, 0.0, 0.6 * b, 0.8 * b, 0.0) for b in bend])

# 3D, the twisting break under compression: twist to 0.16 rad past the break at 0.114 rad, twist back
# to 0; then plastic twisting at (2/3) mu F_n R = 0.248 N m.
twist = ramp(0.0, 0.16, 16) + ramp(0.16, 0.0, 16)
write("twist_to_break.csv", SPATIAL,
      [(un, 0.0, 0.0, 0.0, 0.0, 0.0) for un in ramp(0.0, COMPRESSION, 5)] +
      [(COMPRESSION, 0.0, 0.0, 0.0, 0.0, t) for t in twist])

# 3D, the edge shear criterion: shear along (0.8, 0.6) by 5e-7 m and twist by 0.003 rad per row together.
# The shares K_s |u_s| = 310 N and sqrt(2) K_t |theta_z| / R = 263 N per row break the bonded law at row
# 18 of them in shear (the larger share); the shear share alone breaks at row 33, the twisting share alone at 39.
write("shear_twist_to_break.csv", SPATIAL,
      [(un, 0.0, 0.0, 0.0, 0.0, 0.0) for un in ramp(0.0, COMPRESSION, 5)] +
      [(COMPRESSION, 4e-7 * k, 3e-7 * k, 0.0, 0.0, 0.003 * k) for k in range(1, 41)])
