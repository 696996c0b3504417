/// @brief The styles of this host, listed once for the driver lmp_microcontact (LAMMPS's style maps) and for the
/// plugin (LAMMPS's plugin loader): pair_style microcontact, its history fix, the wall and damping fixes and the
/// energy compute (docs/lammps.md).
#pragma once

#include "compute_microcontact.h"
#include "fix_microcontact_damping.h"
#include "fix_microcontact_history.h"
#include "fix_microcontact_wall.h"
#include "pair_microcontact.h"

namespace microcontact::lammps {

template <class Style, class Base>
Base* make_style(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new Style(lmp, narg, arg);
}

/// Hands each style to `add`: add.pair(name, creator), add.fix(name, creator), add.compute(name, creator).
template <class Visitor>
void visit_styles(Visitor&& add) {
  using namespace LAMMPS_NS;
  add.pair("microcontact", &PairMicrocontact::creator);
  add.fix("microcontact/history", &make_style<FixMicrocontactHistory, Fix>);
  add.fix("microcontact/wall", &make_style<FixMicrocontactWall, Fix>);
  add.fix("microcontact/damping", &make_style<FixMicrocontactDamping, Fix>);
  add.compute("microcontact", &make_style<ComputeMicrocontact, Compute>);
}

}  // namespace microcontact::lammps
