// Shared helpers of the 3D law tests: a contact driven along a path in a fixed frame with the work done
// on it, and every composition of the bundled 3D parts. Nothing here knows a law's internals.
#pragma once

#include <cmath>
#include <random>
#include <tuple>
#include <utility>

#include "microcontact/spatial.hpp"

namespace spatial_test {

using namespace microcontact::spatial;
using microcontact::BondedNormal;
using microcontact::LinearNormal;
using microcontact::Parameters;

/// The zero vector, for paths ({} would leave an Eigen vector uninitialised).
inline const Vector3<double> zero = Vector3<double>::Zero();

/// One point of a path: the cumulative relative motion, in a frame whose normal stays `normal`.
template <class T>
struct PathPoint {
  T overlap = T(0);                         ///< u_n, m
  Vector3<T> shear = Vector3<T>::Zero();    ///< u_s, m (normal to n)
  Vector3<T> bending = Vector3<T>::Zero();  ///< theta_b, rad (normal to n)
  T twist = T(0);                           ///< theta_t, rad
};

/// A contact of law `Law` moved along a path with n fixed, with its ledger and the work done on it:
/// the trapezoid rule on the spring loads (before and after the step) plus the dashpot loads (response
/// minus spring load, constant over the step) times the increment.
template <class Law, class Ledger = EnergyLedger<typename Law::Scalar>>
struct DrivenContact {
  using T = typename Law::Scalar;
  Law law;
  typename Law::State state{};
  Ledger ledger{};
  StepContext<T> step{T(1e-7), T(1e4)};
  Vector3<T> normal = Vector3<T>::UnitZ();
  T effective_mass = T(1e-3);
  PathPoint<T> at{};
  T work = T(0);
  T gross_work = T(0);  ///< sum of |work| of each component and step (the rounding scale)
  Response<T> last{};

  explicit DrivenContact(const Parameters<T>& p = {}, bool bonded = true) : law(p) {
    if (bonded) law.install_bond(state);
  }

  Response<T> move_to(const PathPoint<T>& next) {
    Increment<T> in;
    in.normal = normal;
    in.overlap = next.overlap;
    in.d_shear = next.shear - at.shear;
    in.d_bending = next.bending - at.bending;
    in.d_twist = next.twist - at.twist;
    const T d_normal = next.overlap - at.overlap;
    in.normal_velocity = d_normal / step.dt;
    in.shear_velocity = in.d_shear / step.dt;
    in.effective_mass = effective_mass;
    const T fn0 = law.normal_force(state), mt0 = law.twisting_moment(state);
    const Vector3<T> fs0 = law.shear_force(state), m0 = law.bending_moment(state);
    last = law.update(state, in, step, ledger);
    const T fn1 = law.normal_force(state), mt1 = law.twisting_moment(state);
    const Vector3<T> fs1 = law.shear_force(state), m1 = law.bending_moment(state);
    const T wn = (T(0.5) * (fn0 + fn1) + (last.fn - fn1)) * d_normal;
    const T ws = (T(0.5) * (fs0 + fs1) + (last.fs - fs1)).dot(in.d_shear);
    const T wr = (T(0.5) * (m0 + m1) + (last.m_bending - m1)).dot(in.d_bending);
    const T wt = (T(0.5) * (mt0 + mt1) + (last.m_twist - mt1)) * in.d_twist;
    work += wn + ws + wr + wt;
    gross_work += std::abs(wn) + std::abs(ws) + std::abs(wr) + std::abs(wt);
    at = next;
    return last;
  }

  /// Moves in `steps` equal steps from the current point to `target`.
  void move_linearly(const PathPoint<T>& target, int steps) {
    const PathPoint<T> from = at;
    for (int k = 1; k <= steps; ++k) {
      const T f = T(k) / T(steps);
      move_to({from.overlap + f * (target.overlap - from.overlap), from.shear + f * (target.shear - from.shear),
               from.bending + f * (target.bending - from.bending), from.twist + f * (target.twist - from.twist)});
    }
  }
};

/// A sphere of mass m and radius r (I = 2/5 m r^2) just touching the wall z = 0, the contact of law `Law`
/// bonded, integrated by leapfrog: positions at the steps, velocities and spins at mid-step.
template <class Law>
struct SphereOnWall {
  using T = typename Law::Scalar;
  Law law;
  typename Law::State state{};
  StepContext<T> step;
  Sphere<T> sphere;
  T inertia;
  Plane<T> wall{};
  Response<T> last{};

  SphereOnWall(const Parameters<T>& p, T mass, T radius, T dt, T rnb)
      : law(p), step{dt, rnb}, inertia(T(0.4) * mass * radius * radius) {
    law.install_bond(state);
    sphere.position = Vector3<T>(T(0), T(0), radius);
    sphere.radius = radius;
    sphere.mass = mass;
  }

  void advance() {
    sphere.position += step.dt * sphere.velocity;
    const ContactGeometry<T> g = sphere_wall(sphere, wall, step.dt);
    last = law.update(state, g.increment, step);
    const PairLoad<T> load = pair_load(g, last);
    sphere.velocity += (step.dt / sphere.mass) * load.force_i;
    sphere.spin += (step.dt / inertia) * load.torque_i;
  }
};

template <class... Tuples>
using tuple_cat_t = decltype(std::tuple_cat(std::declval<Tuples>()...));

/// Every composition of the bundled 3D parts (a twisting part only with a tangential one).
template <template <class> class... P>
struct Parts {};
using Normals = Parts<LinearNormal, BondedNormal>;
using Tangentials = Parts<NoTangential, CoulombTangential, BondedTangential>;
using Rollings = Parts<NoRolling, PlasticRolling, SimplifiedRolling, NonlinearRolling>;
using Twistings = Parts<NoTwisting, PlasticTwisting, BondedTwisting>;
using Dampings = Parts<NoDamping, ViscousDamping, ViscousMomentDamping>;

template <class T, template <class> class N, template <class> class S, template <class> class R,
          template <class> class W, class D>
struct WithDamping;
template <class T, template <class> class N, template <class> class S, template <class> class R,
          template <class> class W, template <class> class... D>
struct WithDamping<T, N, S, R, W, Parts<D...>> {
  using type = std::tuple<ContactLaw<T, N, S, R, W, D>...>;
};
template <class T, template <class> class N, template <class> class S, template <class> class R, class W>
struct WithTwisting;
template <class T, template <class> class N, template <class> class S, template <class> class R,
          template <class> class... W>
struct WithTwisting<T, N, S, R, Parts<W...>> {
  using type = tuple_cat_t<typename WithDamping<T, N, S, R, W, Dampings>::type...>;
};
template <class T, template <class> class N, template <class> class S, class R>
struct WithRolling;
template <class T, template <class> class N, template <class> class S, template <class> class... R>
struct WithRolling<T, N, S, Parts<R...>> {
  // Without a tangential part, no twisting part (it takes K_s from it).
  using type = tuple_cat_t<
      typename WithTwisting<T, N, S, R, std::conditional_t<S<T>::present, Twistings, Parts<NoTwisting>>>::type...>;
};
template <class T, template <class> class N, class S>
struct WithTangential;
template <class T, template <class> class N, template <class> class... S>
struct WithTangential<T, N, Parts<S...>> {
  using type = tuple_cat_t<typename WithRolling<T, N, S, Rollings>::type...>;
};
template <class T, class N>
struct Compose;
template <class T, template <class> class... N>
struct Compose<T, Parts<N...>> {
  using type = tuple_cat_t<typename WithTangential<T, N, Tangentials>::type...>;
};
template <class T>
using AllCompositions = typename Compose<T, Normals>::type;
static_assert(std::tuple_size_v<AllCompositions<double>> == 2 * (1 * 4 + 2 * 4 * 3) * 3);

/// A random unit vector normal to `n`.
template <class T>
Vector3<T> random_tangent(std::mt19937_64& rng, const Vector3<T>& n) {
  std::normal_distribution<double> g;
  Vector3<T> v(T(g(rng)), T(g(rng)), T(g(rng)));
  v -= v.dot(n) * n;
  return v.normalized();
}

}  // namespace spatial_test
