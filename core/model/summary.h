#pragma once
// The numbers a user reads first from a run (docs/physics.md, issue: outputs), from its channels and events.

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

#include "core/model/metrics_window.h"
#include "core/model/result.h"

namespace slidelab {

struct Summary {
  double permanent_sliding = 0.0;      // m, sliding_disp at the end
  bool ended_sticking = true;
  double max_abs_sliding = 0.0;        // m
  double sliding_peak_to_peak = 0.0;   // m
  int slip_episodes = 0;
  std::optional<double> first_slip_time;   // s
  std::optional<double> table_acc_at_first_slip;  // m/s^2, the table acceleration at the first slip
  double rigid_yield_acc = 0.0;        // m/s^2, g (mu_s cos - sin)
  std::vector<std::pair<std::string, double>> peak_abs_acc;  // per acceleration channel, m/s^2
  double peak_rod_stress = 0.0;        // Pa, max |rod_stress|
  std::vector<std::pair<std::string, double>> energy_final;  // J, each energy channel at the end
  double max_abs_residual = 0.0;       // J
  double relative_residual = 0.0;      // max|residual| / (max|input| + friction + damping at the end)
  std::vector<double> natural_frequencies_hz;
  std::string peaks_method = kPeaksOverRows;  // the Result's: how its peaks were taken
  // The peaks, max |sliding| and its peak-to-peak are over this window (nullopt: the whole run);
  // the other figures are always of the whole run.
  std::optional<MetricsWindow> window;
};

// Peaks are the largest |value| over the rows and the values the engine located between them
// (Result::between_rows), inside `window` when one is given.
Summary Summarize(const Result& result, const std::optional<MetricsWindow>& window = std::nullopt);
// The run JSON's summary keys (docs/outputs.md), each renamed key's old name beside it.
nlohmann::ordered_json SummaryToJson(const Summary& summary);

// A summary key renamed so that one quantity has one name across outputs, its unit in the name.
// SummaryToJson writes the old name too, with the same value, and ReadSummary reads either, until
// slidelab kRenamedKeysDroppedIn (docs/outputs.md: Renamed).
struct RenamedKey {
  const char* name;
  const char* old_name;
};
inline constexpr const char* kRenamedKeysDroppedIn = "0.2.0";
const std::vector<RenamedKey>& RenamedSummaryKeys();

}  // namespace slidelab
