/// @brief Rigid straight walls: prescribed motion or a stress servo, and their boundary work (docs/integrator.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "microcontact/kinematics.hpp"

namespace dem2d {

template <class T>
using Vector2 = microcontact::Vector2<T>;

/// PFC-style stress servo on a wall: each step the wall's normal speed is
///   v = G (sigma_measured - sigma_target),  G = relaxation * A / (K_n N_c dt),
/// capped at `max_speed`; A = length x thickness, N_c the wall's contacts (at least 1); sigma_measured from
/// the spring forces (RigidWall::spring_force).
/// With relaxation < 1 the wall does not overshoot in one step (PFC uses 0.5).
template <class T>
struct Servo {
  bool active = false;
  T target_stress = T(0);  ///< Pa, compression positive
  T relaxation = T(0.5);   ///< alpha of the gain, in (0, 1]
  T max_speed = T(0);      ///< m/s, > 0 when active
};

/// An infinite straight rigid wall. `normal` (unit) points into the domain. The host sets `velocity`
/// (the velocity of the next move) or a servo; the world moves the wall and accumulates what
/// the particles do to it.
template <class T>
struct RigidWall {
  Vector2<T> point = Vector2<T>::Zero();       ///< a point on the wall, m
  Vector2<T> normal = Vector2<T>(T(0), T(1));  ///< unit, into the domain
  Vector2<T> velocity = Vector2<T>::Zero();    ///< m/s, used for the next move (the servo overwrites its normal part)
  Servo<T> servo;

  /// Length over which the wall's stress is measured, m: when `length_between` names two walls,
  /// the distance between them (e.g. a side wall spans the gap between the platens), else `length`.
  T length = T(1);
  int length_between[2] = {-1, -1};
  /// A segment: only the part between the fractions `share` of the gap between the walls `length_between`
  /// names, measured from the first along its normal (which must lie along this wall), so that its ends
  /// follow those walls. A disk whose centre projects inside touches the face (the back, from behind); one
  /// beyond an end touches the end point, along the line from it to the centre (docs/integrator.md, segments).
  bool segment = false;
  T share[2] = {T(0), T(1)};

  // Filled by the world each step.
  Vector2<T> force = Vector2<T>::Zero();  ///< force the particles exert on the wall this step, N
  /// The same without the contact dashpots: what the servo reads (a dashpot feeds the wall's own velocity
  /// back into its force and would make the servo ring).
  Vector2<T> spring_force = Vector2<T>::Zero();
  int contacts = 0;  ///< contacts with a compressive normal force this step
  double work = 0;   ///< E_w: work done by the wall on the particles since the start, J

  /// Compressive normal stress on the wall, Pa: -force . normal / (length x thickness).
  T stress(T measured_length, T thickness) const noexcept { return -force.dot(normal) / (measured_length * thickness); }
  T spring_stress(T measured_length, T thickness) const noexcept {
    return -spring_force.dot(normal) / (measured_length * thickness);
  }

  microcontact::Wall<T> kinematic(const Vector2<T>& moved_velocity) const noexcept {
    microcontact::Wall<T> w;
    w.point = point;
    w.normal = normal;
    w.velocity = moved_velocity;
    return w;
  }
};

}  // namespace dem2d
