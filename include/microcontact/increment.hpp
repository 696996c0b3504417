/// @brief What a host hands a contact law each step: the contact's motion and the scene (docs/using.md).
#pragma once

#include <cstdint>

#include "microcontact/failure.hpp"

namespace microcontact {

/// The contact's motion over one step (see kinematics.hpp to compute it).
template <class T>
struct Increment {
  T overlap = T(0);          ///< u_n after the step, m (positive = compression), Eq. 1
  T d_shear = T(0);          ///< increment of tangential displacement u_s, m, Eq. 2
  T d_rotation = T(0);       ///< increment of relative rotation theta, rad, Eqs. 3-11
  T normal_velocity = T(0);  ///< d u_n / dt, m/s (dashpots only)
  T shear_velocity = T(0);   ///< d u_s / dt, m/s (dashpots only)
  T effective_mass = T(0);   ///< m* = m_i m_j / (m_i + m_j), kg (dashpots only)
};

/// Scene quantities, the same for every contact of a step.
template <class T>
struct StepContext {
  T dt = T(0);   ///< time step, s (dashpots only)
  T rnb = T(0);  ///< R_nb, normal bond strength, N: finite and >= 0 (bond_strength.hpp)
};

/// What one update returns: forces after the step, and the failure that happened in it.
template <class T>
struct Response {
  T fn = T(0);                    ///< normal force incl. dashpot, N (positive = compression)
  T fs = T(0);                    ///< tangential force incl. dashpot, N
  T m = T(0);                     ///< rolling moment, N m
  Failure broke = Failure::none;  ///< the bond broke in this step, and why
};

}  // namespace microcontact
