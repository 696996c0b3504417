/// @brief Random non-overlapping placement of disks in a rectangle, O(N) with a grid (docs/biaxial.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace biaxial {

struct Point {
  double x = 0, y = 0;
};

/// Random sequential addition: each disk (largest first) is tried at up to `attempts` uniform
/// random positions inside [0, width] x [0, height] and kept at the first one that overlaps no
/// disk placed before. Overlap checks look only at the 3 x 3 grid cells around the candidate
/// (cell side = largest diameter), so the whole placement is O(N attempts). Works up to an area
/// fraction of about 0.5 (the jamming limit of random sequential addition is about 0.55);
/// throws if a disk finds no place.
template <class Rng>
std::vector<Point> place_disks(const std::vector<double>& radii, double width, double height, Rng& rng,
                               int attempts = 2000) {
  const int n = int(radii.size());
  if (n == 0) return {};
  const double r_max = *std::max_element(radii.begin(), radii.end());
  const double cell = 2 * r_max;
  const int nx = std::max(1, int(width / cell)), ny = std::max(1, int(height / cell));
  const double cx = width / nx, cy = height / ny;
  std::vector<int> head(std::size_t(nx) * ny, -1), next(n, -1);
  std::vector<Point> at(n);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return radii[a] > radii[b]; });
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i : order) {
    const double r = radii[i];
    if (2 * r >= width || 2 * r >= height) throw std::invalid_argument("a disk is larger than the box");
    bool placed = false;
    for (int attempt = 0; attempt < attempts && !placed; ++attempt) {
      const Point p{r + unit(rng) * (width - 2 * r), r + unit(rng) * (height - 2 * r)};
      const int ix = std::min(nx - 1, int(p.x / cx)), iy = std::min(ny - 1, int(p.y / cy));
      bool free = true;
      for (int jy = std::max(0, iy - 1); free && jy <= std::min(ny - 1, iy + 1); ++jy)
        for (int jx = std::max(0, ix - 1); free && jx <= std::min(nx - 1, ix + 1); ++jx)
          for (int k = head[std::size_t(jy) * nx + jx]; k >= 0; k = next[k]) {
            const double dx = at[k].x - p.x, dy = at[k].y - p.y, reach = radii[k] + r;
            if (dx * dx + dy * dy < reach * reach) {
              free = false;
              break;
            }
          }
      if (!free) continue;
      at[i] = p;
      const std::size_t c = std::size_t(iy) * nx + ix;
      next[i] = head[c];
      head[c] = i;
      placed = true;
    }
    if (!placed)
      throw std::runtime_error("random placement found no room for disk " + std::to_string(i) +
                               ": lower the initial area fraction");
  }
  return at;
}

}  // namespace biaxial
