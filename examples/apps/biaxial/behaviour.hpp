/// @brief How the sample behaves, beside the numbers: the shape of the curve after the peak, where the
/// cracks lie, how much the material (not the box) dilates, and what the side walls still touch
/// (docs/biaxial.md, "Behaviour").
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <utility>
#include <vector>

#include "report.hpp"

namespace biaxial {

/// The curve after its peak, from the table rows.
struct CurveShape {
  std::size_t peak = 0;        ///< row of the peak deviatoric stress
  double residual_share = -1;  ///< mean deviatoric stress over 12-15 % strain / peak; -1 if the run ended before 12 %
  double largest_drop = 0;     ///< largest fall of the deviatoric stress within 1 % of strain after the peak / peak
  double drop_at_strain = 0;   ///< where that fall starts
};

inline CurveShape curve_shape(const std::vector<Row>& rows) {
  CurveShape c;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].deviatoric_stress_mpa > rows[c.peak].deviatoric_stress_mpa) c.peak = i;
  const double peak = rows.empty() ? 0 : rows[c.peak].deviatoric_stress_mpa;
  if (!(peak > 0)) return c;
  double sum = 0;
  int n = 0;
  for (const Row& r : rows)
    if (r.axial_strain >= 0.12 - 1e-9 && r.axial_strain <= 0.15 + 1e-9) sum += r.deviatoric_stress_mpa, ++n;
  if (n > 0 && rows.back().axial_strain >= 0.15 - 1e-9) c.residual_share = sum / n / peak;
  for (std::size_t i = c.peak; i < rows.size(); ++i)
    for (std::size_t j = i + 1; j < rows.size() && rows[j].axial_strain <= rows[i].axial_strain + 0.01 + 1e-9; ++j) {
      const double drop = (rows[i].deviatoric_stress_mpa - rows[j].deviatoric_stress_mpa) / peak;
      if (drop > c.largest_drop) c.largest_drop = drop, c.drop_at_strain = rows[i].axial_strain;
    }
  return c;
}

struct Point2 {
  double x = 0, y = 0;
};

template <class World>
std::vector<Point2> disk_centres(const World& w) {
  const auto& p = w.particles();
  std::vector<Point2> c(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) c[i] = {double(p.x[i]), double(p.y[i])};
  return c;
}

/// The densest straight band of `width` through `points`: its share of the points, its angle from
/// the horizontal (degrees, in [0, 180)), and the share of `reference` (e.g. the disk centres) in the
/// same band, which is what the points would have if they were spread like the reference.
struct Band {
  double share = 0, angle_deg = 0, reference_share = 0;
};

namespace detail {
/// Most points of `s` (sorted) within a window of `width`, and the window's lower end.
inline std::pair<std::size_t, double> densest_window(const std::vector<double>& s, double width) {
  std::pair<std::size_t, double> best{0, 0};
  for (std::size_t lo = 0, hi = 0; hi < s.size(); ++hi) {
    while (s[hi] - s[lo] > width) ++lo;
    if (hi - lo + 1 > best.first) best = {hi - lo + 1, s[lo]};
  }
  return best;
}
}  // namespace detail

inline Band densest_band(const std::vector<Point2>& points, const std::vector<Point2>& reference, double width) {
  Band band;
  if (points.empty() || reference.empty()) return band;
  std::vector<double> s(points.size());
  double best_low = 0;
  for (int degree = 0; degree < 180; ++degree) {
    const double a = degree * 3.14159265358979323846 / 180, nx = -std::sin(a), ny = std::cos(a);
    for (std::size_t k = 0; k < points.size(); ++k) s[k] = points[k].x * nx + points[k].y * ny;
    std::sort(s.begin(), s.end());
    const auto [count, low] = detail::densest_window(s, width);
    const double share = double(count) / double(points.size());
    if (share > band.share) band.share = share, band.angle_deg = degree, best_low = low;
  }
  const double a = band.angle_deg * 3.14159265358979323846 / 180, nx = -std::sin(a), ny = std::cos(a);
  std::size_t inside = 0;
  for (const Point2& p : reference) {
    const double d = p.x * nx + p.y * ny - best_low;
    inside += d >= 0 && d <= width;
  }
  band.reference_share = double(inside) / double(reference.size());
  return band;
}

/// The area the material occupies: cells of a square grid of side `cell` that hold a disk centre, m^2.
/// Voids wider than a cell (between blocks that slid apart, or where a wall has left the sample)
/// are not counted, unlike in the box's area.
inline double occupied_area(const std::vector<Point2>& centres, double cell) {
  std::set<std::pair<long, long>> cells;
  for (const Point2& p : centres)
    cells.insert({std::lround(std::floor(p.x / cell)), std::lround(std::floor(p.y / cell))});
  return double(cells.size()) * cell * cell;
}

}  // namespace biaxial
