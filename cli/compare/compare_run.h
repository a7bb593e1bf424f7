#pragma once
// One scenario of `slidelab compare`: run the reference and the listed engines from a registry,
// measure each against the reference and judge it (docs/compare.md). The command passes the
// global registry; tests pass their own, e.g. with a stub engine that is not compiled in.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/compare/compare_report.h"
#include "core/model/scenario.h"
#include "engines/api/engine_registry.h"

namespace slidelab::cli {

// Runs `engine_name` on the scenario and writes its run files into out_dir. An engine that is not
// compiled in or cannot run the scenario (UnsupportedError) is skipped with its reason; a run that
// fails (RunError) is reported as failed. Never replaced by another engine.
// Its summary's peaks are over `window` (nullopt: the whole run). `progress`: the engine's progress
// line on a terminal (cli/common/engine_progress.h).
EngineOutcome RunCompareEngine(const EngineRegistry& registry, std::shared_ptr<const Scenario> scenario,
                               const std::string& engine_name, const std::string& out_dir,
                               const std::optional<MetricsWindow>& window = std::nullopt, bool progress = false);

// Checks what compare reads from the scenario and the command line before anything runs: a known
// reference engine, a zoom window that ends after it starts, and a low-pass cut-off below the
// Nyquist frequency of the output rows (0.5 / simulation.output_dt), and a metrics window (`window`,
// --window, else compare.window) inside the run. Throws InputError naming the file, line and key.
void CheckCompareInput(const EngineRegistry& registry, const Scenario& scenario, const std::string& reference,
                       const std::optional<MetricsWindow>& window = std::nullopt);

// Runs the reference (`reference`, or the scenario's compare.reference when empty) first, then every
// listed engine, and measures and judges each one that ran. Throws InputError as CheckCompareInput
// does, UnsupportedError (exit 3) when the
// reference was skipped and RunError (exit 4) when its run failed: then nothing can be compared.
// `window` (--window) replaces the scenario's compare.window.
CompareRun CompareScenario(const EngineRegistry& registry, const Scenario& scenario, const std::string& reference,
                           const std::vector<std::string>& listed, const std::string& out_dir,
                           const std::optional<MetricsWindow>& window = std::nullopt, bool progress = false);

}  // namespace slidelab::cli
