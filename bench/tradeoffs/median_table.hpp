/// @brief Collects the medians of a Google Benchmark run (time and counters) for the CSV tables and
/// plots of the run-time-against-error sweeps (docs/performance.md, "Run time against error").
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace tradeoffs {

/// Prints as the console reporter does and keeps every "median" aggregate by benchmark name.
class MedianTable : public benchmark::ConsoleReporter {
 public:
  struct Row {
    double real_time = 0.0;  ///< per iteration, in the benchmark's time unit
    std::map<std::string, double> counters;
  };

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Aggregate || run.aggregate_name != "median") continue;
      Row row;
      row.real_time = run.GetAdjustedRealTime();
      for (const auto& [name, counter] : run.counters) row.counters[name] = counter.value;
      rows_[run.run_name.function_name + (run.run_name.args.empty() ? "" : "/" + run.run_name.args)] = row;
    }
  }

  /// The median row of a benchmark, by its name without the repetition suffix.
  const Row& at(const std::string& name) const {
    const auto it = rows_.find(name);
    if (it == rows_.end()) throw std::runtime_error("no median for benchmark " + name + " (run with repetitions)");
    return it->second;
  }
  bool has(const std::string& name) const { return rows_.count(name) != 0; }

 private:
  std::map<std::string, Row> rows_;
};

/// Runs the registered benchmarks with at least `repetitions` repetitions (medians need them)
/// and returns the medians. argv[1..] are Google Benchmark's flags; the last non-flag argument,
/// if any, is left in `positional`.
inline MedianTable run_benchmarks(int argc, char** argv, std::vector<std::string>& positional) {
  std::vector<char*> args(argv, argv + argc);
  std::string repetitions = "--benchmark_repetitions=5";
  bool has_repetitions = false;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]).rfind("--benchmark_repetitions", 0) == 0) has_repetitions = true;
  if (!has_repetitions) args.insert(args.begin() + 1, repetitions.data());
  int count = int(args.size());
  benchmark::Initialize(&count, args.data());
  for (int i = 1; i < count; ++i) positional.emplace_back(args[i]);
  MedianTable table;
  benchmark::RunSpecifiedBenchmarks(&table);
  benchmark::Shutdown();
  return table;
}

}  // namespace tradeoffs
