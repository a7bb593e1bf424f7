#include "cli/compare/compare_report.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/base/atomic_file.h"

namespace slidelab::cli {

namespace {

std::string StatusName(EngineStatus status) {
  switch (status) {
    case EngineStatus::kRan: return "ran";
    case EngineStatus::kSkipped: return "skipped";
    case EngineStatus::kRunFailed: return "run failed";
  }
  return "?";
}

nlohmann::ordered_json JsonNumber(double value) {
  if (std::isfinite(value)) return value;
  return nullptr;  // JSON has no infinity: an undefined relative metric (zero reference)
}

std::string Number(double value) {
  if (std::isinf(value)) return "inf";
  if (std::isnan(value)) return "nan";
  return fmt::format("{:.4g}", value);
}

double FinalValue(const Result& result, const std::string& channel) { return result.column(channel).back(); }

// The engine's verdict: FAIL if one failed, pass if one was judged, else not judged.
std::string EngineVerdict(const EngineOutcome& outcome) {
  bool judged = false;
  for (const auto& verdict : outcome.verdicts) {
    if (verdict.state == VerdictState::kFail) return "FAIL";
    judged = judged || verdict.state == VerdictState::kPass;
  }
  return judged ? "pass" : "not judged";
}

const Verdict* FindVerdict(const EngineOutcome& outcome, const std::string& key) {
  for (const auto& verdict : outcome.verdicts) {
    if (verdict.key == key) return &verdict;
  }
  return nullptr;
}

std::string LowPassText(const CompareSettings& settings) {
  if (settings.lowpass_hz <= 0) return "none";
  return fmt::format("{} Hz (zero-phase 2nd-order Butterworth, forward and backward; acceleration channels only)",
                     Number(settings.lowpass_hz));
}

}  // namespace

const EngineOutcome* CompareRun::reference_outcome() const {
  for (const auto& outcome : engines) {
    if (outcome.engine == reference) return &outcome;
  }
  return nullptr;
}

bool CompareRun::failed() const {
  for (const auto& outcome : engines) {
    if (AnyFailed(outcome.verdicts)) return true;
  }
  return false;
}

bool CompareRun::any_run_failed() const {
  for (const auto& outcome : engines) {
    if (outcome.status == EngineStatus::kRunFailed) return true;
  }
  return false;
}

int CompareRun::judged_count() const {
  int count = 0;
  for (const auto& outcome : engines) {
    for (const auto& verdict : outcome.verdicts) count += verdict.state != VerdictState::kNotJudged;
  }
  return count;
}

std::string OverallVerdict(const CompareRun& run) {
  if (run.failed()) return "FAIL";
  return run.judged_count() > 0 ? "PASS" : "NOT JUDGED";
}

std::string CompareMarkdown(const CompareRun& run) {
  std::ostringstream md;
  md << "# Compare: " << run.scenario.name << "\n\n";
  if (!run.scenario.description.empty()) md << run.scenario.description << "\n\n";
  md << "- scenario file: `" << run.scenario.source_file << "`\n";
  md << "- reference: **" << run.reference << "**; every metric is on its output time base (linear interpolation)\n";
  md << "- low-pass before the acceleration RMS: " << LowPassText(run.settings) << "\n";
  md << "- slip events match within " << Number(run.settings.event_window_s) << " s, same kind and direction\n";
  md << "- metrics window (sliding peak-to-peak, channel RMS): " << DescribeWindow(run.window)
     << "; permanent sliding, events and energies are of the whole run\n";
  int failed = 0;
  for (const auto& outcome : run.engines) {
    for (const auto& verdict : outcome.verdicts) failed += verdict.state == VerdictState::kFail;
  }
  md << "\n**Verdict: " << OverallVerdict(run) << "** (" << run.judged_count() << " tolerances judged, " << failed
     << " failed)\n\n";

  md << "## Runs\n\n";
  md << "| engine | status | permanent sliding (mm) | sliding peak-to-peak (mm) | slip episodes | energy_input (J) | "
        "energy_transmitted (J) | energy_friction (J) | wall time (s) |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& outcome : run.engines) {
    if (outcome.status != EngineStatus::kRan) {
      md << "| " << outcome.engine << " | " << StatusName(outcome.status) << " | - | - | - | - | - | - | - |\n";
      continue;
    }
    const Summary& s = *outcome.summary;
    const Result& r = *outcome.result;
    md << "| " << outcome.engine << (outcome.engine == run.reference ? " (reference)" : "") << " | ran | "
       << fmt::format("{:.3f}", s.permanent_sliding * 1e3) << " | " << fmt::format("{:.3f}", s.sliding_peak_to_peak * 1e3)
       << " | " << s.slip_episodes << " | " << fmt::format("{:.3f}", FinalValue(r, "energy_input")) << " | "
       << fmt::format("{:.3f}", FinalValue(r, "energy_transmitted")) << " | "
       << fmt::format("{:.3f}", FinalValue(r, "energy_friction")) << " | " << fmt::format("{:.3f}", r.wall_time_s)
       << " |\n";
  }

  std::vector<const EngineOutcome*> compared;
  for (const auto& outcome : run.engines) {
    if (outcome.metrics) compared.push_back(&outcome);
  }
  if (!compared.empty()) {
    md << "\n## Metrics against " << run.reference << "\n\n";
    md << "Each cell: the value, then its verdict and tolerance when one applies "
          "(`[default]`: a physics engine's documented default). inf: relative to a zero reference.\n\n";
    md << "| metric | unit |";
    for (const auto* outcome : compared) md << " " << outcome->engine << " |";
    md << "\n|---|---|";
    for (std::size_t i = 0; i < compared.size(); ++i) md << "---:|";
    md << "\n";
    const std::vector<MetricValue> first = MetricValues(*compared.front()->metrics);
    for (const auto& metric : first) {
      md << "| " << metric.key << " | " << metric.unit << " |";
      for (const auto* outcome : compared) {
        std::string cell = "-";
        for (const auto& value : MetricValues(*outcome->metrics)) {
          if (value.key == metric.key) cell = Number(value.value);
        }
        if (const Verdict* verdict = FindVerdict(*outcome, metric.key)) {
          const std::string state = verdict->state == VerdictState::kFail ? "**FAIL**" : VerdictName(verdict->state);
          cell += " " + state + " (<= " + Number(verdict->limit) + (verdict->from_default ? " [default]" : "") + ")";
        }
        md << " " << cell << " |";
      }
      md << "\n";
    }
    md << "\nEvents (slip starts and ends): ";
    for (const auto* outcome : compared) {
      const auto& e = outcome->metrics->events;
      md << "\n- " << outcome->engine << ": " << e.matched << " of " << e.reference_events << " reference events matched, "
         << e.missing << " missing, " << e.extra << " extra; mean signed shift " << Number(e.mean_shift)
         << " s (candidate later > 0), mean absolute shift " << Number(e.mean_abs_shift) << " s";
    }
    md << "\n";
  }

  md << "\n## Verdicts\n\n";
  for (const auto& outcome : run.engines) {
    if (outcome.engine == run.reference || outcome.status != EngineStatus::kRan) continue;
    md << "- **" << outcome.engine << "**: " << EngineVerdict(outcome);
    if (outcome.verdicts.empty()) {
      md << " - no tolerance given for it in compare.tolerances." << outcome.engine
         << ": a formulation expected to differ from the reference is reported, not judged";
    }
    md << "\n";
    for (const auto& verdict : outcome.verdicts) {
      md << "  - " << verdict.key << " = " << Number(verdict.value) << " " << verdict.unit << ", tolerance "
         << Number(verdict.limit) << (verdict.from_default ? " (default)" : " (scenario)") << ": "
         << VerdictName(verdict.state);
      if (!verdict.reason.empty()) md << " - " << verdict.reason;
      md << "\n";
    }
  }

  bool any_skipped = false;
  for (const auto& outcome : run.engines) any_skipped = any_skipped || outcome.status != EngineStatus::kRan;
  if (any_skipped) {
    md << "\n## Skipped engines\n\n";
    for (const auto& outcome : run.engines) {
      if (outcome.status == EngineStatus::kRan) continue;
      md << "- " << outcome.engine << " (" << StatusName(outcome.status) << "): " << outcome.reason << "\n";
    }
  }

  md << "\n## Plots\n\n";
  if (!run.plots_note.empty()) md << run.plots_note << "\n\n";
  for (const auto& plot : run.plots) md << "### " << plot.title << "\n\n![" << plot.title << "](" << plot.file << ")\n\n";
  return md.str();
}

nlohmann::ordered_json CompareJson(const CompareRun& run) {
  nlohmann::ordered_json j;
  j["scenario"] = run.scenario.name;
  j["scenario_file"] = run.scenario.source_file;
  j["reference"] = run.reference;
  j["verdict"] = OverallVerdict(run);
  j["settings"] = {{"lowpass_hz", run.settings.lowpass_hz},
                   {"event_window_s", run.settings.event_window_s},
                   {"zoom_s", {run.zoom.start, run.zoom.end}}};
  j["window_s"] = run.window ? nlohmann::ordered_json::array({run.window->start, run.window->end})
                             : nlohmann::ordered_json("whole run");
  j["engines"] = nlohmann::ordered_json::array();
  for (const auto& outcome : run.engines) {
    nlohmann::ordered_json e;
    e["engine"] = outcome.engine;
    e["status"] = StatusName(outcome.status);
    if (!outcome.reason.empty()) e["reason"] = outcome.reason;
    if (outcome.status == EngineStatus::kRan) {
      e["csv"] = outcome.csv;
      e["json"] = outcome.json;
      const Summary& s = *outcome.summary;
      e["permanent_sliding_m"] = s.permanent_sliding;
      e["sliding_peak_to_peak_m"] = s.sliding_peak_to_peak;
      e["slip_episodes"] = s.slip_episodes;
      e["peaks_method"] = s.peaks_method;
      for (const char* channel : {"energy_input", "energy_transmitted", "energy_friction"}) {
        e[std::string(channel) + "_j"] = FinalValue(*outcome.result, channel);
        e[std::string(channel) + "_J"] = e[std::string(channel) + "_j"];  // the old name, until slidelab 0.2.0
      }
    }
    if (outcome.metrics) {
      const CompareMetrics& m = *outcome.metrics;
      e["overlap_s"] = {m.overlap_start, m.overlap_end};
      nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
      for (const auto& value : MetricValues(m)) metrics[value.key] = {{"value", JsonNumber(value.value)}, {"unit", value.unit}};
      e["metrics"] = metrics;
      e["channels"] = nlohmann::ordered_json::array();
      for (const auto& channel : m.channels) {
        e["channels"].push_back({{"channel", channel.channel}, {"unit", channel.unit}, {"rms", channel.rms},
                                 {"reference_range", channel.reference_range}, {"nrmse", JsonNumber(channel.nrmse)},
                                 {"low_passed", channel.low_passed}});
      }
      e["events"] = {{"reference_events", m.events.reference_events}, {"candidate_events", m.events.candidate_events},
                     {"matched", m.events.matched}, {"missing", m.events.missing}, {"extra", m.events.extra},
                     {"mean_abs_shift_s", m.events.mean_abs_shift}, {"max_abs_shift_s", m.events.max_abs_shift},
                     {"mean_shift_s", m.events.mean_shift}, {"first_slip_shift_s", JsonNumber(m.events.first_slip_shift)}};
      e["verdict"] = EngineVerdict(outcome);
      e["verdicts"] = nlohmann::ordered_json::array();
      for (const auto& verdict : outcome.verdicts) {
        nlohmann::ordered_json v = {{"key", verdict.key}, {"value", JsonNumber(verdict.value)}, {"unit", verdict.unit},
                                    {"tolerance", verdict.limit},
                                    {"source", verdict.from_default ? "default" : "scenario"},
                                    {"verdict", VerdictName(verdict.state)}};
        if (!verdict.reason.empty()) v["reason"] = verdict.reason;
        e["verdicts"].push_back(v);
      }
    }
    j["engines"].push_back(e);
  }
  j["plots"] = nlohmann::ordered_json::array();
  for (const auto& plot : run.plots) j["plots"].push_back({{"title", plot.title}, {"file", plot.file}});
  if (!run.plots_note.empty()) j["plots_note"] = run.plots_note;
  return j;
}

CompareFiles WriteCompareReport(const CompareRun& run, const std::string& out_dir) {
  const std::filesystem::path dir(out_dir);
  CompareFiles files{(dir / (run.scenario.name + ".compare.md")).string(), (dir / (run.scenario.name + ".compare.json")).string()};
  // Both written out before either is renamed, so a full disk replaces neither (the report of one
  // run beside the JSON of another); a failed second rename leaves neither.
  AtomicFile markdown(files.markdown), json(files.json);
  markdown.Write(CompareMarkdown(run));
  json.Write(CompareJson(run).dump(2) + "\n");
  markdown.Prepare();
  json.Prepare();
  markdown.Commit();
  try {
    json.Commit();
  } catch (const std::exception&) {
    std::remove(files.markdown.c_str());
    std::remove(files.json.c_str());
    throw;
  }
  return files;
}

}  // namespace slidelab::cli
