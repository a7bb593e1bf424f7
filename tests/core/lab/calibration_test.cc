// Calibration parameters: paths, bounds and their messages; values applied as --set applies them.
// (The fit itself is tested end to end in tests/cli/validate/calibrate_test.cc.)
#include "core/lab/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "core/base/error.h"
#include "core/base/text_file.h"
#include "core/io/records/record_reader.h"
#include "core/lab/response_lag.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

std::string ErrorOf(const std::function<void()>& call) {
  try {
    call();
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(CalibrationParameters, DefaultAndGivenBounds) {
  const Scenario free = testing::ReferenceStudy("free");
  const auto p = ParseCalibrationParameters("interface.friction.static,body.damping.ratio=0.005:0.1,body.plates.2.mass", free);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p[0].initial, 0.326);
  EXPECT_DOUBLE_EQ(p[0].lower, 0.163);  // v - 50 %
  EXPECT_DOUBLE_EQ(p[0].upper, 0.489);  // v + 50 %
  EXPECT_DOUBLE_EQ(p[1].lower, 0.005);
  EXPECT_DOUBLE_EQ(p[1].upper, 0.1);
  EXPECT_DOUBLE_EQ(p[2].initial, 4.44);  // list items by index, as --set
}

TEST(CalibrationParameters, BadPathsAndBoundsAreInputErrors) {
  const Scenario free = testing::ReferenceStudy("free");
  EXPECT_NE(ErrorOf([&] { ParseCalibrationParameters("body.kind", free); }).find("--calibrate body.kind: not a numeric key"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { ParseCalibrationParameters("body.frobnicate", free); }).find("not a numeric key"), std::string::npos);
  EXPECT_EQ(ErrorOf([&] { ParseCalibrationParameters("interface.incline_deg", free); }),
            "--calibrate interface.incline_deg: its value is 0, so give bounds: interface.incline_deg=LOW:HIGH");
  EXPECT_EQ(ErrorOf([&] { ParseCalibrationParameters("body.damping.ratio=0.5:0.9", free); }),
            "--calibrate body.damping.ratio: bounds [0.5, 0.9] must be increasing and hold the scenario's value 0.02");
  EXPECT_EQ(ErrorOf([&] { ParseCalibrationParameters("body.damping.ratio=a:0.9", free); }),
            "--calibrate body.damping.ratio=a:0.9: 'a' is not a finite number");
  EXPECT_EQ(ErrorOf([&] { ParseCalibrationParameters("body.damping.ratio,body.damping.ratio", free); }),
            "--calibrate body.damping.ratio: named twice");
}

TEST(CalibrationParameters, ValuesGoThroughTheLoaderRules) {
  const std::string path = testing::SourcePath("scenarios/botero_romo_free.yaml");
  CalibrationTarget target;
  target.scenario_text = ReadTextFile(path, "scenario");
  target.scenario_source = path;
  target.base_dir = testing::SourcePath("scenarios");
  const Scenario free = LoadScenario(path, ScenarioSections());
  const auto p = ParseCalibrationParameters("interface.friction.static,interface.friction.kinetic", free);
  const Scenario set = ScenarioWithValues(target, p, {0.4, 0.3});
  EXPECT_DOUBLE_EQ(set.interface.friction.static_coefficient, 0.4);
  EXPECT_DOUBLE_EQ(set.interface.friction.kinetic_coefficient, 0.3);
  // mu_k > mu_s is refused by the loader: the fit treats such a trial as a rejected step.
  EXPECT_NE(ErrorOf([&] { ScenarioWithValues(target, p, {0.3, 0.4}); }).find("must not exceed interface.friction.static"),
            std::string::npos);
}

// The noise estimate, against white noise of a known level on a smooth signal and on one that also
// vibrates fast (a plate) in its middle: the quiet stretches give the level.
TEST(WhiteNoise, EstimatedFromTheQuietStretches) {
  std::mt19937 random(7);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double sigma = 0.02, dt = 0.005;  // m/s2, s
  std::vector<double> smooth, vibrating;
  for (int i = 0; i < 2000; ++i) {
    const double t = dt * i;
    const double noise = sigma * unit(random);
    smooth.push_back(4.5 * std::sin(2 * M_PI * 1.4 * t) + noise);
    vibrating.push_back(smooth.back() + (t > 2.0 && t < 8.0 ? 3.0 * std::sin(2 * M_PI * 15.0 * t) : 0.0));
  }
  // 100-row windows: each window's robust scale has about 8 % scatter; 10 % covers it.
  EXPECT_NEAR(EstimateWhiteNoise(smooth, 100) / sigma, 1.0, 0.10);
  EXPECT_NEAR(EstimateWhiteNoise(vibrating, 100) / sigma, 1.0, 0.15);
}

// The stick rows of an LVDT that holds, slides 10 mm and holds again, with 0.05 mm noise: the slide
// and 40 ms around it are out; the holds are in.
TEST(StickRows, FoundInTheMeasuredLvdt) {
  std::mt19937 random(8);
  std::normal_distribution<double> unit(0.0, 0.05e-3);
  std::vector<double> lvdt;
  for (int i = 0; i < 600; ++i) {
    const double slide = i < 200 ? 0.0 : i < 400 ? 0.01 * (i - 200) / 200.0 : 0.01;  // m
    lvdt.push_back(slide + unit(random));
  }
  const std::vector<bool> stick = StickRows(lvdt, 6 * 0.05e-3, 5, 8);
  EXPECT_TRUE(stick[100]);
  EXPECT_TRUE(stick[500]);
  for (int i = 195; i < 405; ++i) EXPECT_FALSE(stick[i]) << i;
}

}  // namespace
}  // namespace slidelab
