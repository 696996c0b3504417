/// @brief The assumed grading of Fujian standard sand, fitted to C_u and C_c, and its sampling (docs/biaxial.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

namespace biaxial {

/// A grading curve by mass (area in 2D): the fraction finer than d is
///   P(d) = (d^q - d_min^q) / (d_max^q - d_min^q),   d_min <= d <= d_max,
/// a truncated power law (mass density proportional to d^(q-1)). Two shape numbers, q and
/// d_max / d_min, are fixed by the two that the paper gives: C_u = d60/d10 and
/// C_c = d30^2 / (d10 d60). A log-uniform or lognormal curve cannot give C_c > 1 with
/// C_u = 1.543, this family can. The paper's Fig. 10 is not in its text: this is an assumption.
struct Grading {
  double d_min = 0;  ///< m
  double d_max = 0;  ///< m
  double q = 1;      ///< exponent of the mass-passing curve

  /// Diameter at which the fraction `passing` (0..1) of the mass is finer.
  double diameter_at(double passing) const {
    const double a = std::pow(d_min, q), b = std::pow(d_max, q);
    return std::pow(a + passing * (b - a), 1 / q);
  }

  /// The shape (q, d_max/d_min) fitted to C_u and C_c, with d_min = 1 (scale it afterwards).
  /// With u = d_min^q / (d_max^q - d_min^q): d_x is proportional to (u + x)^(1/q), so
  /// ln C_c / ln C_u = ln((u+.3)^2 / ((u+.1)(u+.6))) / ln((u+.6)/(u+.1)) fixes u (bisection),
  /// and then q = ln((u+.6)/(u+.1)) / ln C_u.
  static Grading fit(double uniformity, double curvature) {
    if (!(uniformity > 1)) throw std::invalid_argument("C_u must be > 1");
    if (!(curvature >= 1 && curvature < std::sqrt(uniformity)))
      throw std::invalid_argument("C_c must be in [1, sqrt(C_u)) for this grading family");
    const double target = std::log(curvature) / std::log(uniformity);
    const auto ratio = [](double u) {
      return std::log((u + .3) * (u + .3) / ((u + .1) * (u + .6))) / std::log((u + .6) / (u + .1));
    };
    double lo = 1e-12, hi = 0.3;  // ratio falls from ln 1.5 / ln 6 at u = 0 to 0 at u = 0.3
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (ratio(mid) > target ? lo : hi) = mid;
    }
    const double u = 0.5 * (lo + hi);
    Grading g;
    g.q = std::log((u + .6) / (u + .1)) / std::log(uniformity);
    g.d_min = 1;
    g.d_max = std::pow((1 + u) / u, 1 / g.q);
    return g;
  }

  /// Diameters of n disks drawn from this curve by number: the number density is the mass
  /// density over the disk area, d^(q-3). Stratified (one draw per 1/n quantile, jittered)
  /// so that a finite sample reproduces the curve closely; shuffled with `rng`.
  template <class Rng>
  std::vector<double> sample(int n, Rng& rng) const {
    const double p = q - 2;  // number CDF: (d^p - d_min^p) / (d_max^p - d_min^p), or logs for p = 0
    const bool logarithmic = std::abs(p) < 1e-9;
    const double a = logarithmic ? std::log(d_min) : std::pow(d_min, p);
    const double b = logarithmic ? std::log(d_max) : std::pow(d_max, p);
    std::uniform_real_distribution<double> jitter(0.0, 1.0);
    std::vector<double> d(n);
    for (int i = 0; i < n; ++i) {
      const double f = (i + jitter(rng)) / n;
      const double x = a + f * (b - a);
      d[i] = logarithmic ? std::exp(x) : std::pow(x, 1 / p);
    }
    std::shuffle(d.begin(), d.end(), rng);
    return d;
  }
};

/// d_x of a set of disks by mass (area): the diameter below which the fraction x of the total
/// disk area lies, linear between sorted disks (each disk's area centred on its diameter).
inline double passing_diameter(std::vector<double> diameters, double fraction) {
  if (diameters.empty()) throw std::invalid_argument("no disks");
  std::sort(diameters.begin(), diameters.end());
  double total = 0;
  for (double d : diameters) total += d * d;
  double below = 0;
  double previous_mid = 0, previous_d = diameters.front();
  for (double d : diameters) {
    const double mid = (below + 0.5 * d * d) / total;
    if (mid >= fraction) {
      if (mid == previous_mid) return d;
      return previous_d + (d - previous_d) * (fraction - previous_mid) / (mid - previous_mid);
    }
    below += d * d;
    previous_mid = mid;
    previous_d = d;
  }
  return diameters.back();
}

/// C_u = d60 / d10 and C_c = d30^2 / (d10 d60) of a set of disks, by mass.
struct GradingCoefficients {
  double uniformity;
  double curvature;
};

inline GradingCoefficients grading_coefficients(const std::vector<double>& diameters) {
  const double d10 = passing_diameter(diameters, 0.1);
  const double d30 = passing_diameter(diameters, 0.3);
  const double d60 = passing_diameter(diameters, 0.6);
  return {d60 / d10, d30 * d30 / (d10 * d60)};
}

/// Scales diameters so that the disks cover `solid_fraction` of `area` (m^2).
inline void scale_to_area(std::vector<double>& diameters, double area, double solid_fraction) {
  const double pi = std::acos(-1.0);
  double covered = 0;
  for (double d : diameters) covered += pi * d * d / 4;
  const double s = std::sqrt(solid_fraction * area / covered);
  for (double& d : diameters) d *= s;
}

}  // namespace biaxial
