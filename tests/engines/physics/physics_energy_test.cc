// The energy balance of the physics engines (docs/physics.md: energy), each term integrated from the engine's
// own forces and velocities with the native definitions, on cases where every term is non-zero.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engines/physics/physics_test_support.h"

namespace slidelab {
namespace {

using testing::CompiledPhysicsEngines;
using testing::LoadTestScenario;
using testing::MaxAbs;
using testing::RelativeEnergyResidual;
using testing::RunEngine;

class PhysicsEnergy : public ::testing::TestWithParam<std::string> {
 protected:
  const std::string engine = GetParam();
};

// J, how far the friction heat may step back over one row. Rounding (1e-9 J) for an engine whose
// stick holds exactly; mujoco's dry friction is soft (a constraint with impedance 0.9999, MuJoCo's
// largest): a sticking base keeps a residual slip of about 1e-8 m/s, whose work stepped back by up
// to 1.0e-8 J per row on the slope case below (measured; docs/engines.md), against 56 J of heat: 5e-8 J.
double HeatStepTolerance(const std::string& engine) { return engine == "mujoco" ? 5e-8 : 1e-9; }

// `heats`: the interface is a sliding contact, so its work -F s' only ever heats.
void ExpectBookkeeping(const Result& result, bool heats = true, double heat_step_tolerance = 1e-9) {
  const auto& input = result.column("energy_input");
  const auto& transmitted = result.column("energy_transmitted");
  const auto& friction = result.column("energy_friction");
  for (std::size_t r = 0; r < result.rows(); ++r) {
    // J: input = transmitted + friction by definition, to rounding of sums of ~400 J.
    ASSERT_NEAR(input[r], transmitted[r] + friction[r], 1e-9) << "t = " << result.column("time")[r];
    // J: friction only heats (-F s' >= 0); a step's rounding may not.
    if (heats && r > 0) {
      ASSERT_GE(friction[r], friction[r - 1] - heat_step_tolerance) << "t = " << result.column("time")[r];
    }
  }
}

TEST_P(PhysicsEnergy, FlexibleBodySlidingOnASlopeBalances) {
  // The free study on a 5 degree slope, shortened to 6 s: input, gravity, kinetic, strain, damping and
  // friction all non-zero, the body creeping downslope on each cycle.
  const Scenario scenario = LoadTestScenario("scenarios/botero_romo_free.yaml",
                                             {"interface.incline_deg=5", "excitation.duration=4.0"});
  const Result result = RunEngine(engine, scenario);
  ExpectBookkeeping(result, true, HeatStepTolerance(engine));
  EXPECT_GT(std::abs(result.column("energy_gravity").back()), 1.0);  // J: the slope does work
  EXPECT_GT(result.column("energy_damping").back(), 0.1);             // J: the rods damp
  // Relative residual (of max |input| + friction + damping): both engines reach 8.9e-6 here (semi-implicit
  // Euler's step error on the strain/kinetic exchange at 1e-4 s); 3e-5 leaves a factor 3 for platform
  // rounding and is still far below what a missing or mis-signed term gives (of order 1e-2 and more).
  EXPECT_LT(RelativeEnergyResidual(result), 3e-5);

  // The same terms as the exact solution's, within 1 % (relative) of each total.
  const Result reference = RunEngine("coupled", scenario);
  for (const std::string channel : {"energy_input", "energy_friction", "energy_gravity", "energy_damping"}) {
    const double expected = reference.column(channel).back();
    EXPECT_NEAR(result.column(channel).back(), expected, 0.01 * std::abs(expected)) << channel;
  }
}

TEST_P(PhysicsEnergy, FixedBodyBalancesWithNoFrictionHeat) {
  const Scenario scenario = LoadTestScenario("scenarios/botero_romo_fixed.yaml", {"excitation.duration=4.0"});
  const Result result = RunEngine(engine, scenario);
  ExpectBookkeeping(result, false);
  // J: welded, the interface does no friction work. Bullet's weld motor holds the base's velocity to
  // the table's at every state (0 to rounding); ODE's fixed joint is compliant by its CFM, and its force
  // works on that 0.1 micrometre motion: 1.8e-5 J reached, against 0.4 J through the body. 1e-4 J.
  EXPECT_LT(MaxAbs(result.column("energy_friction")), 1e-4);
  // Relative residual: both engines reach 1.2e-5 on this 6 s fixed study (damping is its only sink,
  // so the scale is small); 5e-5 leaves a factor 4 for platform rounding.
  EXPECT_LT(RelativeEnergyResidual(result), 5e-5);
}

TEST_P(PhysicsEnergy, RigidBlockWithStaticAndKineticFrictionBalances) {
  const Scenario scenario = LoadTestScenario("scenarios/engines/rigid_block_slides.yaml",
                                             {"interface.friction.static=0.40", "interface.friction.kinetic=0.30"});
  const Result result = RunEngine(engine, scenario);
  ExpectBookkeeping(result, true, HeatStepTolerance(engine));
  // Relative residual: a rigid block's balance is exact to rounding in both engines (1e-14 reached).
  EXPECT_LT(RelativeEnergyResidual(result), 1e-10);
}

INSTANTIATE_TEST_SUITE_P(CompiledPhysicsEngines, PhysicsEnergy, ::testing::ValuesIn(CompiledPhysicsEngines()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace slidelab
