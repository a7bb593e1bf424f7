#pragma once
// `validate`'s report, as JSON (DIR/validation.json) and Markdown (DIR/validation.md):
// docs/lab-data.md lists every key with its unit.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "core/lab/lab_processing.h"
#include "core/lab/response_lag.h"
#include "core/lab/validation_metrics.h"

namespace slidelab::cli {

// One engine against one recording.
struct EngineComparison {
  std::string engine;
  bool calibrated = false;      // run with the calibrated scenario
  std::string skipped_reason;   // non-empty: it did not run, and why
  double wall_time_s = 0.0;     // s, the engine's run
  RunComparison comparison;
  std::string plot;             // the overlay PNG's file name (empty when not drawn)
};

struct RecordingValidation {
  const ProcessedRecording* processed = nullptr;
  std::string scenario_file;
  std::string scenario_name;
  ResponseLag lag;  // the responses' delay against table_acc, where the model is not in question
  std::vector<EngineComparison> engines;
};

struct ValidationReport {
  std::vector<RecordingValidation> recordings;
  ProcessingOptions processing;
  double max_lag = 0.0;         // s
  double sliding_window = 0.0;  // s
  nlohmann::ordered_json calibration;  // null without --calibrate (see calibration_report.h)
  std::string calibration_markdown;
};

nlohmann::ordered_json ValidationJson(const ValidationReport& report);
std::string ValidationMarkdown(const ValidationReport& report);

}  // namespace slidelab::cli
