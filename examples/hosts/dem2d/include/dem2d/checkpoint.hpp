/// @brief A World's state to and from a binary archive, for a continuation bit for bit identical to a
/// run that was never stopped (docs/integrator.md).
#pragma once

#include <cstdint>
#include <string>

#include "dem2d/archive.hpp"
#include "dem2d/contact_list.hpp"
#include "dem2d/particles.hpp"
#include "dem2d/wall.hpp"
#include "dem2d/world.hpp"

namespace dem2d {

// The members of the scene's types that are not trivially copyable, in a fixed order; the same
// function writes and reads (Archive is ArchiveWriter or ArchiveReader).
template <class A, class T>
void fields(A& a, Eigen::Matrix<T, 2, 1>& v) {
  a(v.x())(v.y());
}
template <class A, class T>
void fields(A& a, Settings<T>& s) {
  a(s.thickness)(s.time_step)(s.safety)(s.local_damping)(s.gravity)(s.skin);
}
template <class A, class T>
void fields(A& a, RigidWall<T>& w) {
  a(w.point)(w.normal)(w.velocity)(w.servo)(w.length)(w.length_between)(w.segment)(w.share);
  a(w.force)(w.spring_force)(w.contacts)(w.work);
}
template <class A, class T>
void fields(A& a, Particles<T>& p) {
  a(p.x)(p.y)(p.vx)(p.vy)(p.spin)(p.radius)(p.density)(p.mass)(p.inertia)(p.fx)(p.fy)(p.torque);
}
template <class A, class State>
void fields(A& a, ContactList<State>& c) {
  a(c.contacts());
}

/// The sizes a checkpoint depends on: another scalar, law or ledger cannot read it.
struct WorldLayout {
  std::uint64_t scalar = 0, pair_state = 0, wall_state = 0, ledger = 0;
};

template <class World>
WorldLayout layout_of() {
  return {sizeof(typename World::Scalar), sizeof(typename World::PairState), sizeof(typename World::WallState),
          sizeof(typename World::LedgerType)};
}

/// Appends everything World::step() reads to `a`. The laws are not saved: the world to load
/// into must be made with the same ones.
template <class World>
void save_world(ArchiveWriter& a, const World& world) {
  a(layout_of<World>());
  world.checkpoint(a);
}

/// Replaces `world`'s state by the one save_world wrote, then checks it is consistent (sizes and
/// indices); throws checkpoint_error naming the file otherwise.
template <class World>
void load_world(ArchiveReader& a, World& world) {
  WorldLayout recorded, here = layout_of<World>();
  a(recorded);
  a.expect(recorded.scalar, here.scalar, "sizeof the scalar");
  a.expect(recorded.pair_state, here.pair_state, "sizeof the pair contact state");
  a.expect(recorded.wall_state, here.wall_state, "sizeof the wall contact state");
  a.expect(recorded.ledger, here.ledger, "sizeof the energy ledger");
  world.checkpoint(a);
  const std::string problem = world.inconsistency();
  if (!problem.empty()) a.fail("inconsistent state: " + problem);
}

}  // namespace dem2d
