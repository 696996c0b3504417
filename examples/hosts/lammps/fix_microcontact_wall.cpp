#include "fix_microcontact_wall.h"

#include <mpi.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "microcontact/microcontact.hpp"
#include "update.h"

namespace LAMMPS_NS {

namespace {
namespace mc = microcontact;
/// The wall contact: Eq. 1's linear spring, frictionless, no rolling resistance. A total spring: its state is the
/// present overlap only, so each step starts from a fresh state and the fix keeps no contact history.
using WallLaw = mc::FrictionlessContact<double>;

const char* const wall_names[FixMicrocontactWall::walls] = {"xlo", "xhi", "ylo", "yhi"};
int axis(int w) { return w / 2; }                ///< 0: x, 1: y
double inward(int w) { return w % 2 ? -1 : 1; }  ///< the wall's normal, into the box, along its axis

int wall_index(const std::string& name, Error* error) {
  for (int w = 0; w < FixMicrocontactWall::walls; ++w)
    if (name == wall_names[w]) return w;
  error->all(FLERR, "fix microcontact/wall: '" + name + "' is not a wall (xlo, xhi, ylo or yhi)");
  return -1;
}
}  // namespace

FixMicrocontactWall::FixMicrocontactWall(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  const auto number = [&](int k, const std::string& key) {
    if (k >= narg) error->all(FLERR, "fix microcontact/wall: keyword " + key + " needs a value");
    return utils::numeric(FLERR, arg[k], false, lmp);
  };
  bool placed[walls] = {false, false, false, false};
  for (int k = 3; k < narg;) {
    const std::string key = arg[k];
    if (key == "kn") {
      kn_ = number(k + 1, key);
      k += 2;
    } else if (key == "relaxation") {
      relaxation_ = number(k + 1, key);
      k += 2;
    } else if (key == "xlo" || key == "xhi" || key == "ylo" || key == "yhi") {
      const int w = wall_index(key, error);
      walls_[w].position = number(k + 1, key);
      placed[w] = true;
      k += 2;
    } else if (key == "velocity") {
      if (k + 2 >= narg) error->all(FLERR, "fix microcontact/wall: velocity WALL V");
      Wall& w = walls_[wall_index(arg[k + 1], error)];
      w.velocity = number(k + 2, key);
      w.servo = false;
      k += 3;
    } else if (key == "servo") {
      if (k + 3 >= narg) error->all(FLERR, "fix microcontact/wall: servo WALL SIGMA VMAX");
      Wall& w = walls_[wall_index(arg[k + 1], error)];
      w.servo = true;
      w.target = number(k + 2, key);
      w.max_speed = number(k + 3, key);
      w.velocity = 0.0;
      if (w.max_speed <= 0.0) error->all(FLERR, "fix microcontact/wall: servo VMAX must be > 0 (m/s)");
      k += 4;
    } else {
      error->all(FLERR, "fix microcontact/wall: unknown keyword " + key);
    }
  }
  for (int w = 0; w < walls; ++w)
    if (!placed[w]) error->all(FLERR, std::string("fix microcontact/wall: keyword ") + wall_names[w] + " is missing");
  try {
    microcontact::require(microcontact::parameters::kn, kn_);  // the library's check, as the pair style's
  } catch (const microcontact::invalid_parameter& e) {
    error->all(FLERR, std::string("fix microcontact/wall: ") + e.what());
  }
  if (!(relaxation_ > 0.0 && relaxation_ <= 1.0)) error->all(FLERR, "fix microcontact/wall: relaxation in (0, 1]");
  if (walls_[0].position >= walls_[1].position) error->all(FLERR, "fix microcontact/wall: xlo must be below xhi");
  if (walls_[2].position >= walls_[3].position) error->all(FLERR, "fix microcontact/wall: ylo must be below yhi");

  vector_flag = 1;
  size_vector = walls * per_wall + extra;
  global_freq = 1;
  extvector = 0;  // already summed over processes
  restart_global = 1;
}

int FixMicrocontactWall::setmask() { return FixConst::POST_INTEGRATE | FixConst::POST_FORCE; }

void FixMicrocontactWall::init() {
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "fix microcontact/wall requires atom_style sphere");
  if (domain->dimension != 2)
    error->all(FLERR,
               "fix microcontact/wall is for 2D disks (dimension 2), not dimension 3: for walls of spheres "
               "give LAMMPS's fix wall/gran (or bonded wall spheres of pair_style microcontact)");
  if (std::string(update->unit_style) != "si")
    error->all(FLERR, std::string("fix microcontact/wall requires units si (its kn, positions, speeds and stresses "
                                  "are SI magnitudes), not units ") +
                          update->unit_style);
  for (int w = 0; w < walls; ++w)
    if (walls_[w].position < domain->boxlo[axis(w)] || walls_[w].position > domain->boxhi[axis(w)])
      error->all(FLERR, std::string("fix microcontact/wall: wall ") + wall_names[w] + " is outside the box");
}

double FixMicrocontactWall::length(int w) const {
  const int other = axis(w) == 0 ? 2 : 0;  // a side wall spans the platens' gap, a platen the side walls'
  return walls_[other + 1].position - walls_[other].position;
}

void FixMicrocontactWall::forces() {
  mc::Parameters<double> p;
  p.set(mc::parameters::kn, kn_);
  const WallLaw law(p);
  const mc::StepContext<double> step{update->dt, 0.0};
  double** x = atom->x;
  double** v = atom->v;
  double** omega = atom->omega;
  double** f = atom->f;
  double** torque = atom->torque;
  const double* radius = atom->radius;
  const double* rmass = atom->rmass;
  const int* mask = atom->mask;
  double mine[2 * walls + 1] = {};  // compressive forces, contacts, stored energy
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    mc::Disk<double> disk;
    disk.position = {x[i][0], x[i][1]};
    disk.velocity = {v[i][0], v[i][1]};
    disk.spin = omega[i][2];
    disk.radius = radius[i];
    disk.mass = rmass[i];
    for (int w = 0; w < walls; ++w) {
      const double gap = (x[i][axis(w)] - walls_[w].position) * inward(w);
      if (gap >= radius[i]) continue;
      mc::Wall<double> wall;
      wall.point = wall.normal = wall.velocity = mc::Vector2<double>::Zero();
      wall.point[axis(w)] = walls_[w].position;
      wall.normal[axis(w)] = inward(w);
      wall.velocity[axis(w)] = walls_[w].velocity;  // of the last move: the objective wall kinematics
      const mc::ContactGeometry<double> g = mc::disk_wall(disk, wall, update->dt);
      WallLaw::State s{};
      const mc::Response<double> r = law.update(s, g.increment, step);
      const mc::PairLoad<double> load = mc::pair_load(g, r);
      f[i][0] += load.force_i.x();
      f[i][1] += load.force_i.y();
      torque[i][2] += load.torque_i;
      const double pushed = load.force_i.dot(wall.normal);  // the disk's push on the wall, outward
      mine[w] += pushed;
      mine[walls + w] += pushed > 0.0;
      mine[2 * walls] += law.stored_energy(s);
    }
  }
  double all[2 * walls + 1];
  MPI_Allreduce(mine, all, 2 * walls + 1, MPI_DOUBLE, MPI_SUM, world);
  for (int w = 0; w < walls; ++w) {
    walls_[w].force = all[w];
    walls_[w].contacts = int(all[walls + w]);
  }
  stored_ = all[2 * walls];
}

void FixMicrocontactWall::setup(int) {
  forces();
  if (!first_) return;  // a later run's setup: the state the last step left
  for (Wall& w : walls_) w.previous = w.force;
  first_ = false;
  advance(false);
}

void FixMicrocontactWall::post_integrate() {
  for (int w = 0; w < walls; ++w) {
    walls_[w].position += walls_[w].velocity * update->dt;
    if (walls_[w].position < domain->boxlo[axis(w)] || walls_[w].position > domain->boxhi[axis(w)])
      error->all(FLERR, std::string("fix microcontact/wall: wall ") + wall_names[w] + " has left the box");
  }
}

void FixMicrocontactWall::post_force(int) {
  forces();
  advance(true);
}

void FixMicrocontactWall::advance(bool moved) {
  const double dt = update->dt;
  for (int w = 0; w < walls; ++w) {
    Wall& wall = walls_[w];
    // E_w: the work of the wall on the disks over its last move, trapezoid rule like the laws.
    if (moved) wall.work += 0.5 * (wall.previous + wall.force) * inward(w) * wall.velocity * dt;
    wall.previous = wall.force;
    // The servo (dem2d::Servo): outward speed G (sigma - sigma_target), G = alpha A / (K_n N_c dt), capped.
    if (wall.servo) {
      const double gain = relaxation_ * length(w) / (kn_ * std::max(wall.contacts, 1) * dt);
      const double speed = std::clamp(gain * (stress(w) - wall.target), -wall.max_speed, wall.max_speed);
      wall.velocity = -inward(w) * speed;
    }
  }
}

namespace {
constexpr int restart_values = 4;  // per wall: position, velocity, previous force, work
}

void FixMicrocontactWall::write_restart(FILE* fp) {
  if (comm->me != 0) return;
  double values[1 + walls * restart_values];
  values[0] = first_ ? 1.0 : 0.0;
  for (int w = 0; w < walls; ++w) {
    const Wall& wall = walls_[w];
    const double mine[restart_values] = {wall.position, wall.velocity, wall.previous, wall.work};
    std::memcpy(&values[1 + w * restart_values], mine, sizeof mine);
  }
  const int bytes = int(sizeof values);
  std::fwrite(&bytes, sizeof bytes, 1, fp);
  std::fwrite(values, sizeof values, 1, fp);
}

void FixMicrocontactWall::restart(char* buf) {
  double values[1 + walls * restart_values];
  std::memcpy(values, buf, sizeof values);  // every process reads the same global record
  first_ = values[0] != 0.0;
  for (int w = 0; w < walls; ++w) {
    Wall& wall = walls_[w];
    const double* v = &values[1 + w * restart_values];
    wall.position = v[0], wall.velocity = v[1], wall.previous = v[2], wall.work = v[3];
  }
}

double FixMicrocontactWall::compute_vector(int n) {
  if (n >= walls * per_wall) {
    if (n == walls * per_wall) return stored_;
    double work = 0.0;
    for (const Wall& w : walls_) work += w.work;
    return work;
  }
  const int w = n / per_wall;
  const Wall& wall = walls_[w];
  switch (n % per_wall) {
    case 0:
      return wall.position;
    case 1:
      return stress(w);
    case 2:
      return wall.force;
    case 3:
      return wall.contacts;
    default:
      return wall.work;
  }
}

}  // namespace LAMMPS_NS
