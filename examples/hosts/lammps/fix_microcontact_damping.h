/// @brief fix microcontact/damping: Cundall's local non-viscous damping of PFC and examples/hosts/dem2d on 2D disks,
/// F -= alpha |F| sign(v) per component of the force and torque, with its work summed over processes
/// (docs/lammps.md).
#pragma once

#include <cstdio>

#include "fix.h"

namespace LAMMPS_NS {

class FixMicrocontactDamping : public Fix {
 public:
  /// fix ID group microcontact/damping ALPHA
  FixMicrocontactDamping(LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void setup(int vflag) override;  ///< damps the setup's forces too (the first half-kick), without a tally
  void post_force(int vflag) override;
  double compute_scalar() override;
  void write_restart(FILE* fp) override;  ///< the work, summed, goes into restart files
  void restart(char* buf) override;

 private:
  void damp(bool tally);
  double alpha_ = 0.0;
  double work_ = 0.0;  ///< J, this process's share of the work the damping took out since the fix was defined
};

}  // namespace LAMMPS_NS
