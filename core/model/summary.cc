#include "core/model/summary.h"

#include <algorithm>
#include <cmath>

#include "core/model/body_model.h"
#include "core/model/table_motion.h"

namespace slidelab {

Summary Summarize(const Result& result) {
  Summary summary;
  if (result.rows() == 0) return summary;
  const auto& sliding = result.column("sliding_disp");
  summary.permanent_sliding = sliding.back();
  summary.ended_sticking = result.column("sticking").back() > 0.5;
  const auto [low, high] = std::minmax_element(sliding.begin(), sliding.end());
  summary.max_abs_sliding = std::max(std::abs(*low), std::abs(*high));
  summary.sliding_peak_to_peak = *high - *low;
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
      double peak = 0.0;
      for (double value : result.columns[c]) peak = std::max(peak, std::abs(value));
      summary.peak_abs_acc.emplace_back(name, peak);
    }
    if (name.rfind("energy_", 0) == 0 && name != "energy_residual") {
      summary.energy_final.emplace_back(name, result.columns[c].back());
    }
  }
  for (double value : result.column("rod_stress")) summary.peak_rod_stress = std::max(summary.peak_rod_stress, std::abs(value));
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
  // The old names after the new ones, for scripts written against them (one release).
  for (const RenamedKey& key : RenamedSummaryKeys()) {
    if (j.contains(key.name)) j[key.old_name] = j[key.name];
  }
  return j;
}

}  // namespace slidelab
