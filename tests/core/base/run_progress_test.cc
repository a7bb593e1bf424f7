// RunProgress: what the engines tell it, thinned to about a thousand reports a run, in order, and
// spread over the duration by passes (decoupled's two).
#include "core/base/run_progress.h"

#include <gtest/gtest.h>

#include <vector>

namespace slidelab {
namespace {

struct Heard {
  std::vector<double> times;
  std::vector<double> durations;
};

RunProgress Listening(Heard* heard, double duration) {
  return RunProgress([heard](double t, double d) { heard->times.push_back(t); heard->durations.push_back(d); }, duration);
}

TEST(RunProgress, AnEmptyCallbackIsNeverCalled) {
  // What an engine gets when nobody listens (Engine::Run without a callback): At must not call it,
  // which would throw std::bad_function_call.
  RunProgress silent(RunProgress::Callback(), 10.0);
  EXPECT_NO_THROW(for (int k = 0; k <= 1000; ++k) silent.At(k * 0.01));
  EXPECT_NO_THROW(silent.BeginPass(1, 2); silent.At(0.0));
  RunProgress by_default;
  EXPECT_NO_THROW(by_default.At(0.0));
}

TEST(RunProgress, EveryStepIsThinnedToAboutAThousandReportsInOrder) {
  Heard heard;
  RunProgress progress = Listening(&heard, 10.0);
  const int steps = 100000;  // 0.1 ms steps over 10 s
  for (int k = 0; k <= steps; ++k) progress.At(10.0 * k / steps);
  // One report every duration / 1000 = 10 ms of simulated time: 1000 over [0, 10), the end one more.
  ASSERT_GE(heard.times.size(), 990u);
  ASSERT_LE(heard.times.size(), 1002u);
  EXPECT_EQ(heard.times.front(), 0.0);
  EXPECT_GE(heard.times.back(), 10.0 - 0.01 - 1e-12);  // within one reporting interval of the end
  for (std::size_t i = 1; i < heard.times.size(); ++i) {
    EXPECT_GT(heard.times[i], heard.times[i - 1]);
    EXPECT_GE(heard.times[i] - heard.times[i - 1], 0.01 - 1e-9);  // never closer than the interval (s)
  }
  for (double d : heard.durations) EXPECT_EQ(d, 10.0);
}

TEST(RunProgress, TwoPassesReportAsTheTwoHalvesOfTheDuration) {
  Heard heard;
  RunProgress progress = Listening(&heard, 8.0);
  progress.BeginPass(0, 2);
  for (int k = 0; k <= 8000; ++k) progress.At(k * 0.001);
  const std::size_t first_pass = heard.times.size();
  progress.BeginPass(1, 2);
  for (int k = 0; k <= 8000; ++k) progress.At(k * 0.001);
  ASSERT_GT(first_pass, 400u);
  // The first pass's 8 s show as 0 to 4 s, the second's as 4 to 8 s: never backwards over the run.
  EXPECT_LE(heard.times[first_pass - 1], 4.0);
  EXPECT_EQ(heard.times[first_pass], 4.0);
  EXPECT_GE(heard.times.back(), 8.0 - 0.008 - 1e-12);
  for (std::size_t i = 1; i < heard.times.size(); ++i) EXPECT_GE(heard.times[i], heard.times[i - 1]);
  // Both passes together still about a thousand reports (500 each, 8 ms of the run apart).
  EXPECT_GE(heard.times.size(), 990u);
  EXPECT_LE(heard.times.size(), 1004u);
}

}  // namespace
}  // namespace slidelab
