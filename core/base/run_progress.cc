#include "core/base/run_progress.h"

#include <limits>
#include <utility>

namespace slidelab {

namespace {
constexpr double kReportsPerRun = 1000.0;
}  // namespace

RunProgress::RunProgress(Callback callback, double duration_s)
    : callback_(std::move(callback)),
      duration_(duration_s),
      next_(callback_ ? 0.0 : std::numeric_limits<double>::infinity()) {}

void RunProgress::BeginPass(int index, int count) {
  pass_start_ = duration_ * index / count;
  pass_share_ = 1.0 / count;
  if (callback_) next_ = 0.0;
}

void RunProgress::Report(double time_s) {
  callback_(pass_start_ + pass_share_ * time_s, duration_);
  // Passes share the reports, so a run of several still reports about kReportsPerRun times.
  next_ = time_s + duration_ / (kReportsPerRun * pass_share_);
}

}  // namespace slidelab
