/// @brief The neighbour lists' upkeep: which disk-disk and disk-wall pairs may touch within a skin, and when the
/// lists are rebuilt (a disk or a wall has moved too far since the last rebuild; docs/integrator.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "dem2d/cell_list.hpp"
#include "dem2d/contact_list.hpp"
#include "dem2d/particles.hpp"
#include "dem2d/wall.hpp"

namespace dem2d {

/// The skin and the positions at the last rebuild, against which the motion since is measured.
template <class T>
class Neighbours {
 public:
  /// Rebuilds the lists at the next step (disks added, resized, removed or moved by hand; walls added).
  void refresh() noexcept { dirty_ = true; }
  bool refreshed() const noexcept { return dirty_; }
  /// Whether the lists must be rebuilt now: refreshed, or a disk has moved half the skin since the last
  /// rebuild, or a disk and a wall together a whole skin.
  bool due(const std::vector<RigidWall<T>>& walls) {
    if (!dirty_) {
      T wall_shift = T(0);
      for (std::size_t w = 0; w < walls.size(); ++w)
        wall_shift = std::max(wall_shift, std::abs((walls[w].point - wall_point0_[w]).dot(walls[w].normal)));
      dirty_ = T(2) * max_shift_ > skin_ || max_shift_ + wall_shift > skin_;
    }
    return dirty_;
  }
  /// Merges the candidates within the skin (`skin`, or half the smallest radius when 0) into the contact lists,
  /// which keep a pair's state while it stays a candidate, and a bonded one's (`pair_bonded`, `wall_bonded`) always.
  template <class PairState, class WallState, class PairBonded, class WallBonded>
  void rebuild(const Particles<T>& p, const std::vector<RigidWall<T>>& walls, T skin, ContactList<PairState>& pairs,
               ContactList<WallState>& wall_contacts, PairBonded pair_bonded, WallBonded wall_bonded) {
    const std::size_t n = p.size();
    if (n > 0) skin_ = skin > T(0) ? skin : T(0.5) * *std::min_element(p.radius.begin(), p.radius.end());
    cells_.build(p, skin_, candidates_);
    pairs.merge(candidates_, pair_bonded);
    wall_candidates_.clear();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t w = 0; w < walls.size(); ++w) {
        const T gap = (Vector2<T>(p.x[i], p.y[i]) - walls[w].point).dot(walls[w].normal);
        if (gap < p.radius[i] + skin_) wall_candidates_.push_back({std::uint32_t(i), std::uint32_t(w)});
      }
    wall_contacts.merge(wall_candidates_, wall_bonded);
    x0_ = p.x;
    y0_ = p.y;
    max_shift_ = T(0);
    wall_point0_.resize(walls.size());
    for (std::size_t w = 0; w < walls.size(); ++w) wall_point0_[w] = walls[w].point;
    dirty_ = false;
    ++rebuilds_;
  }
  /// The positions at the last rebuild (the leapfrog measures each disk's shift from them).
  const std::vector<T>& x0() const noexcept { return x0_; }
  const std::vector<T>& y0() const noexcept { return y0_; }
  /// The largest shift of a disk since the last rebuild, after a step, m.
  void moved(T max_shift) noexcept { max_shift_ = max_shift; }
  std::uint64_t rebuilds() const noexcept { return rebuilds_; }

  /// What is wrong with the positions kept for `disks` and `walls`, or "".
  std::string inconsistency(std::size_t disks, std::size_t walls) const {
    if (!dirty_ && (x0_.size() != disks || y0_.size() != disks)) return "a disk array is not of the disks' size";
    if (!dirty_ && wall_point0_.size() != walls) return "a wall array is not of the walls' size";
    return "";
  }

  /// Hands the members to a checkpoint's archive, in a fixed order (World::checkpoint); the cell list and the
  /// candidates are scratch, refilled before they are read.
  template <class Self, class Archive>
  static void members(Self& s, Archive& a) {
    a(s.x0_)(s.y0_)(s.max_shift_)(s.wall_point0_)(s.skin_)(s.dirty_)(s.rebuilds_);
  }

 private:
  CellList<T> cells_;
  std::vector<Pair> candidates_, wall_candidates_;
  std::vector<T> x0_, y0_;               ///< positions at the last rebuild
  T max_shift_ = T(0);                   ///< largest displacement of a disk since then, m
  std::vector<Vector2<T>> wall_point0_;  ///< wall positions at the last rebuild
  T skin_ = T(0);
  bool dirty_ = true;
  std::uint64_t rebuilds_ = 0;
};

}  // namespace dem2d
