// lmp_microcontact: LAMMPS (Debian's liblammps) with the styles of styles.h added, run like lmp:
//   mpirun -np 2 lmp_microcontact -in in.file [-var name value] [-log file] [-screen file]   (docs/lammps.md)
#include <mpi.h>

#include <cstdio>
#include <exception>

#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "styles.h"

namespace {
/// Fills the maps LAMMPS's plugin loader fills: the styles become known by name, as if compiled in.
struct StyleMaps {
  LAMMPS_NS::LAMMPS* lmp;
  void pair(const char* name, LAMMPS_NS::Force::PairCreator creator) { (*lmp->force->pair_map)[name] = creator; }
  void fix(const char* name, LAMMPS_NS::Modify::FixCreator creator) { (*lmp->modify->fix_map)[name] = creator; }
  void compute(const char* name, LAMMPS_NS::Modify::ComputeCreator creator) {
    (*lmp->modify->compute_map)[name] = creator;
  }
};
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  microcontact::lammps::visit_styles(StyleMaps{lmp});
  try {
    lmp->input->file();
  } catch (const std::exception& e) {
    // A LAMMPS built with LAMMPS_EXCEPTIONS throws its errors (Debian's exits in Error itself): end as lmp does,
    // with the message and a failed status, not with std::terminate.
    std::fprintf(stderr, "%s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  delete lmp;
  MPI_Finalize();
  return 0;
}
