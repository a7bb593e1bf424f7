#pragma once
// Metrics between two Results of one scenario (docs/compare.md): the candidate is put on the
// reference's output time base by linear interpolation, then sliding, accelerations, slip events and
// energies are compared. Pure functions: no files, no engines.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/model/metrics_window.h"
#include "core/model/result.h"
#include "core/signal/interpolation.h"

namespace slidelab {

struct CompareSettings {
  double lowpass_hz = 0.0;      // Hz, zero-phase low-pass of the acceleration channels; 0 = none
  double event_window_s = 0.1;  // s, largest time shift at which two slip events still match
  // The channels' RMS and NRMSE and the sliding peak-to-peak are over this span (nullopt: the whole
  // overlap); values at the end, events and energies stay of the whole run.
  std::optional<MetricsWindow> window;
};

// A scalar of each run and their difference.
struct ScalarDifference {
  double reference = 0.0;
  double candidate = 0.0;
  double abs_diff = 0.0;  // |candidate - reference|, in the quantity's unit
  // |candidate - reference| / |reference|; 0 when both are 0, +inf when only the reference is 0.
  double rel_diff = 0.0;
};

// One channel on the reference's time base.
struct ChannelDifference {
  std::string channel;
  std::string unit;
  double rms = 0.0;              // RMS of (candidate - reference), channel unit
  double reference_range = 0.0;  // max - min of the reference, channel unit
  // rms / reference_range; 0 when rms is 0, +inf when the reference range is 0 and rms is not.
  double nrmse = 0.0;
  bool low_passed = false;       // whether both were low-passed first
};

struct EventMatchSummary {
  int reference_events = 0;
  int candidate_events = 0;
  int matched = 0;
  int missing = 0;  // reference events with no candidate event of the same kind and direction in the window
  int extra = 0;    // candidate events left unmatched
  double mean_abs_shift = 0.0;  // s, over the matched pairs (0 when none matched)
  double max_abs_shift = 0.0;   // s
  double mean_shift = 0.0;      // s, signed (candidate later > 0)
  // s, |shift| of the first slip start; 0 when neither slips, +inf when only one does.
  double first_slip_shift = 0.0;
};

struct CompareMetrics {
  std::string reference_engine;
  std::string candidate_engine;
  double overlap_start = 0.0;  // s, the part of the reference's time base the candidate covers
  double overlap_end = 0.0;    // s
  ScalarDifference permanent_sliding;     // m, sliding_disp at the end
  ScalarDifference sliding_peak_to_peak;  // m, max - min of sliding_disp
  std::vector<ChannelDifference> channels;  // sliding_disp, base_acc, plate1_acc, ...
  EventMatchSummary events;
  ScalarDifference energy_input;        // J, at the end
  ScalarDifference energy_transmitted;  // J
  ScalarDifference energy_friction;     // J
};

// Zero-phase low-pass (core/signal/butterworth.h, second-order run forward then backward: fourth
// order, no lag) of samples spaced `dt` s, cut-off `cutoff_hz`, each pass started at its first
// sample (the end values held before it). Throws
// std::invalid_argument unless 0 < cutoff < Nyquist.
std::vector<double> LowPassZeroPhase(const std::vector<double>& values, double dt, double cutoff_hz);

// RMS of candidate - reference and its NRMSE against the reference's range (see ChannelDifference).
ChannelDifference ChannelRms(const std::vector<double>& reference, const std::vector<double>& candidate);

// Matches events one by one: in time order, each reference event takes the nearest unmatched
// candidate event of the same kind and direction within `window_s`.
EventMatchSummary MatchEvents(const std::vector<Event>& reference, const std::vector<Event>& candidate,
                              double window_s);

ScalarDifference Difference(double reference, double candidate);

// Every metric of candidate against reference. Throws std::invalid_argument when either has no rows
// or they do not overlap in time.
CompareMetrics CompareResults(const Result& reference, const Result& candidate, const CompareSettings& settings);

// A metric by its tolerance key (docs/compare.md), with its unit.
struct MetricValue {
  std::string key;
  std::string unit;
  double value = 0.0;
};
// Every metric in report order; nrmse_plate_acc and rms_plate_acc are the largest over the plates.
std::vector<MetricValue> MetricValues(const CompareMetrics& metrics);

}  // namespace slidelab
