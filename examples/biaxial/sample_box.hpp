/// @brief The four rigid walls of the biaxial sample and what is measured on them: stresses and strains
/// (docs/biaxial.md).
#pragma once

#include <cstddef>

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

/// The box as measured now.
struct BoxState {
  double width = 0, height = 0;  ///< m, between the walls
  double sigma_axial = 0;        ///< sigma_1: mean compressive stress of the platens, Pa
  double sigma_lateral = 0;      ///< sigma_3: mean compressive stress of the side walls, Pa
  double mean_stress() const { return 0.5 * (sigma_axial + sigma_lateral); }
  double deviatoric() const { return sigma_axial - sigma_lateral; }
};

template <class World>
BoxState measure_box(const World& world) {
  const auto& w = world.walls();
  BoxState b;
  b.width = double(w[right].point.x() - w[left].point.x());
  b.height = double(w[top].point.y() - w[bottom].point.y());
  b.sigma_axial = 0.5 * double(world.wall_stress(bottom) + world.wall_stress(top));
  b.sigma_lateral = 0.5 * double(world.wall_stress(left) + world.wall_stress(right));
  return b;
}

}  // namespace biaxial
