// The driver (engines/physics/physics_run.h) allocates nothing per step beyond what the world's Step
// does (issue 18: the adapter near the engine's bare cost). Every malloc of this program is counted
// (glibc: the program's malloc is the one everything calls, including operator new and Eigen's), and
// the allocations per step are the slope between two run lengths, so what a run allocates once (the
// Result's columns, the plan's copies) cancels.
#include "engines/physics/physics_run.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "core/io/scenario_loader.h"
#include "core/model/table_motion.h"

extern "C" void* __libc_malloc(std::size_t size);  // glibc's own

namespace {
std::atomic<long> g_mallocs{0};
}  // namespace

extern "C" void* malloc(std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}

namespace slidelab {
namespace {

// The flexible body glued to the table, its plates held at their start: it reports the force that
// moves the whole mass with the table, so the energy balance and the contact checks hold.
class GluedBodyWorld : public PhysicsWorld {
 public:
  GluedBodyWorld(const PhysicsPlan& plan, double start_vel) : total_mass_(plan.total_mass), step_(plan.step) {
    state_.base_vel = start_vel;
    state_.plate_disp = Eigen::VectorXd::Zero(static_cast<int>(plan.plates.size()));
    state_.plate_vel = Eigen::VectorXd::Zero(static_cast<int>(plan.plates.size()));
    state_.normal_force = plan.normal_force;
  }
  WorldState Initial() const override { return state_; }
  WorldState Step(const StepCommand& command) override {
    const double previous_vel = state_.base_vel;
    state_.base_pos = command.table_disp_next;
    state_.base_vel = command.table_vel;
    state_.interface_force = total_mass_ * (state_.base_vel - previous_vel) / step_;
    return state_;  // a copy: two vectors allocated, as an adapter's Read does
  }

 private:
  double total_mass_, step_;
  WorldState state_;
};

Scenario FlexibleStudy() {
  return LoadScenario(std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/botero_romo_free.yaml", ScenarioSections(),
                      {ParseOverride("excitation.duration=2.0")});
}

// Mallocs of one RunPhysics over `steps` steps.
long RunMallocs(const Scenario& scenario, PhysicsPlan plan, long steps) {
  plan.steps = steps;
  const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
  GluedBodyWorld world(plan, (table.displacement(plan.step) - table.displacement(0.0)) / plan.step);
  Result result = MakeResult("test", scenario);
  const long before = g_mallocs.load();
  RunPhysics(plan, table, &world, &result);
  return g_mallocs.load() - before;
}

TEST(PhysicsRunAllocation, AStepAllocatesOnlyWhatTheWorldsStepDoes) {
  const Scenario scenario = FlexibleStudy();
  const PhysicsPlan plan = BuildPhysicsPlan(scenario, 1e-4, "engines.test.step");
  ASSERT_EQ(plan.plates.size(), 3u);

  GluedBodyWorld world(plan, 0.0);
  StepCommand command;
  command.plate_force = Eigen::VectorXd::Zero(3);
  constexpr long kWorldSteps = 1000;
  const long world_before = g_mallocs.load();
  for (long k = 0; k < kWorldSteps; ++k) world.Step(command);
  const long world_per_step = (g_mallocs.load() - world_before) / kWorldSteps;
  EXPECT_EQ(world_per_step, 2);  // the returned state's two plate vectors

  // 1,000 and 3,000 steps, both on the output grid (every 10 steps); the glued body never slips.
  const long short_run = RunMallocs(scenario, plan, 1000);
  const long long_run = RunMallocs(scenario, plan, 3000);
  // Exact counts: a step that allocated one temporary vector would add 2,000 to the difference.
  EXPECT_EQ(long_run - short_run, world_per_step * 2000);
}

}  // namespace
}  // namespace slidelab
