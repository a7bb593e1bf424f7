// The calibration's cost (issue 14, docs/lab-data.md): mu_s, mu_k and the damping ratio of the study's
// body fitted with the coupled engine to one synthetic 20 s free recording at 200 Hz (the lag
// estimated and fitted, the global stage, the LM polish, the profiles and the verdict), starting 20 %
// above the truth. The target: under 10 s on this 2-core machine (README, "Speed"): 9.6 s at a load
// average of 6.4-6.7 on 2026-12-23, 1,801 model runs (18.1 s and 2,154 runs at load 5 before the
// channels-only model runs and the profiles' earlier stop; 34 s at load 9-10). Wall time (the stages
// run on every core); the counters give the model runs by stage:
//   build/bench/calibration_bench --benchmark_filter=Calibrate
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/validate/validate_calibration.h"
#include "core/io/scenario_loader.h"
#include "core/lab/lab_processing.h"
#include "core/lab/lab_recording.h"
#include "core/lab/synthetic_recording.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;

void BM_CalibrateThreeParametersOnTwentySeconds(benchmark::State& state) {
  const std::string file = std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/botero_romo_free.yaml";
  const std::vector<Override> motion = {{"excitation.duration", "19"}, {"excitation.tail", "1"}};
  std::vector<Override> truth = motion;
  truth.push_back({"interface.friction.static", "0.36"});
  truth.push_back({"interface.friction.kinetic", "0.30"});
  truth.push_back({"body.damping.ratio", "0.03"});
  const SyntheticLabOptions options;
  const Scenario sampled = SyntheticLabTruth(LoadScenario(file, BuiltinScenarioSections(), truth), options);
  const Result run = EngineRegistry::Global().Get("coupled").Run(sampled);
  const fs::path dir = fs::temp_directory_path() / "slidelab_calibration_bench";
  fs::create_directories(dir);
  const std::string csv = (dir / "free_20s.csv").string();
  WriteSyntheticRecording(MakeSyntheticRecording(sampled, run, "coupled", options), csv);

  std::vector<Override> start = motion;
  start.push_back({"interface.friction.static", "0.432"});
  start.push_back({"interface.friction.kinetic", "0.36"});
  start.push_back({"body.damping.ratio", "0.036"});
  const std::vector<Scenario> scenarios = {LoadScenario(file, BuiltinScenarioSections(), start)};
  const LabRecording recording = ReadLabRecording(csv);
  const std::vector<ProcessedRecording> processed = {ProcessRecording(recording, ProcessingOptions{})};
  cli::CalibrationRequest request;
  request.parameters = "interface.friction.static,interface.friction.kinetic,body.damping.ratio";
  std::string verdict;
  int evaluations = 0, design = 0, polish = 0, analysis = 0;
  for (auto _ : state) {
    const cli::CalibrationOutput out = cli::RunCalibration(cli::PrepareCalibration(request, {file}, start, scenarios, processed));
    verdict = out.verdict;
    evaluations = out.json["evaluations"].get<int>();
    design = out.json["evaluations_by_stage"]["global_stage"].get<int>();
    polish = out.json["evaluations_by_stage"]["polish"].get<int>();
    analysis = out.json["evaluations_by_stage"]["analysis"].get<int>();
  }
  state.counters["model_runs"] = evaluations;
  state.counters["global_stage"] = design;
  state.counters["polish"] = polish;
  state.counters["analysis"] = analysis;
  state.SetLabel(verdict);
}
BENCHMARK(BM_CalibrateThreeParametersOnTwentySeconds)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->UseRealTime();

}  // namespace
}  // namespace slidelab
