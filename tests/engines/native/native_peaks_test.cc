// Peaks between rows (issue #13): the native engines take their peaks on the exact solution inside
// their internal steps, so a coarse output_dt no longer lowers them, and every engine says how its
// peaks were taken.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "core/analytic/harmonic_response.h"
#include "core/model/body_model.h"
#include "core/model/summary.h"
#include "engines/api/engine_registry.h"
#include "core/solver/sliding_solver.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

using testing::ReferenceStudy;
using testing::SetSine;

Result RunEngine(const std::string& engine, const Scenario& scenario) {
  return EngineRegistry::Global().Get(engine).Run(scenario);
}

double Lookup(const std::vector<std::pair<std::string, double>>& values, const std::string& name) {
  for (const auto& [key, value] : values) {
    if (key == name) return value;
  }
  ADD_FAILURE() << "no " << name;
  return 0.0;
}

// max |channel| over the rows inside [t0, t1]: what the summary took before issue #13.
double RowPeak(const Result& result, const std::string& channel, double t0, double t1) {
  const auto& time = result.column("time");
  const auto& values = result.column(channel);
  double peak = 0.0;
  for (std::size_t r = 0; r < time.size(); ++r) {
    if (time[r] >= t0 && time[r] <= t1) peak = std::max(peak, std::abs(values[r]));
  }
  return peak;
}

TEST(NativePeaks, FixedBaseSteadyPeaksAtACoarseOutputStepAreTheClosedFormAmplitudes) {
  // The fixed study body (5 % damping) on 4.5 sin(2 pi 1.4 t), rows every 0.037 s (19 a period, a
  // step incommensurate with the period, so rows fall at every phase and rarely on a crest);
  // by 20 s the start's transient is e^{-zeta w1 t} = e^{-30}, so over [20, 25] s each plate moves
  // as the steady state: a sinusoid of the closed form's amplitude.
  Scenario s = ReferenceStudy("fixed", {{"body.damping.ratio", "0.05"}});
  SetSine(&s, 1.4, 4.5, 25.0, 0.0);
  s.simulation.output_dt = 0.037;
  const Result result = RunEngine("coupled", s);
  const MetricsWindow window{20.0, 25.0};
  const Summary summary = Summarize(result, window);
  EXPECT_EQ(summary.peaks_method, kPeaksExact);

  const BodyModel body = BuildBodyModel(s.body);
  const Modes modes = ComputeModes(body.node_mass, body.stiffness);
  const double w1 = modes.omega[0], w2 = modes.omega[1], z = 0.05;
  const double a0 = 2 * z * w1 * w2 / (w1 + w2), a1 = 2 * z / (w1 + w2);
  const Eigen::VectorXd zeta = (a0 / (2 * modes.omega.array()) + a1 * modes.omega.array() / 2).matrix();
  const double w = 2 * std::numbers::pi * 1.4;
  // One frequency: the amplitude is hypot of two samples a quarter period apart.
  const auto now = analytic::SteadyHarmonicResponse(body.node_mass, body.stiffness, zeta, 4.5, w, 20.0);
  const auto later = analytic::SteadyHarmonicResponse(body.node_mass, body.stiffness, zeta, 4.5, w, 20.0 + 0.25 * 2 * std::numbers::pi / w);
  double worst_row_shortfall = 0.0;
  for (int i = 0; i < 3; ++i) {
    const std::string channel = "plate" + std::to_string(i + 1) + "_acc";
    const double amplitude = std::hypot(now.absolute_acceleration[i], later.absolute_acceleration[i]);
    // 1e-9 relative: the closed-form propagation is exact to rounding and the located stationary
    // point's value is off by curvature x (time error)^2, far below that; the transient is e^{-30}.
    EXPECT_NEAR(Lookup(summary.peak_abs_acc, channel), amplitude, 1e-9 * amplitude) << channel;
    const double rows = RowPeak(result, channel, window.start, window.end);
    worst_row_shortfall = std::max(worst_row_shortfall, 1.0 - rows / amplitude);
  }
  // The rows alone miss a crest by up to 1 - cos(pi f dt) = 2.7 %; here at least one plate's by
  // more than 1e-5, four orders outside the tolerance above (what the summary gave before).
  EXPECT_GT(worst_row_shortfall, 1e-5);
  std::cout << "rows' worst shortfall from the closed-form amplitude: " << worst_row_shortfall << "\n";
  // The table's own crest, A = 4.5 m/s2, between rows too (to rounding).
  EXPECT_NEAR(Lookup(summary.peak_abs_acc, "table_acc"), 4.5, 1e-12);
}

TEST(NativePeaks, FreeStudyPeaksDoNotDependOnTheOutputStep) {
  // The free study, where a slip's onset whips the top plate: its peak at rows every 0.05 s was
  // 19 % low. Each native engine at output_dt 0.05 against itself at 0.0005 (100 times finer).
  for (const std::string engine : {"coupled", "decoupled", "newmark"}) {
    SCOPED_TRACE(engine);
    Scenario coarse = ReferenceStudy("free");
    Scenario fine = coarse;
    coarse.simulation.output_dt = 0.05;
    fine.simulation.output_dt = 0.0005;
    const Result coarse_result = RunEngine(engine, coarse);
    const Result fine_result = RunEngine(engine, fine);
    const Summary a = Summarize(coarse_result), b = Summarize(fine_result);
    EXPECT_EQ(a.peaks_method, b.peaks_method);
    EXPECT_EQ(a.peaks_method.rfind(kPeaksExact, 0), 0u) << a.peaks_method;
    // 1e-9 relative (measured 4e-12): both are the exact solution's extrema, located on two
    // different step grids (internal steps 1.16 ms and 0.5 ms); the switch times they share agree
    // to 1e-9 s, and a jump's sides are taken at the switch itself.
    for (const auto& [channel, peak] : b.peak_abs_acc) {
      if (engine == "decoupled" && channel == "base_acc") continue;  // rows only (its peaks_method says so)
      EXPECT_NEAR(Lookup(a.peak_abs_acc, channel), peak, 1e-9 * peak) << channel;
    }
    EXPECT_NEAR(a.peak_rod_stress, b.peak_rod_stress, 1e-9 * b.peak_rod_stress);
    EXPECT_NEAR(a.max_abs_sliding, b.max_abs_sliding, 1e-9 * b.max_abs_sliding);
    EXPECT_NEAR(a.sliding_peak_to_peak, b.sliding_peak_to_peak, 1e-9 * b.sliding_peak_to_peak);
    if (engine == "coupled") {
      // What the rows gave: the top plate's peak 10 % or more low at 0.05 s (measured 12.7 %:
      // 9.359 against 10.723 m/s2; the 19 % was of an earlier build).
      const double end = coarse_result.column("time").back();
      EXPECT_LT(RowPeak(coarse_result, "plate3_acc", 0.0, end), 0.9 * Lookup(b.peak_abs_acc, "plate3_acc"));
    }
  }
}

TEST(NativePeaks, EveryEngineStatesHowItsPeaksWereTaken) {
  Scenario s = ReferenceStudy("free");
  SetSine(&s, 1.4, 4.5, 2.0, 0.5);
  for (const std::string& name : EngineRegistry::Global().compiled_names()) {
    const EngineEntry& entry = EngineRegistry::Global().Entry(name);
    SCOPED_TRACE(name);
    const Summary summary = Summarize(RunEngine(name, s));
    // The natives locate peaks between rows; the physics engines step at their own rate and report
    // rows, and say so.
    if (entry.kind == EngineKind::kNative) EXPECT_EQ(summary.peaks_method.rfind(kPeaksExact, 0), 0u) << summary.peaks_method;
    else EXPECT_EQ(summary.peaks_method, kPeaksOverRows);
    EXPECT_EQ(SummaryToJson(summary)["peaks_method"], summary.peaks_method);
  }
}

}  // namespace
}  // namespace slidelab
