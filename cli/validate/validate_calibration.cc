#include "cli/validate/validate_calibration.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/base/error.h"
#include "core/base/text_file.h"
#include "core/io/records/record_reader.h"
#include "core/io/scenario_json.h"
#include "core/lab/response_lag.h"
#include "core/lab/validation_metrics.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"

namespace slidelab::cli {

namespace {

using Json = nlohmann::ordered_json;

std::vector<std::string> SplitList(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

// Each recording's starting lag: measured in its stick intervals (response_lag.h) where it has them;
// otherwise (a fixed-base test) the median over its fitted channels of the lag that maximizes their
// correlation with the run at the starting values, which the model's error can bias.
void EstimateLags(std::vector<CalibrationTarget>* targets, const std::vector<CalibrationParameter>& parameters,
                  const std::vector<double>& values, const RunEngine& run) {
  for (auto& target : *targets) {
    const ResponseLag stick = StickIntervalLag(*target.processed, target.max_lag);
    if (stick.found) {
      target.lag = stick.lag_s;
      target.lag_method = stick.method;
      target.lag_window = stick.window;
      target.lag_model_free = true;
      continue;
    }
    const Result result = run(DriveWithRecording(ScenarioWithValues(target, parameters, values), *target.processed));
    std::vector<double> lags;
    for (const auto& name : target.channels) {
      const LabChannel& channel = *target.processed->find(name);
      const double dt = target.processed->recording->dt;
      const std::vector<double> computed = ChannelOnRecordingTimes(result, name, dt, channel.values.size());
      lags.push_back(CompareChannel(name, channel.si_unit, channel.values, computed, dt, target.max_lag).lag_s);
    }
    std::sort(lags.begin(), lags.end());
    target.lag = lags[lags.size() / 2];
    target.lag_method = "correlation with the run at the starting values (" + stick.method + ")";
    target.lag_window = "the whole recording, median over the fitted channels";
  }
}

std::string UnitSuffix(const std::string& si_unit) {
  if (si_unit == "m/s2") return "m_s2";
  if (si_unit == "m/s") return "m_s";
  return si_unit;
}

// The processed measured channels and the calibrated run's (delayed by the fitted lag) on the
// recording's times; the unit in each column's name.
std::string FitCsv(const CalibrationTarget& target, const Result& result, double lag) {
  const ProcessedRecording& processed = *target.processed;
  const double dt = processed.recording->dt;
  const std::size_t rows = processed.recording->time.size();
  std::vector<std::vector<double>> computed;
  std::string csv = fmt::format("# processed measured channels and the calibrated model's, delayed by the fitted lag "
                                "{:.6g} s; time from the recording's start\ntime_s", lag);
  for (const auto& name : target.channels) {
    const std::string unit = UnitSuffix(processed.find(name)->si_unit);
    csv += fmt::format(",{0}_measured_{1},{0}_computed_{1}", name, unit);
    computed.push_back(ChannelOnRecordingTimes(result, name, dt, rows, lag));
  }
  csv += "\n";
  for (std::size_t i = 0; i < rows; ++i) {
    csv += fmt::format("{:.9g}", dt * static_cast<double>(i));
    for (std::size_t c = 0; c < target.channels.size(); ++c) {
      csv += fmt::format(",{:.9g},{:.9g}", processed.find(target.channels[c])->values[i], computed[c][i]);
    }
    csv += "\n";
  }
  return csv;
}

}  // namespace

void AddCalibrationOptions(CLI::App* command, CalibrationRequest* request) {
  command->add_option("--calibrate", request->parameters,
                      "fit scenario values: key.path[=LOW:HIGH],... (e.g. interface.friction.static,"
                      "interface.friction.kinetic,body.damping.ratio); writes DIR/<scenario>.calibrated.yaml");
  command->add_option("--fit-engine", request->engine, "engine the calibration runs (native engines are fast)")
      ->capture_default_str();
  command->add_option("--fit-channels", request->channels,
                      "comma-separated channels to fit (default: every measured response channel)");
  command->add_option("--noise-factor", request->noise_factor,
                      "a fit explains a channel when its residual RMS is within this times the channel's noise")
      ->capture_default_str();
}

CalibrationSetup PrepareCalibration(const CalibrationRequest& request, const std::vector<std::string>& scenario_files,
                                    const std::vector<Override>& overrides, const std::vector<Scenario>& scenarios,
                                    const std::vector<ProcessedRecording>& processed) {
  CalibrationSetup setup;
  setup.engine = request.engine;
  setup.max_lag = request.max_lag;
  if (!(request.noise_factor >= 1.0)) throw InputError(fmt::format("--noise-factor must be >= 1 (got {:g})", request.noise_factor));
  setup.noise_factor = request.noise_factor;
  EngineRegistry::Global().Get(request.engine);  // unknown or not compiled: refused now
  setup.parameters = ParseCalibrationParameters(request.parameters, scenarios.front());
  // Every scenario must hold every parameter (they are shared).
  for (const auto& scenario : scenarios) ParseCalibrationParameters(request.parameters, scenario);
  const std::vector<std::string> wanted = SplitList(request.channels);
  std::set<std::string> used;
  for (std::size_t i = 0; i < processed.size(); ++i) {
    CalibrationTarget target;
    target.scenario_text = ReadTextFile(scenario_files[i], "scenario");
    target.scenario_source = scenario_files[i];
    const std::string dir = std::filesystem::path(scenario_files[i]).parent_path().string();
    target.base_dir = dir.empty() ? "." : dir;
    target.sections = BuiltinScenarioSections();
    target.overrides = overrides;
    target.processed = &processed[i];
    target.max_lag = request.max_lag;
    for (const auto& channel : processed[i].channels) {
      if (channel.name == "table_acc") continue;
      if (wanted.empty() || std::find(wanted.begin(), wanted.end(), channel.name) != wanted.end()) {
        target.channels.push_back(channel.name);
        used.insert(channel.name);
      }
    }
    setup.targets.push_back(target);
  }
  for (const auto& name : wanted) {
    if (!used.count(name)) throw InputError("--fit-channels " + name + ": no recording has this channel");
  }
  if (used.empty()) throw InputError("--calibrate: the recordings have no response channel to fit (only table_acc)");
  return setup;
}

CalibrationOutput RunCalibration(CalibrationSetup setup) {
  const Engine& engine = EngineRegistry::Global().Get(setup.engine);
  const RunEngine run = [&engine](const Scenario& s) { return engine.Run(s); };
  std::vector<double> initial;
  for (const auto& p : setup.parameters) initial.push_back(p.initial);

  // The responses may be late against the table channel (sensor and logger delays): each recording's
  // lag is measured where the model is not in question, then fitted with the parameters.
  EstimateLags(&setup.targets, setup.parameters, initial, run);
  CalibrationOptions options;
  options.noise_factor = setup.noise_factor;
  const CalibrationResult result = Calibrate(setup.targets, setup.parameters, run, options);
  const int iterations = result.fit.iterations, evaluations = result.evaluations;
  const double wall_time = result.wall_time_s;
  const std::size_t n = setup.parameters.size();

  CalibrationOutput out;
  out.calibrated = result.calibrated;
  out.verdict = result.verdict;
  out.verdict_reason = result.verdict_reason;
  out.profiles = result.profiles;
  out.parameters = setup.parameters;
  out.cost_min = result.fit.cost_final;
  Json j;
  j["engine"] = setup.engine;
  j["method"] = fmt::format("global stage: Latin hypercube of {} points over the bounds (lags held at their estimates), "
                            "then bounded robust Levenberg-Marquardt (Huber, k = 1.345 robust sigma) from the best {}, "
                            "the lags fitted with the parameters",
                            result.design_points, result.polish_starts.size());
  j["cost"] = "sum over fitted channels of NRMSE^2, each computed channel delayed by its recording's fitted lag";
  j["verdict"] = result.verdict;
  j["verdict_reason"] = result.verdict_reason;
  // A parameter whose profile does not rise past the threshold on both sides, or a value on a bound, is
  // not determined by the fitted channels: the report flags it rather than let the number pass.
  auto poorly_determined = [&](std::size_t k) {
    return result.on_bound[k] || (!result.profiles.empty() && !result.profiles[k].identifiable());
  };
  auto interval_json = [&](std::size_t k) -> Json {
    if (result.profiles.empty()) return nullptr;
    const ParameterProfile& p = result.profiles[k];
    return {{"lower", p.lower}, {"upper", p.upper}, {"lower_open", p.lower_open}, {"upper_open", p.upper_open},
            {"identifiable", p.identifiable()}, {"threshold", p.threshold}, {"values", p.values}, {"costs", p.costs}};
  };
  Json parameters = Json::array();
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = setup.parameters[k];
    parameters.push_back({{"path", p.path}, {"initial", p.initial}, {"fitted", result.fitted[k]},
                          {"standard_error", result.standard_error[k]}, {"lower", p.lower}, {"upper", p.upper},
                          {"on_bound", static_cast<bool>(result.on_bound[k])},
                          {"at_constraint", static_cast<bool>(result.at_constraint[k])}, {"profile", interval_json(k)},
                          {"poorly_determined", poorly_determined(k)}});
  }
  j["parameters"] = parameters;
  Json correlation = Json::array();
  for (std::size_t a = 0; a < n; ++a) {
    Json row = Json::array();
    for (std::size_t b = 0; b < n; ++b) row.push_back(result.correlation(a, b));
    correlation.push_back(row);
  }
  j["correlation"] = correlation;
  j["cost_before"] = result.fit.cost_initial;
  j["cost_after"] = result.fit.cost_final;
  j["global_stage"] = {{"design", "Latin hypercube"}, {"points", result.design_points},
                       {"admissible", result.design_admissible}, {"polish_starts", result.polish_starts},
                       {"polish_costs", result.polish_costs}};
  Json recordings = Json::array();
  for (std::size_t t = 0; t < setup.targets.size(); ++t) {
    const auto& target = setup.targets[t];
    Json channels = Json::array();
    for (std::size_t c = 0; c < target.channels.size(); ++c) {
      const ChannelFit& f = result.channel_fit[t][c];
      channels.push_back({{"channel", target.channels[c]}, {"nrmse_before", result.nrmse_before[t][c]},
                          {"nrmse_after", result.nrmse_after[t][c]}, {"noise", f.noise}, {"drive_noise", f.drive_noise},
                          {"noise_level", f.expected}, {"residual_rms", f.residual_rms},
                          {"residual_robust_rms", f.residual_robust_rms},
                          {"explained", f.explained}, {"lag_method", target.lag_method}});
    }
    recordings.push_back({{"csv", target.processed->recording->csv_path}, {"scenario", target.scenario_source},
                          {"lag_initial_s", target.lag}, {"lag_method", target.lag_method},
                          {"lag_window", target.lag_window}, {"lag_s", result.lags[t]},
                          {"lag_standard_error_s", result.lag_standard_error[t]}, {"channels", channels}});
  }
  j["recordings"] = recordings;
  j["iterations"] = iterations;
  j["evaluations"] = evaluations;
  j["converged"] = result.converged();
  j["optimizer_converged"] = result.fit.converged;
  j["explains_data"] = result.explains_data;
  j["noise_factor"] = options.noise_factor;
  j["autocorrelation_time"] = result.autocorrelation_time;
  j["restarts"] = result.restarts;
  // Where the model runs went: the rest are the analysis (profiles, noise test, restarts).
  j["evaluations_by_stage"] = {{"global_stage", result.evaluations_design}, {"polish", result.evaluations_polish},
                               {"analysis", result.evaluations - result.evaluations_design - result.evaluations_polish}};
  j["stop_reason"] = result.fit.stop_reason;
  j["wall_time_s"] = wall_time;

  // One calibrated file per scenario file, and per recording the measured and computed channels.
  std::set<std::string> written;
  Json files = Json::array();
  Json csvs = Json::array();
  for (std::size_t t = 0; t < setup.targets.size(); ++t) {
    const Scenario& calibrated = result.calibrated[t];
    const auto& target = setup.targets[t];
    const Result fitted_run = run(DriveWithRecording(calibrated, *target.processed));
    const std::string csv_name = std::filesystem::path(target.processed->recording->csv_path).stem().string() + ".fit.csv";
    out.data_files.emplace_back(csv_name, FitCsv(target, fitted_run, result.lags[t]));
    csvs.push_back(csv_name);
    if (!written.insert(target.scenario_source).second) continue;
    Scenario described = calibrated;
    std::string values;
    for (std::size_t k = 0; k < n; ++k) {
      values += fmt::format("{}{} = {:.6g}", k ? ", " : "", setup.parameters[k].path, result.fitted[k]);
    }
    described.description = calibrated.description + " [calibrated by slidelab validate: " + values + "]";
    const std::string name = calibrated.name + ".calibrated.yaml";
    out.scenario_files.emplace_back(name, "# Calibrated by slidelab validate (JSON is YAML: load it as any scenario).\n" +
                                              ScenarioToJson(described).dump(2) + "\n");
    files.push_back(name);
  }
  j["calibrated_scenarios"] = files;
  j["fit_csv"] = csvs;
  out.json = j;

  std::string md = "## Calibration\n\n";
  md += fmt::format("**Verdict: {}** ({}).\n\n", result.verdict, result.verdict_reason);
  md += fmt::format("Engine {}; global stage: {} Latin hypercube points over the bounds ({} admissible), then a bounded "
                    "robust Levenberg-Marquardt from the best {} on the sum of the fitted channels' NRMSE^2 (each computed "
                    "channel delayed by its recording's lag, fitted too); {} iterations, {} model runs, {:.2f} s; stopped: {}.\n\n",
                    setup.engine, result.design_points, result.design_admissible, result.polish_starts.size(), iterations,
                    evaluations, wall_time, result.fit.stop_reason);
  md += "| parameter | initial | fitted | 95 % interval (profile) | bounds | |\n|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = setup.parameters[k];
    std::string interval = "not profiled";
    if (!result.profiles.empty()) {
      const ParameterProfile& pr = result.profiles[k];
      interval = fmt::format("[{}{:.6g}, {:.6g}{}]", pr.lower_open ? "<= " : "", pr.lower, pr.upper, pr.upper_open ? " =>" : "");
    }
    std::string flag;
    if (!result.profiles.empty() && !result.profiles[k].identifiable()) flag = " **not identifiable from these channels**";
    if (result.on_bound[k]) flag += " **on a bound**";
    if (result.at_constraint[k]) flag += " mu_s = mu_k (the physical constraint, not a bound)";
    md += fmt::format("| {} | {:.6g} | {:.6g} | {} | [{:g}, {:g}] |{}\n", p.path, p.initial, result.fitted[k], interval,
                      p.lower, p.upper, flag);
  }
  md += fmt::format("\nCost (sum of NRMSE^2): {:.6g} before, {:.6g} after.\n\n", result.fit.cost_initial, result.fit.cost_final);
  if (n > 1) {
    md += "Correlations of the parameters:\n\n|  |";
    for (std::size_t k = 0; k < n; ++k) md += " " + setup.parameters[k].path + " |";
    md += "\n|---|";
    for (std::size_t k = 0; k < n; ++k) md += "---|";
    md += "\n";
    for (std::size_t a = 0; a < n; ++a) {
      md += "| " + setup.parameters[a].path + " |";
      for (std::size_t b = 0; b < n; ++b) md += fmt::format(" {:+.3f} |", result.correlation(a, b));
      md += "\n";
    }
    md += "\n";
  }
  md += "| recording | lag (ms): start, fitted | found by | channel | NRMSE before | NRMSE after | robust residual RMS / noise level |\n"
        "|---|---|---|---|---|---|---|\n";
  for (std::size_t t = 0; t < setup.targets.size(); ++t) {
    const auto& target = setup.targets[t];
    for (std::size_t c = 0; c < target.channels.size(); ++c) {
      const ChannelFit& f = result.channel_fit[t][c];
      md += fmt::format("| {} | {:+.2f}, {:+.2f} +- {:.2f} | {} ({}) | {} | {:.4f} | {:.4f} | {:.2f}{} |\n",
                        std::filesystem::path(target.processed->recording->csv_path).filename().string(), 1e3 * target.lag,
                        1e3 * result.lags[t], 1e3 * result.lag_standard_error[t], target.lag_method, target.lag_window,
                        target.channels[c], result.nrmse_before[t][c], result.nrmse_after[t][c],
                        f.expected > 0 ? f.residual_robust_rms / f.expected : INFINITY, f.explained ? "" : " **not explained**");
    }
  }
  md += fmt::format("\nA channel is explained when its residual's robust RMS (1.4826 times its median absolute value) is within {:g} times its noise level: its own noise "
                    "(from its high-frequency residual in its quiet stretches) and its response to the drive's noise (the "
                    "fitted model driven with a fresh noise of the table channel's level), added in quadrature. Intervals (95 %): where the profile (the others and the lags re-fitted) rises by "
                    "F(1, rows / tau - unknowns) tau s^2 = {:.3g}, s^2 the residual variance at the fit and tau = {:.1f} rows the "
                    "residuals' integrated autocorrelation time (correlated rows carry less information than independent ones)."
                    "\n\nCalibrated scenario files:",
                    options.noise_factor, result.profiles.empty() ? 0.0 : result.profiles.front().threshold,
                    result.autocorrelation_time);
  for (const auto& [name, text] : out.scenario_files) md += " " + name;
  md += "; measured and computed channels:";
  for (const auto& [name, text] : out.data_files) md += " " + name;
  md += "\n";
  out.markdown = md;
  return out;
}

}  // namespace slidelab::cli
