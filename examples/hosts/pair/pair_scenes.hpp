/// @brief Scenes on the PairStepper: bonded disk pairs for the stable-step bisection and the long runs, and
/// head-on impacts of disks or spheres against their closed forms (docs/stability.md).
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "pair_stepper.hpp"

namespace stability {

/// Which motion a bonded pair starts with (from touching, at zero force).
enum class Mode {
  tension,   ///< the disks move apart along the normal: the normal spring only
  shear,     ///< opposite tangential velocities: the shear spring and the disks' common spin
  rotation,  ///< opposite spins with no tangential slip (r_a w_a = -r_b w_b): the rolling spring, K_r = K_n B^2 / 12
  all,       ///< every relative motion and both spins, pseudo-random, centre of mass at rest: the fastest mode
};

inline const char* to_string(Mode m) noexcept {
  switch (m) {
    case Mode::tension:
      return "tension";
    case Mode::shear:
      return "shear";
    case Mode::rotation:
      return "rotation";
    case Mode::all:
      break;
  }
  return "all";
}

/// A bonded pair of disks (unit thickness, mass rho pi r^2) touching along the x axis.
template <class T>
struct BondedPair {
  microcontact::Parameters<T> params{};
  T radius_a = T(5e-4);  ///< m
  T radius_b = T(5e-4);  ///< m
  T density = T(2650);   ///< kg/m^3
  Mode mode = Mode::all;
  T speed = T(0.01);  ///< scale of the initial velocities, m/s (small: the bond stays elastic)
  /// Strengths far above any force of the scene, so that the pair stays linear elastic.
  T rnb = T(1e30);

  using Law = microcontact::BondedContact<T>;
  using Disk = microcontact::Disk<T>;

  Law law() const {
    microcontact::Parameters<T> p = params;
    p.set(microcontact::parameters::rtb, rnb);
    return Law(p);
  }
  T mass(T r) const noexcept { return Planar<T>::mass(density, r); }

  /// The two disks with the initial velocities of the mode.
  void disks(Disk& a, Disk& b) const {
    a = Disk{};
    b = Disk{};
    a.radius = radius_a;
    b.radius = radius_b;
    a.mass = mass(radius_a);
    b.mass = mass(radius_b);
    a.position = {-radius_a, T(0)};
    b.position = {radius_b, T(0)};
    const T h = T(0.5) * speed;
    switch (mode) {
      case Mode::tension:
        a.velocity = {-h, T(0)};
        b.velocity = {h, T(0)};
        break;
      case Mode::shear:
        a.velocity = {T(0), -h};
        b.velocity = {T(0), h};
        break;
      case Mode::rotation:
        a.spin = h / radius_a;
        b.spin = -h / radius_b;
        break;
      case Mode::all:
        a.velocity = {T(0.31) * h, T(-0.77) * h};
        b.velocity = -(a.mass / b.mass) * a.velocity;  // no net momentum: the pair stays near the origin
        a.spin = T(0.67) * h / radius_a;
        b.spin = T(-0.23) * h / radius_b;
        break;
    }
  }

  PairStepper<Law> stepper(T dt) const {
    Disk a, b;
    disks(a, b);
    return PairStepper<Law>(law(), a, b, dt, rnb, true);
  }

  /// The library's helper for this pair, s.
  T helper_step() const {
    return microcontact::critical_time_step(microcontact::Body<T>::disk(mass(radius_a), radius_a),
                                            microcontact::Body<T>::disk(mass(radius_b), radius_b), law());
  }

  /// The exact stability limit of velocity Verlet for this scene, 2 / omega_max, where omega_max
  /// is the highest normal mode of the linearised pair that the motion excites. From the 6x6
  /// stiffness K = K_n g_n g_n^T + K_s g_s g_s^T + K_r g_r g_r^T and mass M of the pair, with
  /// (x_a, y_a, th_a, x_b, y_b, th_b): g_n = (1,0,0,-1,0,0), g_s = (0,1,r_a,0,-1,r_b), g_r = (0,0,1,0,0,-1).
  double exact_limit() const {
    using Vector6 = Eigen::Matrix<double, 6, 1>;
    using Matrix6 = Eigen::Matrix<double, 6, 6>;
    const double ra = double(radius_a), rb = double(radius_b);
    const double ma = double(mass(radius_a)), mb = double(mass(radius_b));
    const double kn = double(params[microcontact::parameters::kn]), ks = double(params[microcontact::parameters::ks]),
                 w = double(params[microcontact::parameters::width]);
    const double kr = kn * w * w / 12.0;
    Vector6 gn, gs, gr, mass_diagonal, v0;
    gn << 1, 0, 0, -1, 0, 0;
    gs << 0, 1, ra, 0, -1, rb;
    gr << 0, 0, 1, 0, 0, -1;
    mass_diagonal << ma, ma, 0.5 * ma * ra * ra, mb, mb, 0.5 * mb * rb * rb;
    Disk a, b;
    disks(a, b);
    v0 << double(a.velocity.x()), double(a.velocity.y()), double(a.spin), double(b.velocity.x()),
        double(b.velocity.y()), double(b.spin);
    const Vector6 root_mass = mass_diagonal.cwiseSqrt();
    const Vector6 inverse_root_mass = root_mass.cwiseInverse();
    const Matrix6 k = kn * gn * gn.transpose() + ks * gs * gs.transpose() + kr * gr * gr.transpose();
    const Matrix6 scaled = inverse_root_mass.asDiagonal() * k * inverse_root_mass.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Matrix6> modes(scaled);
    const Vector6 q0 = root_mass.cwiseProduct(v0);  // initial velocity in mass-scaled coordinates
    double omega2 = 0.0;
    bool slides = false;
    for (int i = 0; i < 6; ++i) {
      const auto shape = modes.eigenvectors().col(i);
      if (std::abs(shape.dot(q0)) <= 1e-9 * q0.norm()) continue;
      const double lambda = modes.eigenvalues()(i);
      omega2 = std::max(omega2, lambda);
      // Rigid-body modes (lambda ~ 0) do not deform; the 1e-6 is far above the eigenvectors' rounding.
      if (lambda > 1e-12 * modes.eigenvalues()(5)) slides = slides || std::abs(shape(1)) + std::abs(shape(4)) > 1e-6;
    }
    // A relative tangential translation turns the normal and changes the distance at second
    // order: it feeds the (decoupled) normal mode, omega^2 = K_n / mu_n.
    if (slides) omega2 = std::max(omega2, kn * (1.0 / ma + 1.0 / mb));
    return 2.0 / std::sqrt(omega2);
  }
};

/// Bonded pairs over the extremes of docs/stability.md (Extremes), each in every mode: K_n/K_s 0.1..10, B from
/// 1e-3 r to 2 r (r the smaller radius), radius ratio 1 and 0.3.
inline std::vector<BondedPair<double>> stable_step_grid() {
  std::vector<BondedPair<double>> scenes;
  for (double stiffness_ratio : {0.1, 1.0, 10.0})
    for (double width : {1e-3, 0.1, 0.5, 1.0, 2.0})
      for (double radius_ratio : {1.0, 0.3})
        for (Mode mode : {Mode::tension, Mode::shear, Mode::rotation, Mode::all}) {
          BondedPair<double> s;
          s.params.set(microcontact::parameters::ks, s.params[microcontact::parameters::kn] / stiffness_ratio);
          s.radius_b = s.radius_a * radius_ratio;
          s.params.set(microcontact::parameters::width, width * s.radius_b);
          s.mode = mode;
          scenes.push_back(s);
        }
  return scenes;
}

/// "Stable": over `steps` steps the total energy (kinetic + stored + dissipated) stays finite
/// and never exceeds `growth` times its initial value. Velocity Verlet below its limit keeps
/// the energy within 1 / (1 - (omega dt / 2)^2) of the start, so growth = 1e3 misplaces the
/// limit by less than 0.05 %; above it the energy grows like (1 + 2 sqrt(eps))^n.
template <class Stepper>
bool stays_bounded(Stepper s, long steps, double growth) {
  const double e0 = double(s.total_energy());
  for (long n = 0; n < steps; ++n) {
    s.step();
    const double e = double(s.total_energy());
    if (!(e <= growth * e0)) return false;  // also false for NaN
  }
  return true;
}

/// The largest stable step of a scene, s, by bisection to relative width `tolerance`,
/// starting from `guess` (which need not be stable). `make(dt)` returns a fresh stepper.
template <class Make>
double largest_stable_step(Make make, double guess, long steps, double growth = 1e3, double tolerance = 1e-4) {
  double lo = guess, hi = guess;
  while (stays_bounded(make(hi), steps, growth)) {
    lo = hi;
    hi *= 2.0;
  }
  while (lo == hi || !stays_bounded(make(lo), steps, growth)) {
    hi = lo;
    lo *= 0.5;
  }
  while (hi - lo > tolerance * lo) {
    const double mid = 0.5 * (lo + hi);
    (stays_bounded(make(mid), steps, growth) ? lo : hi) = mid;
  }
  return lo;
}

/// Energy drift of an undamped bonded pair, |E_n - E_0| / E_0 over a run.
struct Drift {
  double max_relative = 0.0;  ///< max over all steps so far (includes the scheme's bounded O(dt^2) wobble)
  double secular = 0.0;       ///< |mean over the last window - mean over the first window| / E_0
};

/// Runs `steps` steps and returns the drift at each of the checkpoints in `at` (ascending step counts).
template <class Stepper, class Checkpoints>
void measure_drift(Stepper s, const Checkpoints& at, Drift* out, long window = 1000) {
  const double e0 = double(s.total_energy());
  double first_sum = 0.0, recent_sum = 0.0, worst = 0.0;
  std::size_t next = 0;
  for (long n = 1; next < at.size(); ++n) {
    s.step();
    const double e = double(s.total_energy());
    worst = std::max(worst, std::abs(e - e0) / e0);
    if (n <= window) first_sum += e;
    if (n > at[next] - window) recent_sum += e;
    if (n == at[next]) {
      out[next].max_relative = worst;
      out[next].secular = std::abs(recent_sum - first_sum) / (double(window) * e0);
      recent_sum = 0.0;
      ++next;
    }
  }
}

/// The damped unbonded law of the impacts: linear normal, Coulomb, plastic rolling (and plastic twisting in 3D),
/// viscous dashpots.
template <class Dimension>
struct DampedLaw;
template <class T>
struct DampedLaw<Planar<T>> {
  using type = microcontact::ContactLaw<T, microcontact::LinearNormal, microcontact::CoulombTangential,
                                        microcontact::PlasticRolling, microcontact::ViscousDamping>;
};
template <class T>
struct DampedLaw<Spatial<T>> {
  using type =
      microcontact::spatial::ContactLaw<T, microcontact::LinearNormal, microcontact::spatial::CoulombTangential,
                                        microcontact::spatial::PlasticRolling, microcontact::spatial::PlasticTwisting,
                                        microcontact::spatial::ViscousDamping>;
};

/// A head-on impact of two equal disks (Planar) or spheres (Spatial), or of one against a wall at rest,
/// under the unbonded law with viscous damping (damping ratio zeta, no no-tension clamp so that the linear
/// spring-dashpot closed forms hold):
///   e = exp(-pi zeta / sqrt(1 - zeta^2)),  t_c = pi / (omega sqrt(1 - zeta^2)),  omega = sqrt(K_n / m*),
/// with m* = m / 2 for two bodies and m against the wall.
template <class T, template <class> class Dim = Planar>
struct Impact {
  using Dimension = Dim<T>;
  using Law = typename DampedLaw<Dimension>::type;
  using Body = typename Dimension::Body;

  T radius = T(5e-4);                                    ///< m
  T density = T(2650);                                   ///< kg/m^3
  T kn = T(microcontact::parameters::kn.default_value);  ///< N/m (K_s the same)
  T zeta = T(0);                                         ///< normal damping ratio
  T speed = T(0.1);                                      ///< approach speed, m/s
  bool wall = false;                                     ///< against a wall at rest instead of a second body

  T mass() const noexcept { return Dimension::mass(density, radius); }
  T effective_mass() const noexcept { return wall ? mass() : T(0.5) * mass(); }
  Law law() const {
    microcontact::Parameters<T> p;
    p.set(microcontact::parameters::kn, kn);
    p.set(microcontact::parameters::ks, kn);
    p.set(microcontact::parameters::zeta_n, zeta);
    p.damping_no_tension = false;
    return Law(p);
  }
  T helper_step() const {
    const auto body = Dimension::body(mass(), radius);
    return Dimension::critical_time_step(body, wall ? microcontact::Body<T>::wall() : body, law());
  }
  double restitution() const {
    const double z = double(zeta);
    return std::exp(-pi * z / std::sqrt(1.0 - z * z));
  }
  double contact_time() const {
    const double z = double(zeta);
    return pi / (std::sqrt(double(kn) / double(effective_mass())) * std::sqrt(1.0 - z * z));
  }

  struct Result {
    double restitution = 0.0;   ///< -(approach velocity after) / (before)
    double contact_time = 0.0;  ///< s, overlap crossings located by linear interpolation
    long steps = 0;
  };

  /// One impact at step dt; the first contact falls `phase` (0..1) of a step after t = 0.
  Result run(T dt, double phase) const {
    Body a;
    a.radius = radius;
    a.mass = mass();
    const T gap = T(phase) * speed * dt;  // closes at `speed`
    if (wall) {
      typename Dimension::Wall w;  // at x = 0, facing -x
      w.normal = -Dimension::Vector::UnitX();
      a.position.x() = -radius - gap;
      a.velocity.x() = speed;
      return measure(PairStepper<Law, microcontact::NullLedger, typename Dimension::Wall>(law(), a, w, dt, T(0), false),
                     dt);
    }
    Body b = a;  // each body moves at speed / 2
    a.position.x() = -radius - T(0.5) * gap;
    b.position.x() = radius + T(0.5) * gap;
    a.velocity.x() = T(0.5) * speed;
    b.velocity.x() = T(-0.5) * speed;
    return measure(PairStepper<Law, microcontact::NullLedger>(law(), a, b, dt, T(0), false), dt);
  }

 private:
  template <class Stepper>
  Result measure(Stepper s, T dt) const {
    Result r;
    const double before = double(s.approach_velocity());
    double start = -1.0, previous = double(s.overlap());
    const long limit = long(10.0 * contact_time() / double(dt)) + 10;
    for (long n = 0; n < limit; ++n) {
      const double t0 = double(s.time());
      s.step();
      const double u = double(s.overlap());
      const double crossing = t0 + double(dt) * previous / (previous - u);
      if (start < 0.0 && previous <= 0.0 && u > 0.0) start = crossing;
      if (start >= 0.0 && previous > 0.0 && u <= 0.0) {
        r.contact_time = crossing - start;  // apart: no force acted in this step's second half-kick
        r.restitution = -double(s.approach_velocity()) / before;
        r.steps = n + 1;
        return r;
      }
      previous = u;
    }
    r.steps = limit;
    r.restitution = r.contact_time = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
};

}  // namespace stability
