// How the native solver locates its stick/slip switches: to the event tolerance, in a handful of
// Newton iterations each (SwitchLocator::Locate).
#include <gtest/gtest.h>

#include <cmath>

#include "core/model/table_motion.h"
#include "core/solver/sliding_solver.h"
#include "engines/native/native_problem.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

TEST(SwitchLocation, TakesAHandfulOfNewtonIterationsPerSwitch) {
  // The free study (176 switches on the three-plate body). Newton converges quadratically from the
  // step's 1 ms to 1e-12 s in about four iterations, and one more steps across the root to close the
  // bracket; at most 8 per switch on average. (A Newton step shorter than t's last bit was once taken
  // for a failed one and answered with 30 halvings of the step: 17 iterations per switch.)
  const Scenario scenario = testing::ReferenceStudy("free");
  const SlidingProblem problem = NativeProblem(scenario);
  const SolverSettings settings = NativeSettings(scenario, problem.body);
  const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
  Result result = MakeResult("coupled", scenario);
  const SolverStats stats = SolveSliding(problem, table, settings, &result);
  ASSERT_GT(result.events.size(), 100u);
  const double per_switch = static_cast<double>(stats.event_iterations) / static_cast<double>(result.events.size());
  EXPECT_LE(per_switch, 8.0) << stats.event_iterations << " iterations for " << result.events.size() << " switches";
}

}  // namespace
}  // namespace slidelab
