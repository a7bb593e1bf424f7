#include "cli/common/engine_progress.h"

#include <cmath>

#include "core/base/progress_bar.h"

namespace slidelab::cli {

Result RunWithProgress(const Engine& engine, std::shared_ptr<const Scenario> scenario, bool wanted) {
  // An engine that cannot run the scenario says so (Run throws) without a line that never moved.
  if (engine.CannotRun(*scenario)) return engine.Run(std::move(scenario));
  const auto milliseconds = [](double seconds) { return static_cast<std::size_t>(std::llround(1e3 * seconds)); };
  const std::size_t total = milliseconds(scenario->excitation.end_time());
  ProgressBar bar(scenario->name + " " + engine.name(), "ms", total, wanted);
  RunProgress::Callback tell;
  if (wanted && ProgressBar::StderrIsTerminal()) {
    tell = [&bar, &milliseconds](double time_s, double) { bar.Set(milliseconds(time_s)); };
  }
  Result result = engine.Run(std::move(scenario), tell);
  bar.Set(total);  // the whole duration (an engine may stop reporting a step short of the end)
  bar.Finish();
  return result;
}

}  // namespace slidelab::cli
