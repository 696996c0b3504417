/// @brief 2D contact kinematics for a host: disk-disk and disk-wall, and the loads a response puts on the bodies
/// (docs/using.md).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "microcontact/increment.hpp"

namespace microcontact {

template <class T>
using Vector2 = Eigen::Matrix<T, 2, 1>;

/// A disk as the kinematics sees it (unit thickness is the host's business: mass is per disk).
template <class T>
struct Disk {
  Vector2<T> position = Vector2<T>::Zero();  ///< m
  Vector2<T> velocity = Vector2<T>::Zero();  ///< m/s
  T spin = T(0);                             ///< rad/s, counter-clockwise positive
  T radius = T(0);                           ///< m
  T mass = T(0);                             ///< kg
};

/// A rigid straight wall: a point on it, its unit normal pointing into the domain, its velocity.
template <class T>
struct Wall {
  Vector2<T> point = Vector2<T>::Zero();
  Vector2<T> normal = Vector2<T>(T(0), T(1));
  Vector2<T> velocity = Vector2<T>::Zero();
};

/// The contact frame and the increment of one step. `normal` points from body i to body j,
/// the tangent is `normal` turned by +90 degrees. The lever arms reach the contact point, the
/// middle of the overlap: a_i = r_i - u_n / 2, a_j = r_j - u_n / 2, so a_i + a_j is the centre
/// distance and the kinematics are objective (a rigid rotation of the pair adds no shear, and the
/// pair's loads have no net moment). PFC uses this point; LAMMPS uses it for the torque.
template <class T>
struct ContactGeometry {
  Vector2<T> normal = Vector2<T>(T(1), T(0));
  T arm_i = T(0);  ///< lever arm of body i, centre to contact point, m
  T arm_j = T(0);  ///< lever arm of body j, m (0 for a wall: its loads act at the contact point)
  Increment<T> increment;
};

/// Loads on the bodies from one response: force on i (j gets the opposite) and the torques.
template <class T>
struct PairLoad {
  Vector2<T> force_i = Vector2<T>::Zero();
  T torque_i = T(0);
  T torque_j = T(0);
};

namespace detail {
template <class T>
ContactGeometry<T> geometry(const Vector2<T>& n, T overlap, const Vector2<T>& relative_velocity, T arm_i, T arm_j,
                            T spin_i, T spin_j, T effective_mass, T dt) noexcept {
  const Vector2<T> t(-n.y(), n.x());
  ContactGeometry<T> g;
  g.normal = n;
  g.arm_i = arm_i;
  g.arm_j = arm_j;
  g.increment.overlap = overlap;
  g.increment.normal_velocity = relative_velocity.dot(n);
  g.increment.shear_velocity = relative_velocity.dot(t) + arm_i * spin_i + arm_j * spin_j;
  g.increment.d_shear = g.increment.shear_velocity * dt;
  g.increment.d_rotation = (spin_i - spin_j) * dt;
  g.increment.effective_mass = effective_mass;
  return g;
}
}  // namespace detail

/// Disk i against disk j at the end of a step of length dt (velocities at mid-step for
/// a centred-difference host). Overlap u_n = r_i + r_j - |x_j - x_i|; coincident centres
/// give normal (1, 0). With_mass false leaves the effective mass 0 and the masses unread, for a
/// law without dashpots (the only part that reads it).
template <bool with_mass = true, class T>
ContactGeometry<T> disk_disk(const Disk<T>& i, const Disk<T>& j, T dt) noexcept {
  const Vector2<T> d = j.position - i.position;
  const T distance = d.norm();
  const Vector2<T> n = distance > T(0) ? Vector2<T>(d / distance) : Vector2<T>(T(1), T(0));
  const T mass = with_mass ? i.mass * j.mass / (i.mass + j.mass) : T(0);
  const T overlap = i.radius + j.radius - distance;
  const T half = T(0.5) * overlap;
  return detail::geometry(n, overlap, Vector2<T>(i.velocity - j.velocity), i.radius - half, j.radius - half, i.spin,
                          j.spin, mass, dt);
}

/// Disk i against a wall (body j): overlap u_n = r - (x - p) . n_wall; the contact point is the
/// middle of the overlap, as for two disks.
template <class T>
ContactGeometry<T> disk_wall(const Disk<T>& i, const Wall<T>& w, T dt) noexcept {
  const T overlap = i.radius - (i.position - w.point).dot(w.normal);
  return detail::geometry(Vector2<T>(-w.normal), overlap, Vector2<T>(i.velocity - w.velocity),
                          i.radius - T(0.5) * overlap, T(0), i.spin, T(0), i.mass, dt);
}

/// The contact point: where the forces of pair_load act (x_i + a_i n).
template <class T>
Vector2<T> contact_point(const Disk<T>& i, const ContactGeometry<T>& g) noexcept {
  return i.position + g.arm_i * g.normal;
}

/// The loads of a response on the two bodies: F_i = -F_n n - F_s t,
/// tau_i = -a_i F_s - M, tau_j = -a_j F_s + M (F_j = -F_i), with the arms of the geometry, so
/// that the power of the loads is the power of the increments: no moment and no work appear
/// from nowhere.
template <class T>
PairLoad<T> pair_load(const ContactGeometry<T>& g, const Response<T>& r) noexcept {
  const Vector2<T> t(-g.normal.y(), g.normal.x());
  PairLoad<T> p;
  p.force_i = -r.fn * g.normal - r.fs * t;
  p.torque_i = -g.arm_i * r.fs - r.m;
  p.torque_j = -g.arm_j * r.fs + r.m;
  return p;
}

}  // namespace microcontact
