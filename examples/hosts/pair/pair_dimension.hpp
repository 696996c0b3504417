/// @brief What the pair host's stepper and scenes need of a dimension: the bodies, their mass and inertia, the
/// library's kinematics and time step, 2D (disks) or 3D (spheres) (docs/stability.md).
#pragma once

#include "microcontact/microcontact.hpp"
#include "microcontact/spatial.hpp"

namespace stability {

inline constexpr double pi = 3.14159265358979323846;

/// Disks of unit thickness: m = rho pi r^2, I = m r^2 / 2, a scalar spin.
template <class T>
struct Planar {
  using Body = microcontact::Disk<T>;
  using Wall = microcontact::Wall<T>;
  using Vector = microcontact::Vector2<T>;
  using Geometry = microcontact::ContactGeometry<T>;
  using Load = microcontact::PairLoad<T>;
  using Response = microcontact::Response<T>;
  using Ledger = microcontact::EnergyLedger<T>;

  static T mass(T density, T radius) noexcept { return density * T(pi) * radius * radius; }
  static T inertia(const Body& d) noexcept { return T(0.5) * d.mass * d.radius * d.radius; }
  static T spin_energy(const Body& d) noexcept { return T(0.5) * inertia(d) * d.spin * d.spin; }
  static microcontact::Body<T> body(T mass, T radius) noexcept { return microcontact::Body<T>::disk(mass, radius); }
  static Geometry contact(const Body& i, const Body& j, T dt) noexcept { return microcontact::disk_disk(i, j, dt); }
  static Geometry contact(const Body& i, const Wall& w, T dt) noexcept { return microcontact::disk_wall(i, w, dt); }
  static Load load(const Geometry& g, const Response& r) noexcept { return microcontact::pair_load(g, r); }
  template <class Law>
  static T critical_time_step(const microcontact::Body<T>& i, const microcontact::Body<T>& j, const Law& law) {
    return microcontact::critical_time_step(i, j, law);
  }
};

/// Solid spheres: m = 4/3 rho pi r^3, I = 2/5 m r^2, an angular velocity vector. Spheres are isotropic and
/// the 3D laws incremental, so no orientation is kept.
template <class T>
struct Spatial {
  using Body = microcontact::spatial::Sphere<T>;
  using Wall = microcontact::spatial::Plane<T>;
  using Vector = microcontact::spatial::Vector3<T>;
  using Geometry = microcontact::spatial::ContactGeometry<T>;
  using Load = microcontact::spatial::PairLoad<T>;
  using Response = microcontact::spatial::Response<T>;
  using Ledger = microcontact::spatial::EnergyLedger<T>;

  static T mass(T density, T radius) noexcept { return T(4) / T(3) * density * T(pi) * radius * radius * radius; }
  static T inertia(const Body& s) noexcept { return T(0.4) * s.mass * s.radius * s.radius; }
  static T spin_energy(const Body& s) noexcept { return T(0.5) * inertia(s) * s.spin.squaredNorm(); }
  static microcontact::Body<T> body(T mass, T radius) noexcept {
    return microcontact::spatial::sphere_body(mass, radius);
  }
  static Geometry contact(const Body& i, const Body& j, T dt) noexcept {
    return microcontact::spatial::sphere_sphere(i, j, dt);
  }
  static Geometry contact(const Body& i, const Wall& w, T dt) noexcept {
    return microcontact::spatial::sphere_wall(i, w, dt);
  }
  static Load load(const Geometry& g, const Response& r) noexcept { return microcontact::spatial::pair_load(g, r); }
  template <class Law>
  static T critical_time_step(const microcontact::Body<T>& i, const microcontact::Body<T>& j, const Law& law) {
    return microcontact::spatial::critical_time_step(i, j, law);
  }
};

/// The dimension of a law: Planar for the 2D laws, Spatial for microcontact::spatial::ContactLaw.
template <class Law>
struct DimensionOf {
  using type = Planar<typename Law::Scalar>;
};
template <class T, template <class> class N, template <class> class S, template <class> class R,
          template <class> class W, template <class> class D>
struct DimensionOf<microcontact::spatial::ContactLaw<T, N, S, R, W, D>> {
  using type = Spatial<T>;
};
template <class Law>
using dimension_of = typename DimensionOf<Law>::type;

}  // namespace stability
