#include "core/lab/validation_metrics.h"

#include <algorithm>
#include <cmath>

namespace slidelab {

namespace {

double Interpolate(const std::vector<double>& values, double index) {
  if (values.empty()) return 0.0;
  if (index <= 0.0) return values.front();
  const double last = static_cast<double>(values.size() - 1);
  if (index >= last) return values.back();
  const auto i = static_cast<std::size_t>(index);
  const double f = index - static_cast<double>(i);
  return values[i] * (1.0 - f) + values[i + 1] * f;
}

}  // namespace

double ShiftedCorrelation(const std::vector<double>& a, const std::vector<double>& b, int shift) {
  const long n = static_cast<long>(std::min(a.size(), b.size()));
  const long first = std::max(0L, -static_cast<long>(shift));
  const long last = std::min(n, n - shift);  // i + shift < n
  if (last - first < 3) return 0.0;
  double sa = 0, sb = 0;
  for (long i = first; i < last; ++i) {
    sa += a[i + shift];
    sb += b[i];
  }
  const double count = static_cast<double>(last - first);
  const double ma = sa / count, mb = sb / count;
  double sab = 0, saa = 0, sbb = 0;
  for (long i = first; i < last; ++i) {
    const double da = a[i + shift] - ma, db = b[i] - mb;
    sab += da * db;
    saa += da * da;
    sbb += db * db;
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

double PearsonCorrelation(const std::vector<double>& a, const std::vector<double>& b) { return ShiftedCorrelation(a, b, 0); }

ChannelMetrics CompareChannel(const std::string& channel, const std::string& unit, const std::vector<double>& measured,
                              const std::vector<double>& computed, double dt, double max_lag) {
  ChannelMetrics m;
  m.channel = channel;
  m.unit = unit;
  const std::size_t n = std::min(measured.size(), computed.size());
  double sum_m2 = 0, sum_e2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum_m2 += measured[i] * measured[i];
    sum_e2 += (computed[i] - measured[i]) * (computed[i] - measured[i]);
    m.peak_measured = std::max(m.peak_measured, std::abs(measured[i]));
    m.peak_computed = std::max(m.peak_computed, std::abs(computed[i]));
  }
  m.rms_measured = n ? std::sqrt(sum_m2 / static_cast<double>(n)) : 0.0;
  const double rms_error = n ? std::sqrt(sum_e2 / static_cast<double>(n)) : 0.0;
  m.nrmse = m.rms_measured > 0 ? rms_error / m.rms_measured : (rms_error > 0 ? INFINITY : 0.0);
  m.peak_error = m.peak_computed - m.peak_measured;
  m.peak_error_rel = m.peak_measured > 0 ? m.peak_error / m.peak_measured : 0.0;
  m.correlation = PearsonCorrelation(measured, computed);

  // The best whole-sample shift, then a parabola through it and its neighbours.
  const int max_shift = std::max(1, static_cast<int>(std::floor(max_lag / dt)));
  std::vector<double> corr(2 * max_shift + 1);
  int best = 0;
  for (int k = -max_shift; k <= max_shift; ++k) {
    corr[k + max_shift] = ShiftedCorrelation(measured, computed, k);
    if (corr[k + max_shift] > corr[best + max_shift]) best = k;
  }
  double offset = 0.0;
  if (best > -max_shift && best < max_shift) {
    const double left = corr[best - 1 + max_shift], mid = corr[best + max_shift], right = corr[best + 1 + max_shift];
    const double curvature = left - 2.0 * mid + right;
    if (curvature < 0) offset = 0.5 * (left - right) / curvature;
  }
  m.lag_s = (static_cast<double>(best) + offset) * dt;
  m.lag_correlation_s = m.lag_s;
  m.correlation_at_lag = PearsonCorrelation(Advance(measured, dt, m.lag_s), computed);
  return m;
}

SlidingError PermanentSlidingError(const std::vector<double>& measured, const std::vector<double>& computed, double dt,
                                   double window) {
  auto tail_mean = [&](const std::vector<double>& x) {
    const std::size_t count = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(window / dt)), 1, x.size());
    double sum = 0.0;
    for (std::size_t i = x.size() - count; i < x.size(); ++i) sum += x[i];
    return sum / static_cast<double>(count);
  };
  SlidingError e;
  if (measured.empty() || computed.empty()) return e;
  e.measured = tail_mean(measured);
  e.computed = tail_mean(computed);
  e.error = e.computed - e.measured;
  e.error_rel = std::abs(e.measured) > 0 ? e.error / std::abs(e.measured) : 0.0;
  return e;
}

std::vector<double> ChannelOnRecordingTimes(const Result& result, const std::string& channel, double dt, std::size_t rows,
                                            double delay) {
  const std::vector<double>& time = result.column("time");
  const std::vector<double>& values = result.column(channel);
  std::vector<double> out(rows);
  const double step = time.size() > 1 ? (time.back() - time.front()) / static_cast<double>(time.size() - 1) : dt;
  for (std::size_t i = 0; i < rows; ++i) out[i] = Interpolate(values, (static_cast<double>(i) * dt - delay - time.front()) / step);
  return out;
}

std::vector<double> Advance(const std::vector<double>& values, double dt, double lag) {
  std::vector<double> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = Interpolate(values, static_cast<double>(i) + lag / dt);
  return out;
}

RunComparison CompareRun(const Result& result, const std::vector<LabChannel>& measured, double dt, double max_lag,
                         double sliding_window, const ResponseLag* lag) {
  RunComparison out;
  for (const LabChannel& channel : measured) {
    if (channel.name == "table_acc") continue;  // the drive itself
    const std::vector<double> computed = ChannelOnRecordingTimes(result, channel.name, dt, channel.values.size());
    ChannelMetrics m = CompareChannel(channel.name, channel.si_unit, channel.values, computed, dt, max_lag);
    if (lag && lag->found) {
      m.lag_s = lag->lag_s;
      m.lag_method = channel.name == "base_acc" ? "stick intervals" : "stick intervals of base_acc (one logger)";
      m.correlation_at_lag = PearsonCorrelation(Advance(channel.values, dt, m.lag_s), computed);
    }
    out.channels.push_back(m);
    if (channel.name == "sliding_disp") {
      out.has_sliding = true;
      out.sliding = PermanentSlidingError(channel.values, computed, dt, sliding_window);
    }
  }
  return out;
}

}  // namespace slidelab
