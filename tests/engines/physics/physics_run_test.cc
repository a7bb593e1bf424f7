// The engine-neutral driver (engines/physics/physics_run.h) with a stand-in world, so its own logic is
// tested without Bullet or ODE: the commands it gives, the rows it writes, and how it stops on a bad state.
#include "engines/physics/physics_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/base/error.h"
#include "core/io/scenario_loader.h"

namespace slidelab {
namespace {

// A rigid base glued to the table: it moves exactly as commanded and reports the force m a.
class GluedWorld : public PhysicsWorld {
 public:
  GluedWorld(double mass, double step, double start_vel) : mass_(mass), step_(step) { state_.base_vel = start_vel; }
  WorldState Initial() const override { return state_; }
  WorldState Step(const StepCommand& command) override {
    last = command;
    const double previous_vel = state_.base_vel;
    state_.base_pos = command.table_disp_next;
    state_.base_vel = command.table_vel;
    state_.interface_force = mass_ * (state_.base_vel - previous_vel) / step_;
    state_.normal_force = mass_ * kStandardGravity;
    state_.in_contact = true;
    if (++steps == poison_at) state_.base_vel = std::numeric_limits<double>::quiet_NaN();
    if (from_step >= 0 && steps >= from_step) {
      switch (fault) {
        case Fault::kNone: break;
        case Fault::kLift:
          state_.normal_force = 0.0;
          state_.in_contact = false;
          break;
        case Fault::kCreateEnergy: state_.interface_force = 0.0; break;  // moves with the table, no force doing it
        case Fault::kClampPlate: break;
        case Fault::kDriftFromTable: state_.base_pos += 2e-3 * static_cast<double>(steps - from_step + 1); break;
      }
    }
    return state_;
  }
  StepCommand last;
  long steps = 0;
  long poison_at = -1;
  // From step `from_step` on, what goes wrong (the checks of physics_validity.h), one at a time.
  long from_step = -1;
  enum class Fault { kNone, kLift, kCreateEnergy, kClampPlate, kDriftFromTable } fault = Fault::kNone;
  double clamp = std::numeric_limits<double>::infinity();
  double velocity_clamp() const override { return clamp; }

 private:
  double mass_, step_;
  WorldState state_;
};

Scenario RigidBlock() {
  return LoadScenarioFromText(R"(
name: glued
body: {kind: rigid, base: {mass: 2.0, size: [0.1, 0.1, 0.05]}}
interface: {condition: free, friction: {law: coulomb, static: 0.5, kinetic: 0.4}}
excitation: {kind: sine, frequency: 1.0, amplitude: 2.0, duration: 1.0, ramp: 0.0}
)", "glued.yaml", ".", ScenarioSections());
}

TEST(PhysicsRun, WritesOneRowPerOutputStepAndGivesTheStaticCoefficientWhileSticking) {
  const Scenario scenario = RigidBlock();
  const PhysicsPlan plan = BuildPhysicsPlan(scenario, 1e-4, "engines.test.step");
  const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
  GluedWorld world(2.0, plan.step, (table.displacement(plan.step) - table.displacement(0.0)) / plan.step);
  Result result = MakeResult("test", scenario);
  const PhysicsRunStats stats = RunPhysics(plan, table, &world, &result);
  EXPECT_EQ(result.rows(), 1001u);  // 0 to 1 s every 1 ms
  EXPECT_EQ(stats.steps, 10001);    // one past the last row, for its accelerations
  EXPECT_DOUBLE_EQ(world.last.friction_coefficient, 0.5);
  EXPECT_TRUE(result.events.empty());
  // A glued base never slides; the table displacement and the velocity command agree.
  for (double s : result.column("sliding_disp")) EXPECT_NEAR(s, 0.0, 1e-15);
  const auto& acc = result.column("base_acc");
  const auto& table_acc = result.column("table_acc");
  // m/s2: the differenced acceleration of the step after t is the table's at t to O(step): 2 m/s2 x
  // 2 pi x 1e-4 s / 2 ~ 6e-4 m/s2.
  for (std::size_t r = 0; r < result.rows(); ++r) EXPECT_NEAR(acc[r], table_acc[r], 1e-3) << r;
}

TEST(PhysicsRun, EndsWithARowAtTheLastStepWhenTheEndIsOffTheOutputGrid) {
  Scenario scenario = RigidBlock();
  scenario.excitation.tail = 0.0105;  // s: the end, 1.0105 s, lies between output rows
  const PhysicsPlan plan = BuildPhysicsPlan(scenario, 1e-4, "engines.test.step");
  const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
  GluedWorld world(2.0, plan.step, 0.0);
  Result result = MakeResult("test", scenario);
  RunPhysics(plan, table, &world, &result);
  ASSERT_EQ(result.rows(), 1012u);  // 0 to 1.010 s every 1 ms, then the last step
  // s: the last whole step at or before the end (rounding of 10105 steps of 1e-4 s).
  EXPECT_NEAR(result.column("time").back(), 1.0105, 1e-12);
}

TEST(PhysicsRun, ANonFiniteStateStopsTheRunWithTheTime) {
  const Scenario scenario = RigidBlock();
  const PhysicsPlan plan = BuildPhysicsPlan(scenario, 1e-4, "engines.test.step");
  const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
  GluedWorld world(2.0, plan.step, 0.0);
  world.poison_at = 5000;
  Result result = MakeResult("test", scenario);
  try {
    RunPhysics(plan, table, &world, &result);
    FAIL() << "expected RunError";
  } catch (const RunError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("non-finite physics engine state at t = 0.5 s"), std::string::npos) << message;
    EXPECT_NE(message.find("base velocity nan"), std::string::npos) << message;
  }
}

// Runs the glued world with `fault` from step 5000 (t = 0.5 s) on; the RunError's message, or "".
std::string FailureOf(GluedWorld::Fault fault, const std::string& condition = "free") {
  Scenario scenario = RigidBlock();
  if (condition == "fixed") scenario.interface.condition = InterfaceCondition::kFixed;
  const PhysicsPlan plan = BuildPhysicsPlan(scenario, 1e-4, "engines.test.step");
  const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
  GluedWorld world(2.0, plan.step, (table.displacement(plan.step) - table.displacement(0.0)) / plan.step);
  world.fault = fault;
  world.from_step = 5000;
  Result result = MakeResult("test", scenario);
  try {
    RunPhysics(plan, table, &world, &result);
  } catch (const RunError& error) {
    return error.what();
  }
  return "";
}

TEST(PhysicsValidity, ASoundRunPassesEveryCheck) {
  EXPECT_EQ(FailureOf(GluedWorld::Fault::kNone), "");
  EXPECT_EQ(FailureOf(GluedWorld::Fault::kNone, "fixed"), "");
}

// The issue's 1e5 m/s2 table: both engines let the base leave it (normal force 0) and exited 0.
TEST(PhysicsValidity, ABaseOffTheTableStopsTheRunAfterTenSteps) {
  const std::string message = FailureOf(GluedWorld::Fault::kLift);
  // Steps 5000 to 5010 lifted: the eleventh, ending at t = 0.501 s, is one more than allowed.
  EXPECT_NE(message.find("physics engine result not valid at t = 0.501 s: the base is off the table or lifted: for 11 steps"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("with 0 N (no contact), under 0.5 of the 19.6133 N of its weight"), std::string::npos) << message;
}

// A base moving with the table but with no force moving it creates the table's kinetic energy from
// nothing: the balance's residual grows with it (Bullet on stiff bodies: 1e3 to 1e6 of its scale).
TEST(PhysicsValidity, AnEnergyResidualBeyondItsBoundStopsTheRun) {
  const std::string message = FailureOf(GluedWorld::Fault::kCreateEnergy);
  EXPECT_NE(message.find("physics engine result not valid at t = 0.5"), std::string::npos) << message;
  EXPECT_NE(message.find("the energy balance's residual is"), std::string::npos) << message;
  EXPECT_NE(message.find("(input, friction, damping and gravity work; at most 0.1)"), std::string::npos) << message;
}

// Bullet pins joint velocities at 100 m/s: a velocity held there is the clamp's.
TEST(PhysicsValidity, AVelocityAtTheEnginesClampStopsTheRun) {
  Scenario scenario = RigidBlock();
  const PhysicsPlan plan = BuildPhysicsPlan(scenario, 1e-4, "engines.test.step");
  const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
  GluedWorld world(2.0, plan.step, (table.displacement(plan.step) - table.displacement(0.0)) / plan.step);
  world.clamp = 0.3;  // m/s: the table's 2 / (2 pi) = 0.318 m/s peak reaches it
  Result result = MakeResult("test", scenario);
  try {
    RunPhysics(plan, table, &world, &result);
    FAIL() << "expected RunError";
  } catch (const RunError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("the base's velocity"), std::string::npos) << message;
    EXPECT_NE(message.find("m/s is at the engine's clamp of 0.3 m/s"), std::string::npos) << message;
  }
}

// A welded base slid 2,549 m under Bullet.
TEST(PhysicsValidity, AWeldedBaseMovingOnTheTableStopsTheRun) {
  const std::string message = FailureOf(GluedWorld::Fault::kDriftFromTable, "fixed");
  // The first drifted step, 5000, ends at t = 0.5 s 2 mm off.
  EXPECT_NE(message.find("physics engine result not valid at t = 0.5 s: the welded base moved 0.002 m on the table (the "
                         "weld allows 0.001 m)"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace slidelab
