#include "engines/native/sampled_rows.h"

#include <cmath>

namespace slidelab {

std::size_t SampledRowCount(const Scenario& scenario, double dt) {
  return static_cast<std::size_t>(std::floor(scenario.excitation.end_time() / dt + 1e-9)) + 1;
}

void WriteSampledSlipColumns(const ChannelLayout& c, const SampledSlip& sample, double* row) {
  row[c.time] = sample.time;
  row[c.table_acc] = sample.table_acc;
  row[c.table_vel] = sample.table_vel;
  row[c.table_disp] = sample.table_disp;
  row[c.sliding_disp] = sample.sliding_disp;
  row[c.sliding_vel] = sample.sliding_vel;
  row[c.base_acc] = sample.table_acc + sample.sliding_acc;
  row[c.friction_force] = sample.friction_force;
  row[c.normal_force] = sample.normal_force;
  row[c.sticking] = sample.sliding_vel == 0.0 ? 1.0 : 0.0;
}

void SampledSlipEvents::Observe(double time, double sliding_vel, std::vector<Event>* events) {
  const int direction = sliding_vel > 0 ? 1 : (sliding_vel < 0 ? -1 : 0);
  if (direction == previous_direction_) return;
  if (previous_direction_ != 0) events->push_back({time, EventKind::kSlipEnd, previous_direction_});
  if (direction != 0) events->push_back({time, EventKind::kSlipStart, direction});
  previous_direction_ = direction;
}

void TrapezoidSum::Add(double value, double dt) {
  if (started_) total_ += 0.5 * dt * (value + previous_);
  previous_ = value;
  started_ = true;
}

void NoteSampledRowsAndEvents(nlohmann::ordered_json* info) {
  (*info)["rows"] = "at every record sample; the tail holds SLAMMER's final state (it stops at the record's end)";
  (*info)["events"] = "at the sample where the block's velocity leaves or returns to zero (the scheme's resolution)";
}

}  // namespace slidelab
