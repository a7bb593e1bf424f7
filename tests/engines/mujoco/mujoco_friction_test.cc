// What only the mujoco adapter does (engines/mujoco/), beside the tests every physics engine shares
// (tests/engines/physics): its friction is the dry friction of the base's x joint, which MuJoCo's
// noslip post-solver makes creep, so noslip is off by default (docs/engines.md).
#include <gtest/gtest.h>

#include "tests/engines/physics/physics_test_support.h"

namespace slidelab {
namespace {

using testing::LoadTestScenario;
using testing::MaxAbs;
using testing::RunEngine;

const char* const kRigidBlock = "scenarios/engines/rigid_block_slides.yaml";

TEST(MujocoFriction, ABlockBelowItsYieldHoldsWithTheDefaultsAndCreepsWithNoslip) {
  // 3.0 m/s2 peak < yield 3.236 m/s2: the exact solution never slides.
  const Scenario held = LoadTestScenario(kRigidBlock, {"excitation.amplitude=3.0"});
  // m: measured 1e-21 m; 1e-12 m is far below any creep (a micrometre-scale drift would show).
  EXPECT_LT(MaxAbs(RunEngine("mujoco", held).column("sliding_disp")), 1e-12);
  // With 10 noslip iterations the same block creeps, by 6.8e-6 m at friction_impedance 0.9 (6.8e-9 m
  // at the default 0.9999: the creep goes with 1 - impedance): the reason the default is 0. 1e-7 m
  // (the shared suite's stick bound) separates the two by decades.
  const Scenario noslip = LoadTestScenario(kRigidBlock, {"excitation.amplitude=3.0", "engines.mujoco.noslip_iterations=10",
                                                         "engines.mujoco.friction_impedance=0.9"});
  EXPECT_GT(MaxAbs(RunEngine("mujoco", noslip).column("sliding_disp")), 1e-7);
}

TEST(MujocoFriction, SaysWhichFrictionItUsesAndReportsNoWarnings) {
  const Scenario scenario = LoadTestScenario(kRigidBlock, {"excitation.duration=1.0"});
  const Result result = RunEngine("mujoco", scenario);
  const auto& info = result.engine_info;
  ASSERT_TRUE(info.contains("friction"));
  EXPECT_NE(info["friction"].get<std::string>().find("frictionloss"), std::string::npos);
  EXPECT_NE(info["contact"].get<std::string>().find("frictionless"), std::string::npos);
  EXPECT_TRUE(info["warnings"].empty()) << info["warnings"].dump();
}

}  // namespace
}  // namespace slidelab
