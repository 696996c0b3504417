/// @brief What a host hands a 3D contact law each step, and what it returns (docs/laws/spatial.md).
#pragma once

#include "microcontact/increment.hpp"
#include "microcontact/spatial/failure.hpp"
#include "microcontact/spatial/vector.hpp"

namespace microcontact::spatial {

/// The scene quantities are the planar ones: dt and R_nb.
using microcontact::StepContext;

/// The contact's motion over one step (kinematics.hpp computes it). Vectors are in the host's frame;
/// d_shear and d_bending lie in the plane normal to `normal`.
template <class T>
struct Increment {
  Vector3<T> normal = Vector3<T>::UnitX();         ///< unit n after the step, from body i to body j
  T overlap = T(0);                                ///< u_n after the step, m (positive = compression)
  Vector3<T> d_shear = Vector3<T>::Zero();         ///< tangential displacement increment of i against j, m
  Vector3<T> d_bending = Vector3<T>::Zero();       ///< (omega_i - omega_j) dt less its n part, rad
  T d_twist = T(0);                                ///< (omega_i - omega_j) . n dt, rad
  T frame_spin = T(0);                             ///< 1/2 (omega_i + omega_j) . n dt, rad: the pair's turn about n
  T normal_velocity = T(0);                        ///< d u_n / dt, m/s (dashpots only)
  Vector3<T> shear_velocity = Vector3<T>::Zero();  ///< d_shear / dt, m/s (dashpots only)
  T effective_mass = T(0);                         ///< m* = m_i m_j / (m_i + m_j), kg (dashpots only)
};

/// What one update returns: the loads after the step (on the contact, signs as the 2D laws'), and the
/// failure that happened in it. pair_load (kinematics.hpp) turns them into forces and torques on the bodies.
template <class T>
struct Response {
  T fn = T(0);                                ///< normal force incl. dashpot, N (positive = compression)
  Vector3<T> fs = Vector3<T>::Zero();         ///< tangential force incl. dashpot, N (along d_shear when elastic)
  Vector3<T> m_bending = Vector3<T>::Zero();  ///< rolling (bending) moment, N m (along d_bending when elastic)
  T m_twist = T(0);                           ///< twisting moment about n, N m (the sign of d_twist when elastic)
  Failure broke = Failure::none;              ///< the bond broke in this step, and why
};

}  // namespace microcontact::spatial
