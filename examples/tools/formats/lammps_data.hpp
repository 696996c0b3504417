/// @brief A LAMMPS data file of atom_style sphere for 2D disks (docs/lammps.md): the box, the Atoms section
/// (id type diameter density x y z) and the Velocities section (id vx vy vz wx wy wz), every number with 17
/// significant digits, so that LAMMPS reads the same doubles that were written.
#pragma once

#include <string>
#include <vector>

#include "appendf.hpp"

namespace formats {

/// One disk in the plane z = 0, spinning about z.
struct SphereAtom {
  int type = 1;
  double diameter = 0, density = 0;  ///< m, kg/m^3 (LAMMPS reads the density as a sphere's)
  double x = 0, y = 0;               ///< m
  double vx = 0, vy = 0;             ///< m/s
  double spin = 0;                   ///< rad/s, about z
};

/// What the data file holds: a title line, the atom types, the box and the atoms (ids 1..N in this order).
struct SphereData {
  std::string title;
  int types = 1;
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0, zlo = 0, zhi = 0;  ///< m
  std::vector<SphereAtom> atoms;
};

/// The text of the data file (the title must be one line).
inline std::string lammps_sphere_data(const SphereData& d) {
  std::string t = d.title + "\n\n";
  appendf(t, "%zu atoms\n%d atom types\n\n", d.atoms.size(), d.types);
  appendf(t, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n", d.xlo, d.xhi, d.ylo, d.yhi);
  appendf(t, "%.17g %.17g zlo zhi\n\nAtoms # sphere\n\n", d.zlo, d.zhi);
  for (std::size_t i = 0; i < d.atoms.size(); ++i) {
    const SphereAtom& a = d.atoms[i];
    appendf(t, "%zu %d %.17g %.17g %.17g %.17g 0\n", i + 1, a.type, a.diameter, a.density, a.x, a.y);
  }
  t += "\nVelocities\n\n";
  for (std::size_t i = 0; i < d.atoms.size(); ++i) {
    const SphereAtom& a = d.atoms[i];
    appendf(t, "%zu %.17g %.17g 0 0 0 %.17g\n", i + 1, a.vx, a.vy, a.spin);
  }
  return t;
}

}  // namespace formats
