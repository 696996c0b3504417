/// @brief What the paper leaves open, as the biaxial options choose it: which stiffness Table 3
/// gives, which one eta changes, how many disks, and how Eq. 12 crosses its poles (docs/biaxial.md,
/// "Conventions").
#pragma once

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "grading.hpp"
#include "microcontact/bond_strength.hpp"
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

/// Eq. 12 as printed, held at R_nb(0) across its two pole windows: the strains at which the printed
/// form departs from the cancelled one (microcontact::Eq12Strength::cancelled) by more than 10 %,
/// found by a scan at construction (about [0.0617, 0.0710] and [0.1239, 0.1243]). Elsewhere the
/// printed form, clamped as the library clamps it.
template <class T>
class HeldEq12 {
 public:
  HeldEq12() {
    constexpr double limit = 0.15, step = 1e-6;
    bool inside = false;
    for (double e = 0; e <= limit; e += step) {
      const bool off = std::abs(printed_.raw(e) / cancelled_.raw(e) - 1) > 0.1;
      if (off && !inside) windows_.push_back({e, limit});
      if (!off && inside) windows_.back().second = e;
      inside = off;
    }
  }
  T operator()(T strain) const noexcept {
    const double e = std::min(std::abs(double(strain)), 0.15);
    for (const auto& [from, to] : windows_)
      if (e >= from && e <= to) return T(printed_.raw(0));
    return printed_(T(e));
  }
  const std::vector<std::pair<double, double>>& windows() const noexcept { return windows_; }

 private:
  microcontact::Eq12Strength<T> printed_{};
  microcontact::Eq12Strength<T> cancelled_ = microcontact::Eq12Strength<T>::cancelled();
  std::vector<std::pair<double, double>> windows_;
};

}  // namespace biaxial
