#include "fix_microcontact_damping.h"

#include <mpi.h>

#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "dem2d/local_damping.hpp"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "update.h"

namespace LAMMPS_NS {

FixMicrocontactDamping::FixMicrocontactDamping(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 4) error->all(FLERR, "Illegal fix microcontact/damping command: fix ID group microcontact/damping ALPHA");
  alpha_ = utils::numeric(FLERR, arg[3], false, lmp);
  try {  // the range examples/hosts/dem2d declares for its damping, the same one
    microcontact::require(dem2d::parameters::local_damping, alpha_);
  } catch (const microcontact::invalid_parameter& e) {
    error->all(FLERR, std::string("fix microcontact/damping: ALPHA: ") + e.what());
  }
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;  // already summed over processes
  restart_global = 1;
}

int FixMicrocontactDamping::setmask() { return FixConst::POST_FORCE; }

void FixMicrocontactDamping::init() {
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "fix microcontact/damping requires atom_style sphere");
  if (domain->dimension != 2)
    error->all(FLERR,
               "fix microcontact/damping is for 2D disks (dimension 2), not dimension 3: for spheres give "
               "LAMMPS's fix viscous (or the contact dashpots, pair_style microcontact damping viscous)");
  const int me = modify->find_fix(id);
  for (int k = me + 1; k < modify->nfix; ++k)
    if ((modify->fmask[k] & FixConst::POST_FORCE) && std::strcmp(modify->fix[k]->style, "enforce2d") != 0)
      error->all(FLERR, std::string("fix microcontact/damping must come after every fix that adds forces (") +
                            modify->fix[k]->id + " is defined later)");
}

void FixMicrocontactDamping::setup(int) { damp(false); }

void FixMicrocontactDamping::post_force(int) { damp(true); }

void FixMicrocontactDamping::damp(bool tally) {
  // The velocity LAMMPS has at post_force is v(t - dt/2) of the leapfrog (after the first half-kick and the move),
  // the one dem2d damps with; the work is tallied at the full-step velocity of the kick, v(t - dt/2) + dt/2 (F - D)
  // / m. In a setup the velocity is the full-step one and the work of the step was tallied already.
  const auto sign = [](double v) { return double((v > 0.0) - (v < 0.0)); };
  const double dt = update->dt;
  double** v = atom->v;
  double** omega = atom->omega;
  double** f = atom->f;
  double** torque = atom->torque;
  const double* radius = atom->radius;
  const double* rmass = atom->rmass;
  const int* mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double inertia = 0.5 * rmass[i] * radius[i] * radius[i];  // a disk (fix nve/sphere disc)
    double* load[3] = {&f[i][0], &f[i][1], &torque[i][2]};
    const double speed[3] = {v[i][0], v[i][1], omega[i][2]};
    const double inverse[3] = {1.0 / rmass[i], 1.0 / rmass[i], 1.0 / inertia};
    for (int k = 0; k < 3; ++k) {
      const double d = alpha_ * std::abs(*load[k]) * sign(speed[k]);
      *load[k] -= d;
      if (tally) work_ += d * (speed[k] + 0.5 * dt * *load[k] * inverse[k]) * dt;
    }
  }
}

double FixMicrocontactDamping::compute_scalar() {
  double all = 0.0;
  MPI_Allreduce(&work_, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

void FixMicrocontactDamping::write_restart(FILE* fp) {
  const double all = compute_scalar();
  if (comm->me != 0) return;
  const int bytes = int(sizeof all);
  std::fwrite(&bytes, sizeof bytes, 1, fp);
  std::fwrite(&all, sizeof all, 1, fp);
}

void FixMicrocontactDamping::restart(char* buf) {
  double all = 0.0;
  std::memcpy(&all, buf, sizeof all);
  work_ = comm->me == 0 ? all : 0.0;  // the sum stays that of the file
}

}  // namespace LAMMPS_NS
