// The invalid physics results through the real engines: each used to exit 0 with a result
// that is not the model's (or, for a welded base, slide 2,549 m); the driver's checks
// (engines/physics/physics_validity.h) stop the run with RunError (exit 4) naming the time and the check.
#include <gtest/gtest.h>

#include <string>

#include "core/base/error.h"
#include "engines/physics/physics_plan.h"
#include "engines/physics/physics_validity.h"
#include "tests/engines/physics/physics_test_support.h"

namespace slidelab {
namespace {

using testing::CompiledPhysicsEngines;
using testing::LoadTestScenario;

class PhysicsValidityOfEngines : public ::testing::TestWithParam<std::string> {
 protected:
  const std::string engine = GetParam();
  // The RunError's message, or "" when the run passes every check.
  std::string FailureOf(const Scenario& scenario) const {
    try {
      EngineRegistry::Global().Get(engine).Run(scenario);
    } catch (const RunError& error) {
      return error.what();
    }
    return "";
  }
};

// A 1e5 m/s2 table: the base left it in both engines (normal force 0 on 879 of 901 rows), exit 0.
TEST_P(PhysicsValidityOfEngines, ATableThatThrowsTheBaseOffStopsTheRun) {
  const std::string message = FailureOf(LoadTestScenario("scenarios/agreement/rigid_stick_slip.yaml",
                                                         {"excitation.amplitude=1e5", "excitation.duration=2.0",
                                                          "excitation.tail=0"}));
  EXPECT_NE(message.find("physics engine result not valid at t = "), std::string::npos) << message;
  EXPECT_NE(message.find("the base is off the table or lifted"), std::string::npos) << message;
}

// A rod modulus of 2e16 Pa puts the body's top mode at 27 kHz, above what the 1e-4 s step resolves:
// the explicit rod forces go unstable (Bullet's residual reached 1.3e3 to 1.2e6 of its scale).
TEST_P(PhysicsValidityOfEngines, AStiffBodyBeyondTheStepWarnsAndStopsTheRun) {
  const Scenario stiff = LoadTestScenario("scenarios/agreement/flexible_free.yaml",
                                          {"body.rods.youngs_modulus=2e16", "excitation.duration=2.0", "excitation.tail=0"});
  const std::string message = FailureOf(stiff);
  EXPECT_NE(message.find("physics engine result not valid at t = "), std::string::npos) << message;
  const PhysicsPlan plan = BuildPhysicsPlan(stiff, 1e-4, "engines." + engine + ".step");
  EXPECT_NE(CoarseStepWarning(stiff, plan, "engines." + engine + ".step").find("steps per period of the body's highest mode"),
            std::string::npos);
  // The agreement scenario itself: 117 steps per period of its 85.4 Hz top mode, no warning.
  const Scenario study = LoadTestScenario("scenarios/agreement/flexible_free.yaml");
  EXPECT_EQ(CoarseStepWarning(study, BuildPhysicsPlan(study, 1e-4, "engines." + engine + ".step"), "s"), "");
}

INSTANTIATE_TEST_SUITE_P(Engines, PhysicsValidityOfEngines, ::testing::ValuesIn(CompiledPhysicsEngines()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace slidelab
