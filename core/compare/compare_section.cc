#include "core/compare/compare_section.h"

namespace slidelab {

const std::vector<MetricKey>& CompareMetricKeys() {
  static const std::vector<MetricKey> keys = {
      {"permanent_sliding_abs", "m", "|difference| of sliding_disp at the end"},
      {"permanent_sliding_rel", "1", "the same over |reference's permanent sliding|"},
      {"sliding_peak_to_peak_abs", "m", "|difference| of max - min of sliding_disp"},
      {"sliding_peak_to_peak_rel", "1", "the same over the reference's peak-to-peak"},
      {"nrmse_sliding_disp", "1", "RMS of the sliding_disp difference over the reference's range (max - min)"},
      {"rms_sliding_disp", "m", "RMS of the sliding_disp difference"},
      {"nrmse_base_acc", "1", "RMS of the base_acc difference over the reference's range"},
      {"rms_base_acc", "m/s2", "RMS of the base_acc difference"},
      {"nrmse_plate_acc", "1", "largest over the plates of the plateK_acc NRMSE"},
      {"rms_plate_acc", "m/s2", "largest over the plates of the plateK_acc RMS difference"},
      {"first_slip_shift", "s", "|time shift| of the first slip start (inf when only one of the two slips)"},
      {"event_shift_mean", "s", "mean |time shift| of the matched slip events"},
      {"event_shift_max", "s", "largest |time shift| of the matched slip events"},
      {"events_unmatched", "count", "slip events missing from the candidate plus extra ones in it"},
      {"energy_input_abs", "J", "|difference| of energy_input at the end"},
      {"energy_input_rel", "1", "the same over |reference's energy_input|"},
      {"energy_transmitted_abs", "J", "|difference| of energy_transmitted at the end"},
      {"energy_transmitted_rel", "1", "the same over |reference's energy_transmitted|"},
      {"energy_friction_abs", "J", "|difference| of energy_friction at the end"},
      {"energy_friction_rel", "1", "the same over |reference's energy_friction|"},
  };
  return keys;
}

SectionSpec CompareSectionSpec() {
  SectionSpec spec;
  spec.path = "compare";
  spec.doc = "slidelab compare: reference engine, metric settings, plot zoom and per-engine tolerances (docs/compare.md)";
  spec.options = {
      {"reference", std::string("coupled"), "engine the others are compared against (--reference overrides)", {}, {}, {}},
      {"lowpass_hz", 0.0, "Hz, zero-phase low-pass of the acceleration channels before their RMS; 0 = none", {}, 0.0, {}},
      {"event_window", 0.1, "s, largest time shift at which two slip events still match", {}, 0.0, {}},
      {"zoom_start", 10.2, "s, start of the zoomed plots (the study's figure 7)", {}, 0.0, {}},
      {"zoom_end", 11.3, "s, end of the zoomed plots", {}, 0.0, {}},
      {"window.start", 0.0, "s, start of the metrics window (either key sets one; --window overrides)", {}, 0.0, {}},
      {"window.end", 0.0, "s, end of the metrics window; 0 = the run's end", {}, 0.0, {}},
  };
  for (const auto& metric : CompareMetricKeys()) {
    spec.options.push_back({"tolerances.*." + metric.key, 0.0,
                            "largest allowed " + metric.key + " (" + metric.unit + ") of that engine: " + metric.doc,
                            {}, 0.0, {}});
  }
  return spec;
}

CompareSettings CompareSettingsOf(const Scenario& scenario) {
  const SectionSpec spec = CompareSectionSpec();
  CompareSettings settings;
  settings.lowpass_hz = SectionNumber(scenario, spec, "lowpass_hz");
  settings.event_window_s = SectionNumber(scenario, spec, "event_window");
  return settings;
}

std::optional<MetricsWindow> CompareWindowOf(const Scenario& scenario) {
  const SectionSpec spec = CompareSectionSpec();
  if (!SectionHas(scenario, spec, "window.start") && !SectionHas(scenario, spec, "window.end")) return std::nullopt;
  MetricsWindow window{SectionNumber(scenario, spec, "window.start"), SectionNumber(scenario, spec, "window.end")};
  if (window.end == 0.0) window.end = scenario.excitation.end_time();
  return window;
}

ZoomWindow ZoomWindowOf(const Scenario& scenario) {
  const SectionSpec spec = CompareSectionSpec();
  return {SectionNumber(scenario, spec, "zoom_start"), SectionNumber(scenario, spec, "zoom_end")};
}

}  // namespace slidelab
