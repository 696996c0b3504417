// bonded_pair MODE STEPS DUMP LOG [R_NB]: the library alone on one bonded pair of disks (r = 1 mm, overlap 1 um, bonded
// at step 0) under the constant motion of in.bonded_pair.lmp (x += dt v, as fix nve/noforce), pulled apart
// (MODE tension), sheared (shear) or rolled (rolling); writes the loads after STEPS steps as a LAMMPS dump
// (id fx fy tqz) and the compute microcontact vector as a LAMMPS thermo block, for compare_dumps.py and
// compare_energy.py. R_nb is Eq. 12 at zero strain unless given (N).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "microcontact/microcontact.hpp"

using namespace microcontact;

int main(int argc, char** argv) {
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr, "usage: bonded_pair tension|shear|rolling STEPS DUMP LOG [R_NB]\n");
    return 2;
  }
  const std::string mode = argv[1];
  const int steps = std::atoi(argv[2]);
  const double r = 1e-3, dt = 1e-6, rho = 2650.0;
  Disk<double> i, j;
  i.radius = j.radius = r;
  i.mass = j.mass = M_PI * r * r * rho;  // set density/disc
  j.position = Vector2<double>(2.0 * r - 1e-6, 0.0);
  if (mode == "tension") {
    j.velocity = Vector2<double>(0.01, 0.0);
  } else if (mode == "shear") {
    j.velocity = Vector2<double>(0.0, 0.01);
  } else if (mode == "rolling") {  // opposite spins: no slip at the contact point, relative rotation only
    i.spin = 50.0;
    j.spin = -50.0;
  } else {
    std::fprintf(stderr, "bonded_pair: unknown mode %s\n", mode.c_str());
    return 2;
  }
  const BondedContactd law{Parameters<double>{}};
  BondedContactd::State state{};
  BondedContactd::install_bond(state);  // the pair touches at step 0
  EnergyLedger<double> ledger;
  double broken[failure_mode_count] = {};
  const StepContext<double> step{dt, argc == 6 ? std::atof(argv[5]) : Eq12Strength<double>{}(0.0)};
  PairLoad<double> load;
  for (int k = 1; k <= steps; ++k) {
    i.position += dt * i.velocity;
    j.position += dt * j.velocity;
    const ContactGeometry<double> g = disk_disk(i, j, dt);
    if (g.increment.overlap <= 0.0 && !BondedContactd::bonded(state)) {
      state = {};
      load = {};
      continue;
    }
    const Response<double> response = law.update(state, g.increment, step, ledger);
    if (response.broke != Failure::none) broken[int(response.broke)] += 1.0;
    load = pair_load(g, response);
  }
  std::FILE* dump = std::fopen(argv[3], "w");
  std::FILE* log = std::fopen(argv[4], "w");
  if (!dump || !log) return 1;
  std::fprintf(dump, "ITEM: ATOMS id fx fy tqz\n1 %.17g %.17g %.17g\n2 %.17g %.17g %.17g\n", load.force_i.x(),
               load.force_i.y(), load.torque_i, -load.force_i.x(), -load.force_i.y(), load.torque_j);
  std::fprintf(log, "Step c_energy[1]\n%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %g %g %g %d\n", steps,
               law.stored_energy(state), ledger.slip, ledger.rolling, ledger.damping, ledger.bond[1], ledger.bond[2],
               ledger.bond[3], ledger.exchange, broken[1], broken[2], broken[3], BondedContactd::bonded(state) ? 1 : 0);
  std::fclose(dump);
  std::fclose(log);
  return 0;
}
