/// @brief Cundall's local damping of the integrator (docs/integrator.md): its coefficient alpha, declared once,
/// which every host of the damping (dem2d's Settings, the biaxial test's --damping, LAMMPS's fix
/// microcontact/damping) takes its default and check from.
#pragma once

#include "microcontact/parameters.hpp"

namespace dem2d::parameters {

/// alpha: each force and torque component F loses alpha |F| sign(v), v the half-step velocity; 0.7 is PFC's
/// default, 0 no damping (the energy tests).
inline constexpr microcontact::ParameterDeclaration local_damping{
    "damping",
    "alpha",
    "1",
    0.7,
    microcontact::Range::unit_from_zero,
    "Cundall's local damping coefficient: each force component F loses alpha |F| sign(v)"};

}  // namespace dem2d::parameters
