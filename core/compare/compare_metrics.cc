#include "core/compare/compare_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/signal/butterworth.h"

namespace slidelab {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool IsAccelerationChannel(const std::string& name) {
  return name.size() > 4 && name.compare(name.size() - 4, 4, "_acc") == 0;
}

}  // namespace

std::vector<double> LowPassZeroPhase(const std::vector<double>& values, double dt, double cutoff_hz) {
  if (!(dt > 0) || !(cutoff_hz > 0) || !(cutoff_hz < 0.5 / dt)) {
    throw std::invalid_argument("low-pass cut-off must be > 0 Hz and below the Nyquist frequency " +
                                std::to_string(0.5 / dt) + " Hz (given " + std::to_string(cutoff_hz) + " Hz)");
  }
  // Two engines' accelerations need not start at zero (a slope's base_acc, a table that is already
  // moving): from rest, both would get a step at the start that is not in either run.
  return ButterworthZeroPhase(values, dt, FilterKind::kLowPass, cutoff_hz, FilterStart::kAtFirstSample);
}

ChannelDifference ChannelRms(const std::vector<double>& reference, const std::vector<double>& candidate) {
  if (reference.empty() || reference.size() != candidate.size()) {
    throw std::invalid_argument("ChannelRms: need two series of the same, non-zero length");
  }
  ChannelDifference out;
  double sum = 0.0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    const double d = candidate[i] - reference[i];
    sum += d * d;
  }
  out.rms = std::sqrt(sum / static_cast<double>(reference.size()));
  const auto [low, high] = std::minmax_element(reference.begin(), reference.end());
  out.reference_range = *high - *low;
  if (out.rms == 0.0) out.nrmse = 0.0;
  else out.nrmse = out.reference_range > 0 ? out.rms / out.reference_range : kInfinity;
  return out;
}

EventMatchSummary MatchEvents(const std::vector<Event>& reference, const std::vector<Event>& candidate,
                              double window_s) {
  EventMatchSummary out;
  out.reference_events = static_cast<int>(reference.size());
  out.candidate_events = static_cast<int>(candidate.size());
  std::vector<bool> taken(candidate.size(), false);
  double sum_abs = 0.0, sum = 0.0;
  for (const Event& wanted : reference) {
    int best = -1;
    double best_shift = 0.0;
    for (std::size_t c = 0; c < candidate.size(); ++c) {
      if (taken[c] || candidate[c].kind != wanted.kind || candidate[c].direction != wanted.direction) continue;
      const double shift = candidate[c].time - wanted.time;
      if (std::abs(shift) > window_s) continue;
      if (best < 0 || std::abs(shift) < std::abs(best_shift)) {
        best = static_cast<int>(c);
        best_shift = shift;
      }
    }
    if (best < 0) {
      ++out.missing;
      continue;
    }
    taken[best] = true;
    ++out.matched;
    sum += best_shift;
    sum_abs += std::abs(best_shift);
    out.max_abs_shift = std::max(out.max_abs_shift, std::abs(best_shift));
  }
  out.extra = out.candidate_events - out.matched;
  auto first_slip = [](const std::vector<Event>& events) -> const Event* {
    for (const auto& event : events) {
      if (event.kind == EventKind::kSlipStart) return &event;
    }
    return nullptr;
  };
  const Event* reference_first = first_slip(reference);
  const Event* candidate_first = first_slip(candidate);
  if (reference_first && candidate_first) out.first_slip_shift = std::abs(candidate_first->time - reference_first->time);
  else if (reference_first || candidate_first) out.first_slip_shift = kInfinity;
  if (out.matched > 0) {
    out.mean_abs_shift = sum_abs / out.matched;
    out.mean_shift = sum / out.matched;
  }
  return out;
}

ScalarDifference Difference(double reference, double candidate) {
  ScalarDifference out{reference, candidate, std::abs(candidate - reference), 0.0};
  if (out.abs_diff == 0.0) out.rel_diff = 0.0;
  else out.rel_diff = reference != 0.0 ? out.abs_diff / std::abs(reference) : kInfinity;
  return out;
}

CompareMetrics CompareResults(const Result& reference, const Result& candidate, const CompareSettings& settings) {
  if (reference.rows() == 0 || candidate.rows() == 0) {
    throw std::invalid_argument("compare: the results of " + reference.engine + " and " + candidate.engine +
                                " must both have rows");
  }
  CompareMetrics out;
  out.reference_engine = reference.engine;
  out.candidate_engine = candidate.engine;

  // The reference's rows inside the candidate's time span (a small slack absorbs rounding of the
  // last output time).
  const auto& ref_time = reference.column("time");
  const auto& cand_time = candidate.column("time");
  const double slack = 1e-9 * std::max(1.0, std::abs(ref_time.back()));
  std::vector<std::size_t> rows;
  const double from = settings.window ? std::max(cand_time.front(), settings.window->start) : cand_time.front();
  const double to = settings.window ? std::min(cand_time.back(), settings.window->end) : cand_time.back();
  for (std::size_t r = 0; r < ref_time.size(); ++r) {
    if (ref_time[r] >= from - slack && ref_time[r] <= to + slack) rows.push_back(r);
  }
  if (rows.empty()) {
    throw std::invalid_argument("compare: " + candidate.engine + " and " + reference.engine + " do not overlap in time" +
                                (settings.window ? " inside the window" : ""));
  }
  std::vector<double> time;
  for (std::size_t r : rows) time.push_back(ref_time[r]);
  out.overlap_start = time.front();
  out.overlap_end = time.back();
  const double dt = time.size() > 1 ? (time.back() - time.front()) / static_cast<double>(time.size() - 1) : 0.0;

  std::vector<std::string> names = {"sliding_disp", "base_acc"};
  for (int i = 1; reference.channel_index("plate" + std::to_string(i) + "_acc") >= 0; ++i) {
    names.push_back("plate" + std::to_string(i) + "_acc");
  }
  for (const auto& name : names) {
    if (candidate.channel_index(name) < 0) continue;  // reported as absent by MetricValues' caller
    const auto& ref_column = reference.column(name);
    std::vector<double> ref_values;
    for (std::size_t r : rows) ref_values.push_back(ref_column[r]);
    std::vector<double> cand_values = InterpolateLinear(cand_time, candidate.column(name), time);
    const bool filter = settings.lowpass_hz > 0 && IsAccelerationChannel(name) && time.size() > 2;
    if (filter) {
      ref_values = LowPassZeroPhase(ref_values, dt, settings.lowpass_hz);
      cand_values = LowPassZeroPhase(cand_values, dt, settings.lowpass_hz);
    }
    ChannelDifference difference = ChannelRms(ref_values, cand_values);
    difference.channel = name;
    difference.unit = reference.channels[reference.channel_index(name)].unit;
    difference.low_passed = filter;
    out.channels.push_back(difference);
  }

  const auto& ref_sliding = reference.column("sliding_disp");
  const auto& cand_sliding = candidate.column("sliding_disp");
  out.permanent_sliding = Difference(ref_sliding.back(), cand_sliding.back());
  // Peak-to-peak over the compared rows (the window's, or the whole run's when the candidate
  // covers it), each run's own rows.
  auto peak_to_peak = [&](const Result& result) {
    const auto& time_column = result.column("time");
    const auto& sliding = result.column("sliding_disp");
    double low = 0.0, high = 0.0;
    bool any = false;
    for (std::size_t r = 0; r < sliding.size(); ++r) {
      if (settings.window && (time_column[r] < settings.window->start - slack || time_column[r] > settings.window->end + slack)) continue;
      low = any ? std::min(low, sliding[r]) : sliding[r];
      high = any ? std::max(high, sliding[r]) : sliding[r];
      any = true;
    }
    return high - low;
  };
  out.sliding_peak_to_peak = Difference(peak_to_peak(reference), peak_to_peak(candidate));
  out.events = MatchEvents(reference.events, candidate.events, settings.event_window_s);
  out.energy_input = Difference(reference.column("energy_input").back(), candidate.column("energy_input").back());
  out.energy_transmitted =
      Difference(reference.column("energy_transmitted").back(), candidate.column("energy_transmitted").back());
  out.energy_friction = Difference(reference.column("energy_friction").back(), candidate.column("energy_friction").back());
  return out;
}

std::vector<MetricValue> MetricValues(const CompareMetrics& m) {
  std::vector<MetricValue> out = {
      {"permanent_sliding_abs", "m", m.permanent_sliding.abs_diff},
      {"permanent_sliding_rel", "1", m.permanent_sliding.rel_diff},
      {"sliding_peak_to_peak_abs", "m", m.sliding_peak_to_peak.abs_diff},
      {"sliding_peak_to_peak_rel", "1", m.sliding_peak_to_peak.rel_diff},
  };
  double plate_nrmse = -1.0, plate_rms = -1.0;
  for (const auto& channel : m.channels) {
    if (channel.channel.rfind("plate", 0) == 0) {
      plate_nrmse = std::max(plate_nrmse, channel.nrmse);
      plate_rms = std::max(plate_rms, channel.rms);
      continue;
    }
    out.push_back({"nrmse_" + channel.channel, "1", channel.nrmse});
    out.push_back({"rms_" + channel.channel, channel.unit, channel.rms});
  }
  if (plate_nrmse >= 0) {
    out.push_back({"nrmse_plate_acc", "1", plate_nrmse});
    out.push_back({"rms_plate_acc", "m/s2", plate_rms});
  }
  out.push_back({"first_slip_shift", "s", m.events.first_slip_shift});
  out.push_back({"event_shift_mean", "s", m.events.mean_abs_shift});
  out.push_back({"event_shift_max", "s", m.events.max_abs_shift});
  out.push_back({"events_unmatched", "count", static_cast<double>(m.events.missing + m.events.extra)});
  out.push_back({"energy_input_abs", "J", m.energy_input.abs_diff});
  out.push_back({"energy_input_rel", "1", m.energy_input.rel_diff});
  out.push_back({"energy_transmitted_abs", "J", m.energy_transmitted.abs_diff});
  out.push_back({"energy_transmitted_rel", "1", m.energy_transmitted.rel_diff});
  out.push_back({"energy_friction_abs", "J", m.energy_friction.abs_diff});
  out.push_back({"energy_friction_rel", "1", m.energy_friction.rel_diff});
  return out;
}

}  // namespace slidelab
