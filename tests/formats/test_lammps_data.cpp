// examples/tools/formats/lammps_data.hpp against LAMMPS's read_data format of atom_style sphere (its doc page of
// read_data: "atom-ID atom-type diameter density x y z" and "atom-ID vx vy vz wx wy wz").
#include <catch2/catch.hpp>
#include <cstdlib>
#include <sstream>

#include "lammps_data.hpp"

namespace {

/// Two disks whose numbers are exact in binary, so that their 17 digits are their shortest ones.
formats::SphereData two_disks() {
  formats::SphereData d;
  d.title = "two disks";
  d.types = 2;
  d.xlo = -1, d.xhi = 3, d.ylo = 0, d.yhi = 2.5, d.zlo = -0.5, d.zhi = 0.5;
  d.atoms = {{1, 0.001953125, 2650, 0.25, 1.5, -0.125, 0.5, 3}, {2, 0.00390625, 1000, 2, 0.75, 0, 0, -0.25}};
  return d;
}

}  // namespace

TEST_CASE("lammps_sphere_data writes read_data's header, Atoms # sphere and Velocities", "[formats][lammps]") {
  CHECK(formats::lammps_sphere_data(two_disks()) ==
        "two disks\n"
        "\n"
        "2 atoms\n"
        "2 atom types\n"
        "\n"
        "-1 3 xlo xhi\n"
        "0 2.5 ylo yhi\n"
        "-0.5 0.5 zlo zhi\n"
        "\n"
        "Atoms # sphere\n"
        "\n"
        "1 1 0.001953125 2650 0.25 1.5 0\n"
        "2 2 0.00390625 1000 2 0.75 0\n"
        "\n"
        "Velocities\n"
        "\n"
        "1 -0.125 0.5 0 0 0 3\n"
        "2 0 0 0 0 0 -0.25\n");
}

TEST_CASE("lammps_sphere_data: every number reads back as the double written", "[formats][lammps]") {
  formats::SphereData d = two_disks();
  d.atoms.resize(1);
  d.atoms[0].x = 0.1 + 0.2;  // 0.30000000000000004: 15 digits would lose its last bit
  d.atoms[0].y = 1.0 / 3.0;
  d.atoms[0].spin = -2.0 / 3.0;
  d.atoms[0].diameter = 1e-3 / 7.0;
  const std::string text = formats::lammps_sphere_data(d);
  std::istringstream in(text.substr(text.find("Atoms # sphere\n\n") + 16));
  std::string id, type, diameter, density, x, y, z;
  in >> id >> type >> diameter >> density >> x >> y >> z;
  CHECK(std::strtod(diameter.c_str(), nullptr) == d.atoms[0].diameter);
  CHECK(std::strtod(x.c_str(), nullptr) == d.atoms[0].x);
  CHECK(std::strtod(y.c_str(), nullptr) == d.atoms[0].y);
  std::istringstream velocities(text.substr(text.find("Velocities\n\n") + 12));
  std::string vx, vy, vz, wx, wy, wz;
  velocities >> id >> vx >> vy >> vz >> wx >> wy >> wz;
  CHECK(std::strtod(wz.c_str(), nullptr) == d.atoms[0].spin);
}
