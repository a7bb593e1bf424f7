#include "cli/validate/validation_report.h"

#include <fmt/format.h>

#include "core/io/result_writer.h"

namespace slidelab::cli {

namespace {

using Json = nlohmann::ordered_json;

Json ChannelJson(const ChannelMetrics& m) {
  return {{"channel", m.channel},       {"unit", m.unit},
          {"rms_measured", m.rms_measured}, {"nrmse", m.nrmse},
          {"peak_measured", m.peak_measured}, {"peak_computed", m.peak_computed},
          {"peak_error", m.peak_error}, {"peak_error_rel", m.peak_error_rel},
          {"correlation", m.correlation}, {"lag_s", m.lag_s},
          {"correlation_at_lag", m.correlation_at_lag}, {"lag_method", m.lag_method},
          {"lag_correlation_s", m.lag_correlation_s}};
}

Json EngineJson(const EngineComparison& e) {
  Json j;
  j["engine"] = e.engine;
  j["calibrated"] = e.calibrated;
  if (!e.skipped_reason.empty()) {
    j["status"] = "skipped";
    j["reason"] = e.skipped_reason;
    return j;
  }
  j["status"] = "ran";
  j["wall_time_s"] = e.wall_time_s;
  Json channels = Json::array();
  for (const auto& m : e.comparison.channels) channels.push_back(ChannelJson(m));
  j["channels"] = channels;
  if (e.comparison.has_sliding) {
    const SlidingError& s = e.comparison.sliding;
    j["permanent_sliding"] = {{"measured_m", s.measured}, {"computed_m", s.computed}, {"error_m", s.error},
                              {"error_rel", s.error_rel}};
  } else {
    j["permanent_sliding"] = nullptr;
  }
  j["plot"] = e.plot.empty() ? Json(nullptr) : Json(e.plot);
  return j;
}

std::string Scaled(const ChannelMetrics& m, double value) {
  // Displacements read best in mm.
  if (m.unit == "m") return fmt::format("{:.3f} mm", value * 1e3);
  return fmt::format("{:.3f} {}", value, m.unit);
}

}  // namespace

Json ValidationJson(const ValidationReport& report) {
  Json j;
  j["tool"] = "slidelab";
  j["version"] = SlidelabVersion();
  j["command"] = "validate";
  j["processing"] = {{"band_pass_hz", report.processing.band_pass_hz
                                          ? Json::array({report.processing.band_pass_hz->first, report.processing.band_pass_hz->second})
                                          : Json(nullptr)},
                     {"zero_window_s", report.processing.zero_window},
                     {"max_lag_s", report.max_lag},
                     {"sliding_window_s", report.sliding_window}};
  Json recordings = Json::array();
  for (const auto& r : report.recordings) {
    const LabRecording& rec = *r.processed->recording;
    Json jr;
    jr["csv"] = rec.csv_path;
    jr["sidecar"] = rec.sidecar_path.empty() ? Json(nullptr) : Json(rec.sidecar_path);
    jr["synthetic"] = rec.synthetic;
    jr["description"] = rec.description;
    jr["scenario"] = r.scenario_name;
    jr["scenario_file"] = r.scenario_file;
    jr["rows"] = rec.time.size();
    jr["sample_dt_s"] = rec.dt;
    jr["start_time_s"] = rec.time.front();
    jr["duration_s"] = rec.time.back() - rec.time.front();
    Json channels = Json::array();
    for (const auto& c : rec.channels) {
      channels.push_back({{"channel", c.name}, {"file_column", c.file_column}, {"file_unit", c.file_unit}, {"unit", c.si_unit}});
    }
    jr["channels"] = channels;
    Json steps = Json::array();
    for (const auto& s : r.processed->steps) steps.push_back({{"channel", s.channel}, {"step", s.step}, {"detail", s.detail}});
    jr["processing"] = steps;
    jr["response_lag"] = {{"found", r.lag.found}, {"lag_s", r.lag.found ? Json(r.lag.lag_s) : Json(nullptr)},
                          {"method", r.lag.method}, {"window", r.lag.window}, {"rows", r.lag.rows},
                          {"seconds", r.lag.seconds}};
    Json engines = Json::array();
    for (const auto& e : r.engines) engines.push_back(EngineJson(e));
    jr["engines"] = engines;
    recordings.push_back(jr);
  }
  j["recordings"] = recordings;
  j["calibration"] = report.calibration;
  return j;
}

std::string ValidationMarkdown(const ValidationReport& report) {
  std::string md = "# slidelab validate\n\n";
  md += fmt::format("slidelab {}. Metrics are on each recording's time base; NRMSE = rms(computed - measured) / "
                    "rms(measured); lag > 0 means the measured channel is late (searched within +-{:g} s); the "
                    "permanent sliding is the mean of sliding_disp over the last {:g} s.\n\n",
                    SlidelabVersion(), report.max_lag, report.sliding_window);
  for (const auto& r : report.recordings) {
    const LabRecording& rec = *r.processed->recording;
    md += fmt::format("## {} vs {}\n\n", rec.csv_path, r.scenario_name);
    if (rec.synthetic) md += "**SYNTHETIC recording** (made by a model, not measured on a rig).\n\n";
    if (!rec.description.empty()) md += rec.description + "\n\n";
    md += fmt::format("{} rows at {:g} s ({:g} Hz) from {:g} s, {:g} s long; scenario file {}.\n\n", rec.time.size(), rec.dt,
                      1.0 / rec.dt, rec.time.front(), rec.time.back() - rec.time.front(), r.scenario_file);
    md += "Processing, in order:\n\n";
    for (const auto& s : r.processed->steps) md += fmt::format("- {}: {}: {}\n", s.channel, s.step, s.detail);
    md += r.lag.found ? fmt::format("\nResponse lag {:+.2f} ms, found by {}: {}.\n", 1e3 * r.lag.lag_s, r.lag.method, r.lag.window)
                      : fmt::format("\nResponse lag: {}; each channel's lag is its correlation with the run (it absorbs the "
                                    "model's error).\n", r.lag.method);
    md += "\n| engine | channel | NRMSE | peak measured | peak computed | peak error | correlation | lag (ms) | corr. at lag |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& e : r.engines) {
      const std::string name = e.engine + (e.calibrated ? " (calibrated)" : "");
      if (!e.skipped_reason.empty()) {
        md += fmt::format("| {} | skipped: {} | | | | | | | |\n", name, e.skipped_reason);
        continue;
      }
      for (const auto& m : e.comparison.channels) {
        md += fmt::format("| {} | {} | {:.4f} | {} | {} | {:+.1f} % | {:.4f} | {:+.1f} | {:.4f} |\n", name, m.channel, m.nrmse,
                          Scaled(m, m.peak_measured), Scaled(m, m.peak_computed), 100.0 * m.peak_error_rel, m.correlation,
                          1e3 * m.lag_s, m.correlation_at_lag);
      }
    }
    md += "\n";
    for (const auto& e : r.engines) {
      if (!e.skipped_reason.empty() || !e.comparison.has_sliding) continue;
      const SlidingError& s = e.comparison.sliding;
      md += fmt::format("- {}{}: permanent sliding measured {:.3f} mm, computed {:.3f} mm, error {:+.3f} mm ({:+.1f} %); run "
                        "{:.3f} s\n",
                        e.engine, e.calibrated ? " (calibrated)" : "", 1e3 * s.measured, 1e3 * s.computed, 1e3 * s.error,
                        100.0 * s.error_rel, e.wall_time_s);
    }
    for (const auto& e : r.engines) {
      if (!e.plot.empty()) md += fmt::format("\n![{}{}]({})\n", e.engine, e.calibrated ? " calibrated" : "", e.plot);
    }
    md += "\n";
  }
  md += report.calibration_markdown;
  return md;
}

}  // namespace slidelab::cli
