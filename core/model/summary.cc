#include "core/model/summary.h"

#include <algorithm>
#include <cmath>

#include "core/model/body_model.h"
#include "core/model/table_motion.h"

namespace slidelab {

namespace {

// The smallest and largest value of channel c over the rows and the values between them, inside
// the window; {0, 0} when none falls in it.
std::pair<double, double> ChannelRange(const Result& result, int c, const std::optional<MetricsWindow>& window) {
  const std::vector<double>& time = result.columns[result.channel_index("time")];
  auto inside = [&](double t) { return !window || (t >= window->start && t <= window->end); };
  bool any = false;
  double low = 0.0, high = 0.0;
  auto take = [&](double value) {
    low = any ? std::min(low, value) : value;
    high = any ? std::max(high, value) : value;
    any = true;
  };
  const std::vector<double>& column = result.columns[c];
  for (std::size_t r = 0; r < column.size(); ++r) {
    if (inside(time[r])) take(column[r]);
  }
  if (static_cast<std::size_t>(c) < result.between_rows.size()) {
    const BetweenRows& between = result.between_rows[c];
    for (std::size_t k = 0; k < between.time.size(); ++k) {
      if (inside(between.time[k])) take(between.value[k]);
    }
  }
  return {low, high};
}

double PeakAbs(const Result& result, int c, const std::optional<MetricsWindow>& window) {
  const auto [low, high] = ChannelRange(result, c, window);
  return std::max(std::abs(low), std::abs(high));
}

}  // namespace

Summary Summarize(const Result& result, const std::optional<MetricsWindow>& window) {
  Summary summary;
  summary.peaks_method = result.peaks_method;
  summary.window = window;
  if (result.rows() == 0) return summary;
  const auto& sliding = result.column("sliding_disp");
  summary.permanent_sliding = sliding.back();
  summary.ended_sticking = result.column("sticking").back() > 0.5;
  const auto [low, high] = ChannelRange(result, result.channel_index("sliding_disp"), window);
  summary.max_abs_sliding = std::max(std::abs(low), std::abs(high));
  summary.sliding_peak_to_peak = high - low;
  for (const auto& event : result.events) {
    if (event.kind != EventKind::kSlipStart) continue;
    ++summary.slip_episodes;
    if (!summary.first_slip_time) summary.first_slip_time = event.time;
  }
  if (summary.first_slip_time) {
    const TableMotion table = TableMotion::FromExcitation(result.scenario->excitation);
    summary.table_acc_at_first_slip = table.acceleration(*summary.first_slip_time);
  }
  summary.rigid_yield_acc = result.scenario->rigid_yield_acceleration();
  for (std::size_t c = 0; c < result.channels.size(); ++c) {
    const std::string& name = result.channels[c].name;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, "_acc") == 0) {
      summary.peak_abs_acc.emplace_back(name, PeakAbs(result, static_cast<int>(c), window));
    }
    if (name.rfind("energy_", 0) == 0 && name != "energy_residual") {
      summary.energy_final.emplace_back(name, result.columns[c].back());
    }
  }
  summary.peak_rod_stress = PeakAbs(result, result.channel_index("rod_stress"), window);
  double max_input = 0.0;
  for (double value : result.column("energy_input")) max_input = std::max(max_input, std::abs(value));
  for (double value : result.column("energy_residual")) summary.max_abs_residual = std::max(summary.max_abs_residual, std::abs(value));
  const double scale = max_input + std::abs(result.column("energy_friction").back()) + std::abs(result.column("energy_damping").back());
  summary.relative_residual = scale > 0 ? summary.max_abs_residual / scale : 0.0;
  const BodyModel body = BuildBodyModel(result.scenario->body);
  if (body.size() > 0) {
    const Modes modes = ComputeModes(body.node_mass, body.stiffness);
    summary.natural_frequencies_hz.assign(modes.frequency_hz.data(), modes.frequency_hz.data() + modes.frequency_hz.size());
  }
  return summary;
}

const std::vector<RenamedKey>& RenamedSummaryKeys() {
  static const std::vector<RenamedKey> keys = {
      {"permanent_sliding_m", "permanent_sliding"},
      {"max_abs_sliding_m", "max_abs_sliding"},
      {"sliding_peak_to_peak_m", "sliding_peak_to_peak"},
      {"first_slip_time_s", "first_slip_time"},
      {"table_acc_at_first_slip_mps2", "yield_table_acc"},
      {"rigid_yield_acc_mps2", "rigid_yield_acc"},
      {"peak_abs_acc_mps2", "peak_abs_acc"},
      {"peak_rod_stress_pa", "peak_rod_stress"},
      {"energy_totals_j", "energy_totals"},
      {"max_abs_energy_residual_j", "max_abs_energy_residual"},
  };
  return keys;
}

nlohmann::ordered_json SummaryToJson(const Summary& s) {
  nlohmann::ordered_json j;
  j["permanent_sliding_m"] = s.permanent_sliding;
  j["ended_sticking"] = s.ended_sticking;
  j["max_abs_sliding_m"] = s.max_abs_sliding;
  j["sliding_peak_to_peak_m"] = s.sliding_peak_to_peak;
  j["slip_episodes"] = s.slip_episodes;
  j["first_slip_time_s"] = s.first_slip_time ? nlohmann::ordered_json(*s.first_slip_time) : nlohmann::ordered_json();
  j["table_acc_at_first_slip_mps2"] =
      s.table_acc_at_first_slip ? nlohmann::ordered_json(*s.table_acc_at_first_slip) : nlohmann::ordered_json();
  j["rigid_yield_acc_mps2"] = s.rigid_yield_acc;
  nlohmann::ordered_json peaks = nlohmann::ordered_json::object();
  for (const auto& [name, value] : s.peak_abs_acc) peaks[name] = value;
  j["peak_abs_acc_mps2"] = peaks;
  j["peak_rod_stress_pa"] = s.peak_rod_stress;
  nlohmann::ordered_json energy = nlohmann::ordered_json::object();
  for (const auto& [name, value] : s.energy_final) energy[name] = value;
  j["energy_totals_j"] = energy;
  j["max_abs_energy_residual_j"] = s.max_abs_residual;
  j["relative_energy_residual"] = s.relative_residual;
  j["natural_frequencies_hz"] = s.natural_frequencies_hz;
  // New keys (docs/outputs.md): how the peaks were taken and over which span.
  j["peaks_method"] = s.peaks_method;
  j["window_s"] = s.window ? nlohmann::ordered_json::array({s.window->start, s.window->end})
                           : nlohmann::ordered_json("whole run");
  // The old names after the new ones, for scripts written against them (one release).
  for (const RenamedKey& key : RenamedSummaryKeys()) {
    if (j.contains(key.name)) j[key.old_name] = j[key.name];
  }
  return j;
}

}  // namespace slidelab
