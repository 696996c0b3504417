// Shared helpers of the law tests: a contact driven along a path with the work done on it,
// and random paths. Nothing here knows a law's internals.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include "microcontact/microcontact.hpp"

namespace law_test {

using namespace microcontact;

/// What a part sees of the others (Coupling) for a linear normal spring of stiffness kn at force fn.
template <class T>
Coupling<T> coupling(T fn, T rnb, T kn = T(6.2e8), bool bonded = true) {
  Coupling<T> c;
  c.fn = fn;
  c.fn_compressive = std::max(fn, T(0));
  c.kn = kn;
  c.kn_inverse = T(1) / kn;
  c.rnb = rnb;
  c.bonded = bonded;
  return c;
}

/// One point of a path: the cumulative relative motion since the bond was installed.
template <class T>
struct PathPoint {
  T overlap = T(0);   ///< u_n, m
  T shear = T(0);     ///< u_s, m
  T rotation = T(0);  ///< theta, rad
};

/// A contact of law `Law` moved along a path, with its ledger and the work done on it.
/// Work per step: the trapezoid rule on the spring forces (state before and after the step)
/// plus the dashpot force (response minus spring force, constant over the step: the
/// velocities are the increments over dt) times the increment.
template <class Law, class Ledger = EnergyLedger<typename Law::Scalar>>
struct DrivenContact {
  using T = typename Law::Scalar;
  Law law;
  typename Law::State state{};
  Ledger ledger{};
  StepContext<T> step{T(1e-7), T(1e4)};
  T effective_mass = T(1e-3);
  PathPoint<T> at{};
  T work = T(0);
  T gross_work = T(0);  ///< sum of |work| of each component and step (rounding scale)
  Response<T> last{};

  explicit DrivenContact(const Parameters<T>& p = {}, bool bonded = true) : law(p) {
    if (bonded) law.install_bond(state);
  }

  Response<T> move_to(const PathPoint<T>& next) {
    Increment<T> in;
    in.overlap = next.overlap;
    in.d_shear = next.shear - at.shear;
    in.d_rotation = next.rotation - at.rotation;
    const T d_normal = next.overlap - at.overlap;
    in.normal_velocity = d_normal / step.dt;
    in.shear_velocity = in.d_shear / step.dt;
    in.effective_mass = effective_mass;
    const T fn0 = law.normal_force(state), fs0 = law.shear_force(state), m0 = law.moment(state);
    if constexpr (Ledger::enabled) {
      last = law.update(state, in, step, ledger);
    } else {
      last = law.update(state, in, step);
    }
    const T fn1 = law.normal_force(state), fs1 = law.shear_force(state), m1 = law.moment(state);
    const T wn = (T(0.5) * (fn0 + fn1) + (last.fn - fn1)) * d_normal;
    const T ws = (T(0.5) * (fs0 + fs1) + (last.fs - fs1)) * in.d_shear;
    const T wr = T(0.5) * (m0 + m1) * in.d_rotation;
    work += wn + ws + wr;
    gross_work += std::abs(wn) + std::abs(ws) + std::abs(wr);
    at = next;
    return last;
  }

  /// Moves in `steps` equal steps from the current point to `target`.
  void move_linearly(const PathPoint<T>& target, int steps) {
    const PathPoint<T> from = at;
    for (int k = 1; k <= steps; ++k) {
      const T f = T(k) / T(steps);
      move_to({from.overlap + f * (target.overlap - from.overlap), from.shear + f * (target.shear - from.shear),
               from.rotation + f * (target.rotation - from.rotation)});
    }
  }
};

template <class... Tuples>
using tuple_cat_t = decltype(std::tuple_cat(std::declval<Tuples>()...));

/// Every composition of the bundled parts, from the lists of part_list.hpp (the product of the lists'
/// sizes, checked below); a part added to a list is tested here without another edit.
template <template <class> class... P>
struct Parts {};
template <class T, class Normal, class Tangential, class Rolling, class Damping>
struct Compose;
template <class T, template <class> class... N, template <class> class... S, template <class> class... R,
          template <class> class... D>
struct Compose<T, Parts<N...>, Parts<S...>, Parts<R...>, Parts<D...>> {
  template <template <class> class Ni, template <class> class Si, template <class> class Ri>
  using with_damping = std::tuple<ContactLaw<T, Ni, Si, Ri, D>...>;
  template <template <class> class Ni, template <class> class Si>
  using with_rolling = tuple_cat_t<with_damping<Ni, Si, R>...>;
  template <template <class> class Ni>
  using with_tangential = tuple_cat_t<with_rolling<Ni, S>...>;
  using type = tuple_cat_t<with_tangential<N>...>;
};
template <class T>
using AllCompositions = typename Compose<T, NormalParts::apply<Parts>, TangentialParts::apply<Parts>,
                                         RollingParts::apply<Parts>, DampingParts::apply<Parts>>::type;
static_assert(std::tuple_size_v<AllCompositions<double>> ==
              NormalParts::size * TangentialParts::size * RollingParts::size * DampingParts::size);

/// Scales of the default parameters (Table 3): the displacement at which a spring carries
/// 10 kN, and theta_0 of Eq. 9 at F_n = 0.
inline constexpr double force_scale = 1e4;
inline constexpr double displacement_scale = 1e4 / 6.2e8;
inline constexpr double rotation_scale = 2 * 1e4 / (6.2e8 * 4e-4);

/// A random piecewise-linear path: `segments` random targets, `steps` equal steps each.
/// Overlap in [-2, 3], shear in [-3, 3] displacement scales, rotation in [-3, 3] theta_0;
/// `constant_overlap` >= 0 holds the overlap there instead.
template <class T>
std::vector<PathPoint<T>> random_path(std::mt19937_64& rng, int segments, int steps, double constant_overlap = -1) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<PathPoint<T>> path;
  PathPoint<double> from{constant_overlap >= 0 ? constant_overlap : 0.0, 0.0, 0.0};
  for (int s = 0; s < segments; ++s) {
    PathPoint<double> to;
    to.overlap = constant_overlap >= 0 ? constant_overlap : (0.5 + 2.5 * unit(rng)) * displacement_scale;
    to.shear = 3 * unit(rng) * displacement_scale;
    to.rotation = 3 * unit(rng) * rotation_scale;
    for (int k = 1; k <= steps; ++k) {
      const double f = double(k) / steps;
      path.push_back({T(from.overlap + f * (to.overlap - from.overlap)), T(from.shear + f * (to.shear - from.shear)),
                      T(from.rotation + f * (to.rotation - from.rotation))});
    }
    from = to;
  }
  return path;
}

}  // namespace law_test
