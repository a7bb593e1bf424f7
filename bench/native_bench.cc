// Solver time of the native formulations (no output writing): the 32 s reference study through the
// coupled engine at 1 ms output, and the rigid-block kernel over a 2,000-sample record.
#include <benchmark/benchmark.h>

#include "core/scenario_loader.h"
#include "engines/engine_registry.h"

namespace slidelab {
namespace {

const Scenario& ReferenceStudy(const char* file) {
  static std::map<std::string, Scenario> cache;
  auto found = cache.find(file);
  if (found == cache.end()) {
    EngineRegistry::Global();
    found = cache.emplace(file, LoadScenario(std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/" + file)).first;
  }
  return found->second;
}

void BM_Engine(benchmark::State& state, const char* engine, const char* file) {
  const Scenario& scenario = ReferenceStudy(file);
  const Engine& solver = EngineRegistry::Global().Get(engine);
  for (auto _ : state) {
    Result result = solver.Run(scenario);
    benchmark::DoNotOptimize(result.columns.data());
  }
  state.counters["rows"] = static_cast<double>(solver.Run(scenario).rows());
}

BENCHMARK_CAPTURE(BM_Engine, coupled_free_study, "coupled", "botero_romo_free.yaml")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Engine, coupled_fixed_study, "coupled", "botero_romo_fixed.yaml")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Engine, decoupled_free_study, "decoupled", "botero_romo_free.yaml")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Engine, newmark_free_study, "newmark", "botero_romo_free.yaml")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace slidelab

BENCHMARK_MAIN();
