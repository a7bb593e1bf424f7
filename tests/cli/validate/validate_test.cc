// slidelab validate against synthetic recordings (tests/support/synthetic_lab.h): the report, the lag,
// the overlay plots, and bad recordings refused with exit 2 before anything is written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "tests/support/run_command.h"
#include "tests/support/synthetic_lab.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;
using testing::RunSlidelab;

// The synthetic truth: the reference body with Coulomb mu_s 0.36, mu_k 0.30 and 3 % damping, 8 s of
// the study's sine (1 s ramps) and 1 s of rest.
const std::vector<Override> kTruth = {{"interface.friction.static", "0.36"}, {"interface.friction.kinetic", "0.30"},
                                      {"body.damping.ratio", "0.03"},       {"excitation.duration", "8"},
                                      {"excitation.tail", "1"}};

std::string SetTruth() {
  std::string sets;
  for (const auto& o : kTruth) sets += " --set " + o.path + "=" + o.value;
  return sets;
}

class Validate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("slidelab_validate_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!std::getenv("SLIDELAB_KEEP_TEST_OUTPUT")) fs::remove_all(dir_);
  }
  std::string Free() const { return testing::SourcePath("scenarios/botero_romo_free.yaml"); }
  nlohmann::json ReadJson(const fs::path& path) const {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
  }
  fs::path dir_;
};

TEST_F(Validate, ReportsTheTwelveMillisecondLagWithinOneSample) {
  const std::string rec = testing::WriteSyntheticRecording(testing::ReferenceStudy("free", kTruth), dir_.string(), "free_lab");
  const fs::path out = dir_ / "out";
  const auto run = RunSlidelab("validate " + Free() + SetTruth() + " --lab " + rec + " --engines coupled,decoupled,newmark --out " +
                               out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_TRUE(fs::exists(out / "validation.md"));
  const nlohmann::json report = ReadJson(out / "validation.json");
  ASSERT_EQ(report["recordings"].size(), 1u);
  const auto& recording = report["recordings"][0];
  EXPECT_TRUE(recording["synthetic"].get<bool>());
  EXPECT_DOUBLE_EQ(recording["sample_dt_s"].get<double>(), 0.005);
  ASSERT_EQ(recording["engines"].size(), 3u);
  const auto& coupled = recording["engines"][0];
  ASSERT_EQ(coupled["engine"], "coupled");
  ASSERT_EQ(coupled["channels"].size(), 4u);  // base_acc, plate1_acc, plate3_acc, sliding_disp
  for (const auto& channel : coupled["channels"]) {
    // The spec's tolerance: one sample (5 ms at 200 Hz) around the 12 ms the responses were delayed.
    EXPECT_NEAR(channel["lag_s"].get<double>(), 0.012, 0.005) << channel["channel"];
    // The model that made the recording, driven by its noisy table channel: close, not exact.
    EXPECT_GT(channel["correlation_at_lag"].get<double>(), 0.95) << channel["channel"];
  }
  // Permanent sliding of the model that made the recording: within the LVDT's noise and the drive's
  // noise, 0.5 mm (the sliding is tens of mm).
  EXPECT_NEAR(coupled["permanent_sliding"]["error_m"].get<double>(), 0.0, 0.5e-3);
  for (const auto& engine : recording["engines"]) {
    ASSERT_TRUE(engine["plot"].is_string()) << engine["engine"];
    EXPECT_TRUE(fs::exists(out / engine["plot"].get<std::string>()));
  }
  // The report states the processing with its amounts.
  EXPECT_EQ(recording["processing"][0]["step"], "mean removed");
  EXPECT_NE(run.output.find("SYNTHETIC recording"), std::string::npos);
}

// Issue 14: against a model whose friction is 10 % off the recording's, the correlation with the run
// absorbs the model's error into the lag (+22 ms for 12 ms); the stick intervals do not.
TEST_F(Validate, LagFromStickIntervalsIgnoresAFrictionTenPercentOff) {
  const std::string rec = testing::WriteSyntheticRecording(testing::ReferenceStudy("free", kTruth), dir_.string(), "free_lab");
  const fs::path out = dir_ / "out";
  const auto run = RunSlidelab("validate " + Free() + " --set interface.friction.static=0.324 --set "
                               "interface.friction.kinetic=0.27 --set excitation.duration=8 --set excitation.tail=1 --lab " +
                               rec + " --engines coupled --no-plots --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json report = ReadJson(out / "validation.json");
  const auto& recording = report["recordings"][0];
  ASSERT_TRUE(recording["response_lag"]["found"].get<bool>()) << recording["response_lag"];
  EXPECT_EQ(recording["response_lag"]["method"], "stick intervals: base_acc against table_acc while the LVDT is still");
  for (const auto& channel : recording["engines"][0]["channels"]) {
    // The tolerance: 2 ms around the 12 ms the responses were delayed.
    EXPECT_NEAR(channel["lag_s"].get<double>(), 0.012, 0.002) << channel["channel"];
    EXPECT_NE(channel["lag_method"].get<std::string>().find("stick intervals"), std::string::npos);
  }
  EXPECT_NE(run.output.find("found by stick intervals"), std::string::npos) << run.output;
}

TEST_F(Validate, HelpNamesTheOptions) {
  const auto help = RunSlidelab("validate --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option : {"--lab", "--engines", "--band-pass", "--max-lag", "--calibrate", "--fit-channels"}) {
    EXPECT_NE(help.output.find(option), std::string::npos) << option;
  }
  EXPECT_EQ(RunSlidelab("validate " + Free()).exit_code, kExitBadInput);  // --lab is required
}

TEST_F(Validate, BadRecordingsExitTwoAndWriteNothing) {
  const fs::path out = dir_ / "out";
  struct Case {
    const char* name;
    std::string csv, sidecar, message;
  };
  const std::string header = "time,table_acc,base_acc\n";
  const std::vector<Case> cases = {
      {"missing", "time,base_acc\n0,0\n0.005,0\n0.01,0\n", "", "needs a 'table_acc' column"},
      {"backwards", header + "0,0,0\n0.005,0,0\n0.004,0,0\n", "", ":4: time must increase"},
      {"nan", header + "0,0,0\n0.005,NaN,0\n0.01,0,0\n", "", ":3: column 'table_acc' holds 'NaN'"},
      {"unit", header + "0,0,0\n0.005,0,0\n0.01,0,0\n", "units: {base_acc: furlong}\n", "is not a known unit"},
      {"sidecar_channel", header + "0,0,0\n0.005,0,0\n0.01,0,0\n", "units: {sliding_disp: mm}\n",
       "units.sliding_disp: names a channel the CSV lacks"},
      {"plate_beyond_body", "time,table_acc,plate4_acc\n0,0,0\n0.005,0,0\n0.01,0,0\n", "",
       "channel 'plate4_acc' (column 'plate4_acc') is not an output of"},
      // Issue 17: three rows spanning 2e7 s ran for minutes; the steps are bounded before the run.
      {"span_2e7", header + "0,0,0\n1e7,1,0\n2e7,0,0\n", "",
       "over the 2e+07 s of motion and tail; at most 1e+08 (limits.max_steps raises it)"},
  };
  for (const auto& c : cases) {
    const fs::path csv = dir_ / (std::string(c.name) + ".csv");
    std::ofstream(csv) << c.csv;
    if (!c.sidecar.empty()) std::ofstream(dir_ / (std::string(c.name) + ".yaml")) << c.sidecar;
    const auto run = RunSlidelab("validate " + Free() + " --lab " + csv.string() + " --engines coupled --out " + out.string());
    EXPECT_EQ(run.exit_code, kExitBadInput) << c.name << ": " << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.name << ": " << run.output;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
}

}  // namespace
}  // namespace slidelab
