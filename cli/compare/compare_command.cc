// slidelab compare SCENARIO [SCENARIO2] [--engines a,b] [--reference coupled] [--out DIR] [--no-plots] [--no-progress]
#include <iostream>

#include "cli/common/commands.h"
#include "cli/common/engine_settings_check.h"
#include "cli/common/output_name.h"
#include "cli/common/record_readout.h"
#include "cli/compare/compare_plots.h"
#include "cli/common/gnuplot.h"
#include "cli/compare/compare_report.h"
#include "cli/compare/compare_run.h"
#include "core/base/error.h"
#include "core/io/scenario_loader.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab::cli {

namespace {

// Every known engine: the native formulations from the fullest to the simplest (the registry lists
// them the other way round), then the physics engines in the registry's order.
std::string EveryEngine() {
  const EngineRegistry& registry = EngineRegistry::Global();
  std::vector<std::string> natives, physics;
  for (const auto& name : registry.names()) {
    (registry.Entry(name).kind == EngineKind::kNative ? natives : physics).push_back(name);
  }
  std::string list;
  for (auto name = natives.rbegin(); name != natives.rend(); ++name) list += (list.empty() ? "" : ",") + *name;
  for (const auto& name : physics) list += "," + name;
  return list;
}

struct CompareOptions {
  std::vector<std::string> scenarios;
  std::string engines = EveryEngine();
  std::string reference;  // empty: the scenario's compare.reference
  std::string out = "out";
  bool plots = true;
  bool progress = true;  // a line per engine on a terminal
  std::string name;  // --name: the outputs' name instead of the scenario's
  std::string window;  // --window T0,T1: the metrics' span instead of compare.window
  ScenarioOptions scenario;
};

// compare.tolerances.<engine>.* must name a known engine: a misspelt one would be silently unused.
void CheckToleranceEngines(const Scenario& scenario) {
  const auto section = scenario.sections.find("compare");
  if (section == scenario.sections.end()) return;
  for (const auto& entry : section->second) {
    const std::string& key = entry.first;
    if (key.rfind("tolerances.", 0) != 0) continue;
    const std::size_t start = std::string("tolerances.").size();
    const std::string engine = key.substr(start, key.find('.', start) - start);
    if (!EngineRegistry::Global().known(engine)) {
      std::string known;
      for (const auto& name : EngineRegistry::Global().names()) known += (known.empty() ? "" : ", ") + name;
      throw InputError(scenario.source_file + ": compare." + key + ": unknown engine '" + engine +
                       "' (known engines: " + known + ")");
    }
  }
}

void PrintVerdicts(const CompareRun& run, const CompareFiles& files) {
  std::cout << run.scenario.name << ": " << OverallVerdict(run) << " (reference " << run.reference << ") -> "
            << files.markdown << "\n";
  for (const auto& outcome : run.engines) {
    if (outcome.engine == run.reference) continue;
    std::cout << "  " << outcome.engine << ": ";
    if (outcome.status != EngineStatus::kRan) {
      std::cout << (outcome.status == EngineStatus::kSkipped ? "skipped: " : "run failed: ") << outcome.reason << "\n";
      continue;
    }
    int failed = 0, judged = 0;
    for (const auto& verdict : outcome.verdicts) {
      failed += verdict.state == VerdictState::kFail;
      judged += verdict.state != VerdictState::kNotJudged;
    }
    if (judged == 0) std::cout << "reported, not judged (no tolerance)\n";
    else std::cout << (failed ? "FAIL" : "pass") << " (" << judged - failed << " of " << judged << " tolerances met)\n";
    for (const auto& verdict : outcome.verdicts) {
      if (verdict.state == VerdictState::kFail) std::cout << "    FAIL " << verdict.reason << "\n";
    }
  }
}

int Compare(const CompareOptions& options) {
  const std::vector<Override> overrides = ScenarioOverrides(options.scenario);
  const std::vector<std::string> engines = ParseEngineList(EngineRegistry::Global(), options.engines);
  std::optional<MetricsWindow> window;
  if (!options.window.empty()) window = ParseMetricsWindow(options.window, "--window");
  // Load every scenario first: bad input stops the command before anything runs or is written.
  std::vector<Scenario> scenarios;
  for (const auto& path : options.scenarios) {
    scenarios.push_back(LoadScenario(path, BuiltinScenarioSections(), overrides));
    CheckToleranceEngines(scenarios.back());
    CheckCompareInput(EngineRegistry::Global(), scenarios.back(), options.reference, window);
    const std::string readout = RecordReadout(scenarios.back());
    if (!readout.empty()) std::cerr << scenarios.back().name << ": " << readout << "\n";
  }
  ApplyOutputName(options.name, &scenarios);
  CheckOutputFolder(options.out);
  std::vector<const Scenario*> checked;
  for (const auto& scenario : scenarios) checked.push_back(&scenario);
  CheckEngineSettings(checked, engines);
  if (scenarios.size() == 2 && scenarios[0].name == scenarios[1].name) {
    throw InputError("compare: the two scenarios have the same name '" + scenarios[0].name +
                     "'; their output files would collide");
  }

  std::vector<CompareRun> runs;
  for (const auto& scenario : scenarios) runs.push_back(CompareScenario(EngineRegistry::Global(), scenario, options.reference, engines, options.out, window, options.progress));

  const bool plots = options.plots && HaveGnuplot();
  for (auto& run : runs) {
    if (!options.plots) run.plots_note = "Plots not drawn (--no-plots).";
    else if (!plots) run.plots_note = "Plots not drawn: gnuplot is not installed (apt-get install gnuplot-nox).";
    else run.plots = DrawComparePlots(run, options.out);
  }
  if (plots && runs.size() == 2) {
    // The sliding body first (solid), the fixed one against it, whichever order they were given in.
    const bool swap = runs[0].scenario.interface.condition == InterfaceCondition::kFixed &&
                      runs[1].scenario.interface.condition == InterfaceCondition::kFree;
    const auto overlay = swap ? DrawScenarioOverlay(runs[1], runs[0], options.out)
                              : DrawScenarioOverlay(runs[0], runs[1], options.out);
    for (auto& run : runs) run.plots.insert(run.plots.end(), overlay.begin(), overlay.end());
  }
  if (!plots && options.plots) std::cerr << "slidelab: warning: gnuplot not installed; no plots drawn\n";

  int exit_code = kExitOk;
  for (const auto& run : runs) {
    const CompareFiles files = WriteCompareReport(run, options.out);
    PrintVerdicts(run, files);
    if (run.failed()) exit_code = kExitCheckFailed;
    else if (run.any_run_failed() && exit_code == kExitOk) exit_code = kExitRunFailed;
  }
  return exit_code;
}

}  // namespace

void AddCompareCommand(CLI::App& app, Action* action) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare", "run a scenario through several engines and compare them with a reference; write "
                 "DIR/<name>.compare.md, .json and plots (exit 1 when a tolerance fails)");
  command->add_option("scenario", options->scenarios,
                      "scenario file (YAML); a second one (e.g. fixed and free) is overlaid on the first")
      ->required()
      ->expected(1, 2);
  command->add_option("--engines", options->engines,
                      "comma-separated engines; one not compiled or unable to run is skipped with its reason")
      ->capture_default_str();
  command->add_option("--reference", options->reference,
                      "engine the others are compared against (default: the scenario's compare.reference, coupled)");
  command->add_option("--out", options->out, "output folder")->capture_default_str();
  AddPlotsFlags(command, &options->plots, "draw the PNG plots");
  AddProgressFlag(command, &options->progress);
  command->add_option("--window", options->window,
                      "T0,T1 (s): sliding peak-to-peak, channel RMS and peaks over this span only (default: the "
                      "scenario's compare.window, else the whole run)");
  AddOutputNameOption(command, &options->name);
  AddScenarioOptions(command, &options->scenario);
  command->callback([action, options] { *action = [options] { return Compare(*options); }; });
}

}  // namespace slidelab::cli
