// Cost of one World step per disk (docs/integrator.md): a bonded hexagonal packing of N disks, each
// overlapping its six neighbours (3 contacts per disk), the paper's law (BondedContact, Table 3), four
// frictionless walls, ledger on and off, double and float. Run in Release:
//   dem2d_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "dem2d/dem2d.hpp"

namespace {

template <class World>
World hexagonal_packing(int columns, int rows) {
  using T = typename World::Scalar;
  using Law = std::decay_t<decltype(std::declval<World>().pair_law())>;
  using WallLaw = std::decay_t<decltype(std::declval<World>().wall_law())>;
  dem2d::Settings<T> s;
  World world{Law(microcontact::Parameters<T>{}), WallLaw(microcontact::Parameters<T>{}), s};
  const T r = T(2e-4), a = T(2) * r * T(1 - 1e-5), h = a * T(std::sqrt(3.0) / 2);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jiggle(-1e-3, 1e-3);
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < columns; ++col) {
      const std::size_t i = world.add_disk(r + col * a + (row % 2) * a / 2, r + row * h, r, T(2650));
      world.particles().vx[i] = T(jiggle(rng));
      world.particles().vy[i] = T(jiggle(rng));
    }
  world.add_wall({0, 0}, {0, 1});
  world.add_wall({0, T(2) * r + (rows - 1) * h}, {0, -1});
  world.add_wall({0, 0}, {1, 0});
  world.add_wall({T(2) * r + (columns - 0.5) * a, 0}, {-1, 0});
  world.set_bond_strength(T(1e4));
  world.step();
  world.install_bonds(T(1e-9));
  world.reset_energy();
  return world;
}

template <class World>
void step(benchmark::State& state) {
  const int columns = int(state.range(0)), rows = int(state.range(0)) * 3 / 2;
  World world = hexagonal_packing<World>(columns, rows);
  for (auto _ : state) world.step();
  const double disks = double(world.particles().size());
  state.counters["disks"] = disks;
  state.counters["contacts"] = double(world.pair_contacts().size());
  // Seconds of CPU time per (disk x step) x 1e9: nanoseconds per disk per step.
  state.counters["ns_per_disk_step"] = benchmark::Counter(double(state.iterations()) * disks / 1e9,
                                                          benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  const dem2d::Energy e = world.energy();
  state.counters["residual_rel"] = std::abs(e.residual()) / std::max(1e-300, e.initial);
}

template <class T>
using Paper = microcontact::BondedContact<T>;
template <class T, class L>
using World = dem2d::World<Paper<T>, dem2d::FrictionlessWall<T>, L>;

BENCHMARK_TEMPLATE(step, World<double, microcontact::NullLedger>)->Arg(64);
BENCHMARK_TEMPLATE(step, World<double, microcontact::EnergyLedger<double>>)->Arg(64);
BENCHMARK_TEMPLATE(step, World<float, microcontact::NullLedger>)->Arg(64);
BENCHMARK_TEMPLATE(step, World<float, microcontact::EnergyLedger<double>>)->Arg(64);

}  // namespace

BENCHMARK_MAIN();
