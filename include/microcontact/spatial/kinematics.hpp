/// @brief 3D contact kinematics for a host: sphere-sphere and sphere-wall, and the loads a response puts on the
/// bodies (docs/laws/spatial.md).
#pragma once

#include <cmath>

#include "microcontact/spatial/increment.hpp"
#include "microcontact/spatial/vector.hpp"

namespace microcontact::spatial {

/// A sphere as the kinematics sees it.
template <class T>
struct Sphere {
  Vector3<T> position = Vector3<T>::Zero();  ///< m
  Vector3<T> velocity = Vector3<T>::Zero();  ///< m/s
  Vector3<T> spin = Vector3<T>::Zero();      ///< angular velocity, rad/s
  T radius = T(0);                           ///< m
  T mass = T(0);                             ///< kg
};

/// A rigid plane wall: a point on it, its unit normal pointing into the domain, its velocity.
template <class T>
struct Plane {
  Vector3<T> point = Vector3<T>::Zero();
  Vector3<T> normal = Vector3<T>::UnitZ();
  Vector3<T> velocity = Vector3<T>::Zero();
};

/// The contact of one step: n from body i to body j, the lever arms to the contact point (the middle of
/// the overlap, a_i = r_i - u_n / 2, a_j = r_j - u_n / 2, so a_i + a_j is the centre distance), and the
/// increment. The contact point is x_i + a_i n.
template <class T>
struct ContactGeometry {
  Vector3<T> normal = Vector3<T>::UnitX();
  T arm_i = T(0);  ///< m
  T arm_j = T(0);  ///< m (0 for a wall: its loads act at the contact point)
  Increment<T> increment;
};

/// Loads on the bodies from one response: force on i (j gets the opposite) and the torques.
template <class T>
struct PairLoad {
  Vector3<T> force_i = Vector3<T>::Zero();
  Vector3<T> torque_i = Vector3<T>::Zero();
  Vector3<T> torque_j = Vector3<T>::Zero();
};

namespace detail {
/// g = v_i + omega_i x (a_i n) - v_j - omega_j x (-a_j n), the velocity of i's material point at the
/// contact against j's; its tangential part is the shear velocity. The relative rotation omega_i -
/// omega_j splits along n into bending and twist; the pair's mean spin about n turns the frame.
template <class T>
ContactGeometry<T> geometry(const Vector3<T>& n, T overlap, const Vector3<T>& relative_velocity, T arm_i, T arm_j,
                            const Vector3<T>& spin_i, const Vector3<T>& spin_j, T effective_mass, T dt) noexcept {
  ContactGeometry<T> g;
  g.normal = n;
  g.arm_i = arm_i;
  g.arm_j = arm_j;
  Increment<T>& in = g.increment;
  in.normal = n;
  in.overlap = overlap;
  in.normal_velocity = relative_velocity.dot(n);
  const Vector3<T> contact = relative_velocity + (arm_i * spin_i + arm_j * spin_j).cross(n);
  in.shear_velocity = contact - contact.dot(n) * n;
  in.d_shear = in.shear_velocity * dt;
  const Vector3<T> rotation = (spin_i - spin_j) * dt;
  in.d_twist = rotation.dot(n);
  in.d_bending = rotation - in.d_twist * n;
  in.frame_spin = T(0.5) * (spin_i + spin_j).dot(n) * dt;
  in.effective_mass = effective_mass;
  return g;
}
}  // namespace detail

/// Sphere i against sphere j at the end of a step of length dt (velocities at mid-step for a
/// centred-difference host). u_n = r_i + r_j - |x_j - x_i|; coincident centres give n = (1, 0, 0).
/// With_mass false leaves the effective mass 0 and the masses unread (a law without dashpots).
template <bool with_mass = true, class T>
ContactGeometry<T> sphere_sphere(const Sphere<T>& i, const Sphere<T>& j, T dt) noexcept {
  const Vector3<T> d = j.position - i.position;
  const T distance = d.norm();
  const Vector3<T> n = distance > T(0) ? Vector3<T>(d / distance) : Vector3<T>::UnitX();
  const T mass = with_mass ? i.mass * j.mass / (i.mass + j.mass) : T(0);
  const T overlap = i.radius + j.radius - distance;
  const T half = T(0.5) * overlap;
  return detail::geometry(n, overlap, Vector3<T>(i.velocity - j.velocity), i.radius - half, j.radius - half, i.spin,
                          j.spin, mass, dt);
}

/// Sphere i against a wall (body j, not spinning): u_n = r - (x - p) . n_wall, n = -n_wall; the contact
/// point is the middle of the overlap.
template <class T>
ContactGeometry<T> sphere_wall(const Sphere<T>& i, const Plane<T>& w, T dt) noexcept {
  const T overlap = i.radius - (i.position - w.point).dot(w.normal);
  return detail::geometry(Vector3<T>(-w.normal), overlap, Vector3<T>(i.velocity - w.velocity),
                          i.radius - T(0.5) * overlap, T(0), i.spin, Vector3<T>(Vector3<T>::Zero()), i.mass, dt);
}

/// The contact point: where the forces of pair_load act.
template <class T>
Vector3<T> contact_point(const Sphere<T>& i, const ContactGeometry<T>& g) noexcept {
  return i.position + g.arm_i * g.normal;
}

/// The loads of a response on the two bodies, with M = M_b + M_t n:
///   F_i = -F_n n - F_s,  tau_i = -a_i n x F_s - M,  tau_j = -a_j n x F_s + M  (F_j = -F_i),
/// so that the loads' power is minus the power of the contact loads on the increments
/// (F_n du_n + F_s . du_s + M_b . dtheta_b + M_t dtheta_t) and their moment about any point is zero.
template <class T>
PairLoad<T> pair_load(const ContactGeometry<T>& g, const Response<T>& r) noexcept {
  const Vector3<T> moment = r.m_bending + r.m_twist * g.normal;
  const Vector3<T> lever = g.normal.cross(r.fs);
  PairLoad<T> p;
  p.force_i = -r.fn * g.normal - r.fs;
  p.torque_i = -g.arm_i * lever - moment;
  p.torque_j = -g.arm_j * lever + moment;
  return p;
}

}  // namespace microcontact::spatial
