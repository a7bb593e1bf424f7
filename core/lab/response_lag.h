#pragma once
// The delay of a recording's response channels against its table channel, measured where the model is
// not in question (docs/lab-data.md, "How lags are found"): while the base sticks, the base moves with
// the table whatever the friction, so the measured base acceleration is the table's, late by the
// sensors' delay. The stick intervals are found in the measured LVDT itself (a reading that stays
// within its noise band), and the lag is the shift of the table channel that best matches base_acc
// there. A recording without base_acc and sliding_disp (a fixed-base test) has no such interval.

#include <string>
#include <vector>

#include "core/lab/lab_processing.h"

namespace slidelab {

// The standard deviation of a channel's white noise, from its high-frequency residual: the third
// difference x[i+2] - 3 x[i+1] + 3 x[i] - x[i-1] has variance 20 sigma^2 for white noise and removes a
// smooth signal up to its second derivative; a robust scale (1.4826 MAD) ignores the stick-slip jumps.
// It is taken per `window` rows, and the quiet windows (within 1.5 times the quietest, e.g. the rest
// before and after the motion) give the estimate: a vibrating plate is not smooth at 200 Hz.
double EstimateWhiteNoise(const std::vector<double>& values, int window);

// Rows where the LVDT stays within `band` (m) over +-`half_window` rows, eroded by `margin` rows at
// each end of every interval (the edges of a slip move slowly): the base sticks there.
std::vector<bool> StickRows(const std::vector<double>& sliding, double band, int half_window, int margin);

struct ResponseLag {
  bool found = false;        // false: no stick interval to measure it in (see `method`)
  double lag_s = 0.0;        // s, > 0: the responses are late, measured(t) ~ table(t - lag)
  std::string method;        // how it was found, for the report
  std::string window;        // where: the stick intervals used
  int rows = 0;              // the recording's rows it was measured on
  double seconds = 0.0;      // s, their total duration
};

// The lag of base_acc against table_acc over the stick rows (searched within +-max_lag, refined
// between samples exactly: the table channel is linearly interpolated, so the squared mismatch is a
// quadratic in the fraction of a sample). Not found without base_acc, sliding_disp or enough stick rows.
ResponseLag StickIntervalLag(const ProcessedRecording& processed, double max_lag);

}  // namespace slidelab
