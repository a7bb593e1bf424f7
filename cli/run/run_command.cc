// slidelab run SCENARIO... [--engines a,b] [--out DIR] [--name NAME] [--set k=v] [--unset k] [--plots] [--window T0,T1]
//   [--no-progress]
#include <filesystem>
#include <iostream>

#include "cli/common/commands.h"
#include "cli/common/engine_progress.h"
#include "cli/common/engine_settings_check.h"
#include "cli/common/output_name.h"
#include "cli/common/record_readout.h"
#include "cli/common/result_plot.h"
#include "cli/common/summary_table.h"
#include "core/base/error.h"
#include "core/io/result_writer.h"
#include "core/io/scenario_loader.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab::cli {

namespace {

struct RunOptions {
  std::vector<std::string> scenarios;
  std::string engines = "coupled,decoupled,newmark";
  std::string out = "out";
  bool plots = false;
  bool progress = true;  // a line per engine on a terminal
  std::string name;  // --name: the outputs' name instead of the scenario's
  std::string window;  // --window T0,T1: the summary's peaks over this span
  ScenarioOptions scenario;
};

int Run(const RunOptions& options) {
  const std::vector<Override> overrides = ScenarioOverrides(options.scenario);
  const std::vector<std::string> engines = ParseEngineList(EngineRegistry::Global(), options.engines);
  // Load every scenario first: bad input stops the command before anything is written.
  std::vector<Scenario> loaded;
  for (const auto& path : options.scenarios) loaded.push_back(LoadScenario(path, BuiltinScenarioSections(), overrides));
  ApplyOutputName(options.name, &loaded);
  std::optional<MetricsWindow> window;
  if (!options.window.empty()) {
    window = ParseMetricsWindow(options.window, "--window");
    for (const auto& scenario : loaded) {
      CheckMetricsWindow(*window, scenario.excitation.end_time(), "--window (" + scenario.source_file + ")");
    }
  }
  CheckOutputFolder(options.out);
  std::vector<const Scenario*> checked;
  for (const auto& scenario : loaded) {
    checked.push_back(&scenario);
    for (const auto& engine_name : engines) {
      const std::string json = ResultJsonPath(options.out, scenario.name, engine_name);
      CheckOutputTarget(json);
      CheckOutputTarget(json.substr(0, json.size() - 5) + ".csv");
      if (options.plots) CheckOutputTarget(json.substr(0, json.size() - 5) + ".png");
    }
  }
  CheckEngineSettings(checked, engines);
  for (const auto& scenario : loaded) {
    const std::string readout = RecordReadout(scenario);
    if (!readout.empty()) std::cerr << scenario.name << ": " << readout << "\n";
  }
  // Shared with the engines' Results, so running several engines copies no scenario.
  std::vector<std::shared_ptr<const Scenario>> scenarios;
  for (auto& scenario : loaded) scenarios.push_back(std::make_shared<const Scenario>(std::move(scenario)));
  auto& registry = EngineRegistry::Global();

  int exit_code = kExitOk;
  std::vector<RunSummary> runs;
  for (const auto& shared_scenario : scenarios) {
    const Scenario& scenario = *shared_scenario;
    for (const auto& engine_name : engines) {
      try {
        const Engine& engine = registry.Get(engine_name);
        const Result result = RunWithProgress(engine, shared_scenario, options.progress);
        const Summary summary = Summarize(result, window);
        WarnIfReplacingOtherScenario(ResultJsonPath(options.out, scenario.name, engine_name), scenario);
        const WrittenFiles files = WriteResult(result, summary, options.out);
        std::cerr << "wrote " << files.csv << " and " << files.json << " (" << result.rows() << " rows, "
                  << result.wall_time_s << " s)\n";
        if (options.plots) {
          const std::string png = (std::filesystem::path(options.out) / (scenario.name + "." + engine_name + ".png")).string();
          PlotResult(result, png);
          std::cerr << "wrote " << png << "\n";
        }
        runs.push_back({scenario.name, engine_name, summary, scenario.body.node_count()});
      } catch (const UnsupportedError& error) {
        // Skipped with its reason, never replaced by another engine; the others still run.
        std::cerr << "slidelab: skipped: " << error.what() << "\n";
        exit_code = std::max(exit_code, static_cast<int>(kExitUnsupported));
      } catch (const RunError& error) {
        std::cerr << "slidelab: run failed: " << error.what() << "\n";
        exit_code = kExitRunFailed;
      } catch (const OutputError& error) {
        // Nothing of this run was left half written (WriteResult); the other runs still write theirs.
        std::cerr << "slidelab: write failed: " << error.what() << "\n";
        exit_code = kExitRunFailed;
      }
    }
  }
  PrintSummaryTable(runs, std::cout);
  return exit_code;
}

}  // namespace

void AddRunCommand(CLI::App& app, Action* action) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand("run", "run scenarios through engines; write DIR/<name>.<engine>.csv and .json");
  command->add_option("scenario", options->scenarios, "scenario file(s) (YAML, docs/scenario.md)")->required();
  command->add_option("--engines", options->engines, "comma-separated engines (slidelab engines lists them)")
      ->capture_default_str();
  command->add_option("--out", options->out, "output folder")->capture_default_str();
  AddPlotsFlags(command, &options->plots, "also write DIR/<name>.<engine>.png (sliding and accelerations)");
  AddProgressFlag(command, &options->progress);
  command->add_option("--window", options->window,
                      "T0,T1 (s): the summary's peaks, peak |sliding| and sliding peak-to-peak over this span only "
                      "(e.g. the steady part of a sine); default the whole run");
  AddOutputNameOption(command, &options->name);
  AddScenarioOptions(command, &options->scenario);
  command->callback([action, options] { *action = [options] { return Run(*options); }; });
}

}  // namespace slidelab::cli
