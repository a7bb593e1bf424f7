#include "core/lab/response_lag.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace slidelab {

namespace {

double Median(std::vector<double> x) {
  if (x.empty()) return 0.0;
  const auto middle = x.begin() + static_cast<long>(x.size() / 2);
  std::nth_element(x.begin(), middle, x.end());
  return *middle;
}

double Interpolate(const std::vector<double>& values, double index) {
  if (index <= 0.0) return values.front();
  const double last = static_cast<double>(values.size() - 1);
  if (index >= last) return values.back();
  const auto i = static_cast<std::size_t>(index);
  const double f = index - static_cast<double>(i);
  return values[i] * (1.0 - f) + values[i + 1] * f;
}

// Sum over the stick rows of (base - table(i - shift) - c)^2 with the best constant c (the sensors'
// offsets differ).
double Mismatch(const std::vector<double>& base, const std::vector<double>& table, const std::vector<std::size_t>& rows,
                double shift) {
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i : rows) {
    const double d = base[i] - Interpolate(table, static_cast<double>(i) - shift);
    sum += d;
    sum2 += d * d;
  }
  return sum2 - sum * sum / static_cast<double>(rows.size());
}

}  // namespace

double EstimateWhiteNoise(const std::vector<double>& values, int window) {
  if (values.size() < 8) return 0.0;
  std::vector<double> third;
  third.reserve(values.size());
  for (std::size_t i = 1; i + 2 < values.size(); ++i) {
    third.push_back(std::abs(values[i + 2] - 3.0 * values[i + 1] + 3.0 * values[i] - values[i - 1]));
  }
  // Per window the robust scale; the quiet windows (within 1.5 times the quietest) give the noise,
  // since a vibrating plate's signal also has third differences.
  window = std::max(window, 16);
  std::vector<double> scales;
  for (std::size_t first = 0; first < third.size(); first += window) {
    const std::size_t last = std::min(third.size(), first + window);
    if (last - first < static_cast<std::size_t>(window) / 2 && !scales.empty()) break;
    scales.push_back(1.4826 * Median(std::vector<double>(third.begin() + first, third.begin() + last)) / std::sqrt(20.0));
  }
  std::sort(scales.begin(), scales.end());
  std::vector<double> quiet;
  for (double s : scales) {
    if (s <= 1.5 * scales.front()) quiet.push_back(s);
  }
  return Median(quiet);
}

std::vector<bool> StickRows(const std::vector<double>& sliding, double band, int half_window, int margin) {
  const long n = static_cast<long>(sliding.size());
  std::vector<bool> quiet(sliding.size(), false);
  for (long i = half_window; i + half_window < n; ++i) {
    const auto first = sliding.begin() + (i - half_window), last = sliding.begin() + (i + half_window + 1);
    const auto [low, high] = std::minmax_element(first, last);
    quiet[i] = *high - *low <= band;
  }
  // Erode: a row counts when every row within `margin` of it is quiet.
  std::vector<bool> stick(sliding.size(), false);
  long run = 0;  // quiet rows ending at i
  std::vector<long> quiet_before(sliding.size());
  for (long i = 0; i < n; ++i) quiet_before[i] = run = quiet[i] ? run + 1 : 0;
  for (long i = margin; i + margin < n; ++i) stick[i] = quiet_before[i + margin] >= 2 * margin + 1;
  return stick;
}

ResponseLag StickIntervalLag(const ProcessedRecording& processed, double max_lag) {
  ResponseLag out;
  const LabChannel* base = processed.find("base_acc");
  const LabChannel* sliding = processed.find("sliding_disp");
  if (!base || !sliding) {
    out.method = "none: the recording has no base_acc and sliding_disp (a fixed-base test has no stick interval)";
    return out;
  }
  const double dt = processed.recording->dt;
  // The LVDT is still when its reading stays within 6 noise standard deviations over 50 ms (the range of
  // 11 white-noise samples stays below 6 sigma 99.9 % of the time); rows within 40 ms of a slip are left
  // out, because a slip starts and ends slowly (its relative displacement grows as t^2 or t^3).
  const double noise = EstimateWhiteNoise(sliding->values, static_cast<int>(std::lround(0.5 / dt)));
  const double band = std::max(6.0 * noise, 1e-5);  // m; the floor: a noise-free recording
  const int half_window = std::max(1, static_cast<int>(std::lround(0.025 / dt)));
  const int margin = std::max(1, static_cast<int>(std::lround(0.04 / dt)));
  const std::vector<bool> stick = StickRows(sliding->values, band, half_window, margin);
  std::vector<std::size_t> rows;
  int intervals = 0;
  for (std::size_t i = 0; i < stick.size(); ++i) {
    if (!stick[i]) continue;
    if (i == 0 || !stick[i - 1]) ++intervals;
    rows.push_back(i);
  }
  out.rows = static_cast<int>(rows.size());
  out.seconds = dt * static_cast<double>(rows.size());
  out.window = fmt::format("{} stick intervals, {:.2f} s in all (LVDT within {:.3g} mm over 50 ms, 40 ms margins)",
                           intervals, out.seconds, 1e3 * band);
  // The table must move during them, or there is nothing to time.
  double table_sum = 0.0, table_sum2 = 0.0;
  for (std::size_t i : rows) {
    table_sum += processed.table_acc[i];
    table_sum2 += processed.table_acc[i] * processed.table_acc[i];
  }
  const double count = static_cast<double>(std::max<std::size_t>(rows.size(), 1));
  const double table_spread = std::sqrt(std::max(0.0, table_sum2 / count - table_sum * table_sum / (count * count)));
  if (rows.size() < 20 || table_spread < 10.0 * EstimateWhiteNoise(processed.table_acc, static_cast<int>(std::lround(0.5 / dt)))) {
    out.method = "none: too few stick rows with table motion to time base_acc against table_acc";
    return out;
  }

  // Every whole-sample shift within +-max_lag, then a golden-section search between the best one's
  // neighbours (the mismatch is quadratic in the fraction of a sample between two of them).
  const int max_shift = std::max(1, static_cast<int>(std::floor(max_lag / dt)));
  int best = 0;
  double best_cost = INFINITY;
  for (int k = -max_shift; k <= max_shift; ++k) {
    const double cost = Mismatch(base->values, processed.table_acc, rows, k);
    if (cost < best_cost) best_cost = cost, best = k;
  }
  double a = best - 1.0, b = best + 1.0;
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
  double f1 = Mismatch(base->values, processed.table_acc, rows, x1), f2 = Mismatch(base->values, processed.table_acc, rows, x2);
  for (int iteration = 0; iteration < 40; ++iteration) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - ratio * (b - a);
      f1 = Mismatch(base->values, processed.table_acc, rows, x1);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + ratio * (b - a);
      f2 = Mismatch(base->values, processed.table_acc, rows, x2);
    }
  }
  out.found = true;
  out.lag_s = 0.5 * (a + b) * dt;
  out.method = "stick intervals: base_acc against table_acc while the LVDT is still";
  return out;
}

}  // namespace slidelab
