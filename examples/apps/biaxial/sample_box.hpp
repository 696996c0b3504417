/// @brief The four rigid walls of the biaxial sample and what is measured on them: stresses and strains
/// (docs/biaxial.md).
#pragma once

#include <cstddef>
#include <vector>

#include "dem2d/world.hpp"

namespace biaxial {

/// Indices of the walls in the world, in the order they are added.
enum WallIndex : std::size_t { bottom = 0, top = 1, left = 2, right = 3 };

/// Adds the box [0, width] x [0, height] (m): platens at the bottom and top, side walls left and
/// right, each measuring its stress over the distance between the other two.
template <class World>
void add_box(World& world, double width, double height) {
  using T = typename World::Scalar;
  using V = dem2d::Vector2<T>;
  world.add_wall(V(T(0), T(0)), V(T(0), T(1)));
  world.add_wall(V(T(0), T(height)), V(T(0), T(-1)));
  world.add_wall(V(T(0), T(0)), V(T(1), T(0)));
  world.add_wall(V(T(width), T(0)), V(T(-1), T(0)));
  auto& w = world.walls();
  w[bottom].length_between[0] = w[top].length_between[0] = left;
  w[bottom].length_between[1] = w[top].length_between[1] = right;
  w[left].length_between[0] = w[right].length_between[0] = bottom;
  w[left].length_between[1] = w[right].length_between[1] = top;
}

/// The walls on one side of the box: the rigid side wall, or the segments it was cut into (segment_side_walls;
/// the first is the wall itself), from the bottom up.
template <class World>
std::vector<std::size_t> side(const World& world, WallIndex s) {
  std::vector<std::size_t> walls{s};
  const auto& w = world.walls();
  for (std::size_t k = right + 1; k < w.size(); ++k)
    if (w[k].normal == w[s].normal) walls.push_back(k);
  return walls;
}

/// Cuts each side wall into `n` equal segments, each spanning its share of the gap between the platens
/// (dem2d::RigidWall::segment) with the wall's servo: the first is the wall itself, the others are added at
/// its place. Each platen's stress is then measured between the two segments at its end.
template <class World>
void segment_side_walls(World& world, int n) {
  using T = typename World::Scalar;
  for (WallIndex s : {left, right}) {
    auto& w = world.walls();
    w[s].segment = true;
    w[s].share[0] = T(0), w[s].share[1] = T(1) / T(n);
    for (int k = 1; k < n; ++k) {
      const std::size_t added = world.add_wall(world.walls()[s].point, world.walls()[s].normal);
      auto& segment = world.walls()[added];
      const auto& first = world.walls()[s];
      segment.segment = true;
      segment.share[0] = T(k) / T(n), segment.share[1] = T(k + 1) / T(n);
      segment.length_between[0] = first.length_between[0], segment.length_between[1] = first.length_between[1];
      segment.servo = first.servo;
      segment.velocity = first.velocity;
    }
  }
  auto& w = world.walls();
  w[top].length_between[0] = int(side(world, left).back());
  w[top].length_between[1] = int(side(world, right).back());
}

/// The mean over one side's walls of `of(wall index)`: the wall's own with one wall a side.
template <class World, class Of>
double side_mean(const World& world, WallIndex s, Of of) {
  const std::vector<std::size_t> walls = side(world, s);
  double sum = 0;
  for (std::size_t k : walls) sum += of(k);
  return sum / double(walls.size());
}

/// A side's mean place across the box, m.
template <class World>
double side_place(const World& world, WallIndex s) {
  return side_mean(world, s, [&](std::size_t k) { return double(world.walls()[k].point.x()); });
}

/// The box as measured now.
struct BoxState {
  double width = 0, height = 0;  ///< m, between the walls; with segments, between their mean places
  double sigma_axial = 0;        ///< sigma_1: mean compressive stress of the platens, Pa
  double sigma_lateral = 0;      ///< sigma_3: mean compressive stress of the side walls, Pa
  double mean_stress() const { return 0.5 * (sigma_axial + sigma_lateral); }
  double deviatoric() const { return sigma_axial - sigma_lateral; }
};

template <class World>
BoxState measure_box(const World& world) {
  const auto& w = world.walls();
  BoxState b;
  // Equal segments: the box's area is the height times the mean distance between facing segments, and
  // sigma_3 the segments' mean (one wall a side: that wall's place and stress).
  const auto stress = [&](std::size_t k) { return double(world.wall_stress(k)); };
  b.width = side_place(world, right) - side_place(world, left);
  b.height = double(w[top].point.y() - w[bottom].point.y());
  b.sigma_axial = 0.5 * double(world.wall_stress(bottom) + world.wall_stress(top));
  b.sigma_lateral = 0.5 * (side_mean(world, left, stress) + side_mean(world, right, stress));
  return b;
}

}  // namespace biaxial
