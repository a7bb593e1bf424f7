#pragma once
// The compare report of one scenario: DIR/<name>.compare.md (tables, verdicts, skipped engines,
// plots) and DIR/<name>.compare.json (the same, machine-readable). docs/compare.md describes both.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "core/compare/compare_metrics.h"
#include "core/compare/compare_section.h"
#include "core/compare/compare_verdicts.h"
#include "core/model/result.h"
#include "core/model/summary.h"

namespace slidelab::cli {

enum class EngineStatus { kRan, kSkipped, kRunFailed };

struct EngineOutcome {
  std::string engine;
  EngineStatus status = EngineStatus::kSkipped;
  std::string reason;               // why it was skipped or failed
  std::optional<Result> result;     // when it ran
  std::optional<Summary> summary;
  std::string csv, json;            // its run files
  std::optional<CompareMetrics> metrics;  // against the reference (not for the reference itself)
  std::vector<Verdict> verdicts;
};

struct PlotFile {
  std::string title;
  std::string file;  // name inside DIR
};

struct CompareRun {
  Scenario scenario;
  std::string reference;
  CompareSettings settings;
  ZoomWindow zoom;
  std::optional<MetricsWindow> window;  // the figures' span (--window, compare.window); nullopt: whole run
  std::vector<EngineOutcome> engines;
  std::vector<PlotFile> plots;
  std::string plots_note;  // why plots are missing, when they are

  const EngineOutcome* reference_outcome() const;
  bool failed() const;          // a judged tolerance failed
  bool any_run_failed() const;
  int judged_count() const;     // verdicts that were judged (pass or fail)
};

// "PASS", "FAIL" or "NOT JUDGED" (nothing had a tolerance).
std::string OverallVerdict(const CompareRun& run);

std::string CompareMarkdown(const CompareRun& run);
nlohmann::ordered_json CompareJson(const CompareRun& run);

struct CompareFiles {
  std::string markdown;
  std::string json;
};
// Writes both through temporary names; returns their paths.
CompareFiles WriteCompareReport(const CompareRun& run, const std::string& out_dir);

}  // namespace slidelab::cli
