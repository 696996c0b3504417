/// @brief One leapfrog step of the disks under their loads, with Cundall's local damping and a body force, and
/// the energy terms it books (docs/integrator.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "dem2d/particles.hpp"
#include "dem2d/wall.hpp"

// Before a loop whose iterations touch disjoint elements of distinct arrays: vectorise it without alias checks.
// GCC only: Clang's `loop vectorize(assume_safety)` is an order that warns where it cannot be kept (under the
// sanitizers' checks, an error with -Werror), and without it Clang's cost model leaves the loop scalar.
#if defined(__GNUC__) && !defined(__clang__)
#define DEM2D_INDEPENDENT_ITERATIONS _Pragma("GCC ivdep")
#else
#define DEM2D_INDEPENDENT_ITERATIONS
#endif

namespace dem2d {

/// The per-disk loads of the contact dashpots in a step (zero-sized when not tallied).
template <class T>
struct DashpotLoads {
  std::vector<T> fx, fy, torque;
  void clear(std::size_t disks) {
    fx.assign(disks, T(0));
    fy.assign(disks, T(0));
    torque.assign(disks, T(0));
  }
};

/// What a step sums across the disks, J (the tallies, with `tally`) and m^2 (the shift).
struct LeapfrogSums {
  double shift2 = 0;      ///< the largest squared displacement since the last rebuild
  double local = 0;       ///< work of the local damping
  double gravity = 0;     ///< work of the body force
  double correction = 0;  ///< the kinetic energy's leapfrog correction, -dt/2 F_spring . v(t + dt/2)
  double dashpot = 0;     ///< the dashpots' work from v(t - dt/2) to the full-step velocity
};

/// Velocities to t + dt/2 and positions to t + dt from the forces and torques in `p` (the contacts'), which leave
/// with the body force added. `x_rebuilt`, `y_rebuilt`: the positions at the last rebuild; `dashpots`: their share of
/// the loads (read with `tally_dashpots`); `terms`: scratch. Two passes: the first treats each disk on its own and
/// writes what the sums across disks need into `terms`, so that the compiler vectorises it; the second adds those terms
/// up in the disks' order. Every disk's motion and every sum are those of one pass over the disks, bit for bit.
template <bool tally, bool tally_dashpots, class T>
LeapfrogSums leapfrog(Particles<T>& p, T dt, T alpha, const Vector2<T>& body_force, const std::vector<T>& x_rebuilt,
                      const std::vector<T>& y_rebuilt, const DashpotLoads<T>& dashpots, std::vector<double>& terms) {
  const std::size_t n = p.size();
  constexpr std::size_t sums = tally ? (tally_dashpots ? 5 : 3) : 0;  // local, gravity, correction, [dashpot x 2]
  if (terms.size() != (1 + sums) * n) terms.assign((1 + sums) * n, 0.0);
  const auto row = [&](std::size_t k) { return k <= sums ? terms.data() + k * n : nullptr; };
  double* shift = row(0);  // squared displacement since the last rebuild
  double* local = row(1);
  double* gravity = row(2);
  double* correction = row(3);
  double* dashpot_correction = row(4);
  double* dashpot = row(5);
  const T* mass = p.mass.data();
  const T* inertia = p.inertia.data();
  const T* torque = p.torque.data();
  const T* x0 = x_rebuilt.data();
  const T* y0 = y_rebuilt.data();
  const T* ex = dashpots.fx.data();
  const T* ey = dashpots.fy.data();
  const T* et = dashpots.torque.data();
  T* fx = p.fx.data();
  T* fy = p.fy.data();
  T* vx = p.vx.data();
  T* vy = p.vy.data();
  T* spin = p.spin.data();
  T* x = p.x.data();
  T* y = p.y.data();
  const T gx = body_force.x(), gy = body_force.y();
  // Cundall's local damping: F -= alpha |F| sign(v) per component, with v the known half-step velocity.
  const auto damping = [alpha](T f, T v) { return alpha * std::abs(f) * (T(v > T(0)) - T(v < T(0))); };
  DEM2D_INDEPENDENT_ITERATIONS
  for (std::size_t i = 0; i < n; ++i) {
    const T m = mass[i], dt_m = dt / m, dt_i = dt / inertia[i];
    const T cx = fx[i], cy = fy[i], ct = torque[i];  // contact force and torque
    const T bx = cx + m * gx, by = cy + m * gy;      // with the body force
    const T ux = vx[i], uy = vy[i], u = spin[i];     // v(t - dt/2)
    const T lx = damping(bx, ux), ly = damping(by, uy), lt = damping(ct, u);
    const T wx = ux + (bx - lx) * dt_m, wy = uy + (by - ly) * dt_m, w = u + (ct - lt) * dt_i;
    if constexpr (tally) {
      // Tallies at the full-step velocity (v(t - dt/2) + v(t + dt/2)) / 2: the one that makes
      // the kinetic-energy change of a step exact (docs/integrator.md).
      const T ax = T(0.5) * (ux + wx), ay = T(0.5) * (uy + wy), aw = T(0.5) * (u + w);
      local[i] = double(lx * ax + ly * ay + lt * aw) * double(dt);
      gravity[i] = double(m * (gx * ax + gy * ay)) * double(dt);
      // Leapfrog-consistent kinetic energy: 1/2 m v(t + dt/2)^2 - dt/2 F_spring(t) . v(t + dt/2).
      correction[i] = 0.5 * double(dt) * double(cx * wx + cy * wy + ct * w);
      if constexpr (tally_dashpots) {
        // The laws tally the dashpots at v(t - dt/2); the disks feel them at the full-step velocity.
        dashpot_correction[i] = 0.5 * double(dt) * double(ex[i] * wx + ey[i] * wy + et[i] * w);
        dashpot[i] = 0.5 * double(dt) * double(ex[i] * (wx - ux) + ey[i] * (wy - uy) + et[i] * (w - u));
      }
    }
    fx[i] = bx;
    fy[i] = by;
    vx[i] = wx;
    vy[i] = wy;
    spin[i] = w;
    x[i] += wx * dt;
    y[i] += wy * dt;
    const T sx = x[i] - x0[i], sy = y[i] - y0[i];
    shift[i] = double(sx * sx + sy * sy);
  }
  LeapfrogSums s;
  for (std::size_t i = 0; i < n; ++i) {
    s.shift2 = std::max(s.shift2, shift[i]);
    if constexpr (tally) {
      s.local += local[i];
      s.gravity += gravity[i];
      s.correction -= correction[i];
      if constexpr (tally_dashpots) {
        s.correction += dashpot_correction[i];
        s.dashpot -= dashpot[i];
      }
    }
  }
  return s;
}

}  // namespace dem2d
