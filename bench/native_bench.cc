// Solver time of the native formulations (no output writing): the 32 s reference study through the
// coupled engine at 1 ms output, and the rigid-block kernel over a 2,000-sample record.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/kernels/rigid_block_kernel.h"
#include "core/io/scenario_loader.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab {
namespace {

const Scenario& ReferenceStudy(const char* file) {
  static std::map<std::string, Scenario> cache;
  auto found = cache.find(file);
  if (found == cache.end()) {
    found = cache.emplace(file, LoadScenario(std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/" + file, BuiltinScenarioSections())).first;
  }
  return found->second;
}

// channels_only: Simulation::channels_only (what calibration runs), no peaks between rows and no
// energy integrals, the state, switches and channels unchanged; set against the full run, what the
// exact peaks and the energies cost.
void BM_Engine(benchmark::State& state, const char* engine, const char* file, bool channels_only = false) {
  Scenario scenario = ReferenceStudy(file);
  scenario.simulation.channels_only = channels_only;
  const Engine& solver = EngineRegistry::Global().Get(engine);
  for (auto _ : state) {
    Result result = solver.Run(scenario);
    benchmark::DoNotOptimize(result.columns.data());
  }
  state.counters["rows"] = static_cast<double>(solver.Run(scenario).rows());
}

// The same with a progress callback, as `run` passes one on a terminal (cli/common/engine_progress.h):
// set against BM_Engine, the cost of reporting progress.
void BM_EngineWithProgress(benchmark::State& state, const char* engine, const char* file) {
  const Scenario& scenario = ReferenceStudy(file);
  const Engine& solver = EngineRegistry::Global().Get(engine);
  long reports = 0;
  for (auto _ : state) {
    Result result = solver.Run(scenario, [&reports](double, double) { ++reports; });
    benchmark::DoNotOptimize(result.columns.data());
  }
  state.counters["reports_per_run"] = static_cast<double>(reports) / static_cast<double>(state.iterations());
}

// On a shared, noisy machine the fastest repetition is the steadiest figure: with
// --benchmark_repetitions=N the aggregates include it beside the mean and median.
double Fastest(const std::vector<double>& times) { return *std::min_element(times.begin(), times.end()); }

BENCHMARK_CAPTURE(BM_Engine, coupled_free_study, "coupled", "botero_romo_free.yaml")
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Fastest);
BENCHMARK_CAPTURE(BM_EngineWithProgress, coupled_free_study, "coupled", "botero_romo_free.yaml")
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Fastest);
BENCHMARK_CAPTURE(BM_Engine, coupled_free_study_channels_only, "coupled", "botero_romo_free.yaml", true)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Fastest);
BENCHMARK_CAPTURE(BM_Engine, coupled_fixed_study, "coupled", "botero_romo_fixed.yaml")
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Fastest);
BENCHMARK_CAPTURE(BM_Engine, decoupled_free_study, "decoupled", "botero_romo_free.yaml")
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Fastest);
BENCHMARK_CAPTURE(BM_Engine, newmark_free_study, "newmark", "botero_romo_free.yaml")
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Fastest);

// Newmark's kernel over the first 2,000 samples of Loma Prieta LGP-000 (dt 0.005 s), ky = 0.1 g, two-way.
void BM_RigidBlockKernel2000(benchmark::State& state) {
  const std::string text = std::string("name: r\nbody: {kind: rigid, base: {mass: 1, size: [1, 1, 1]}}\n") +
                           "interface: {condition: free, friction: {static: 0.1}}\n"
                           "excitation: {kind: record, format: column, units: g, dt: 0.005, duration: 9.995, file: " +
                           SLIDELAB_SOURCE_DIR + "/data/records/LomaPrieta1989_LGP-000}\n";
  const Scenario s = LoadScenarioFromText(text, "bench.yaml", ".", BuiltinScenarioSections());
  const auto& acc = s.excitation.record()->acceleration;
  const RigidBlockParameters block{0.0, 0.1 * kStandardGravity, 0.1 * kStandardGravity, false};
  for (auto _ : state) {
    RigidBlockSummary summary = SlideRigidBlock(acc, 0.005, block);
    benchmark::DoNotOptimize(summary);
  }
  state.counters["samples"] = static_cast<double>(acc.size());
  state.counters["slides_mm"] = 1e3 * SlideRigidBlock(acc, 0.005, block).permanent;
}
BENCHMARK(BM_RigidBlockKernel2000)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", Fastest);

}  // namespace
}  // namespace slidelab
