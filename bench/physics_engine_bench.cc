// Cost per simulated second of each engine on the free reference study (issues 3 and 4: the README
// gives these beside the native engines'). Each iteration runs a 4 s stretch of the study (2 s of
// motion with its 1 s ramps, 2 s of rest); the counter sim_s_per_wall_s is simulated seconds per
// second of wall time, and the time per iteration divided by 4 is the cost per simulated second.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/scenario_loader.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab {
namespace {

Scenario FreeStudy(const std::string& setting) {
  std::vector<Override> overrides = {ParseOverride("excitation.duration=2.0")};
  if (!setting.empty()) overrides.push_back(ParseOverride(setting));
  return LoadScenario(std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/botero_romo_free.yaml", BuiltinScenarioSections(), overrides);
}

// `setting`: one engine setting (key=value) to benchmark besides the defaults, or empty.
void BM_FreeStudy(benchmark::State& state, const std::string& engine_name, const std::string& setting) {
  const auto& registry = EngineRegistry::Global();
  if (!registry.compiled(engine_name)) {
    state.SkipWithError(("engine " + engine_name + " is not compiled in").c_str());
    return;
  }
  const Engine& engine = registry.Get(engine_name);
  const Scenario scenario = FreeStudy(setting);
  const double simulated = scenario.excitation.end_time();
  for (auto _ : state) {
    Result result = engine.Run(scenario);
    benchmark::DoNotOptimize(result.columns.data());
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(simulated * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["simulated_s"] = simulated;
}

BENCHMARK_CAPTURE(BM_FreeStudy, coupled, std::string("coupled"), std::string())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeStudy, bullet, std::string("bullet"), std::string())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeStudy, ode, std::string("ode"), std::string())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeStudy, mujoco, std::string("mujoco"), std::string())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeStudy, dart, std::string("dart"), std::string())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeStudy, dart_pgs, std::string("dart"), std::string("engines.dart.lcp_solver=pgs"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeStudy, simbody, std::string("simbody"), std::string())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeStudy, simbody_realize, std::string("simbody"), std::string("engines.simbody.dynamics=realize"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeStudy, mujoco_step_5e-4, std::string("mujoco"), std::string("engines.mujoco.step=5e-4"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeStudy, ode_quickstep, std::string("ode"), std::string("engines.ode.stepper=quick"))
    ->Unit(benchmark::kMillisecond);

// Every engine of the registry on every agreement case (scenarios/agreement), side by side in one run:
// the cost column of docs/engines.md's engine table. One iteration each (a case is seconds of
// simulated motion, up to a minute of CPU for bullet on the longest record); cost_ms_per_sim_s is CPU
// milliseconds per simulated second. A case an engine refuses (CannotRun) is reported as skipped.
void BM_AgreementCase(benchmark::State& state, const std::string& engine_name, const std::string& file) {
  const Engine& engine = EngineRegistry::Global().Get(engine_name);
  const Scenario scenario = LoadScenario(file, BuiltinScenarioSections());
  if (const auto refusal = engine.CannotRun(scenario)) {
    state.SkipWithError(refusal->c_str());
    return;
  }
  const double simulated = scenario.excitation.end_time();
  for (auto _ : state) {
    Result result = engine.Run(scenario);
    benchmark::DoNotOptimize(result.columns.data());
  }
  state.counters["cost_ms_per_sim_s"] = benchmark::Counter(
      simulated * static_cast<double>(state.iterations()) * 1e-3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["simulated_s"] = simulated;
}

const bool kAgreementCasesRegistered = [] {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/agreement")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  const auto& registry = EngineRegistry::Global();
  for (const auto& file : files) {
    const std::string stem = std::filesystem::path(file).stem().string();
    for (const auto& engine : registry.names()) {
      if (!registry.compiled(engine)) continue;
      benchmark::RegisterBenchmark(("BM_AgreementCase/" + stem + "/" + engine).c_str(), BM_AgreementCase, engine, file)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }
  }
  return true;
}();

}  // namespace
}  // namespace slidelab

BENCHMARK_MAIN();
