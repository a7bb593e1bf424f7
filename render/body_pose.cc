#include "render/body_pose.h"

#include <algorithm>

#include "core/base/error.h"

namespace slidelab::render {

namespace {

const std::vector<double>* Channel(const Result& result, const std::string& name) {
  const int index = result.channel_index(name);
  if (index < 0) {
    throw InputError("the result of " + result.scenario->name + " (engine " + result.engine + ") has no channel '" +
                     name + "', which the scene needs");
  }
  return &result.columns[index];
}

}  // namespace

PoseSampler::PoseSampler(const Result& result, double exaggeration)
    : time_(Channel(result, "time")),
      table_disp_(Channel(result, "table_disp")),
      sliding_disp_(Channel(result, "sliding_disp")),
      sticking_(Channel(result, "sticking")),
      exaggeration_(exaggeration) {
  if (time_->size() < 2) throw InputError("the result of engine " + result.engine + " has fewer than two rows");
  const int plates = result.scenario->body.node_count();  // a modal body's top is plate1
  for (int i = 1; i <= plates; ++i) plate_disp_.push_back(Channel(result, "plate" + std::to_string(i) + "_disp"));
}

BodyPose PoseSampler::At(double t) const {
  const std::vector<double>& time = *time_;
  t = std::clamp(t, time.front(), time.back());
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  const std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - time.begin(), 1) - 1, time.size() - 2);
  const double w = (t - time[i]) / (time[i + 1] - time[i]);
  const auto lerp = [&](const std::vector<double>& c) { return c[i] + w * (c[i + 1] - c[i]); };
  BodyPose pose;
  pose.time = t;
  pose.table_x = lerp(*table_disp_);
  pose.sliding_disp = lerp(*sliding_disp_);
  pose.base_x = pose.table_x + exaggeration_ * pose.sliding_disp;
  for (const auto* plate : plate_disp_) pose.plate_x.push_back(pose.base_x + exaggeration_ * lerp(*plate));
  // The state holds from a sample until the next one changes it.
  pose.sticking = (*sticking_)[w >= 1.0 ? i + 1 : i] > 0.5;
  return pose;
}

}  // namespace slidelab::render
