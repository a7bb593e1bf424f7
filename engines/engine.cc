#include "engines/engine.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace slidelab {

Result Engine::Run(const Scenario& scenario) const {
  if (auto reason = CannotRun(scenario)) {
    throw UnsupportedError("engine " + name() + " cannot run scenario " + scenario.name + ": " + *reason);
  }
  const auto start = std::chrono::steady_clock::now();
  Result result = DoRun(scenario);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The last guard before any file: no non-finite value reaches an output. A column's sum is finite
  // when every value is (a NaN or an infinity makes it non-finite); only then is it scanned.
  const auto& time = result.columns.front();
  for (std::size_t c = 0; c < result.columns.size(); ++c) {
    double sum = 0.0;
    for (double value : result.columns[c]) sum += value;
    if (std::isfinite(sum)) continue;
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
