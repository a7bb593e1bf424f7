// --window T0,T1 of run and compare, and compare.window (issue #13): the summaries say which span
// their figures are over, and a window outside the run stops the command before anything runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "tests/support/run_command.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;
using testing::RunSlidelab;

// A 1 kg block, mu 0.2, on a 2 s sine of 4 m/s2 with 0.5 s ramps: it slides, and its base's peak
// acceleration over the steady part differs from the ramps'.
const char* kBlock =
    "name: block\n"
    "body: {kind: rigid, base: {mass: 1.0, size: [0.1, 0.1, 0.05]}}\n"
    "interface:\n"
    "  condition: free\n"
    "  friction: {law: coulomb, static: 0.2, kinetic: 0.2}\n"
    "excitation: {kind: sine, frequency: 2.0, amplitude: 4.0, duration: 2.0, ramp: 0.5}\n"
    "simulation: {output_dt: 0.01}\n";

class WindowOption : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("slidelab_window_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  nlohmann::json Json(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
  }
  std::string Out() const { return (dir_ / "out").string(); }
  fs::path dir_;
};

TEST_F(WindowOption, RunTakesThePeaksInsideTheWindowAndSaysSo) {
  const std::string scenario = Write("s.yaml", kBlock);
  ASSERT_EQ(RunSlidelab("run " + scenario + " --engines newmark --out " + Out() + "/whole").exit_code, 0);
  const auto run = RunSlidelab("run " + scenario + " --engines newmark --window 0.5,1.5 --out " + Out() + "/steady");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("0.5 to 1.5 s"), std::string::npos) << run.output;  // the table's "peaks over" row
  const nlohmann::json whole = Json(Out() + "/whole/block.newmark.json");
  const nlohmann::json steady = Json(Out() + "/steady/block.newmark.json");
  EXPECT_EQ(whole["window_s"], "whole run");
  EXPECT_EQ(steady["window_s"], nlohmann::json::array({0.5, 1.5}));
  EXPECT_EQ(steady["peaks_method"], "exact (between rows)");
  // The table's crest: 4 m/s2 in the steady part; the half-cosine taper overshoots it in the ramps
  // (docs/scenario.md), so the whole run's is larger. 1e-9: the exact crest, located between rows.
  EXPECT_NEAR(steady["peak_abs_acc"]["table_acc"].get<double>(), 4.0, 1e-9);
  EXPECT_GT(whole["peak_abs_acc"]["table_acc"].get<double>(), 4.0 + 1e-3);
  // Figures of the whole run are the same either way.
  EXPECT_EQ(steady["permanent_sliding"], whole["permanent_sliding"]);
  EXPECT_EQ(steady["energy_totals"], whole["energy_totals"]);
}

TEST_F(WindowOption, AWindowOutsideTheRunIsRefusedBeforeAnythingRuns) {
  const std::string scenario = Write("s.yaml", kBlock);
  for (const char* bad : {"1.5,0.5", "1,1", "0.5,9", "-1,1", "0.5", "a,b"}) {
    SCOPED_TRACE(bad);
    for (const char* verb : {"run", "compare"}) {
      const auto run = RunSlidelab(std::string(verb) + " " + scenario + " --engines newmark --window=" + bad + " --out " + Out());
      EXPECT_EQ(run.exit_code, kExitBadInput) << run.output;
      EXPECT_NE(run.output.find("--window"), std::string::npos) << run.output;
      EXPECT_NE(run.output.find(bad), std::string::npos) << run.output;  // the value as given
      EXPECT_FALSE(fs::exists(Out())) << "nothing written";
    }
  }
}

TEST_F(WindowOption, CompareReadsTheWindowFromItsSectionAndChecksIt) {
  const std::string good = Write("good.yaml", std::string(kBlock) + "compare:\n  window: {start: 0.5, end: 1.5}\n");
  const auto run = RunSlidelab("compare " + good + " --engines newmark,decoupled --no-plots --out " + Out());
  ASSERT_LE(run.exit_code, 1) << run.output;  // the verdict is not what this test is about
  const nlohmann::json report = Json(Out() + "/block.compare.json");
  EXPECT_EQ(report["window_s"], nlohmann::json::array({0.5, 1.5}));
  EXPECT_EQ(Json(Out() + "/block.newmark.json")["window_s"], nlohmann::json::array({0.5, 1.5}));
  for (const auto& engine : report["engines"]) EXPECT_EQ(engine["peaks_method"].get<std::string>().rfind("exact", 0), 0u);
  // --window replaces the section's.
  const auto overridden = RunSlidelab("compare " + good + " --engines newmark --no-plots --window 1,2 --out " + Out() + "/o");
  ASSERT_LE(overridden.exit_code, 1) << overridden.output;
  EXPECT_EQ(Json(Out() + "/o/block.compare.json")["window_s"], nlohmann::json::array({1.0, 2.0}));

  const std::string bad = Write("bad.yaml", std::string(kBlock) + "compare:\n  window: {start: 1.5, end: 9}\n");
  const auto refused = RunSlidelab("compare " + bad + " --engines newmark --no-plots --out " + Out() + "/bad");
  EXPECT_EQ(refused.exit_code, kExitBadInput) << refused.output;
  EXPECT_NE(refused.output.find("bad.yaml:9"), std::string::npos) << refused.output;  // file and line of window.end
  EXPECT_NE(refused.output.find("compare.window"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("1.5,9"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(Out() + "/bad"));
}

}  // namespace
}  // namespace slidelab
