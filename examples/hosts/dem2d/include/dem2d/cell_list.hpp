/// @brief Neighbour search: a cell list, O(N) per rebuild, giving candidate pairs within a skin (docs/integrator.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dem2d/particles.hpp"

namespace dem2d {

/// A candidate pair i < j.
struct Pair {
  std::uint32_t i, j;
};

/// Bins the disks into square cells of side 2 r_max + skin, then lists every pair i < j whose gap
/// r_i + r_j - |x_j - x_i| > -skin, sorted by (i, j). Buffers are kept between rebuilds (no
/// allocation once they have grown to size).
template <class T>
class CellList {
 public:
  void build(const Particles<T>& p, T skin, std::vector<Pair>& out) {
    out.clear();
    const std::size_t n = p.size();
    if (n == 0) return;
    T x0 = p.x[0], x1 = p.x[0], y0 = p.y[0], y1 = p.y[0], r_max = T(0);
    for (std::size_t i = 0; i < n; ++i) {
      x0 = std::min(x0, p.x[i]);
      x1 = std::max(x1, p.x[i]);
      y0 = std::min(y0, p.y[i]);
      y1 = std::max(y1, p.y[i]);
      r_max = std::max(r_max, p.radius[i]);
    }
    T cell = T(2) * r_max + skin;
    // Never more cells than about 4 per disk, whatever the spread (a disk thrown far away).
    const T area = (x1 - x0 + cell) * (y1 - y0 + cell);
    cell = std::max(cell, std::sqrt(area / T(4 * n + 4)));
    const auto nx = std::size_t((x1 - x0) / cell) + 1, ny = std::size_t((y1 - y0) / cell) + 1;
    cell_x_.resize(n);
    cell_y_.resize(n);
    start_.assign(nx * ny + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      cell_x_[i] = std::uint32_t(std::min(nx - 1, std::size_t((p.x[i] - x0) / cell)));
      cell_y_[i] = std::uint32_t(std::min(ny - 1, std::size_t((p.y[i] - y0) / cell)));
      ++start_[cell_y_[i] * nx + cell_x_[i] + 1];
    }
    for (std::size_t c = 0; c < nx * ny; ++c) start_[c + 1] += start_[c];
    fill_.assign(start_.begin(), start_.end() - 1);
    items_.resize(n);
    for (std::size_t i = 0; i < n; ++i) items_[fill_[cell_y_[i] * nx + cell_x_[i]]++] = std::uint32_t(i);

    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t first = out.size();
      const std::size_t cx = cell_x_[i], cy = cell_y_[i];
      for (std::size_t yy = cy > 0 ? cy - 1 : 0; yy <= std::min(ny - 1, cy + 1); ++yy)
        for (std::size_t xx = cx > 0 ? cx - 1 : 0; xx <= std::min(nx - 1, cx + 1); ++xx)
          for (std::size_t k = start_[yy * nx + xx]; k < start_[yy * nx + xx + 1]; ++k) {
            const std::uint32_t j = items_[k];
            if (j <= i) continue;
            const T dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], reach = p.radius[i] + p.radius[j] + skin;
            if (dx * dx + dy * dy < reach * reach) out.push_back({std::uint32_t(i), j});
          }
      std::sort(out.begin() + long(first), out.end(), [](Pair a, Pair b) { return a.j < b.j; });
    }
  }

 private:
  std::vector<std::uint32_t> cell_x_, cell_y_, items_;
  std::vector<std::size_t> start_, fill_;
};

}  // namespace dem2d
