// Every compiled engine tells Engine::Run's progress callback how far its run has got: in order,
// from the start to the end of the scenario's time, about a thousand times, and without changing
// a single value of its result.
#include <gtest/gtest.h>

#include <vector>

#include "engines/api/engine_registry.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

TEST(EngineProgress, EveryEngineReportsItsSimulatedTimeFromStartToEnd) {
  // The free reference study cut to 3 s: it slides, so the stick and slip phases both report.
  const Scenario scenario = testing::ReferenceStudy("free", {{"excitation.duration", "3"}, {"excitation.tail", "0"}});
  const double end = scenario.excitation.end_time();
  ASSERT_DOUBLE_EQ(end, 3.0);
  const EngineRegistry& registry = EngineRegistry::Global();
  int engines = 0;
  for (const auto& name : registry.compiled_names()) {
    const Engine& engine = registry.Get(name);
    if (engine.CannotRun(scenario)) continue;
    ++engines;
    std::vector<double> times;
    bool durations_match = true;
    const Result heard = engine.Run(scenario, [&](double t, double duration) {
      times.push_back(t);
      durations_match = durations_match && duration == end;
    });
    EXPECT_TRUE(durations_match) << name;
    ASSERT_GE(times.size(), 100u) << name;   // at most one report per output row (3000) or step
    EXPECT_LE(times.size(), 1100u) << name;  // about a thousand a run (1000 plus the passes' ends)
    EXPECT_LE(times.front(), 0.01 * end) << name;  // s: from the first rows
    EXPECT_GE(times.back(), 0.99 * end) << name;   // s: to the last (decoupled: its second pass)
    EXPECT_LE(times.back(), 1.01 * end) << name;   // s: a physics engine steps once past the last row
    for (std::size_t i = 1; i < times.size(); ++i) EXPECT_GE(times[i], times[i - 1]) << name << " at " << i;
    // An observer only: the run without a callback gives the same numbers, bit for bit.
    const Result silent = engine.Run(scenario);
    ASSERT_EQ(heard.rows(), silent.rows()) << name;
    EXPECT_EQ(heard.columns, silent.columns) << name;
  }
  EXPECT_GE(engines, 3) << "the three native formulations always run the free study";
}

}  // namespace
}  // namespace slidelab
