// One bonded contact, the simplified rolling law (Eq. 11, BondedContactd) against the full nonlinear
// law (Eq. 9, BondedNonlinearContactd) on the same rotation histories: the error of Eq. 11 in moment and
// in dissipated energy (Eq. 9 the reference), and the cost per update of each law in the same run.
// Writes rolling.csv and rolling_cyclic.svg (M against theta on the cyclic history).
//   rolling_tradeoffs [Google Benchmark flags] OUTDIR
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "median_table.hpp"
#include "output_file.hpp"
#include "plot.hpp"
#include "rolling_histories.hpp"

namespace {

constexpr int contacts = 256;  // a batch of independent contacts, each its own state

const tradeoffs::HistoryScales scales{};

/// Every contact of the batch runs the whole history, cyclically shifted by its own offset so that
/// the batch mixes elastic, softening and broken states within a step, as a host's contacts do.
template <class Law>
void batch(benchmark::State& state, const tradeoffs::History* h) {
  const Law law(scales.params);
  const int n = int(h->overlap.size());
  std::vector<microcontact::Increment<double>> path(n);
  for (int i = 0; i < n; ++i) path[i].overlap = h->overlap[i], path[i].d_rotation = h->d_rotation[i];
  std::vector<int> offset(contacts);
  for (int c = 0; c < contacts; ++c) offset[c] = int((c * 7919L) % n);
  std::vector<typename Law::State> states(contacts);
  const microcontact::StepContext<double> step{0.0, scales.rnb};
  for (auto _ : state) {
    for (auto& s : states) {
      s = {};
      Law::install_bond(s);
    }
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < contacts; ++c) {
        int k = i + offset[c];
        if (k >= n) k -= n;
        benchmark::DoNotOptimize(law.update(states[c], path[k], step));
      }
    }
    benchmark::ClobberMemory();
  }
  const double updates = double(contacts) * n;
  state.SetItemsProcessed(state.iterations() * std::int64_t(updates));
  state.counters["s_per_update"] =
      benchmark::Counter(updates, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

std::string name(const char* law, const tradeoffs::History& h) {
  return std::string("BM_rolling/") + law + "/" + h.name;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<tradeoffs::History> histories = tradeoffs::make_histories(scales);
  for (const auto& h : histories) {
    benchmark::RegisterBenchmark(name("simplified", h).c_str(), batch<microcontact::BondedContactd>, &h);
    benchmark::RegisterBenchmark(name("nonlinear", h).c_str(), batch<microcontact::BondedNonlinearContactd>, &h);
  }
  std::vector<std::string> positional;
  const tradeoffs::MedianTable table = tradeoffs::run_benchmarks(argc, argv, positional);
  const std::string dir = positional.empty() ? "." : positional.back();

  std::FILE* csv = tradeoffs::open_for_writing(dir + "/rolling.csv");
  std::fprintf(csv,
               "history,ns_simplified,ns_nonlinear,cost_ratio,moment_error,dissipation_error,"
               "final_dissipation_error,final_dissipation_simplified_J,final_dissipation_nonlinear_J\n");
  for (const auto& h : histories) {
    if (!table.has(name("simplified", h)) || !table.has(name("nonlinear", h))) continue;
    const double ts = 1e9 * table.at(name("simplified", h)).counters.at("s_per_update");
    const double tn = 1e9 * table.at(name("nonlinear", h)).counters.at("s_per_update");
    const tradeoffs::LawErrors e = tradeoffs::simplified_against_nonlinear(scales, h);
    std::fprintf(csv, "%s,%.4g,%.4g,%.4g,%.4e,%.4e,%.4e,%.4e,%.4e\n", h.name.c_str(), ts, tn, tn / ts, e.moment,
                 e.dissipation, e.final_dissipation, e.final_simplified, e.final_nonlinear);
  }
  std::fclose(csv);

  // The cyclic history, M against theta, both laws (theta in units of theta_0, M in N m).
  const auto& cyclic =
      *std::find_if(histories.begin(), histories.end(), [](const auto& h) { return h.name == "cyclic_fn_constant"; });
  plot::LinePlot figure{"Cyclic rotation, F_n = 5 kN: Eq. 11 against Eq. 9", "theta / theta_0", "M (N m)", {}};
  const tradeoffs::Trace simplified = tradeoffs::trace(microcontact::BondedContactd(scales.params), cyclic, scales.rnb);
  const tradeoffs::Trace nonlinear =
      tradeoffs::trace(microcontact::BondedNonlinearContactd(scales.params), cyclic, scales.rnb);
  plot::Series s{"Eq. 11 (simplified)", "#d62728", {}}, n{"Eq. 9 (nonlinear)", "#1f77b4", {}, "6,3"};
  double theta = 0.0;
  for (std::size_t i = 0; i < cyclic.d_rotation.size(); ++i) {
    theta += cyclic.d_rotation[i];
    s.points.emplace_back(theta / scales.theta0(), simplified.moment[i]);
    n.points.emplace_back(theta / scales.theta0(), nonlinear.moment[i]);
  }
  figure.series = {s, n};
  figure.write(dir + "/rolling_cyclic.svg");
  return 0;
}
