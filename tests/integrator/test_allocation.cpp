#include <atomic>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "packing.hpp"

// Counts every allocation of the test program, to check that the time loop makes none.
namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

TEST_CASE("The time loop allocates nothing once its buffers have grown", "[performance]") {
  using Law = microcontact::BondedContactd;
  dem2d::World<Law, dem2d::FrictionlessWall<double>, microcontact::EnergyLedger<double>> world{
      Law(microcontact::Parameters<double>{}), dem2d::FrictionlessWall<double>(microcontact::Parameters<double>{})};
  packing::fill(world, 8, 3);
  world.set_bond_strength(1e4);
  world.walls()[packing::top].velocity = {0, -0.2};
  world.walls()[packing::right].velocity = {-0.2, 0};
  world.run(20000);  // warm-up: the lists grow while the packing closes
  world.install_bonds();
  world.run(5000);
  const long before = allocations.load();
  const auto rebuilds = world.rebuilds();
  world.run(5000);
  const long after = allocations.load();
  CAPTURE(world.rebuilds() - rebuilds, world.pair_contacts().size());
  CHECK(world.rebuilds() > rebuilds);  // rebuilds happened in the counted steps
  CHECK(after == before);
}
