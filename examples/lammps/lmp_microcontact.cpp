// lmp_microcontact: LAMMPS (Debian's liblammps) with pair_style microcontact and its history fix, run like lmp:
//   mpirun -np 2 lmp_microcontact -in in.file [-var name value] [-log file] [-screen file]   (docs/lammps.md)
#include <mpi.h>

#include "compute_microcontact.h"
#include "fix_microcontact_damping.h"
#include "fix_microcontact_history.h"
#include "fix_microcontact_wall.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "pair_microcontact.h"

namespace {
LAMMPS_NS::Compute* energy_creator(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new LAMMPS_NS::ComputeMicrocontact(lmp, narg, arg);
}
LAMMPS_NS::Fix* history_creator(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new LAMMPS_NS::FixMicrocontactHistory(lmp, narg, arg);
}
LAMMPS_NS::Fix* wall_creator(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new LAMMPS_NS::FixMicrocontactWall(lmp, narg, arg);
}
LAMMPS_NS::Fix* damping_creator(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new LAMMPS_NS::FixMicrocontactDamping(lmp, narg, arg);
}
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  // The maps LAMMPS's plugin loader fills: our styles become known by name, as if compiled in.
  (*lmp->force->pair_map)["microcontact"] = &LAMMPS_NS::PairMicrocontact::creator;
  (*lmp->modify->fix_map)["microcontact/history"] = &history_creator;
  (*lmp->modify->fix_map)["microcontact/wall"] = &wall_creator;
  (*lmp->modify->fix_map)["microcontact/damping"] = &damping_creator;
  (*lmp->modify->compute_map)["microcontact"] = &energy_creator;
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
