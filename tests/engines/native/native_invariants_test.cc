// Invariants of the native formulations that need no closed form: the energy balance, event times
// independent of the output step, the slope convention, and cross-checks of the two slip schemes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"
#include "core/model/summary.h"
#include "engines/api/engine_registry.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

using testing::ReferenceStudy;
using testing::RigidBlock;
using testing::SetSine;

Result RunEngine(const std::string& engine, const Scenario& scenario) {
  return EngineRegistry::Global().Get(engine).Run(scenario);
}

struct BalanceCase {
  std::string label;
  std::string engine;
  Scenario scenario;
};

std::vector<BalanceCase> BalanceCases() {
  std::vector<BalanceCase> cases;
  for (const char* engine : {"coupled", "decoupled", "newmark"}) {
    cases.push_back({"free_study", engine, ReferenceStudy("free")});
    cases.push_back({"fixed_study", engine, ReferenceStudy("fixed")});
    // mu_s > mu_k, on a 10 degree slope sliding downslope only, under a shorter sine.
    Scenario slope = ReferenceStudy("free", {{"interface.friction.static", "0.45"}, {"interface.friction.kinetic", "0.35"},
                                             {"interface.incline_deg", "10"}, {"interface.sliding", "downslope-only"},
                                             {"excitation.duration", "8"}});
    cases.push_back({"slope_downslope", engine, slope});
    // A real record (Northridge RRS-228, 10 s of it): broadband, so the decoupled a_eq carries the
    // body's modes into the block's energy terms.
    Scenario record = ReferenceStudy("free");
    record.excitation = LoadScenarioFromText(
        "name: r\nbody: {kind: rigid, base: {mass: 1, size: [1, 1, 1]}}\ninterface: {condition: free, friction: {static: 0.2}}\n"
        "excitation: {kind: record, format: column, units: g, dt: 0.01, duration: 10, tail: 2, file: " +
            testing::RecordPath("Northridge1994_RRS-228") + "}\n", "r.yaml", ".", ScenarioSections()).excitation;
    record.interface.friction.static_coefficient = record.interface.friction.kinetic_coefficient = 0.2;
    cases.push_back({"record", engine, record});
    Scenario velocity = ReferenceStudy("free", {{"excitation.duration", "6"}});
    velocity.interface.friction = {FrictionLaw::kVelocityDependent, 0, 0, 0.40, 0.30, 20.0};
    cases.push_back({"velocity_dependent", engine, velocity});
  }
  return cases;
}

class EnergyBalance : public ::testing::TestWithParam<BalanceCase> {};

TEST_P(EnergyBalance, ResidualIsBelowOneMillionthOfTheEnergyScale) {
  const Result result = RunEngine(GetParam().engine, GetParam().scenario);
  const Summary summary = Summarize(result);
  // docs/physics.md's residual over max|input| + friction + damping; 1e-6 is the bar. The exact
  // phases reach ~1e-8 (the corrected trapezoid on the stick phases), the Runge-Kutta ones the
  // integrator's tolerance.
  EXPECT_LT(summary.relative_residual, 1e-6);
  // And energy flowed (a balance of zeros proves nothing): the kinetic energy swings by joules.
  const auto& kinetic = result.column("energy_kinetic");
  EXPECT_GT(*std::max_element(kinetic.begin(), kinetic.end()), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Native, EnergyBalance, ::testing::ValuesIn(BalanceCases()),
                         [](const auto& info) { return info.param.label + "_" + info.param.engine; });

TEST(NativeEvents, HalvingTheOutputStepChangesNoEventTime) {
  for (const char* engine : {"coupled", "decoupled", "newmark"}) {
    Scenario coarse = ReferenceStudy("free", {{"excitation.duration", "10"}});
    Scenario fine = coarse;
    fine.simulation.output_dt = coarse.simulation.output_dt / 2;
    const Result a = RunEngine(engine, coarse);
    const Result b = RunEngine(engine, fine);
    ASSERT_EQ(a.events.size(), b.events.size()) << engine;
    ASSERT_GT(a.events.size(), 20u);
    for (std::size_t i = 0; i < a.events.size(); ++i) {
      EXPECT_EQ(a.events[i].kind, b.events[i].kind);
      // Events are located to 1e-12 s on the exact solution; 1e-9 s is the bar.
      EXPECT_NEAR(a.events[i].time, b.events[i].time, 1e-9) << engine << " event " << i;
    }
  }
}

TEST(NativeEvents, CoarseOutputStillLocatesEveryEvent) {
  // Output every 50 ms: internal steps stay short, so the same switches are found.
  Scenario coarse = ReferenceStudy("free", {{"excitation.duration", "10"}, {"simulation.output_dt", "0.05"}});
  Scenario fine = ReferenceStudy("free", {{"excitation.duration", "10"}});
  const Result a = RunEngine("coupled", coarse);
  const Result b = RunEngine("coupled", fine);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) EXPECT_NEAR(a.events[i].time, b.events[i].time, 1e-9);
}

TEST(NativeSlope, DownslopeOnlyNeverSlidesUpslope) {
  Scenario s = RigidBlock(5.0, 0.40, 0.40);
  s.interface.incline_deg = 15.0;
  s.interface.sliding = SlidingDirection::kDownslopeOnly;
  SetSine(&s, 2.0, 3.0, 6.0, 0.5);
  const Result result = RunEngine("newmark", s);
  for (double v : result.column("sliding_vel")) EXPECT_GE(v, -1e-12);
  // It does slide, downslope: the ratchet accumulates.
  EXPECT_GT(result.column("sliding_disp").back(), 1e-3);
  for (const auto& event : result.events) EXPECT_EQ(event.direction, +1);
}

TEST(NativeSlope, AStableSlopeAtRestDoesNotCreep) {
  // tan(15 deg) = 0.27 < mu_s = 0.4: gravity alone is held by friction.
  Scenario s = RigidBlock(5.0, 0.40, 0.40);
  s.interface.incline_deg = 15.0;
  SetSine(&s, 2.0, 0.0, 3.0, 0.0);
  const Result result = RunEngine("coupled", s);
  EXPECT_TRUE(result.events.empty());
  EXPECT_EQ(result.column("sliding_disp").back(), 0.0);
  // The friction holds the weight's component along the plane: -M g sin(theta).
  EXPECT_NEAR(result.column("friction_force").back(), -5.0 * kStandardGravity * std::sin(15.0 * M_PI / 180), 1e-9);
}

TEST(NativeSlope, AnUnstableSlopeSlidesAtOnceAtTheGravityExcess) {
  // tan(30 deg) = 0.577 > mu = 0.3: s'' = g (sin - mu cos) from rest.
  Scenario s = RigidBlock(1.0, 0.30, 0.30);
  s.interface.incline_deg = 30.0;
  SetSine(&s, 1.0, 0.0, 1.0, 0.0);
  const Result result = RunEngine("newmark", s);
  const double theta = 30.0 * M_PI / 180, acc = kStandardGravity * (std::sin(theta) - 0.3 * std::cos(theta));
  EXPECT_NEAR(result.column("sliding_disp").back(), 0.5 * acc * 1.0, 1e-12);
}

TEST(NativeSlipSchemes, VelocityDependentLawWithEqualCoefficientsMatchesCoulomb) {
  // fast = slow makes the velocity-dependent law Coulomb: the Runge-Kutta slip phases must then
  // reproduce the closed-form ones.
  Scenario coulomb = ReferenceStudy("free", {{"excitation.duration", "8"}});
  Scenario velocity = coulomb;
  velocity.interface.friction = {FrictionLaw::kVelocityDependent, 0, 0, 0.326, 0.326, 5.0};
  const Result a = RunEngine("coupled", coulomb);
  const Result b = RunEngine("coupled", velocity);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    // The stop is found by bisection to 1e-12 s on a 5th-order step with 1e-9 tolerance: 1e-6 s.
    EXPECT_NEAR(a.events[i].time, b.events[i].time, 1e-6) << "event " << i;
  }
  const auto& sa = a.column("sliding_disp");
  const auto& sb = b.column("sliding_disp");
  double worst = 0.0;
  for (std::size_t r = 0; r < sa.size(); ++r) worst = std::max(worst, std::abs(sa[r] - sb[r]));
  // Over 8 s of stick-slip, 1e-7 m (0.1 micrometre) against a 30 mm peak-to-peak.
  EXPECT_LT(worst, 1e-7);
}

TEST(NativeFormulations, AStiffBodyBehavesAsTheRigidBlock) {
  // Rods 7 times thicker: f1 = 248 Hz against a 1.4 Hz excitation, so coupled tends to newmark
  // (the stiff limit; stiffer still only costs steps: the solver resolves the top mode).
  Scenario stiff = ReferenceStudy("free", {{"body.rods.diameter", "0.1"}, {"excitation.duration", "4"}});
  const Result coupled = RunEngine("coupled", stiff);
  const Result newmark = RunEngine("newmark", stiff);
  // Within 0.1 % of the peak-to-peak sliding (the body's residual flexibility).
  const double p2p = Summarize(newmark).sliding_peak_to_peak;
  EXPECT_NEAR(Summarize(coupled).sliding_peak_to_peak, p2p, 1e-3 * p2p);
  EXPECT_NEAR(coupled.column("sliding_disp").back(), newmark.column("sliding_disp").back(), 1e-3 * p2p);
}

TEST(NativeFormulations, FixedBodyIsTheSameInCoupledAndDecoupled) {
  const Scenario fixed = ReferenceStudy("fixed", {{"excitation.duration", "5"}});
  const Result a = RunEngine("coupled", fixed);
  const Result b = RunEngine("decoupled", fixed);
  for (const char* channel : {"plate1_acc", "plate3_acc", "plate3_disp", "base_shear"}) {
    const auto& x = a.column(channel);
    const auto& y = b.column(channel);
    for (std::size_t r = 0; r < x.size(); ++r) ASSERT_NEAR(x[r], y[r], 1e-12 * (1 + std::abs(x[r]))) << channel;
  }
}

// A failing engine, to check that a non-finite value never reaches a result.
class NanEngine : public Engine {
 public:
  std::string name() const override { return "nan"; }
  std::string description() const override { return "test"; }
  std::optional<std::string> CannotRun(const Scenario&) const override { return std::nullopt; }

 protected:
  Result DoRun(const Scenario& scenario, RunProgress&) const override {
    Result result = MakeResult(name(), scenario);
    std::vector<double> row(result.channels.size(), 0.0);
    result.AppendRow(row.data());
    row[0] = 0.5;
    row[4] = NAN;
    result.AppendRow(row.data());
    return result;
  }
};

TEST(EngineRun, ANonFiniteValueStopsTheRunWithTimeAndChannel) {
  Scenario s = RigidBlock(1.0, 0.3, 0.3);
  SetSine(&s, 1.0, 1.0, 1.0, 0.0);
  try {
    NanEngine().Run(s);
    FAIL() << "expected RunError";
  } catch (const RunError& error) {
    EXPECT_NE(std::string(error.what()).find("non-finite sliding_disp at t = 0.5 s"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace slidelab
