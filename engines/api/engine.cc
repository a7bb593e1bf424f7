#include "engines/api/engine.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/base/error.h"

namespace slidelab {

namespace {

// True when the sum of the values is finite, which it is whenever every value is (a NaN or an
// infinity makes it non-finite; finite values that overflow give a false alarm, settled by a scan).
// Four partial sums, so the adds do not wait on each other: one chain cost ~1 ms on the study.
bool SumIsFinite(const std::vector<double>& values) {
  double sums[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  for (; i + 4 <= values.size(); i += 4) {
    for (int k = 0; k < 4; ++k) sums[k] += values[i + k];
  }
  for (; i < values.size(); ++i) sums[0] += values[i];
  return std::isfinite((sums[0] + sums[1]) + (sums[2] + sums[3]));
}

}  // namespace

Result Engine::Run(std::shared_ptr<const Scenario> scenario, const RunProgress::Callback& progress) const {
  if (auto reason = CannotRun(*scenario)) {
    throw UnsupportedError("engine " + name() + " cannot run scenario " + scenario->name + ": " + *reason);
  }
  const auto start = std::chrono::steady_clock::now();
  RunProgress reporter(progress, scenario->excitation.end_time());
  Result result = DoRun(*scenario, reporter);
  result.scenario = std::move(scenario);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The last guard before any file: no non-finite value reaches an output. A column is scanned
  // only when its sum is not finite.
  const auto& time = result.columns.front();
  for (std::size_t c = 0; c < result.columns.size(); ++c) {
    if (SumIsFinite(result.columns[c])) continue;
    for (std::size_t r = 0; r < result.columns[c].size(); ++r) {
      if (std::isfinite(result.columns[c][r])) continue;
      std::ostringstream message;
      message << "engine " << name() << " produced a non-finite " << result.channels[c].name << " at t = " << time[r]
              << " s; nothing was written";
      throw RunError(message.str());
    }
  }
  return result;
}

}  // namespace slidelab
