// slidelab validate SCENARIO... --lab REC.csv... [--engines a,b] [--out DIR] [--band-pass LO,HI]
//   [--max-lag S] [--max-nrmse X] [--no-plots] [--no-progress] [--calibrate path,path,... [--fit-engine E] [--fit-channels c,c]]
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/common/commands.h"
#include "cli/common/engine_progress.h"
#include "cli/common/engine_settings_check.h"
#include "cli/common/output_name.h"
#include "cli/common/overlay_plot.h"
#include "cli/validate/profile_plot.h"
#include "cli/validate/validation_report.h"
#include "cli/validate/validate_calibration.h"
#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/lab/lab_processing.h"
#include "core/lab/lab_recording.h"
#include "core/lab/response_lag.h"
#include "core/io/records/record_reader.h"
#include "core/io/scenario_loader.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab::cli {

namespace {

namespace fs = std::filesystem;

struct ValidateOptions {
  std::vector<std::string> scenarios;
  std::vector<std::string> labs;
  std::string engines;  // empty: every compiled engine
  std::string out = "out";
  std::string band_pass;
  double max_lag = 0.5;
  double max_nrmse = 0.0;  // 0: no check
  bool plots = true;
  bool progress = true;  // a line per engine run on a terminal (not per calibration trial)
  std::string name;  // --name: prefixes the outputs, so a second validation does not replace the first
  ScenarioOptions scenario;
  CalibrationRequest calibration;
};

std::optional<std::pair<double, double>> ParseBandPass(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::istringstream in(text);
  double low = 0, high = 0;
  char comma = 0;
  if (!(in >> low >> comma >> high) || comma != ',' || !in.eof()) {
    throw InputError("--band-pass " + text + ": must be LOW,HIGH in Hz (e.g. 0.1,25)");
  }
  return std::make_pair(low, high);
}

// Every recording channel must be one the scenario's runs write.
void CheckChannelsAgainstBody(const LabRecording& rec, const Scenario& scenario) {
  const int plates = scenario.body.kind == BodyKind::kLumped ? static_cast<int>(scenario.body.plates.size()) : 0;
  const std::vector<ChannelSpec> specs = StandardChannels(plates);
  for (const auto& channel : rec.channels) {
    bool known = false;
    for (const auto& spec : specs) known = known || spec.name == channel.name;
    if (!known) {
      throw InputError(rec.csv_path + ": channel '" + channel.name + "' (column '" + channel.file_column +
                       "') is not an output of " + scenario.source_file + ", whose body has " + std::to_string(plates) +
                       " plates");
    }
  }
}

std::string Stem(const std::string& path) { return fs::path(path).stem().string(); }

struct Input {
  std::vector<Scenario> scenarios;  // one per recording
  std::vector<std::string> scenario_files;
  std::vector<LabRecording> recordings;
  std::vector<ProcessedRecording> processed;
  std::vector<ResponseLag> lags;  // per recording, measured where the model is not in question
};

EngineComparison RunOne(const Engine& engine, const Scenario& driven, const ProcessedRecording& processed,
                        const ResponseLag& lag, const ValidationReport& report, bool progress, std::vector<OverlayChannel>* overlay,
                        int* exit_code) {
  EngineComparison out;
  out.engine = engine.name();
  try {
    const Result result = RunWithProgress(engine, std::make_shared<const Scenario>(driven), progress);
    out.wall_time_s = result.wall_time_s;
    out.comparison = CompareRun(result, processed.channels, processed.recording->dt, report.max_lag, report.sliding_window,
                                &lag);
    for (const auto& channel : processed.channels) {
      if (channel.name == "table_acc") continue;
      overlay->push_back({channel.name, channel.values,
                          ChannelOnRecordingTimes(result, channel.name, processed.recording->dt, channel.values.size())});
    }
  } catch (const UnsupportedError& error) {
    out.skipped_reason = error.what();
    *exit_code = std::max(*exit_code, static_cast<int>(kExitUnsupported));
  } catch (const RunError& error) {
    out.skipped_reason = std::string("run failed: ") + error.what();
    *exit_code = kExitRunFailed;
  }
  return out;
}

int Validate(const ValidateOptions& options) {
  // Everything is read and checked before anything runs or is written.
  const std::vector<Override> overrides = ScenarioOverrides(options.scenario);
  auto& registry = EngineRegistry::Global();
  const std::vector<std::string> engines =
      options.engines.empty() ? registry.compiled_names() : ParseEngineList(EngineRegistry::Global(), options.engines);
  if (options.labs.empty()) throw InputError("validate needs at least one --lab REC.csv");
  if (options.scenarios.size() != 1 && options.scenarios.size() != options.labs.size()) {
    throw InputError("validate takes one scenario for all recordings or one per --lab, in order (got " +
                     std::to_string(options.scenarios.size()) + " scenarios and " + std::to_string(options.labs.size()) +
                     " recordings)");
  }
  if (!(options.max_lag > 0)) throw InputError("--max-lag must be > 0 s");
  if (!options.name.empty()) CheckOutputName(options.name);
  CheckOutputFolder(options.out);
  const std::string prefix = options.name.empty() ? "" : options.name + ".";
  ValidationReport report;
  report.processing.band_pass_hz = ParseBandPass(options.band_pass);
  report.max_lag = options.max_lag;
  report.sliding_window = 0.1;  // s: 20 samples at 200 Hz average the LVDT's noise down

  Input input;
  input.recordings.reserve(options.labs.size());
  for (std::size_t i = 0; i < options.labs.size(); ++i) {
    const std::string& scenario_file = options.scenarios.size() == 1 ? options.scenarios[0] : options.scenarios[i];
    input.scenario_files.push_back(scenario_file);
    input.scenarios.push_back(LoadScenario(scenario_file, BuiltinScenarioSections(), overrides));
    input.recordings.push_back(ReadLabRecording(options.labs[i]));
    CheckChannelsAgainstBody(input.recordings.back(), input.scenarios.back());
  }
  std::vector<const Scenario*> checked;
  for (const auto& scenario : input.scenarios) checked.push_back(&scenario);
  CheckEngineSettings(checked, engines);
  for (const auto& rec : input.recordings) input.processed.push_back(ProcessRecording(rec, report.processing));
  for (const auto& processed : input.processed) input.lags.push_back(StickIntervalLag(processed, options.max_lag));
  std::optional<CalibrationSetup> calibration;
  if (!options.calibration.parameters.empty()) {
    CalibrationRequest request = options.calibration;
    request.max_lag = options.max_lag;
    calibration = PrepareCalibration(request, input.scenario_files, overrides, input.scenarios, input.processed);
  }
  const bool plot = options.plots && HaveGnuplot();
  if (options.plots && !plot) std::cerr << "slidelab: plots skipped: gnuplot is not installed (apt-get install gnuplot-nox)\n";

  int exit_code = kExitOk;
  std::vector<std::pair<std::string, std::function<void()>>> plots;  // drawn once every number is known
  auto add_plot = [&](EngineComparison* e, const RecordingValidation& r, std::vector<OverlayChannel> overlay) {
    if (!plot || !e->skipped_reason.empty() || overlay.empty()) return;
    const LabRecording& rec = *r.processed->recording;
    e->plot = prefix + Stem(rec.csv_path) + "." + e->engine + (e->calibrated ? ".calibrated" : "") + ".png";
    const std::string title = Stem(rec.csv_path) + (rec.synthetic ? " (SYNTHETIC)" : "") + " vs " + r.scenario_name +
                              ", engine " + e->engine + (e->calibrated ? " calibrated" : "");
    const std::string path = (fs::path(options.out) / e->plot).string();
    const std::string label = e->engine + (e->calibrated ? ", calibrated" : "");
    plots.emplace_back(path, [title, label, time = rec.time, overlay = std::move(overlay), path] {
      PlotOverlay(title, label, time, overlay, path);
    });
  };
  for (std::size_t i = 0; i < input.recordings.size(); ++i) {
    RecordingValidation r;
    r.processed = &input.processed[i];
    r.lag = input.lags[i];
    r.scenario_file = input.scenario_files[i];
    r.scenario_name = input.scenarios[i].name;
    const Scenario driven = DriveWithRecording(input.scenarios[i], input.processed[i]);
    for (const auto& name : engines) {
      std::vector<OverlayChannel> overlay;
      EngineComparison e;
      try {
        e = RunOne(registry.Get(name), driven, input.processed[i], input.lags[i], report, options.progress, &overlay, &exit_code);
      } catch (const UnsupportedError& error) {  // not compiled in
        e.engine = name;
        e.skipped_reason = error.what();
        exit_code = std::max(exit_code, static_cast<int>(kExitUnsupported));
      }
      if (!e.skipped_reason.empty()) std::cerr << "slidelab: skipped " << name << ": " << e.skipped_reason << "\n";
      add_plot(&e, r, std::move(overlay));
      r.engines.push_back(std::move(e));
    }
    report.recordings.push_back(std::move(r));
  }

  std::vector<std::pair<std::string, std::string>> files;  // path, content
  std::string calibration_verdict;  // empty: converged (or no calibration)
  if (calibration) {
    const CalibrationOutput fit = RunCalibration(*calibration);
    report.calibration = fit.json;
    report.calibration_markdown = fit.markdown;
    for (const auto& [name, text] : fit.scenario_files) files.emplace_back((fs::path(options.out) / name).string(), text);
    for (const auto& [name, text] : fit.data_files) files.emplace_back((fs::path(options.out) / (prefix + name)).string(), text);
    calibration_verdict = fit.verdict == "converged" ? "" : fit.verdict + ": " + fit.verdict_reason;
    if (plot && !fit.profiles.empty()) {
      const std::string path = (fs::path(options.out) / (prefix + "calibration.profiles.png")).string();
      report.calibration["profile_plot"] = prefix + "calibration.profiles.png";
      report.calibration_markdown += "\n![profiles](" + prefix + "calibration.profiles.png)\n";
      plots.emplace_back(path, [fit, path] {
        PlotProfiles("calibration profiles (the others re-fitted at each point)", fit.parameters, fit.profiles, fit.cost_min,
                     path);
      });
    } else {
      report.calibration["profile_plot"] = nullptr;
    }
    // The fit engine again, on each recording, with the calibrated scenario.
    const Engine& engine = registry.Get(calibration->engine);
    for (std::size_t i = 0; i < input.recordings.size(); ++i) {
      std::vector<OverlayChannel> overlay;
      EngineComparison e = RunOne(engine, DriveWithRecording(fit.calibrated[i], input.processed[i]), input.processed[i],
                                  input.lags[i], report, options.progress, &overlay, &exit_code);
      e.calibrated = true;
      add_plot(&e, report.recordings[i], std::move(overlay));
      report.recordings[i].engines.push_back(std::move(e));
    }
  }

  // The tolerance check, if asked for, over every compared channel of every run.
  std::string failures;
  if (options.max_nrmse > 0) {
    for (const auto& r : report.recordings) {
      for (const auto& e : r.engines) {
        for (const auto& m : e.comparison.channels) {
          if (m.nrmse > options.max_nrmse) {
            failures += (failures.empty() ? "" : "; ") + Stem(r.processed->recording->csv_path) + " " + e.engine +
                        (e.calibrated ? " (calibrated)" : "") + " " + m.channel + " NRMSE " + std::to_string(m.nrmse);
          }
        }
      }
    }
  }

  fs::create_directories(options.out);
  for (const auto& [path, draw] : plots) {
    draw();
    std::cerr << "wrote " << path << "\n";
  }
  for (const auto& [path, text] : files) {
    WriteFileAtomically(path, text);
    std::cerr << "wrote " << path << "\n";
  }
  const std::string json_path = (fs::path(options.out) / (prefix + "validation.json")).string();
  const std::string md_path = (fs::path(options.out) / (prefix + "validation.md")).string();
  WriteFileAtomically(json_path, ValidationJson(report).dump(2) + "\n");
  const std::string markdown = ValidationMarkdown(report);
  WriteFileAtomically(md_path, markdown);
  std::cerr << "wrote " << json_path << " and " << md_path << "\n";
  std::cout << markdown;
  if (!calibration_verdict.empty()) throw CheckFailed("calibration: " + calibration_verdict);
  if (!failures.empty()) {
    throw CheckFailed("--max-nrmse " + std::to_string(options.max_nrmse) + " exceeded: " + failures);
  }
  return exit_code;
}

}  // namespace

void AddValidateCommand(CLI::App& app, Action* action) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* command = app.add_subcommand(
      "validate", "drive engines with lab recordings' table motion, compare with the measured channels, optionally "
                  "calibrate; write DIR/validation.md and .json and overlay plots (docs/lab-data.md)");
  command->add_option("scenario", options->scenarios, "scenario file(s): one for all recordings or one per --lab")->required();
  command->add_option("--lab", options->labs, "recording REC.csv (sidecar REC.yaml beside it); repeatable")->required();
  command->add_option("--engines", options->engines, "comma-separated engines (default: every compiled engine)");
  command->add_option("--out", options->out, "output folder")->capture_default_str();
  command->add_option("--band-pass", options->band_pass, "LOW,HIGH: zero-phase band-pass of the table acceleration, Hz");
  command->add_option("--max-lag", options->max_lag, "s, the lag search range (+-)")->capture_default_str();
  command->add_option("--max-nrmse", options->max_nrmse, "fail (exit 1) when any compared channel's NRMSE exceeds this");
  AddPlotsFlags(command, &options->plots, "draw the overlay plots");
  AddProgressFlag(command, &options->progress);
  command->add_option("--name", options->name,
                      "prefix the outputs with NAME. (NAME.validation.md, NAME.validation.json and the plots), so "
                      "another validation does not replace them");
  AddCalibrationOptions(command, &options->calibration);
  AddScenarioOptions(command, &options->scenario);
  command->callback([action, options] { *action = [options] { return Validate(*options); }; });
}

}  // namespace slidelab::cli
