// Each physics engine's bare loop beside slidelab's adapter on the same scenario (issue 18): the 4 s
// stretch of the free reference study that physics_engine_bench runs (2 s of motion with its 1 s ramps,
// 2 s of rest). BM_Adapter/<engine> is Engine::Run (plan, world, driver, channels, energies, validity,
// progress, the Result); BM_Bare/<engine> is bench/bare/<engine>_bare_loop.cc (the same world built
// with the engine's API and stepped with nothing of slidelab's in the loop). Both count the world's
// construction. ms_per_sim_s is CPU milliseconds per simulated second.
//
// The bare loop must run the adapter's model: its state at the last row's time is compared with the
// adapter's last row, and a bare loop that differs by more than kSameModelTolerance is reported as an
// error instead of a time, and the program exits 1 (the ctest physics_bare_loops_run_the_adapters_model
// runs it once).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "bare/bare_loop.h"
#include "core/base/memory_reuse.h"
#include "core/io/scenario_loader.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab {
namespace {

// m: the same model, stepped with the same operations, differs only by the rounding of the rods'
// forces summed in another order (1e-16 relative a step; measured: bullet 1.4e-11 m, ode, mujoco, dart
// and simbody under 1e-15 m); 1e-9 m is under a millionth of the stretch's sliding (5.2 mm at its end).
constexpr double kSameModelTolerance = 1e-9;

struct BareEngine {
  const char* name;
  BareLoop (*prepare)(const Scenario&);
};

// One line per engine with a bare loop (bench/bare/<engine>_bare_loop.cc).
const std::vector<BareEngine>& BareEngines() {
  static const std::vector<BareEngine> engines = {
#ifdef SLIDELAB_BARE_BULLET
      {"bullet", PrepareBulletBareLoop},
#endif
#ifdef SLIDELAB_BARE_ODE
      {"ode", PrepareOdeBareLoop},
#endif
#ifdef SLIDELAB_BARE_MUJOCO
      {"mujoco", PrepareMujocoBareLoop},
#endif
#ifdef SLIDELAB_BARE_DART
      {"dart", PrepareDartBareLoop},
#endif
#ifdef SLIDELAB_BARE_SIMBODY
      {"simbody", PrepareSimbodyBareLoop},
#endif
  };
  return engines;
}

Scenario Stretch() {
  return LoadScenario(std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/botero_romo_free.yaml", BuiltinScenarioSections(),
                      {ParseOverride("excitation.duration=2.0")});
}

void SetCost(benchmark::State& state, double simulated) {
  state.counters["ms_per_sim_s"] = benchmark::Counter(simulated * static_cast<double>(state.iterations()) * 1e-3,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BareEnd AdapterEnd(const Result& result, const Scenario& scenario) {
  const std::size_t plates = scenario.body.plates.size();
  BareEnd end;
  end.sliding = result.column("sliding_disp").back();
  end.top_plate = plates > 0 ? result.column("plate" + std::to_string(plates) + "_disp").back() : 0.0;
  return end;
}

// Set when a bare loop did not run the adapter's model: the program then exits 1 (its ctest).
bool g_model_differs = false;

// The adapter's last row by engine, kept by BM_Adapter for BM_Bare's check.
std::map<std::string, BareEnd>& AdapterEnds() {
  static std::map<std::string, BareEnd> ends;
  return ends;
}

void BM_Adapter(benchmark::State& state, const std::string& engine_name) {
  const Engine& engine = EngineRegistry::Global().Get(engine_name);
  const Scenario scenario = Stretch();
  Result result;
  for (auto _ : state) {
    result = engine.Run(scenario);
    benchmark::DoNotOptimize(result.columns.data());
  }
  AdapterEnds()[engine_name] = AdapterEnd(result, scenario);
  SetCost(state, scenario.excitation.end_time());
}

void BM_Bare(benchmark::State& state, const BareEngine& bare) {
  const Scenario scenario = Stretch();
  const BareLoop loop = bare.prepare(scenario);
  BareEnd end;
  for (auto _ : state) {
    end = loop();
    benchmark::DoNotOptimize(end);
  }
  auto& ends = AdapterEnds();
  if (!ends.count(bare.name)) ends[bare.name] = AdapterEnd(EngineRegistry::Global().Get(bare.name).Run(scenario), scenario);
  const BareEnd& adapter = ends[bare.name];
  const double differs = std::max(std::abs(end.sliding - adapter.sliding), std::abs(end.top_plate - adapter.top_plate));
  state.counters["end_sliding_m"] = end.sliding;
  state.counters["differs_from_adapter_m"] = differs;
  if (!(differs <= kSameModelTolerance)) {
    g_model_differs = true;
    state.SkipWithError(("the bare loop is not the adapter's model: its last state differs by " +
                         std::to_string(differs) + " m")
                            .c_str());
  }
  SetCost(state, scenario.excitation.end_time());
}

const bool kRegistered = [] {
  for (const BareEngine& bare : BareEngines()) {
    const std::string name = bare.name;
    benchmark::RegisterBenchmark(("BM_Adapter/" + name).c_str(), BM_Adapter, name)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Bare/" + name).c_str(), BM_Bare, bare)->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace slidelab

// bench_main.cc's, with the exit status of the same-model check.
int main(int argc, char** argv) {
  slidelab::KeepFreedMemoryForReuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return slidelab::g_model_differs ? 1 : 0;
}
