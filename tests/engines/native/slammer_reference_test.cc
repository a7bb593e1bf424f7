// simulation.scheme: slammer against SLAMMER itself: its three rigorous analyses, both polarity
// columns, on the three records of data/records (tests/support/slammer_reference.h says how the
// numbers were made), and its convention of reporting the displacement's magnitude.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/model/summary.h"
#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"
#include "engines/native/slammer_flexible_result.h"
#include "tests/support/slammer_reference.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

using testing::kSlammerReference;

// SLAMMER's slope as a scenario: the modal body on a horizontal plane (SLAMMER's mode feels no
// g sin theta), downslope-only, ky through yield_acceleration_g, the record times `scale`.
Scenario SlammerSlope(const std::string& file, double dt, double scale) {
  const std::string text =
      "name: slammer\nbody: {kind: modal, height: " + std::to_string(testing::kSlammerReferenceHeight) +
      ", shear_wave_velocity: " + std::to_string(testing::kSlammerReferenceVs) +
      ", damping: {ratio: " + std::to_string(testing::kSlammerReferenceDamping) + "}}\n" +
      "interface: {condition: free, sliding: downslope-only, yield_acceleration_g: " +
      std::to_string(testing::kSlammerReferenceKy) + "}\n" +
      "excitation: {kind: record, format: column, units: g, scale: " + std::to_string(scale) +
      ", dt: " + std::to_string(dt) + ", tail: 0, file: " + file + "}\n" +
      "simulation: {output_dt: " + std::to_string(dt) + ", scheme: slammer}\n";
  return LoadScenarioFromText(text, "slammer.yaml", ".", BuiltinScenarioSections());
}

double Permanent(const std::string& engine, const Scenario& scenario) {
  return Summarize(EngineRegistry::Global().Get(engine).Run(scenario)).permanent_sliding;
}

// The rule docs/formulations.md states: SLAMMER's "normal" column is the record times -1 for the
// rigid block (its RigidBlock takes a positive value as driving the block downslope, slidelab's
// -a_g) and times +1 for decoupled and coupled (its Decoupled and Coupled take it as a_g).
double SlammerNormalScale(const std::string& engine) { return engine == "newmark" ? -1.0 : 1.0; }

TEST(SlammerReference, EveryAnalysisAndPolarityReproducesSlammersOwnNumbers) {
  const char* engines[] = {"newmark", "decoupled", "coupled"};
  for (const auto& reference : kSlammerReference) {
    const std::string file = testing::RecordPath(reference.record);
    for (int analysis = 0; analysis < 3; ++analysis) {
      const std::string engine = engines[analysis];
      for (int polarity = 0; polarity < 2; ++polarity) {
        const double scale = SlammerNormalScale(engine) * (polarity == 0 ? 1.0 : -1.0);
        const double expected = reference.displacement[analysis][polarity];
        // The same arithmetic as SLAMMER's, in m instead of cm: they agree to SLAMMER's printed 1e-12 m
        // (measured); 1e-9 m leaves room for the rounding of other units through a few thousand steps.
        EXPECT_NEAR(Permanent(engine, SlammerSlope(file, reference.dt, scale)), expected, 1e-9)
            << reference.record << " " << engine << (polarity == 0 ? " normal" : " inverse");
      }
      // The rule can fail: the other sign is another column, 5 % to 54 % away on these records.
      const double other = Permanent(engine, SlammerSlope(file, reference.dt, -SlammerNormalScale(engine)));
      EXPECT_GT(std::abs(other - reference.displacement[analysis][0]), 0.04 * reference.displacement[analysis][0])
          << reference.record << " " << engine;
    }
  }
}

TEST(SlammerReference, TheSummaryOfSlammersStepsIsItsEnginesSummary) {
  // The batch's slammer kernels (SummarizeSlammerFlexible, no Result) against the engines' Summary,
  // both signs, on the three records: the same scheme on the same inputs, so equal but for the
  // order of a max (bar 1e-11 m, the batch's one-mode kernels' figure).
  for (const auto& reference : kSlammerReference) {
    for (const char* engine : {"decoupled", "coupled"}) {
      for (double scale : {1.0, -1.0}) {
        const Scenario scenario = SlammerSlope(testing::RecordPath(reference.record), reference.dt, scale);
        const Summary full = Summarize(EngineRegistry::Global().Get(engine).Run(scenario));
        const SlammerFlexibleSummary fast = SummarizeSlammerFlexible(engine, scenario);
        EXPECT_NEAR(fast.permanent, full.permanent_sliding, 1e-11) << reference.record << " " << engine;
        EXPECT_NEAR(fast.max_abs, full.max_abs_sliding, 1e-11) << reference.record << " " << engine;
        EXPECT_EQ(fast.ended_sticking, full.ended_sticking) << reference.record << " " << engine;
      }
    }
  }
}

TEST(SlammerReference, CoupledReportsTheMagnitudeAsSlammerDoes) {
  // One 0.5 g sample (downslope table acceleration -0.5 g) between rests: the coupled scheme starts
  // sliding at it, and its first trapezoid step turns back (s' < 0 with SLAMMER's stop split skipped),
  // so SLAMMER's s ends at -6.4857691e-5 m and it reports |s|: 0.0064857691 cm, from the same
  // headless run of its Coupled.Coupled as slammer_reference.h (the record 0, 0, 0, -0.5, then 100
  // zeros in g at dt 0.01 s, scale +1, the reference's slope).
  const auto dir = std::filesystem::temp_directory_path() / ("slidelab_slammer_spike_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "spike").string();
  {
    std::ofstream out(file);
    out << "0\n0\n0\n-0.5\n";
    for (int i = 0; i < 100; ++i) out << "0\n";
  }
  const Result result = EngineRegistry::Global().Get("coupled").Run(SlammerSlope(file, 0.01, 1.0));
  std::filesystem::remove_all(dir);
  // SLAMMER printed to 1e-12 m; the port's arithmetic is SLAMMER's (1e-15 m measured).
  EXPECT_NEAR(Summarize(result).permanent_sliding, 6.4857691e-5, 1e-12);
  for (double s : result.column("sliding_disp")) EXPECT_GE(s, 0.0) << "SLAMMER's |s| throughout";
}

}  // namespace
}  // namespace slidelab
