// slidelab validate --calibrate on a synthetic free and a synthetic fixed-base recording of one body,
// fitted together: the friction coefficients and the damping ratio the recordings were made with are
// recovered, and the calibrated scenarios load back.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/io/scenario_loader.h"
#include "tests/support/run_command.h"
#include "tests/support/synthetic_lab.h"
#include "tests/support/test_scenarios.h"
#include "engines/builtin_engines.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;
using testing::RunSlidelab;

// The synthetic truth.
constexpr double kMuStatic = 0.36, kMuKinetic = 0.30, kDamping = 0.03;

std::vector<Override> Truth() {
  return {{"interface.friction.static", "0.36"}, {"interface.friction.kinetic", "0.30"}, {"body.damping.ratio", "0.03"},
          {"excitation.duration", "8"}, {"excitation.tail", "1"}};
}

class Calibrate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("slidelab_calibrate_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!std::getenv("SLIDELAB_KEEP_TEST_OUTPUT")) fs::remove_all(dir_);
  }
  std::string Study(const std::string& which) const { return testing::SourcePath("scenarios/botero_romo_" + which + ".yaml"); }
  fs::path dir_;
};

TEST_F(Calibrate, FreeAndFixedRecordingsTogetherRecoverFrictionAndDamping) {
  const std::string free_rec = testing::WriteSyntheticRecording(testing::ReferenceStudy("free", Truth()), dir_.string(), "free_lab");
  const std::string fixed_rec = testing::WriteSyntheticRecording(testing::ReferenceStudy("fixed", Truth()), dir_.string(), "fixed_lab");
  const fs::path out = dir_ / "out";
  const auto started = std::chrono::steady_clock::now();
  // The start is the scenario files' values: mu_s = mu_k = 0.326, 2 % damping. The drive is
  // band-passed to 0.1-20 Hz, which takes the table accelerometer's noise out of the slip starts (the
  // sine is at 1.4 Hz).
  const auto run = RunSlidelab("validate " + Study("free") + " " + Study("fixed") + " --lab " + free_rec + " --lab " + fixed_rec +
                               " --band-pass 0.1,20 --engines coupled --calibrate interface.friction.static,"
                               "interface.friction.kinetic,body.damping.ratio=0.005:0.1 --out " + out.string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(out / "validation.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  const auto& calibration = report["calibration"];
  ASSERT_EQ(calibration["parameters"].size(), 3u);
  const double mu_s = calibration["parameters"][0]["fitted"];
  const double mu_k = calibration["parameters"][1]["fitted"];
  const double zeta = calibration["parameters"][2]["fitted"];
  // The targets: friction within 2 %, damping within 10 % (relative errors).
  EXPECT_NEAR(mu_s / kMuStatic - 1.0, 0.0, 0.02) << run.output;
  EXPECT_NEAR(mu_k / kMuKinetic - 1.0, 0.0, 0.02) << run.output;
  EXPECT_NEAR(zeta / kDamping - 1.0, 0.0, 0.10) << run.output;
  EXPECT_LT(calibration["cost_after"].get<double>(), calibration["cost_before"].get<double>());
  for (const auto& p : calibration["parameters"]) {
    EXPECT_GT(p["standard_error"].get<double>(), 0.0) << p["path"];
    EXPECT_FALSE(p["poorly_determined"].get<bool>()) << p["path"];
  }
  EXPECT_EQ(calibration["verdict"], "converged") << calibration["verdict_reason"];
  // The measured and computed channels on the recording's time base, units in the header.
  std::ifstream fit(out / "free_lab.fit.csv");
  std::string comment, header;
  std::getline(fit, comment);
  std::getline(fit, header);
  EXPECT_EQ(header.rfind("time_s,base_acc_measured_m_s2,base_acc_computed_m_s2,", 0), 0u) << header;
  EXPECT_NE(header.find("sliding_disp_measured_m,sliding_disp_computed_m"), std::string::npos) << header;
  EXPECT_TRUE(fs::exists(out / "calibration.profiles.png"));
  // The recordings' response lag is fitted too: 12 ms, within one sample (5 ms).
  for (const auto& recording : calibration["recordings"]) EXPECT_NEAR(recording["lag_s"].get<double>(), 0.012, 0.005);
  std::cerr << "calibration: mu_s " << mu_s << ", mu_k " << mu_k << ", damping " << zeta << "; "
            << calibration["evaluations"] << " evaluations, " << calibration["wall_time_s"] << " s fitting, " << seconds
            << " s the whole command\n";

  // The calibrated scenarios load back with the fitted values.
  ASSERT_EQ(calibration["calibrated_scenarios"].size(), 2u);
  const Scenario calibrated = LoadScenario((out / "botero_romo_free.calibrated.yaml").string(), BuiltinScenarioSections());
  EXPECT_DOUBLE_EQ(calibrated.interface.friction.static_coefficient, mu_s);
  EXPECT_DOUBLE_EQ(calibrated.body.damping.ratio, zeta);
  EXPECT_TRUE(fs::exists(out / "botero_romo_fixed.calibrated.yaml"));
  // The calibrated run is in the report beside the initial one.
  const auto& engines = report["recordings"][0]["engines"];
  ASSERT_EQ(engines.size(), 2u);
  EXPECT_TRUE(engines[1]["calibrated"].get<bool>());
  EXPECT_TRUE(fs::exists(out / engines[1]["plot"].get<std::string>()));
}

TEST_F(Calibrate, BadParametersExitTwoBeforeRunning) {
  const std::string rec = testing::WriteSyntheticRecording(testing::ReferenceStudy("free", {{"excitation.duration", "2"}}),
                                                           dir_.string(), "short_lab");
  const fs::path out = dir_ / "out";
  const std::string base = "validate " + Study("free") + " --lab " + rec + " --engines coupled --out " + out.string();
  struct Case { std::string args, message; };
  for (const Case& c : {Case{" --calibrate body.kind", "--calibrate body.kind: not a numeric key"},
                        Case{" --calibrate body.damping.ratio=0.5:0.9", "must be increasing and hold the scenario's value"},
                        Case{" --calibrate body.damping.ratio --fit-channels plate2_acc", "--fit-channels plate2_acc: no recording"},
                        Case{" --calibrate body.damping.ratio --fit-engine frobnicate", "frobnicate"}}) {
    const auto result = RunSlidelab(base + c.args);
    EXPECT_EQ(result.exit_code, kExitBadInput) << c.args << ": " << result.output;
    EXPECT_NE(result.output.find(c.message), std::string::npos) << c.args << ": " << result.output;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

}  // namespace
}  // namespace slidelab
