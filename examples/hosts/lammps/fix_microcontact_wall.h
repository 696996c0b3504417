/// @brief fix microcontact/wall: the four rigid walls of a 2D box (the biaxial test's platens and side walls), each
/// fixed, moving at a prescribed speed, or driven by a stress servo, with the library's frictionless wall contact
/// and objective wall kinematics (docs/lammps.md). Its global vector gives each wall's position, stress, force,
/// contacts and boundary work, summed over processes.
#pragma once

#include <array>
#include <cstdio>

#include "fix.h"
#include "microcontact/normal.hpp"

namespace LAMMPS_NS {

class FixMicrocontactWall : public Fix {
 public:
  /// fix ID group microcontact/wall kn K xlo X xhi X ylo Y yhi Y [velocity WALL V] [servo WALL SIGMA VMAX]
  ///                                   [relaxation ALPHA]
  FixMicrocontactWall(LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void setup(int vflag) override;
  void post_integrate() override;
  void post_force(int vflag) override;
  double compute_vector(int n) override;
  /// The walls' positions, speeds, last forces and work go into restart files; a fix of the same ID defined after
  /// read_restart takes them over its keywords' positions and speeds (servos and their targets stay the keywords').
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

  static constexpr int walls = 4;     ///< xlo, xhi, ylo, yhi
  static constexpr int per_wall = 5;  ///< position, stress, force, contacts, work
  static constexpr int extra = 2;     ///< stored energy of the wall springs, work of all walls

 private:
  struct Wall {
    double position = 0.0;  ///< m, along its axis
    double velocity = 0.0;  ///< m/s along the axis: of the last move and, unless servo, of the next
    bool servo = false;
    double target = 0.0;     ///< servo: compressive stress, Pa
    double max_speed = 0.0;  ///< servo: m/s
    double force = 0.0;      ///< N, compressive (along the outward normal), this step, all processes
    double previous = 0.0;   ///< the same, the step before
    int contacts = 0;        ///< contacts pushing on the wall this step
    double work = 0.0;       ///< J, done by the wall on the disks since the fix was defined
  };
  void forces();               ///< the wall contacts' loads on the disks, and the walls' forces (all processes)
  void advance(bool moved);    ///< the boundary work of the last move (if `moved`), then the servos' next speeds
  double length(int w) const;  ///< m, over which wall w's stress is measured: the distance between the other pair
  double stress(int w) const { return walls_[w].force / length(w); }

  std::array<Wall, walls> walls_{};
  double kn_ = microcontact::parameters::kn.default_value;  ///< N/m: the walls' law's K_n, as pair_style microcontact
  double relaxation_ = 0.5;
  double stored_ = 0.0;  ///< J, in the wall springs now, all processes
  bool first_ = true;    ///< no move before this step's forces: work and servo start here
};

}  // namespace LAMMPS_NS
