#pragma once
// The scenario file's `compare` section (docs/compare.md): the reference engine, the metric settings,
// the zoom window of the plots and per-engine tolerances, compare.tolerances.<engine>.<metric>.

#include <optional>
#include <string>
#include <vector>

#include "core/compare/compare_metrics.h"
#include "core/model/metrics_window.h"
#include "core/model/scenario.h"
#include "core/model/scenario_sections.h"

namespace slidelab {

// A tolerance key (the name of a metric in MetricValues) with its unit and meaning.
struct MetricKey {
  std::string key;
  std::string unit;
  std::string doc;
};
const std::vector<MetricKey>& CompareMetricKeys();

// The section's keys, for the loader (BuiltinScenarioSections) and for reading it.
SectionSpec CompareSectionSpec();

// The compare settings of a scenario (its section's values or their defaults).
CompareSettings CompareSettingsOf(const Scenario& scenario);

// The section's metrics window (window.start, window.end; an end of 0 is the run's end), or nullopt
// when neither key is given: the whole run. Not checked here (CheckCompareInput does).
std::optional<MetricsWindow> CompareWindowOf(const Scenario& scenario);

struct ZoomWindow {
  double start = 10.2;  // s
  double end = 11.3;    // s
};
ZoomWindow ZoomWindowOf(const Scenario& scenario);

}  // namespace slidelab
