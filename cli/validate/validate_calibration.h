#pragma once
// `validate --calibrate`: the options, the set-up checked before anything runs, and the fit with its
// report section (JSON and Markdown) and calibrated scenario files.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "core/lab/calibration.h"

namespace slidelab::cli {

struct CalibrationRequest {
  std::string parameters;           // --calibrate path[=LOW:HIGH],...
  std::string engine = "coupled";   // --fit-engine
  std::string channels;             // --fit-channels; empty: every measured response channel
  double max_lag = 0.5;             // s, set by the command: the lag search used for realignment
  double noise_factor = 2.0;        // --noise-factor: a channel is explained within this times its noise
};
void AddCalibrationOptions(CLI::App* command, CalibrationRequest* request);

struct CalibrationSetup {
  std::vector<CalibrationParameter> parameters;
  std::vector<CalibrationTarget> targets;
  std::string engine;
  double max_lag = 0.5;  // s
  double noise_factor = 2.0;
};
// Throws InputError for unknown paths, bad bounds, an unknown engine or a channel no recording has.
CalibrationSetup PrepareCalibration(const CalibrationRequest& request, const std::vector<std::string>& scenario_files,
                                    const std::vector<Override>& overrides, const std::vector<Scenario>& scenarios,
                                    const std::vector<ProcessedRecording>& processed);

struct CalibrationOutput {
  nlohmann::ordered_json json;
  std::string markdown;
  std::vector<std::pair<std::string, std::string>> scenario_files;  // file name in DIR, text
  std::vector<std::pair<std::string, std::string>> data_files;      // REC.fit.csv in DIR, text
  std::vector<Scenario> calibrated;                                 // per recording
  std::string verdict, verdict_reason;                              // "converged" or why not
  std::vector<CalibrationParameter> parameters;                     // for the profile plot
  std::vector<ParameterProfile> profiles;
  double cost_min = 0.0;
};
CalibrationOutput RunCalibration(CalibrationSetup setup);

}  // namespace slidelab::cli
