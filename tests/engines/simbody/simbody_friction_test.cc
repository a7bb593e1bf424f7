// What only the simbody adapter does (engines/simbody/), beside the tests every physics engine shares
// (tests/engines/physics): the normal force is the reaction of the base's slider mobilizer, and the
// friction is the multiplier of a constraint on the base's acceleration, clamped to mu N
// (docs/engines.md).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/engines/physics/physics_test_support.h"

namespace slidelab {
namespace {

using testing::LoadTestScenario;
using testing::RunEngine;

const char* const kRigidBlock = "scenarios/engines/rigid_block_slides.yaml";

TEST(SimbodyFriction, TheNormalForceIsTheMobilizersReactionOfTheWeightAcrossTheSlope) {
  // Closed form: N = M_t g cos(theta), whatever the sliding. 5 degrees, the free study's 53.3 kg.
  const Scenario scenario =
      LoadTestScenario("scenarios/botero_romo_free.yaml", {"interface.incline_deg=5", "excitation.duration=2.0"});
  const Result result = RunEngine("simbody", scenario);
  const double total_mass = scenario.total_mass();
  const double expected = total_mass * kStandardGravity * std::cos(5.0 * M_PI / 180.0);
  // N, 1e-9 relative: Simbody's reaction is rounding away from the closed form (1e-13 measured); a
  // tilt off by 0.01 degree would be 1.3e-6 relative.
  for (double normal : result.column("normal_force")) ASSERT_NEAR(normal, expected, 1e-9 * expected);
}

TEST(SimbodyFriction, SlidingFrictionIsExactlyTheKineticCoefficientTimesTheNormalForce) {
  // mu_s 0.40 > mu_k 0.30: on every row where the base slides (and did so in the steps either side,
  // so no row at a switch) the friction is mu_k N, to rounding, and on every row where it sticks it
  // is within mu_s N. Catches a clamp at the wrong coefficient (0.1 N here) or no clamp at all.
  const Scenario scenario = LoadTestScenario(
      kRigidBlock, {"interface.friction.static=0.40", "interface.friction.kinetic=0.30", "excitation.duration=3.0"});
  const Result result = RunEngine("simbody", scenario);
  const auto& sticking = result.column("sticking");
  const auto& friction = result.column("friction_force");
  const auto& normal = result.column("normal_force");
  int sliding_rows = 0;
  for (std::size_t i = 1; i + 1 < sticking.size(); ++i) {
    const double n = normal[i];
    if (sticking[i - 1] < 0.5 && sticking[i] < 0.5 && sticking[i + 1] < 0.5) {
      ++sliding_rows;
      EXPECT_NEAR(std::abs(friction[i]), 0.30 * n, 1e-12 * n) << "row " << i;  // N, rounding
    } else {
      EXPECT_LE(std::abs(friction[i]), 0.40 * n * (1.0 + 1e-12)) << "row " << i;
    }
  }
  EXPECT_GT(sliding_rows, 100);  // the block does slide (about half of its cycles)
}

TEST(SimbodyFriction, ItsMassOperatorGivesWhatRealizingEveryStepGives) {
  // The default dynamics applies Simbody's M^-1 operator on the tree realized at the start; realize has
  // Simbody realize the moving state every step (its general path). Sliders along one axis keep the
  // mass matrix and gravity's forces constant, so the two must agree to rounding: 1e-12 m over the
  // free study's first 4 s (millimetres of sliding). Using the start's operator where the tree did
  // change would differ at the scale of the change.
  // At a 5e-4 s step (40 steps a period of the top mode) to keep the realize run short.
  const std::vector<std::string> sets = {"excitation.duration=2.0", "engines.simbody.step=5e-4"};
  std::vector<std::string> realize = sets;
  realize.push_back("engines.simbody.dynamics=realize");
  const Result op = RunEngine("simbody", LoadTestScenario("scenarios/botero_romo_free.yaml", sets));
  const Result re = RunEngine("simbody", LoadTestScenario("scenarios/botero_romo_free.yaml", realize));
  ASSERT_EQ(op.column("time").size(), re.column("time").size());
  for (const char* channel : {"sliding_disp", "plate3_disp"}) {
    const auto& a = op.column(channel);
    const auto& b = re.column(channel);
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-12) << channel << " row " << i;
  }
  EXPECT_GT(testing::MaxAbs(op.column("sliding_disp")), 1e-3);  // m: it does slide
  EXPECT_EQ(op.engine_info["settings"]["dynamics"], "operator");
  EXPECT_EQ(re.engine_info["settings"]["dynamics"], "realize");
}

TEST(SimbodyFriction, SaysWhichFrictionItUses) {
  const Result result = RunEngine("simbody", LoadTestScenario(kRigidBlock, {"excitation.duration=0.5"}));
  const auto& info = result.engine_info;
  ASSERT_TRUE(info.contains("friction"));
  EXPECT_NE(info["friction"].get<std::string>().find("Coulomb law of one row"), std::string::npos);
  EXPECT_NE(info["friction"].get<std::string>().find("transition velocity"), std::string::npos);
}

}  // namespace
}  // namespace slidelab
