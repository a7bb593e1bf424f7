#include "cli/compare/compare_run.h"

#include <fmt/format.h>

#include <iostream>

#include "cli/common/engine_progress.h"
#include "cli/common/output_name.h"
#include "core/base/error.h"
#include "core/io/result_writer.h"
#include "core/io/yaml_reader.h"
#include "core/model/scenario_sections.h"

namespace slidelab::cli {

EngineOutcome RunCompareEngine(const EngineRegistry& registry, std::shared_ptr<const Scenario> scenario,
                               const std::string& engine_name, const std::string& out_dir,
                               const std::optional<MetricsWindow>& window, bool progress) {
  EngineOutcome outcome;
  outcome.engine = engine_name;
  try {
    const Engine& engine = registry.Get(engine_name);
    Result result = RunWithProgress(engine, std::move(scenario), progress);
    outcome.summary = Summarize(result, window);
    WarnIfReplacingOtherScenario(ResultJsonPath(out_dir, result.scenario->name, engine_name), *result.scenario);
    const WrittenFiles files = WriteResult(result, *outcome.summary, out_dir);
    outcome.csv = files.csv;
    outcome.json = files.json;
    outcome.result = std::move(result);
    outcome.status = EngineStatus::kRan;
  } catch (const UnsupportedError& error) {
    // Skipped with its reason, never replaced by another engine.
    outcome.status = EngineStatus::kSkipped;
    outcome.reason = error.what();
  } catch (const RunError& error) {
    outcome.status = EngineStatus::kRunFailed;
    outcome.reason = error.what();
  }
  return outcome;
}

void CheckCompareInput(const EngineRegistry& registry, const Scenario& scenario, const std::string& reference,
                       const std::optional<MetricsWindow>& window) {
  const std::string engine = reference.empty() ? SectionText(scenario, CompareSectionSpec(), "reference") : reference;
  if (!registry.known(engine)) {
    throw InputError((reference.empty() ? LocateKeyInFile(scenario.source_file, "compare.reference") + ": compare.reference"
                                        : std::string("--reference")) +
                     ": unknown engine '" + engine + "'");
  }
  const ZoomWindow zoom = ZoomWindowOf(scenario);
  if (!(zoom.end > zoom.start)) {
    throw InputError(fmt::format("{}: compare.zoom_end: must be after compare.zoom_start ({:g}) (got {:g})",
                                 LocateKeyInFile(scenario.source_file, "compare.zoom_end"), zoom.start, zoom.end));
  }
  // The metrics filter the rows of the runs, spaced output_dt apart (closer at the very end).
  const double nyquist = 0.5 / scenario.simulation.output_dt;
  const double lowpass = CompareSettingsOf(scenario).lowpass_hz;
  if (lowpass > 0 && !(lowpass < nyquist)) {
    throw InputError(fmt::format("{}: compare.lowpass_hz: must be below the Nyquist frequency of the output rows, "
                                 "0.5 / simulation.output_dt = {:g} Hz (got {:g})",
                                 LocateKeyInFile(scenario.source_file, "compare.lowpass_hz"), nyquist, lowpass));
  }
  const double end_time = scenario.excitation.end_time();
  if (window) {
    CheckMetricsWindow(*window, end_time, "--window");
  } else if (const std::optional<MetricsWindow> section = CompareWindowOf(scenario)) {
    const SectionSpec spec = CompareSectionSpec();
    const std::string key = SectionHas(scenario, spec, "window.end") ? "compare.window.end" : "compare.window.start";
    CheckMetricsWindow(*section, end_time, LocateKeyInFile(scenario.source_file, key) + ": compare.window");
  }
}

CompareRun CompareScenario(const EngineRegistry& registry, const Scenario& scenario, const std::string& reference,
                           const std::vector<std::string>& listed, const std::string& out_dir,
                           const std::optional<MetricsWindow>& window, bool progress) {
  CheckCompareInput(registry, scenario, reference, window);
  CompareRun run;
  run.scenario = scenario;
  run.reference = reference.empty() ? SectionText(scenario, CompareSectionSpec(), "reference") : reference;
  run.settings = CompareSettingsOf(scenario);
  run.zoom = ZoomWindowOf(scenario);
  run.window = window ? window : CompareWindowOf(scenario);
  run.settings.window = run.window;
  // One copy, shared by every engine's Result.
  const auto shared_scenario = std::make_shared<const Scenario>(scenario);
  // The reference runs first even when --engines leaves it out: everything is measured against it.
  std::vector<std::string> engines = {run.reference};
  for (const auto& name : listed) {
    if (name != run.reference) engines.push_back(name);
  }
  for (const auto& name : engines) {
    run.engines.push_back(RunCompareEngine(registry, shared_scenario, name, out_dir, run.window, progress));
    const EngineOutcome& outcome = run.engines.back();
    std::cerr << scenario.name << " / " << name << ": "
              << (outcome.status == EngineStatus::kRan ? "ran" : outcome.reason) << "\n";
  }
  const EngineOutcome* reference_outcome = run.reference_outcome();
  if (reference_outcome->status != EngineStatus::kRan) {
    bool any_ran = false;
    for (const auto& outcome : run.engines) any_ran = any_ran || outcome.status == EngineStatus::kRan;
    const std::string message = scenario.name + ": the reference engine " + run.reference +
                                " did not run, so nothing can be compared (" + reference_outcome->reason + ")" +
                                (any_ran ? "; choose another with --reference" : "; no engine could run");
    if (reference_outcome->status == EngineStatus::kRunFailed) throw RunError(message);
    throw UnsupportedError(message);
  }
  for (auto& outcome : run.engines) {
    if (outcome.engine == run.reference || outcome.status != EngineStatus::kRan) continue;
    outcome.metrics = CompareResults(*reference_outcome->result, *outcome.result, run.settings);
    outcome.verdicts = Judge(MetricValues(*outcome.metrics), TolerancesFor(scenario, outcome.engine, registry.Entry(outcome.engine).agreement_tolerances));
  }
  return run;
}

}  // namespace slidelab::cli
