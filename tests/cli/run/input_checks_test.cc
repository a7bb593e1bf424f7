// Inputs that cannot mislead: each bad input a new user met gives exit 2 with the file, line, key,
// rule and value before anything runs or is written, and what was read is printed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <sys/wait.h>

#include "core/base/error.h"
#include "tests/support/run_command.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;
using testing::RunSlidelab;

// A 1 kg block, mu 0.1, driven by the record rec.txt (format and units set by each test).
std::string RecordScenario(const std::string& record_keys) {
  return "name: block\n"
         "body: {kind: rigid, base: {mass: 1.0, size: [0.1, 0.1, 0.05]}}\n"
         "interface:\n"
         "  condition: free\n"
         "  friction: {law: coulomb, static: 0.1, kinetic: 0.1}\n"
         "excitation: {kind: record, file: rec.txt, " + record_keys + "}\n"
         "simulation: {output_dt: 0.01}\n";
}

const char* kSineScenario =
    "name: block\n"
    "body:\n"
    "  kind: rigid\n"
    "  base: {mass: 1.0, size: [0.1, 0.1, 0.05]}\n"
    "interface:\n"
    "  condition: free\n"
    "  friction: {law: coulomb, static: 0.33, kinetic: 0.33}\n"
    "excitation: {kind: sine, frequency: 1.4, amplitude: 4.64, duration: 1.0}\n"
    "simulation: {output_dt: 0.001}\n";

class InputChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("slidelab_inputs_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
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
  std::string Out() const { return (dir_ / "out").string(); }
  // Runs slidelab with stdout and stderr kept apart, to tell which one a line went to.
  struct Streams {
    int exit_code = -1;
    std::string out, err;
  };
  Streams RunApart(const std::string& arguments) {
    const std::string out = (dir_ / "stdout.txt").string(), err = (dir_ / "stderr.txt").string();
    const int status = std::system((std::string(SLIDELAB_BINARY) + " " + arguments + " >" + out + " 2>" + err).c_str());
    auto text = [](const std::string& path) {
      std::ifstream in(path);
      std::stringstream all;
      all << in.rdbuf();
      return all.str();
    };
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text(out), text(err)};
  }
  fs::path dir_;
};

// Bullet 1: a two-column file read as `column` is refused at its first line, nothing written.
TEST_F(InputChecks, AColumnRecordWithTwoNumbersOnALineIsRefusedWithItsLine) {
  const std::string record = Write("rec.txt", "0.00 0.0123\n0.01 0.0456\n0.02 0.0\n");
  const std::string scenario = Write("s.yaml", RecordScenario("format: column, dt: 0.01"));
  const auto run = RunSlidelab("run " + scenario + " --engines newmark --out " + Out());
  EXPECT_EQ(run.exit_code, kExitBadInput) << run.output;
  EXPECT_NE(run.output.find(record + ":1: a column record holds one number per line, read whole (got '0.00 0.0123'); "
                                     "time and acceleration in two columns are format: time-series"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("s.yaml:6: excitation.file]"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Out()));
}

// Bullet 1: the same motion as time-series (dt from its time column) and as column (dt given) runs
// to the same result; a given dt that disagrees with the time column is refused.
TEST_F(InputChecks, ATimeSeriesRecordRunsAsTheColumnRecordWithItsDt) {
  std::ostringstream column, series;
  for (int i = 0; i <= 100; ++i) {
    const double g = i < 50 ? 0.3 : -0.3;  // a square wave that makes the block slide both ways
    column << g << "\n";
    series << i * 0.01 << "  " << g << "\n";
  }
  Write("rec.txt", column.str());
  Write("series.txt", series.str());
  const std::string from_column = Write("column.yaml", RecordScenario("format: column, dt: 0.01"));
  std::string text = RecordScenario("format: time-series");
  text.replace(text.find("rec.txt"), 7, "series.txt");
  const std::string from_series = Write("series.yaml", text);
  ASSERT_EQ(RunSlidelab("run " + from_column + " --engines newmark --out " + Out() + "/column").exit_code, 0);
  const auto run = RunSlidelab("run " + from_series + " --engines newmark --out " + Out() + "/series");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  auto sliding = [&](const std::string& which) {
    std::ifstream in(Out() + "/" + which + "/block.newmark.json");
    return nlohmann::json::parse(in)["permanent_sliding_m"].get<double>();
  };
  ASSERT_GT(std::abs(sliding("column")), 1e-3) << "a case that slides";
  // The time column's step is 1 / 100 of 1.00 to one rounding (1e-18 s): the same motion, so the
  // same exact solution to 1e-12 m.
  EXPECT_NEAR(sliding("series"), sliding("column"), 1e-12);

  text = RecordScenario("format: time-series, dt: 0.02");
  text.replace(text.find("rec.txt"), 7, "series.txt");
  const auto disagreeing = RunSlidelab("run " + Write("dt.yaml", text) + " --engines newmark --out " + Out() + "/dt");
  EXPECT_EQ(disagreeing.exit_code, kExitBadInput) << disagreeing.output;
  EXPECT_NE(disagreeing.output.find("series.txt: excitation.dt (0.02) disagrees with the time column's step (0.01)"),
            std::string::npos)
      << disagreeing.output;
}

// Bullet 2: run (stderr) and check (with the resolved scenario) say what was read. A constant 0.1 g
// for 1 s: PGV = a T = 0.9807 m/s, PGD = a T^2 / 2 = 0.4903 m, Arias = pi a^2 T / (2 g) = 0.154 m/s;
// written in gal with scale 2 the table gets 0.2 g, which the readout shows beside the 0.1 g read.
TEST_F(InputChecks, RunAndCheckPrintWhatTheRecordHolds) {
  std::string values;
  for (int i = 0; i <= 100; ++i) values += "98.0665\n";  // gal: 0.1 g
  Write("rec.txt", values);
  const std::string scenario = Write("s.yaml", RecordScenario("format: column, dt: 0.01, units: gal, scale: 2"));
  const std::string expected =
      "record rec.txt (column, units gal, scale 2): 101 samples, dt 0.01 s, duration 1 s; PGA 0.1 g = 0.9807 m/s2, "
      "PGV 0.9807 m/s, PGD 0.4903 m, Arias 0.154 m/s; peak table acceleration 1.961 m/s2 = 0.2 g";
  const auto run = RunApart("run " + scenario + " --engines newmark --out " + Out());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("block: " + expected + "\n"), std::string::npos) << run.err;
  const auto check = RunApart("check " + scenario);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("# " + expected + "\n"), std::string::npos) << check.out;
}

// Bullet 3: a misspelt key is named first, with its line and the key meant.
TEST_F(InputChecks, AMisspeltKeyIsNamedWithTheKeyMeant) {
  std::string text = kSineScenario;
  const auto body = RunSlidelab("check " + Write("body.yaml", text.replace(text.find("body:"), 5, "bdoy:")));
  EXPECT_EQ(body.exit_code, kExitBadInput) << body.output;
  EXPECT_NE(body.output.find("body.yaml:2: bdoy: is not a known key; did you mean `body`? (got 'bdoy')"), std::string::npos)
      << body.output;
  text = kSineScenario;
  const auto friction = RunSlidelab("check " + Write("friction.yaml", text.replace(text.find("friction:"), 9, "frictoin:")));
  EXPECT_EQ(friction.exit_code, kExitBadInput) << friction.output;
  EXPECT_NE(friction.output.find(
                "friction.yaml:7: interface.frictoin: is not a known key here; did you mean `friction`? (got 'frictoin')"),
            std::string::npos)
      << friction.output;
}

// Bullet 4: --unset (and --set key=~) removes a key, so another friction law or a yield
// acceleration replaces the file's friction.
TEST_F(InputChecks, UnsetRemovesAKeySoAnotherFrictionLawCanReplaceIt) {
  const std::string scenario = Write("s.yaml", kSineScenario);
  const auto yield = RunSlidelab("check " + scenario + " --unset interface.friction --set interface.yield_acceleration_g=0.2");
  ASSERT_EQ(yield.exit_code, 0) << yield.output;
  // mu = ky on a horizontal plane (docs/scenario.md): the resolved friction is 0.2, not the file's 0.33.
  EXPECT_NE(yield.output.find("\"static\": 0.2"), std::string::npos) << yield.output;
  const auto tilde = RunSlidelab("check " + scenario + " --set interface.friction=~ --set interface.yield_acceleration_g=0.2");
  EXPECT_EQ(tilde.exit_code, 0) << tilde.output;
  const auto law = RunSlidelab("check " + scenario +
                               " --set interface.friction.law=velocity-dependent --set interface.friction.fast=0.3"
                               " --set interface.friction.slow=0.4 --set interface.friction.rate=2 --unset interface.friction");
  ASSERT_EQ(law.exit_code, 0) << law.output;
  EXPECT_NE(law.output.find("\"law\": \"velocity-dependent\""), std::string::npos) << law.output;
  const auto nothing = RunSlidelab("check " + scenario + " --unset interface.frictoin");
  EXPECT_EQ(nothing.exit_code, kExitBadInput) << nothing.output;
  EXPECT_NE(nothing.output.find("--unset interface.frictoin: the scenario has no interface.frictoin to remove"),
            std::string::npos)
      << nothing.output;
  // render's own tests (tests/render/, built with it) check its --help.
  for (const char* verb : {"run", "check", "compare", "validate", "modes"}) {
    const auto help = RunSlidelab(std::string(verb) + " --help");
    EXPECT_NE(help.output.find("--unset"), std::string::npos) << verb << ": " << help.output;
  }
}

// Bullet 5: a low-pass above the Nyquist frequency of the rows is bad input found before any
// engine runs (it was exit 4 after every engine had run).
TEST_F(InputChecks, ALowPassAboveNyquistIsRefusedBeforeAnythingRuns) {
  const std::string scenario = Write("s.yaml", std::string(kSineScenario) + "compare:\n  lowpass_hz: 600\n");
  const auto compare = RunSlidelab("compare " + scenario + " --engines newmark --reference coupled --no-plots --out " + Out());
  EXPECT_EQ(compare.exit_code, kExitBadInput) << compare.output;
  EXPECT_NE(compare.output.find("s.yaml:11: compare.lowpass_hz: must be below the Nyquist frequency of the output rows, "
                                "0.5 / simulation.output_dt = 500 Hz (got 600)"),
            std::string::npos)
      << compare.output;
  EXPECT_EQ(compare.output.find(" / coupled: ran"), std::string::npos) << compare.output;
  EXPECT_FALSE(fs::exists(Out()));
}

// Bullet 5: input that used to throw a std::exception (exit 4, "a run failed") is bad input, exit 2,
// found before anything runs: a list index past std::stoul ("stoul"), an output step that no
// vector can hold ("vector::reserve"), an --out that is a file ("filesystem error", after the run).
TEST_F(InputChecks, InputThatThrewAsAFailedRunIsBadInput) {
  const std::string lumped = std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/botero_romo_free.yaml";
  const auto index = RunSlidelab("check " + lumped + " --set body.plates.99999999999999999999.mass=1");
  EXPECT_EQ(index.exit_code, kExitBadInput) << index.output;
  EXPECT_NE(index.output.find("--set body.plates.99999999999999999999.mass: body.plates.99999999999999999999: the list has 3 "
                              "items (index from 0)"),
            std::string::npos)
      << index.output;
  const std::string scenario = Write("s.yaml", kSineScenario);
  const auto step = RunSlidelab("run " + scenario + " --engines newmark --set simulation.output_dt=1e-300 --out " + Out());
  EXPECT_EQ(step.exit_code, kExitBadInput) << step.output;
  EXPECT_NE(step.output.find("s.yaml: --set: simulation.output_dt: gives 1e+300 rows over the 1 s of motion and tail (about "
                             "3e+293 GB of CSV); at most 1e+07 (limits.max_rows raises it) (got 1e-300)"),
            std::string::npos)
      << step.output;
  const std::string file = Write("a_file", "");
  const auto out = RunSlidelab("run " + scenario + " --engines newmark --out " + file);
  EXPECT_EQ(out.exit_code, kExitBadInput) << out.output;
  EXPECT_NE(out.output.find("--out " + file + ": is a file, not a folder"), std::string::npos) << out.output;
  EXPECT_EQ(out.output.find("wrote"), std::string::npos) << out.output;
}

// Bullet 6: --name names the outputs; the run JSON carries scenario_hash, and replacing an output
// from a different resolved scenario warns, while rerunning the same one does not.
TEST_F(InputChecks, NameKeepsAVariantApartAndReplacingAnotherScenarioWarns) {
  const std::string scenario = Write("s.yaml", kSineScenario);
  ASSERT_EQ(RunSlidelab("run " + scenario + " --engines newmark --out " + Out()).exit_code, 0);
  const auto variant = RunSlidelab("run " + scenario + " --engines newmark --set interface.friction.static=0.4 "
                                   "--set interface.friction.kinetic=0.4 --name heavy --out " + Out());
  ASSERT_EQ(variant.exit_code, 0) << variant.output;
  EXPECT_TRUE(fs::exists(Out() + "/heavy.newmark.json"));
  EXPECT_EQ(variant.output.find("warning"), std::string::npos) << variant.output;
  auto hash = [&](const std::string& stem) {
    std::ifstream in(Out() + "/" + stem + ".newmark.json");
    return nlohmann::json::parse(in)["scenario_hash"].get<std::string>();
  };
  EXPECT_TRUE(std::regex_match(hash("block"), std::regex("[0-9a-f]{16}"))) << hash("block");
  EXPECT_NE(hash("block"), hash("heavy"));

  const auto again = RunSlidelab("run " + scenario + " --engines newmark --out " + Out());
  EXPECT_EQ(again.output.find("warning"), std::string::npos) << again.output;
  const auto replaced = RunSlidelab("run " + scenario + " --engines newmark --set interface.friction.static=0.4 "
                                    "--set interface.friction.kinetic=0.4 --out " + Out());
  ASSERT_EQ(replaced.exit_code, 0) << replaced.output;
  EXPECT_NE(replaced.output.find("slidelab: warning: replacing " + Out() + "/block.newmark.json, written from a different "
                                 "scenario (scenario_hash "),
            std::string::npos)
      << replaced.output;
  // The same resolved scenario under another name is the same scenario: its hash does not hold the name.
  EXPECT_EQ(hash("block"), hash("heavy"));

  const auto two = RunSlidelab("run " + scenario + " " + scenario + " --name x --engines newmark --out " + Out());
  EXPECT_EQ(two.exit_code, kExitBadInput) << two.output;
  const auto slash = RunSlidelab("run " + scenario + " --name a/b --engines newmark --out " + Out());
  EXPECT_EQ(slash.exit_code, kExitBadInput) << slash.output;
  for (const char* verb : {"run", "compare", "validate"}) {
    const auto help = RunSlidelab(std::string(verb) + " --help");
    EXPECT_NE(help.output.find("--name"), std::string::npos) << verb << ": " << help.output;
  }
}

// Issue #17: a spreadsheet's "CSV UTF-8" manifest starts with a byte order mark, which was read as
// part of the first column's name ("unknown manifest column"); the batch now runs it.
TEST_F(InputChecks, AManifestWithAByteOrderMarkRuns) {
  const std::string record = std::string(SLIDELAB_SOURCE_DIR) + "/data/records/CapeMendocino1992_PET-000";
  const std::string manifest = Write("m.csv", "\xEF\xBB\xBFid,record,dt,ky_g,engine\npet," + record + ",0.02,0.1,newmark\n");
  const std::string base = Write("s.yaml", kSineScenario);
  const auto run = RunSlidelab("batch " + manifest + " --scenario " + base + " --out " + Out() + " --no-progress");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("unknown manifest column"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::exists(fs::path(Out()) / "results.csv"));
}

// Issue #17: what ended as exit 4 (a yaml-cpp conversion, std::bad_alloc) is bad input, exit 2.
TEST_F(InputChecks, AListKeyAndAFolderAreBadInputNotAFailedRun) {
  const std::string scenario = Write("s.yaml", std::string(kSineScenario) + "? [a, b]\n: 1\n");
  const auto key = RunSlidelab("run " + scenario + " --engines newmark --out " + Out());
  EXPECT_EQ(key.exit_code, kExitBadInput) << key.output;
  EXPECT_NE(key.output.find("s.yaml:10: <top level>: a key must be a single word (got a list)"), std::string::npos) << key.output;
  fs::create_directories(dir_ / "folder.yaml");
  const auto folder = RunSlidelab("run " + (dir_ / "folder.yaml").string() + " --engines newmark --out " + Out());
  EXPECT_EQ(folder.exit_code, kExitBadInput) << folder.output;
  EXPECT_NE(folder.output.find("folder.yaml: is a folder, not a scenario file"), std::string::npos) << folder.output;
  EXPECT_FALSE(fs::exists(Out()));
}

}  // namespace
}  // namespace slidelab
