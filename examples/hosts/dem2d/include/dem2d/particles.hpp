/// @brief Disks of a 2D scene as a structure of arrays (docs/integrator.md).
#pragma once

#include <cstddef>
#include <vector>

#include "microcontact/error.hpp"

namespace dem2d {

/// Disks of thickness `thickness` (m): mass = rho pi r^2 t, inertia = m r^2 / 2.
/// One array per quantity (structure of arrays) so that the time loop streams through memory.
/// Velocities and spins live at half steps (centred difference, docs/integrator.md).
template <class T>
struct Particles {
  std::vector<T> x, y;            ///< centre, m
  std::vector<T> vx, vy;          ///< velocity, m/s (at the half step)
  std::vector<T> spin;            ///< angular velocity, rad/s, counter-clockwise positive (half step)
  std::vector<T> radius;          ///< m
  std::vector<T> density;         ///< kg/m^3
  std::vector<T> mass, inertia;   ///< kg, kg m^2
  std::vector<T> fx, fy, torque;  ///< contact + body force and torque of the last step, N, N m (undamped)

  std::size_t size() const noexcept { return x.size(); }

  /// Adds a disk at rest; returns its index. Throws microcontact::invalid_parameter on a bad radius or density.
  std::size_t add(T px, T py, T r, T rho, T thickness = T(1)) {
    microcontact::detail::require_positive("radius", r);
    microcontact::detail::require_positive("density", rho);
    microcontact::detail::require_positive("thickness", thickness);
    for (auto* v : {&x, &y, &vx, &vy, &spin, &radius, &density, &mass, &inertia, &fx, &fy, &torque}) v->push_back(T(0));
    const std::size_t i = size() - 1;
    x[i] = px;
    y[i] = py;
    density[i] = rho;
    set_radius(i, r, thickness);
    return i;
  }

  /// Changes a radius and updates mass and inertia from the disk's density (e.g. radius expansion).
  void set_radius(std::size_t i, T r, T thickness = T(1)) {
    microcontact::detail::require_positive("radius", r);
    radius[i] = r;
    mass[i] = density[i] * T(3.14159265358979323846) * r * r * thickness;
    inertia[i] = T(0.5) * mass[i] * r * r;
  }

  /// Keeps the disks whose `keep[i]` is true, in their order; returns the new index of each old one (-1 if gone).
  std::vector<long> compact(const std::vector<bool>& keep) {
    std::vector<long> index(size(), -1);
    std::size_t n = 0;
    for (std::size_t i = 0; i < size(); ++i) {
      if (!keep[i]) continue;
      index[i] = long(n);
      for (auto* v : {&x, &y, &vx, &vy, &spin, &radius, &density, &mass, &inertia, &fx, &fy, &torque})
        (*v)[n] = (*v)[i];
      ++n;
    }
    for (auto* v : {&x, &y, &vx, &vy, &spin, &radius, &density, &mass, &inertia, &fx, &fy, &torque}) v->resize(n);
    return index;
  }
};

}  // namespace dem2d
