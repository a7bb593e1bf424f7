// Faults of the output folder and of an engine's settings are bad input found before any engine runs
// (exit 2, nothing written), not a run failure after other engines wrote their files (docs/outputs.md,
// "What a failure leaves").
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/support/slidelab_process.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;
using testing_cli::Quoted;
using testing_cli::RunSlidelab;
using testing_cli::TestFolder;

// engines.bullet.step on line 7: 1.5e-4 s does not divide output_dt 0.005 s (33.3 steps).
constexpr const char* kScenario =
    "name: tiny\n"
    "body: {kind: rigid, base: {mass: 10, size: [0.2, 0.2, 0.1]}}\n"
    "interface: {condition: free, friction: {law: coulomb, static: 0.3, kinetic: 0.3}}\n"
    "excitation: {kind: sine, frequency: 2, amplitude: 4, duration: 1, ramp: 0.2}\n"
    "simulation: {output_dt: 0.005}\n"
    "engines:\n"
    "  bullet: {step: 0.00015}\n";

std::size_t FilesIn(const fs::path& dir) {
  if (!fs::exists(dir)) return 0;
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(OutputChecks, AnEngineStepThatDoesNotDivideOutputDtStopsTheRunBeforeAnyEngineWrites) {
  TestFolder dir("output_checks_step");
  const fs::path scenario = fs::path(std::string(dir)) / "tiny.yaml", out = fs::path(std::string(dir)) / "out";
  std::ofstream(scenario) << kScenario;
  // bullet last: before the check, coupled and newmark had written their files when bullet refused.
  const auto run = RunSlidelab("run " + Quoted(scenario.string()) + " --engines coupled,newmark,bullet --out " +
                                   Quoted(out.string()),
                               std::string(dir) + "/log.txt");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(scenario.string() + ":7: engines.bullet.step: must divide simulation.output_dt (0.005 s) "
                            "into a whole number of engine steps (got 0.00015)"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(FilesIn(out), 0u);
  // The same step given on the command line names no line, only the file.
  std::ofstream(scenario) << std::string(kScenario).substr(0, std::string(kScenario).find("engines:"));
  const auto set = RunSlidelab("run " + Quoted(scenario.string()) + " --engines newmark,ode --set engines.ode.step=0.00015 --out " +
                                   Quoted(out.string()),
                               std::string(dir) + "/log.txt");
  EXPECT_EQ(set.exit_code, 2) << set.output;
  EXPECT_NE(set.output.find(scenario.string() + ": engines.ode.step: must divide"), std::string::npos) << set.output;
  EXPECT_EQ(FilesIn(out), 0u);
}

TEST(OutputChecks, AFolderWhereAnOutputGoesStopsTheRunBeforeAnyEngineRuns) {
  TestFolder dir("output_checks_target");
  const fs::path scenario = fs::path(std::string(dir)) / "tiny.yaml", out = fs::path(std::string(dir)) / "out";
  std::ofstream(scenario) << std::string(kScenario).substr(0, std::string(kScenario).find("engines:"));
  fs::create_directories(out / "tiny.newmark.json" / "x");
  const auto run = RunSlidelab("run " + Quoted(scenario.string()) + " --engines coupled,newmark --out " + Quoted(out.string()),
                               std::string(dir) + "/log.txt");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find((out / "tiny.newmark.json").string() + ": an output goes there, but it is a folder"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(out / "tiny.coupled.csv"));  // coupled, first, did not run either
  EXPECT_EQ(FilesIn(out), 1u);
}

TEST(OutputChecks, OutThatIsAFileIsBadInputForRunAndBatch) {
  TestFolder dir("output_checks_file");
  const fs::path scenario = fs::path(std::string(dir)) / "tiny.yaml", out = fs::path(std::string(dir)) / "out";
  std::ofstream(scenario) << std::string(kScenario).substr(0, std::string(kScenario).find("engines:"));
  std::ofstream(out) << "not a folder";
  const auto run = RunSlidelab("run " + Quoted(scenario.string()) + " --engines newmark --out " + Quoted(out.string()),
                               std::string(dir) + "/log.txt");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("--out " + out.string() + ": is a file, not a folder"), std::string::npos) << run.output;
  std::ofstream(fs::path(std::string(dir)) / "m.csv") << "id,record,dt\na," SLIDELAB_SOURCE_DIR "/data/records/CapeMendocino1992_PET-000,0.02\n";
  const auto batch = RunSlidelab("batch " + Quoted(std::string(dir) + "/m.csv") + " --out " + Quoted(out.string()),
                                 std::string(dir) + "/log.txt");
  EXPECT_EQ(batch.exit_code, 2) << batch.output;
  EXPECT_NE(batch.output.find("--out " + out.string() + ": is a file, not a folder"), std::string::npos) << batch.output;
}

// A folder the user cannot write (mode 0555). root writes any folder whatever its mode, so under
// root the commands run as the user nobody (setpriv, util-linux), whom the mode stops as it stops a
// user. Before the check, run and synth-lab ran their engines and failed at the write (exit 4).
TEST(OutputChecks, AReadOnlyFolderIsBadInputBeforeAnythingRuns) {
  TestFolder dir("output_checks_read_only");
  const fs::path base = std::string(dir);
  const fs::path scenario = base / "tiny.yaml", out = base / "out";
  std::ofstream(scenario) << std::string(kScenario).substr(0, std::string(kScenario).find("engines:"));
  fs::create_directories(out);
  fs::permissions(base, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                            fs::perms::others_exec);
  fs::permissions(scenario, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  const std::string as_user = ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups" : "";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"run " + Quoted(scenario.string()) + " --engines newmark --out " + Quoted(out.string()),
       "--out " + out.string() + ": the folder cannot be written (Permission denied)"},
      {"run " + Quoted(scenario.string()) + " --engines newmark --out " + Quoted((out / "sub").string()),
       "--out " + (out / "sub").string() + ": " + out.string() + " cannot be written, so the folder cannot be made (Permission denied)"},
      {"synth-lab " + Quoted(scenario.string()) + " --out " + Quoted((out / "rec.csv").string()),
       "--out " + out.string() + ": the folder cannot be written (Permission denied)"},
  };
  for (const auto& c : cases) {
    const auto run = RunSlidelab(c.args, std::string(dir) + "/log.txt", as_user);
    EXPECT_EQ(run.exit_code, 2) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.args << "\n" << run.output;
    EXPECT_EQ(FilesIn(out), 0u) << c.args;
  }
  fs::permissions(out, fs::perms::owner_all);  // so that the folder can be removed
}

}  // namespace
}  // namespace slidelab
