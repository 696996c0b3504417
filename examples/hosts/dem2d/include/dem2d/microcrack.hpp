/// @brief A broken bond, where and when, for plots (docs/integrator.md).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "microcontact/failure.hpp"

namespace dem2d {

/// One microcrack: the contact point of the bond at its break, the failure mode and the step, and
/// the bond's two bodies, so that a picture can place the crack where they are now.
template <class T>
struct Microcrack {
  T x = T(0), y = T(0);  ///< m, at the break
  microcontact::Failure mode = microcontact::Failure::none;
  std::uint64_t step = 0;
  std::uint32_t i = 0;  ///< the disk of the bond
  std::uint32_t j = 0;  ///< the other disk, or the wall's index when `wall`
  bool wall = false;
  bool tracked = true;  ///< false once remove_particles removed one of its disks: only x, y remain
};

/// The bond breaks of a run: a count by microcontact::Failure, and each one's microcrack.
template <class T>
class CrackLog {
 public:
  void record(microcontact::Failure mode, T x, T y, std::uint64_t step, std::size_t i, std::size_t j, bool wall) {
    ++failures_[std::size_t(mode)];
    cracks_.push_back({x, y, mode, step, std::uint32_t(i), std::uint32_t(j), wall, true});
  }
  /// Room for `more` cracks beyond those so far (bonds installed: no allocation when they break).
  void reserve(std::size_t more) { cracks_.reserve(cracks_.size() + more); }
  const std::array<std::uint64_t, microcontact::failure_mode_count>& failures() const noexcept { return failures_; }
  const std::vector<Microcrack<T>>& cracks() const noexcept { return cracks_; }
  /// After disks were removed: `index[k]` is disk k's new index, or < 0 if it is gone (its cracks stay, untracked).
  void renumber(const std::vector<long>& index) {
    for (Microcrack<T>& c : cracks_) {
      const long i = index[c.i], j = c.wall ? long(c.j) : index[c.j];
      c.tracked = c.tracked && i >= 0 && j >= 0;
      if (c.tracked) c.i = std::uint32_t(i), c.j = std::uint32_t(j);
    }
  }
  /// What is wrong with the cracks of `disks` disks and `walls` walls, or "".
  std::string inconsistency(std::size_t disks, std::size_t walls) const {
    for (const Microcrack<T>& c : cracks_)
      if (c.tracked && (c.i >= disks || c.j >= (c.wall ? walls : disks))) return "a microcrack names no disk or wall";
    return "";
  }

  /// Hands the members to a checkpoint's archive, in a fixed order (World::checkpoint).
  template <class Self, class Archive>
  static void members(Self& s, Archive& a) {
    a(s.failures_)(s.cracks_);
  }

 private:
  std::array<std::uint64_t, microcontact::failure_mode_count> failures_{};
  std::vector<Microcrack<T>> cracks_;
};

}  // namespace dem2d
