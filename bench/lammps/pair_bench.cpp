// The force loop on the side-by-side packing, one core (docs/performance.md, "Side by side with LAMMPS"):
//   lammps_pair_bench DATA [--steps=N] [Google Benchmark flags]
// Each run starts from DATA and makes N steps of the prescribed motion, as LAMMPS's `run N` does.
//   forces: the pair computation only (zeroing the sums included), to set against LAMMPS's "Pair" time;
//   step:   the same plus moving the disks, to set against LAMMPS's whole loop.
// Times are CPU times (the machine is shared): contact_time = CPU seconds per contact per step,
// particle_time = CPU seconds per disk per step.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "packing.hpp"

namespace {

using namespace microcontact;
using namespace microcontact::side_by_side;
using Law = RollingFrictionContactd;

void run(benchmark::State& state, const Packing& packing, const std::vector<Pair>& pairs, bool time_the_motion) {
  const Scene scene;
  ForceLoop<Law> loop(packing, pairs, Law(scene.law), scene.dt);
  double contacts = 0.0;
  for (auto _ : state) {
    if (!time_the_motion) state.PauseTiming();
    loop.advance();
    if (!time_the_motion) state.ResumeTiming();
    loop.compute();
    contacts += double(loop.contacts());
    benchmark::DoNotOptimize(loop.force().data());
  }
  if (loop.max_displacement() >= 0.5 * scene.skin) state.SkipWithError("the motion left the pair list");
  const auto inverse_rate = benchmark::Counter::kIsRate | benchmark::Counter::kInvert;
  state.counters["contact_time"] = benchmark::Counter(contacts, inverse_rate);
  state.counters["particle_time"] =
      benchmark::Counter(double(packing.disks.size()) * double(state.iterations()), inverse_rate);
  state.counters["contacts"] = contacts / double(state.iterations());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') {
    std::fprintf(stderr, "usage: %s DATA [--steps=N] [benchmark flags]\n", argv[0]);
    return 2;
  }
  try {
    const Packing packing = read_lammps_data(argv[1]);
    const std::vector<Pair> pairs = build_pairs(packing, Scene{}.skin);
    long steps = 1000;
    std::vector<char*> rest{argv[0]};
    for (int k = 2; k < argc; ++k) {
      if (std::strncmp(argv[k], "--steps=", 8) == 0) {
        steps = std::atol(argv[k] + 8);
      } else {
        rest.push_back(argv[k]);
      }
    }
    if (steps < 1) throw std::invalid_argument("--steps must be >= 1");
    for (bool motion : {false, true}) {
      benchmark::RegisterBenchmark(motion ? "step" : "forces",
                                   [&, motion](benchmark::State& s) { run(s, packing, pairs, motion); })
          ->Iterations(steps)
          ->Unit(benchmark::kMillisecond);
    }
    int count = int(rest.size());
    benchmark::Initialize(&count, rest.data());
    if (benchmark::ReportUnrecognizedArguments(count, rest.data())) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lammps_pair_bench: %s\n", e.what());
    return 1;
  }
}
