/// @brief compute microcontact: the energy ledger, stored energy and bond counts of pair_style microcontact, summed
/// over processes with each contact once, as a global vector for thermo output (docs/lammps.md).
#pragma once

#include "compute.h"

namespace LAMMPS_NS {

class ComputeMicrocontact : public Compute {
 public:
  /// compute ID all microcontact
  ComputeMicrocontact(LAMMPS* lmp, int narg, char** arg);
  ~ComputeMicrocontact() override;
  void init() override;
  void compute_vector() override;

 private:
  class PairMicrocontact* pair_ = nullptr;
};

}  // namespace LAMMPS_NS
