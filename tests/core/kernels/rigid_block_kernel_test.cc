// The batch kernel against the newmark engine: two independent exact solutions of one problem.
#include "core/kernels/rigid_block_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/model/summary.h"
#include "engines/api/engine_registry.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

struct RecordCase {
  const char* file;
  double dt;
};

class RigidBlockKernel : public ::testing::TestWithParam<RecordCase> {};

Scenario RecordBlock(const RecordCase& record, double mu, double incline_deg, bool downslope_only) {
  Scenario s = testing::RigidBlock(1.0, mu, mu);
  s.interface.incline_deg = incline_deg;
  s.interface.sliding = downslope_only ? SlidingDirection::kDownslopeOnly : SlidingDirection::kTwoWay;
  const std::string text = "name: r\nbody: {kind: rigid, base: {mass: 1, size: [1, 1, 1]}}\n"
                           "interface: {condition: free, friction: {static: 0.1}}\n"
                           "excitation: {kind: record, format: column, units: g, tail: 10, dt: " + std::to_string(record.dt) +
                           ", file: " + testing::RecordPath(record.file) + "}\n"
                           "simulation: {output_dt: " + std::to_string(record.dt) + "}\n";
  Scenario loaded = LoadScenarioFromText(text, "r.yaml", ".", ScenarioSections());
  s.excitation = loaded.excitation;
  s.simulation = loaded.simulation;
  return s;
}

TEST_P(RigidBlockKernel, AgreesWithTheNewmarkEngineTwoWayAndDownslope) {
  for (const bool downslope : {false, true}) {
    const double incline = downslope ? 10.0 : 0.0, mu = downslope ? 0.35 : 0.1;
    const Scenario s = RecordBlock(GetParam(), mu, incline, downslope);
    const Result engine = EngineRegistry::Global().Get("newmark").Run(s);
    const double theta = incline * M_PI / 180.0, g = kStandardGravity;
    const RigidBlockParameters block{g * std::sin(theta), mu * g * std::cos(theta), mu * g * std::cos(theta), downslope};
    const RigidBlockSummary kernel = SlideRigidBlock(s.excitation.record()->acceleration, s.excitation.record()->sample_dt, block);
    const Summary summary = Summarize(engine);
    ASSERT_TRUE(summary.ended_sticking) << "the tail lets the block stop";
    ASSERT_GT(std::abs(summary.permanent_sliding), 1e-3) << "a case that slides";
    // Both are exact on a piecewise-linear record: they differ by rounding (~1e-12 m).
    EXPECT_NEAR(kernel.permanent, summary.permanent_sliding, 1e-9) << GetParam().file << " downslope " << downslope;
    // Both peaks are at the stops themselves (the engine's between its rows since issue #13; over
    // the rows it was up to s'' dt^2 / 2 ~ 5e-5 m low): equal to rounding, as the permanent sliding.
    EXPECT_NEAR(kernel.max_abs, summary.max_abs_sliding, 1e-9);
    EXPECT_EQ(kernel.episodes, summary.slip_episodes);
    EXPECT_TRUE(kernel.came_to_rest);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedRecords, RigidBlockKernel,
                         ::testing::Values(RecordCase{"CapeMendocino1992_PET-000", 0.02}, RecordCase{"LomaPrieta1989_LGP-000", 0.005},
                                           RecordCase{"Northridge1994_RRS-228", 0.01}),
                         [](const auto& info) { return std::string(info.param.file).substr(0, 10); });

TEST(RigidBlockKernelCases, AnUnstableSlopeNeverComesToRest) {
  const std::vector<double> quiet(10, 0.0);
  const RigidBlockParameters block{kStandardGravity * 0.5, 0.3 * kStandardGravity, 0.3 * kStandardGravity, true};
  EXPECT_FALSE(SlideRigidBlock(quiet, 0.01, block).came_to_rest);
}

}  // namespace
}  // namespace slidelab
