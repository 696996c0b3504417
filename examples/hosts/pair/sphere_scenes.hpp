/// @brief 3D scenes on the PairStepper: a sphere rolling, twisting or rocking on a plane against the closed forms
/// of its limit moments and springs, an oblique impact on a plane with every dashpot, and bonded sphere pairs for
/// the long runs (docs/stability.md, 3D scenes).
#pragma once

#include <cmath>
#include <limits>

#include "pair_stepper.hpp"

namespace stability {

namespace mcs = microcontact::spatial;

/// A sphere (radius r, density rho) on the plane z = 0 facing +z, pressed by gravity g: at rest at the overlap
/// m g / K_n, where F_n = m g. The contact point is a = r - u_n / 2 below the centre.
template <class T, class L>
struct SphereOnPlane {
  using Law = L;
  using Dimension = Spatial<T>;
  using Sphere = typename Dimension::Body;
  using Plane = typename Dimension::Wall;
  using Vector = typename Dimension::Vector;
  using Stepper = PairStepper<Law, typename Dimension::Ledger, Plane>;

  microcontact::Parameters<T> params{};
  T radius = T(5e-4);   ///< m
  T density = T(2650);  ///< kg/m^3
  T gravity = T(9.81);  ///< m/s^2

  Law law() const { return Law(params); }
  T mass() const noexcept { return Dimension::mass(density, radius); }
  T inertia() const noexcept { return T(0.4) * mass() * radius * radius; }
  T normal_force() const noexcept { return mass() * gravity; }
  T overlap() const noexcept { return normal_force() / params[microcontact::parameters::kn]; }
  T arm() const noexcept { return radius - T(0.5) * overlap(); }
  T bond_radius() const noexcept { return params[microcontact::parameters::bond_radius]; }
  T helper_step() const {
    return Dimension::critical_time_step(Dimension::body(mass(), radius), microcontact::Body<T>::wall(), law());
  }

  /// The sphere at rest on the plane, F_n = m g.
  Sphere sphere() const noexcept {
    Sphere s;
    s.radius = radius;
    s.mass = mass();
    s.position.z() = radius - overlap();
    return s;
  }
  Stepper stepper(const Sphere& s, T dt, bool bonded) const {
    return Stepper(law(), s, Plane{}, dt, params[microcontact::parameters::rnb], bonded, Vector(T(0), T(0), -gravity));
  }
};

/// Rolling without slip along x at `speed` (spin v / a about y) against PlasticRolling's limit
/// M_r = F_n R_b / 4: (I + m a^2) domega/dt = -M_r, so the sphere stops after the rotation
///   theta = E_0 / M_r,  E_0 = 1/2 (m a^2 + I) omega_0^2  (the limit's work is the kinetic energy),
/// the distance a theta, in the time (I + m a^2) omega_0 / M_r. Friction holds it: |F_s| <= 10/7 M_r / a,
/// twice the mean m a domega/dt, below mu F_n while R_b / a < 2.8 mu.
template <class T>
struct RollingSphere : SphereOnPlane<T, mcs::RollingFrictionContact<T>> {
  T speed = T(0.01);  ///< m/s

  T limit_moment() const noexcept { return this->normal_force() * this->bond_radius() / T(4); }
  T rolling_inertia() const noexcept { return this->inertia() + this->mass() * this->arm() * this->arm(); }
  T initial_spin() const noexcept { return speed / this->arm(); }
  double kinetic_energy() const noexcept {
    return 0.5 * double(rolling_inertia()) * double(initial_spin()) * double(initial_spin());
  }
  double stopping_rotation() const noexcept { return kinetic_energy() / double(limit_moment()); }
  double stopping_time() const noexcept {
    return double(rolling_inertia()) * double(initial_spin()) / double(limit_moment());
  }

  typename RollingSphere::Stepper stepper(T dt) const {
    typename RollingSphere::Sphere s = this->sphere();
    s.velocity.x() = speed;
    s.spin.y() = initial_spin();
    return SphereOnPlane<T, mcs::RollingFrictionContact<T>>::stepper(s, dt, false);
  }
};

/// Spinning about the normal at `spin` against PlasticTwisting's limit M_t* = (2/3) mu F_n R_b: a spin about n
/// gives no shear and no bending, I domega/dt = -M_t*, and the spin stops at t = I omega_0 / M_t*.
template <class T>
struct TwistingSphere : SphereOnPlane<T, mcs::RollingFrictionContact<T>> {
  T spin = T(20);  ///< rad/s

  T limit_moment() const noexcept {
    return T(2) / T(3) * this->params[microcontact::parameters::mu] * this->normal_force() * this->bond_radius();
  }
  double stopping_time() const noexcept { return double(this->inertia()) * double(spin) / double(limit_moment()); }

  typename TwistingSphere::Stepper stepper(T dt) const {
    typename TwistingSphere::Sphere s = this->sphere();
    s.spin.z() = spin;
    return SphereOnPlane<T, mcs::RollingFrictionContact<T>>::stepper(s, dt, false);
  }
};

/// The time at which `value(stepper)` first falls to zero, located by linear interpolation between steps (exact
/// where it is linear in time, as under a constant moment), NaN if it does not within `steps` steps; the stepper
/// is left at the first step at or below zero.
template <class Stepper, class Value>
double first_zero(Stepper& s, Value value, long steps) {
  double previous = double(value(s));
  for (long n = 0; n < steps; ++n) {
    const double t0 = double(s.time());
    s.step();
    const double v = double(value(s));
    if (previous > 0.0 && v <= 0.0) return t0 + double(s.dt()) * previous / (previous - v);
    previous = v;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// Bonded to the plane at zero overlap without gravity or a shear spring, spun about x: the bending spring alone
/// rocks it at Omega = sqrt(K_r / I), K_r = K_n R_b^2 / 4 (a shear spring would couple rocking with sliding).
/// Leapfrog turns a linear oscillator of frequency Omega at step dt at Omega_h with sin(Omega_h dt / 2) =
/// Omega dt / 2, exactly.
template <class T>
struct RockingSphere
    : SphereOnPlane<T, mcs::ContactLaw<T, microcontact::BondedNormal, mcs::NoTangential, mcs::SimplifiedRolling>> {
  T spin = T(1);  ///< rad/s: far below the bond's limit (sqrt(2) R_nb + F_n) R_b / 4

  RockingSphere() { this->gravity = T(0); }
  double frequency() const { return std::sqrt(double(this->law().rolling_stiffness()) / double(this->inertia())); }
  double leapfrog_frequency(double dt) const { return 2.0 / dt * std::asin(0.5 * frequency() * dt); }

  /// The frequency of the spin's oscillation over `periods` periods, from its downward zero crossings.
  double measured_frequency(T dt, int periods) const {
    typename RockingSphere::Sphere s0 = this->sphere();
    s0.spin.x() = spin;
    auto s = SphereOnPlane<T, typename RockingSphere::Law>::stepper(s0, dt, true);
    const auto rate = [](const auto& st) { return st.a().spin.x(); };
    const long budget = long(8.0 * pi / (frequency() * double(dt))) + 10;
    const double first = first_zero(s, rate, budget);
    double last = first;
    for (int k = 0; k < periods; ++k) {
      while (!(rate(s) > 0)) s.step();  // past the minimum, rising again
      last = first_zero(s, rate, budget);
    }
    return 2.0 * pi * periods / (last - first);
  }
};

/// A sphere hitting the plane obliquely while spinning about all three axes, without gravity, under the unbonded
/// law with every dashpot (normal, shear, rolling, twisting): it slides, rolls and twists, and each spring, limit
/// and dashpot books its share. No no-tension clamp: the normal motion, decoupled on a plane, is the damped
/// oscillator of Impact.
template <class T>
struct ObliqueImpact
    : SphereOnPlane<T, mcs::ContactLaw<T, microcontact::LinearNormal, mcs::CoulombTangential, mcs::PlasticRolling,
                                       mcs::PlasticTwisting, mcs::ViscousMomentDamping>> {
  using Base = SphereOnPlane<T, typename ObliqueImpact::Law>;
  T speed = T(0.1);  ///< m/s, normal approach; the tangential velocity and spins are of its order

  explicit ObliqueImpact(T zeta) {
    this->gravity = T(0);
    this->params.set(microcontact::parameters::zeta_n, zeta);
    this->params.set(microcontact::parameters::zeta_s, zeta);
    this->params.damping_no_tension = false;
  }
  double normal_frequency() const {
    return std::sqrt(double(this->params[microcontact::parameters::kn]) / double(this->mass()));
  }

  /// The sphere, touching the plane, starts moving into it.
  typename Base::Stepper stepper(T dt) const {
    typename Base::Sphere s = this->sphere();
    s.position.z() = this->radius;
    s.velocity = typename Base::Vector(T(0.6) * speed, T(-0.3) * speed, -speed);
    s.spin = typename Base::Vector(T(0.2), T(-0.7), T(0.5)) * (speed / this->radius);
    return Base::stepper(s, dt, false);
  }
};

/// Two spheres bonded at zero overlap with the bonded 3D model (strengths out of reach: linear elastic), touching
/// along x, with pseudo-random velocities and spins about all three axes and no net momentum: every mode of the
/// contact (normal, shear and bending in both tangent directions, twisting) is excited.
template <class T>
struct BondedSpheres {
  using Law = mcs::BondedContact<T>;
  using Dimension = Spatial<T>;
  using Sphere = typename Dimension::Body;

  microcontact::Parameters<T> params{};
  T radius_a = T(5e-4);  ///< m
  T radius_b = T(5e-4);  ///< m
  T density = T(2650);   ///< kg/m^3
  T speed = T(0.01);     ///< scale of the initial velocities, m/s
  T rnb = T(1e30);       ///< N

  Law law() const {
    microcontact::Parameters<T> p = params;
    p.set(microcontact::parameters::rtb, rnb);
    return Law(p);
  }
  T helper_step() const {
    return Dimension::critical_time_step(Dimension::body(Dimension::mass(density, radius_a), radius_a),
                                         Dimension::body(Dimension::mass(density, radius_b), radius_b), law());
  }
  PairStepper<Law> stepper(T dt) const {
    Sphere a, b;
    a.radius = radius_a;
    b.radius = radius_b;
    a.mass = Dimension::mass(density, radius_a);
    b.mass = Dimension::mass(density, radius_b);
    a.position.x() = -radius_a;
    b.position.x() = radius_b;
    const T h = T(0.5) * speed;
    a.velocity = typename Dimension::Vector(T(0.31), T(-0.77), T(0.45)) * h;
    b.velocity = -(a.mass / b.mass) * a.velocity;
    a.spin = typename Dimension::Vector(T(0.52), T(0.67), T(-0.38)) * (h / radius_a);
    b.spin = typename Dimension::Vector(T(-0.61), T(-0.23), T(0.29)) * (h / radius_b);
    return PairStepper<Law>(law(), a, b, dt, rnb, true);
  }
};

}  // namespace stability
