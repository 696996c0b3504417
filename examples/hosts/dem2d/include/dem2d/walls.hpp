/// @brief The walls of a scene and their motion: each step's move (a servo's speed, E_w by the trapezoid rule, the
/// position kept in double) and the surface a disk meets, a segment's ends included (docs/integrator.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "dem2d/wall.hpp"
#include "microcontact/error.hpp"
#include "microcontact/kinematics.hpp"

namespace dem2d {

/// The walls, with what their motion carries from one step to the next.
template <class T>
class Walls {
 public:
  /// Adds a wall through `point` with `normal` (normalised here) pointing into the domain; returns its index.
  std::size_t add(const Vector2<T>& point, const Vector2<T>& normal) {
    microcontact::detail::require_positive("wall normal length", normal.norm());
    RigidWall<T> w;
    w.point = point;
    w.normal = normal.normalized();
    walls_.push_back(w);
    moved_velocity_.push_back(Vector2<T>::Zero());
    previous_force_.push_back(Vector2<T>::Zero());
    exact_.push_back(w.point.template cast<double>());
    return walls_.size() - 1;
  }
  std::vector<RigidWall<T>>& all() noexcept { return walls_; }
  const std::vector<RigidWall<T>>& all() const noexcept { return walls_; }
  std::size_t size() const noexcept { return walls_.size(); }
  /// The velocity of the move that brought wall w here (what its contacts see).
  const Vector2<T>& moved_velocity(std::size_t w) const noexcept { return moved_velocity_[w]; }

  /// The length over which wall w's stress is measured, m (RigidWall::length_between or length).
  T length(std::size_t w) const {
    const RigidWall<T>& wall = walls_.at(w);
    const int a = wall.length_between[0], b = wall.length_between[1];
    if (a < 0 || b < 0) return wall.length;
    const T gap = std::abs(
        (walls_.at(std::size_t(b)).point - walls_.at(std::size_t(a)).point).dot(walls_[std::size_t(a)].normal));
    return wall.segment ? (wall.share[1] - wall.share[0]) * gap : gap;
  }

  /// Clears what the contacts add up each step (forces and contact counts).
  void start_step() noexcept {
    for (RigidWall<T>& w : walls_) {
      w.force.setZero();
      w.spring_force.setZero();
      w.contacts = 0;
    }
  }

  /// Moves every wall by its velocity, a servo's first set from its stress (`kn` the wall contacts' normal
  /// stiffness), and books E_w over the last move.
  void move(T dt, T kn, T thickness) {
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      RigidWall<T>& wall = walls_[w];
      // E_w: work of the wall on the particles over the last move, trapezoid rule like the laws.
      wall.work -= double(T(0.5) * (previous_force_[w] + wall.force).dot(moved_velocity_[w]) * dt);
      previous_force_[w] = wall.force;
      if (wall.servo.active) {
        const Servo<T>& s = wall.servo;
        const T area = length(w) * thickness;
        const T gain = s.relaxation * area / (kn * T(std::max(wall.contacts, 1)) * dt);
        const T speed =
            std::clamp(gain * (wall.spring_stress(length(w), thickness) - s.target_stress), -s.max_speed, s.max_speed);
        wall.velocity += -wall.normal * (speed + wall.velocity.dot(wall.normal));
      }
      moved_velocity_[w] = wall.velocity;
      // In double: in float a platen's move per step can be below half an ulp of its position.
      Vector2<double>& exact = exact_[w];
      if (exact.template cast<T>() != wall.point) exact = wall.point.template cast<double>();  // set by the host
      exact += wall.velocity.template cast<double>() * double(dt);
      wall.point = exact.template cast<T>();
    }
  }

  /// What a disk centred at `centre` meets of wall w, moving with the last move: the face, or for a segment
  /// (RigidWall::segment) the nearer end point where the centre does not project onto it, with the normal from
  /// it to the centre, and its back where the centre is behind it.
  microcontact::Wall<T> surface(const Vector2<T>& centre, std::size_t w) const {
    const RigidWall<T>& wall = walls_[w];
    microcontact::Wall<T> face = wall.kinematic(moved_velocity_[w]);
    if (!wall.segment) return face;
    const std::size_t a = std::size_t(wall.length_between[0]), b = std::size_t(wall.length_between[1]);
    const Vector2<T>& along = walls_[a].normal;  // the segment's tangent, from wall a towards wall b
    const T gap = (walls_[b].point - walls_[a].point).dot(along), at = (centre - walls_[a].point).dot(along);
    const int end = at < wall.share[0] * gap ? 0 : at > wall.share[1] * gap ? 1 : -1;
    if (end < 0) {
      // A line touched from either side: a disk that came behind it through the opening between two segments
      // meets its back, as it met the end on the way.
      if ((centre - wall.point).dot(wall.normal) < T(0)) face.normal = -face.normal;
      return face;
    }
    const T offset = (walls_[a].point - wall.point).dot(along) + wall.share[end] * gap;
    microcontact::Wall<T> tip = face;
    tip.point = wall.point + along * offset;
    const Vector2<T> d = centre - tip.point;
    if (d.norm() > T(0)) tip.normal = d.normalized();
    // The end moves with the wall across and with its share of the gap along.
    const T gap_rate = (moved_velocity_[b] - moved_velocity_[a]).dot(along);
    tip.velocity += along * (moved_velocity_[a].dot(along) + wall.share[end] * gap_rate - face.velocity.dot(along));
    return tip;
  }

  /// What is wrong with the walls (array sizes, the walls they name), or "".
  std::string inconsistency() const {
    const std::size_t n = walls_.size();
    if (moved_velocity_.size() != n || previous_force_.size() != n || exact_.size() != n)
      return "a wall array is not of the walls' size";
    for (const RigidWall<T>& w : walls_)
      for (const int k : w.length_between)
        if (k < -1 || k >= long(n)) return "a wall's length_between names no wall";
    for (const RigidWall<T>& w : walls_)
      if (w.segment && (w.length_between[0] < 0 || w.length_between[1] < 0 || !(w.share[0] < w.share[1])))
        return "a segment's length_between names no two walls or its share is empty";
    return "";
  }

  /// Hands the members to a checkpoint's archive, in a fixed order (World::checkpoint).
  template <class Self, class Archive>
  static void members(Self& s, Archive& a) {
    a(s.walls_)(s.moved_velocity_)(s.previous_force_)(s.exact_);
  }

 private:
  std::vector<RigidWall<T>> walls_;
  std::vector<Vector2<T>> moved_velocity_;  ///< per wall: the velocity of the move that brought it here
  std::vector<Vector2<T>> previous_force_;  ///< per wall: the force of the step before (trapezoid for E_w)
  std::vector<Vector2<double>> exact_;      ///< per wall: its position in double; `point` is it rounded to T
};

}  // namespace dem2d
