/// @brief What the options imply, checked before anything is made (docs/biaxial.md, options): the
/// overlap the confinement needs, the shearing's rate, step count and steps per table row, each
/// estimated from the nominal sizes; a run that cannot give a result is refused naming its options.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "microcontact/time_step.hpp"
#include "options.hpp"

namespace biaxial {

/// Overlap the confining stress needs at a contact, sigma_c d / K_n over d (1 m thickness), beyond which
/// the disks are not the stiff grains the model is for (0.2 MPa at 6.2e8 N/m: 3.2e-4).
inline constexpr double largest_confining_overlap = 0.05;
/// Shearing steps a run may take (the default run takes about 5e5).
inline constexpr double most_shearing_steps = 1e10;
/// Shearing steps the smallest table row must span (a row every strain_end / 10).
inline constexpr double least_steps_per_row = 1;

/// Spacings of the scalar at the box's height that each platen must move in a step when the scalar is
/// float: below it the disks' positions in float cannot carry their moves and the energy does not close
/// (--quick, to 0.4 % strain: 2.1 spacings, --inertial-number 2.5e-4, a residual of 1.4e-2 of the
/// boundary work; 4.2 spacings, 5e-4: 4e-5; in double below 1e-7 at both).
inline constexpr double least_platen_spacings = 4;

/// Throws usage_error naming the options when the run they describe cannot give a result. `diameters`
/// the nominal sizes (sample_diameters), `density` the grains', kg/m^3, `height` the box's, m.
template <class Law>
void check_feasible(const Options& o, const Law& law, const std::vector<double>& diameters, double density,
                    double height) {
  using T = typename Law::Scalar;
  char text[512];
  const double kn = double(law.normal_stiffness()), sigma = o.confining * 1e6;
  const double overlap = sigma / kn;  // sigma_c d (1 m) / K_n, over d
  if (!(overlap <= largest_confining_overlap)) {
    std::snprintf(text, sizeof text,
                  "options --confining and --eta (%g MPa at K_n = %g N/m): the confinement needs overlaps of %.3g "
                  "diameters (sigma_c / K_n), beyond %g: lower --confining or raise --eta",
                  o.confining, kn, overlap, largest_confining_overlap);
    throw usage_error(text);
  }
  double d_min = diameters.front(), d_mean = 0;
  for (double d : diameters) d_min = std::min(d_min, d), d_mean += d / double(diameters.size());
  const double r = 0.5 * d_min, mass = density * 3.14159265358979323846 * r * r;
  const auto small = microcontact::Body<T>::disk(T(mass), T(r));
  const double dt = o.dt_fraction * double(microcontact::critical_time_step(small, small, law));
  const double rate = o.inertial_number / (d_mean * std::sqrt(2 * density / sigma));  // as shear() sets it
  const double steps = o.strain_end / (rate * dt);
  const bool feasible_at_stable = steps * o.dt_fraction / stable_dt_fraction <= most_shearing_steps;
  if (!(std::isfinite(steps) && steps <= most_shearing_steps) && feasible_at_stable) {
    std::snprintf(text, sizeof text,
                  "option --dt-fraction: %s makes the shearing take %.3g steps of %.3g s, beyond %g: raise "
                  "--dt-fraction (up to %g)",
                  detail::shortest(o.dt_fraction).c_str(), steps, dt, most_shearing_steps, stable_dt_fraction);
    throw usage_error(text);
  }
  if (!(std::isfinite(steps) && steps <= most_shearing_steps)) {
    std::snprintf(text, sizeof text,
                  "options --inertial-number, --strain-end and --confining (%g, %g, %g MPa): the shearing would take "
                  "%.3g steps of %.3g s at a strain rate of %.3g /s, beyond %g: raise --inertial-number",
                  o.inertial_number, o.strain_end, o.confining, steps, dt, rate, most_shearing_steps);
    throw usage_error(text);
  }
  if constexpr (std::numeric_limits<T>::digits < std::numeric_limits<double>::digits) {
    const double spacing = double(std::nextafter(T(height), T(2 * height))) - double(T(height));
    const double move = 0.5 * rate * height * dt;  // each platen's, per step (shear()'s platen speed)
    if (!(move >= least_platen_spacings * spacing) && !o.force) {
      std::snprintf(text, sizeof text,
                    "options --scalar %s and --inertial-number (%g): each platen moves %.3g m a step, %.2g "
                    "spacings of the scalar at the box's height (%.3g m), below %g: positions in this scalar "
                    "cannot carry the moves and the energy would not close; raise --inertial-number to at "
                    "least %.2g, or use --scalar double (add --force to run it anyway)",
                    to_string(o.scalar), o.inertial_number, move, move / spacing, spacing, least_platen_spacings,
                    o.inertial_number * least_platen_spacings * spacing / move * 1.01);
      throw usage_error(text);
    }
  }
  const double row = std::min(0.001, o.strain_end / 10);  // shear()'s row spacing
  if (!(row / (rate * dt) >= least_steps_per_row)) {
    std::snprintf(text, sizeof text,
                  "option --strain-end: %g is too small a strain for this run: a table row every %g of strain is "
                  "%.3g steps (a step shears %.3g at --inertial-number %g); give at least %.3g",
                  o.strain_end, row, row / (rate * dt), rate * dt, o.inertial_number,
                  10 * least_steps_per_row * rate * dt);
    throw usage_error(text);
  }
}

}  // namespace biaxial
