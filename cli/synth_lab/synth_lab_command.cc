// slidelab synth-lab SCENARIO --out FILE [--engine coupled] [--seed N] [--lag-ms MS] [--set k=v]
// Runs the scenario and writes what a lab's data logger would have recorded of it (docs/lab-data.md):
// FILE and its sidecar, with seeded sensor noise, offsets and the responses late.
#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli/common/commands.h"
#include "cli/common/output_name.h"
#include "core/base/error.h"
#include "core/io/scenario_loader.h"
#include "core/lab/lab_recording.h"
#include "core/lab/synthetic_recording.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab::cli {

namespace {

struct SynthLabOptions {
  std::string scenario;
  std::string out;
  std::string engine = "coupled";
  std::uint32_t seed = SyntheticLabOptions{}.seed;
  double lag_ms = 1e3 * SyntheticLabOptions{}.response_delay;
  ScenarioOptions scenario_options;
};

int SynthLab(const SynthLabOptions& options) {
  std::vector<Override> overrides;
  for (const auto& text : options.scenario_options.overrides) overrides.push_back(ParseOverride(text));
  if (std::filesystem::path(options.out).extension() != ".csv") {
    throw InputError("--out: the recording must be a .csv file, its sidecar is written beside it as .yaml (got '" +
                     options.out + "')");
  }
  // The recording's folder and its two files are checked before the run, as every verb's --out.
  const std::filesystem::path out_folder = std::filesystem::path(options.out).parent_path();
  CheckOutputFolder(out_folder.empty() ? "." : out_folder.string());
  CheckOutputTarget(options.out);
  CheckOutputTarget(SidecarPath(options.out));
  SyntheticLabOptions lab;
  lab.seed = options.seed;
  lab.response_delay = options.lag_ms * 1e-3;
  // Everything is checked before the run: the scenario, the engine, the options.
  const Scenario truth = SyntheticLabTruth(LoadScenario(options.scenario, BuiltinScenarioSections(), overrides), lab);
  const std::vector<std::string> engines = ParseEngineList(EngineRegistry::Global(), options.engine);
  if (engines.size() != 1) throw InputError("--engine: give one engine (got '" + options.engine + "')");
  const Engine& engine = EngineRegistry::Global().Get(engines.front());
  const Result run = engine.Run(truth);
  const SyntheticRecording recording = MakeSyntheticRecording(truth, run, options.engine, lab);
  const std::filesystem::path folder = std::filesystem::path(options.out).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder);
  const std::string sidecar = WriteSyntheticRecording(recording, options.out);
  std::cerr << "wrote " << options.out << " and " << sidecar << " (SYNTHETIC: " << options.engine << " model of "
            << truth.name << ", seed " << lab.seed << ", responses " << options.lag_ms << " ms late)\n";
  return kExitOk;
}

}  // namespace

void AddSynthLabCommand(CLI::App& app, Action* action) {
  auto options = std::make_shared<SynthLabOptions>();
  CLI::App* command = app.add_subcommand(
      "synth-lab", "run a scenario and write a synthetic lab recording of it (FILE.csv and its sidecar FILE.yaml): "
                   "200 Hz, seeded sensor noise, offsets, responses late (docs/lab-data.md)");
  command->add_option("scenario", options->scenario, "scenario file (YAML, docs/scenario.md)")->required();
  command->add_option("--out", options->out, "the recording to write (.csv; the sidecar goes beside it)")->required();
  command->add_option("--engine", options->engine, "the engine that makes the truth")->capture_default_str();
  command->add_option("--seed", options->seed, "seed of the sensor noise (std::mt19937)")->capture_default_str();
  command->add_option("--lag-ms", options->lag_ms, "ms by which the response channels are late (whole ms, >= 0)")
      ->capture_default_str();
  AddScenarioOptions(command, &options->scenario_options);
  command->callback([action, options] { *action = [options] { return SynthLab(*options); }; });
}

}  // namespace slidelab::cli
