/// @brief What the paper leaves open, as the biaxial options choose it: which stiffness Table 3
/// gives, which one eta changes, how many disks, and how Eq. 12 crosses its poles (docs/biaxial.md,
/// "Conventions"; Eq. 12's forms are microcontact's Eq12Strength, its cancelled() and HeldEq12Strength).
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "grading.hpp"
#include "options.hpp"

namespace biaxial {

struct Stiffnesses {
  double kn = 0, ks = 0;  ///< N/m, of a disk-disk contact (a disk-wall contact takes the same K_n)
};

/// Table 3's `k` (N/m) as a contact stiffness, or as a particle stiffness (PFC2D's linear model puts
/// the two particles' springs in series: K = k / 2); eta = K_n / K_s applied by holding K_s or K_n.
inline Stiffnesses contact_stiffnesses(const Options& o, double k) {
  const double contact = o.stiffness == Stiffness::particle ? 0.5 * k : k;
  if (o.eta_holds == EtaHolds::ks) return {o.eta * contact, contact};
  return {contact, contact / o.eta};
}

/// The number of disks of the grading, at the size of Fujian sand's grains (d_max = 1 mm, assumed:
/// the paper's grading curve is not in its text), that cover `area` (m^2) at `porosity`.
inline int particles_from_grading(double area, double porosity, double uniformity, double curvature) {
  const Grading g = Grading::fit(uniformity, curvature);
  std::mt19937_64 rng(1);
  const std::vector<double> d = g.sample(100000, rng);
  const double scale = 1e-3 / g.d_max;
  double mean_area = 0;
  for (const double x : d) mean_area += std::acos(-1.0) * 0.25 * x * x * scale * scale / double(d.size());
  return int(std::lround(area * (1 - porosity) / mean_area));
}

}  // namespace biaxial
