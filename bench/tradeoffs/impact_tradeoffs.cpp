// Two-disk impacts: time step as a fraction of microcontact::critical_time_step against the error in
// the restitution coefficient and the contact time (closed forms in examples/hosts/pair/pair_scenes.hpp),
// and the wall time per impact, from the same run. Writes impact.csv and two SVG plots.
//   impact_tradeoffs [Google Benchmark flags] OUTDIR
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "median_table.hpp"
#include "output_file.hpp"
#include "pair_scenes.hpp"
#include "plot.hpp"

namespace {

constexpr double fractions[] = {0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5};
constexpr double zetas[] = {0.0, 0.1, 0.3};
constexpr int phases = 8;  // first contact at (k + 1/2) / 8 of a step: the error is the worst of them

std::string name(double zeta, double fraction) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "BM_impact/zeta:%g/fraction:%g", zeta, fraction);
  return buffer;
}

void impacts(benchmark::State& state, double zeta, double fraction) {
  stability::Impact<double> impact;
  impact.zeta = zeta;
  const double dt = fraction * impact.helper_step();
  double e_error = 0.0, tc_error = 0.0;
  long steps = 0;
  for (auto _ : state) {
    for (int k = 0; k < phases; ++k) {
      const auto r = impact.run(dt, (k + 0.5) / phases);
      benchmark::DoNotOptimize(r);
      e_error = std::max(e_error, std::abs(r.restitution / impact.restitution() - 1.0));
      tc_error = std::max(tc_error, std::abs(r.contact_time / impact.contact_time() - 1.0));
      steps = r.steps;
    }
  }
  state.SetItemsProcessed(state.iterations() * phases);
  state.counters["s_per_impact"] =
      benchmark::Counter(phases, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["e_error"] = e_error;
  state.counters["tc_error"] = tc_error;
  state.counters["steps"] = double(steps);
  state.counters["dt_over_tc"] = dt / impact.contact_time();
}

plot::Series series(const std::string& label, const std::string& colour, const std::vector<double>& x,
                    const std::vector<double>& y) {
  plot::Series s{label, colour, {}};
  for (std::size_t i = 0; i < x.size(); ++i) s.points.emplace_back(std::log10(x[i]), std::log10(std::max(y[i], 1e-12)));
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  for (double zeta : zetas)
    for (double fraction : fractions)
      benchmark::RegisterBenchmark(name(zeta, fraction).c_str(), impacts, zeta, fraction);
  std::vector<std::string> positional;
  const tradeoffs::MedianTable table = tradeoffs::run_benchmarks(argc, argv, positional);
  const std::string dir = positional.empty() ? "." : positional.back();

  std::FILE* csv = tradeoffs::open_for_writing(dir + "/impact.csv");
  std::fprintf(csv, "zeta,fraction,dt_over_tc,steps,us_per_impact,e_error,tc_error\n");
  plot::LinePlot e_plot{
      "Two-disk impact: restitution coefficient", "log10 wall time per impact (us)", "log10 relative error of e", {}};
  plot::LinePlot tc_plot{
      "Two-disk impact: contact time", "log10 wall time per impact (us)", "log10 relative error of t_c", {}};
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c"};
  int c = 0;
  for (double zeta : zetas) {
    std::vector<double> time, e_error, tc_error;
    for (double fraction : fractions) {
      if (!table.has(name(zeta, fraction))) continue;
      const auto& row = table.at(name(zeta, fraction));
      const double us = 1e6 * row.counters.at("s_per_impact");
      std::fprintf(csv, "%g,%g,%.5g,%g,%.5g,%.4e,%.4e\n", zeta, fraction, row.counters.at("dt_over_tc"),
                   row.counters.at("steps"), us, row.counters.at("e_error"), row.counters.at("tc_error"));
      time.push_back(us);
      e_error.push_back(row.counters.at("e_error"));
      tc_error.push_back(row.counters.at("tc_error"));
    }
    char label[32];
    std::snprintf(label, sizeof label, "zeta = %g", zeta);
    e_plot.series.push_back(series(label, colours[c], time, e_error));
    tc_plot.series.push_back(series(label, colours[c], time, tc_error));
    ++c;
  }
  std::fclose(csv);
  e_plot.write(dir + "/impact_restitution.svg");
  tc_plot.write(dir + "/impact_contact_time.svg");
  return 0;
}
