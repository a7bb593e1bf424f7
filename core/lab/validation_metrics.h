#pragma once
// How far a computed channel is from a measured one on the same time base (docs/lab-data.md):
// NRMSE, peak error, correlation, the lag that maximizes the correlation, and for the LVDT the
// permanent sliding error.

#include <string>
#include <vector>

#include "core/lab/lab_recording.h"
#include "core/lab/response_lag.h"
#include "core/model/result.h"

namespace slidelab {

struct ChannelMetrics {
  std::string channel;
  std::string unit;             // SI unit of the channel
  double rms_measured = 0.0;    // unit
  double nrmse = 0.0;           // 1: rms(computed - measured) / rms(measured)
  double peak_measured = 0.0;   // unit, max |measured|
  double peak_computed = 0.0;   // unit, max |computed|
  double peak_error = 0.0;      // unit, peak_computed - peak_measured
  double peak_error_rel = 0.0;  // 1, peak_error / peak_measured
  double correlation = 0.0;     // 1, Pearson's at zero lag
  double lag_s = 0.0;           // s, > 0 when the measured channel is late: measured(t) ~ computed(t - lag)
  double correlation_at_lag = 0.0;  // 1, Pearson's with the measured channel moved back by lag_s
  // s, the lag maximizing the correlation with the run: it absorbs the model's error, so lag_s is the
  // recording's stick-interval lag when there is one (lag_method says which).
  double lag_correlation_s = 0.0;
  std::string lag_method = "correlation with the run";
};

// `max_lag` (s) bounds the lag search; the lag is refined between samples by a parabola through the
// best correlation and its neighbours.
ChannelMetrics CompareChannel(const std::string& channel, const std::string& unit, const std::vector<double>& measured,
                              const std::vector<double>& computed, double dt, double max_lag);

double PearsonCorrelation(const std::vector<double>& a, const std::vector<double>& b);
// Pearson's correlation of a[i + shift] with b[i] over the rows both have.
double ShiftedCorrelation(const std::vector<double>& a, const std::vector<double>& b, int shift);

// The permanent sliding: the mean of sliding_disp over the last `window` s, measured and computed.
struct SlidingError {
  double measured = 0.0;   // m
  double computed = 0.0;   // m
  double error = 0.0;      // m, computed - measured
  double error_rel = 0.0;  // 1, error / |measured| (0 when nothing was measured)
};
SlidingError PermanentSlidingError(const std::vector<double>& measured, const std::vector<double>& computed, double dt,
                                   double window);

// A result's channel at the recording's times (time[0] of the recording is the run's t = 0) minus
// `delay` (s; a response sensor `delay` late reads the channel then), linearly interpolated; outside
// the run it holds the first or last value. Throws std::out_of_range when absent.
std::vector<double> ChannelOnRecordingTimes(const Result& result, const std::string& channel, double dt, std::size_t rows,
                                            double delay = 0.0);

// `values` moved earlier by `lag` s (linear interpolation; the end holds the last value): a channel
// that is `lag` late, realigned.
std::vector<double> Advance(const std::vector<double>& values, double dt, double lag);

// One engine's run against a recording's processed channels.
struct RunComparison {
  std::vector<ChannelMetrics> channels;  // every measured response channel (all but table_acc)
  bool has_sliding = false;              // the recording has sliding_disp
  SlidingError sliding;                  // over the last `sliding_window` s
};
// `measured` are the processed channels on the recording's step `dt`; the run must have each of them
// (std::out_of_range otherwise). Metrics are on the recording's time base as it is (no realignment).
// With a found `lag` (StickIntervalLag), each channel's lag_s is it, shared by the recording's channels
// (one logger), and correlation_at_lag is taken at it.
RunComparison CompareRun(const Result& result, const std::vector<LabChannel>& measured, double dt, double max_lag,
                         double sliding_window, const ResponseLag* lag = nullptr);

}  // namespace slidelab
