// The command line as a user meets it: verbs, files written, exit codes (docs/physics.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "engines/api/engine_registry.h"
#include "tests/support/run_command.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;
using testing::RunSlidelab;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("slidelab_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string Study(const std::string& which) const { return testing::SourcePath("scenarios/botero_romo_" + which + ".yaml"); }
  fs::path dir_;
};

TEST_F(Cli, VersionAndHelpOnEveryVerb) {
  const auto version = RunSlidelab("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("slidelab 0."), std::string::npos) << version.output;
  for (const char* verb : {"run", "check", "modes", "engines"}) {
    const auto help = RunSlidelab(std::string(verb) + " --help");
    EXPECT_EQ(help.exit_code, 0) << verb;
    EXPECT_NE(help.output.find("Usage"), std::string::npos) << help.output;
  }
  EXPECT_EQ(RunSlidelab("").exit_code, kExitBadInput);
  EXPECT_EQ(RunSlidelab("frobnicate").exit_code, kExitBadInput);
}

TEST_F(Cli, RunWritesCsvAndJsonPerEngineWithTheDocumentedColumns) {
  const std::string out = (dir_ / "out").string();
  const auto run = RunSlidelab("run " + Study("free") + " --set excitation.duration=3 --engines coupled,newmark --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* engine : {"coupled", "newmark"}) {
    const fs::path csv = fs::path(out) / (std::string("botero_romo_free.") + engine + ".csv");
    const fs::path json = fs::path(out) / (std::string("botero_romo_free.") + engine + ".json");
    ASSERT_TRUE(fs::exists(csv) && fs::exists(json)) << engine;
    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header,
              "time,table_acc,table_vel,table_disp,sliding_disp,sliding_vel,base_acc,plate1_acc,plate2_acc,plate3_acc,"
              "plate1_disp,plate2_disp,plate3_disp,friction_force,normal_force,base_shear,rod_stress,sticking,"
              "energy_input,energy_transmitted,energy_kinetic,energy_strain,energy_damping,energy_friction,"
              "energy_gravity,energy_residual");
    const auto j = nlohmann::json::parse(std::ifstream(json));
    for (const char* key : {"version", "engine", "scenario", "units", "settings", "events", "permanent_sliding_m",
                            "ended_sticking", "max_abs_sliding_m", "sliding_peak_to_peak_m", "slip_episodes",
                            "first_slip_time_s", "table_acc_at_first_slip_mps2", "rigid_yield_acc_mps2",
                            "peak_abs_acc_mps2", "peak_rod_stress_pa", "energy_totals_j", "max_abs_energy_residual_j",
                            "relative_energy_residual", "natural_frequencies_hz", "wall_time_s"}) {
      EXPECT_TRUE(j.contains(key)) << key;
    }
    // The old names (docs/outputs.md: Renamed), with the same values, until 0.2.0.
    for (const auto& [name, old_name] : std::vector<std::pair<const char*, const char*>>{
             {"permanent_sliding_m", "permanent_sliding"}, {"max_abs_sliding_m", "max_abs_sliding"},
             {"sliding_peak_to_peak_m", "sliding_peak_to_peak"}, {"first_slip_time_s", "first_slip_time"},
             {"table_acc_at_first_slip_mps2", "yield_table_acc"}, {"rigid_yield_acc_mps2", "rigid_yield_acc"},
             {"peak_abs_acc_mps2", "peak_abs_acc"}, {"peak_rod_stress_pa", "peak_rod_stress"},
             {"energy_totals_j", "energy_totals"}, {"max_abs_energy_residual_j", "max_abs_energy_residual"}}) {
      EXPECT_EQ(j[old_name], j[name]) << old_name;
    }
    EXPECT_EQ(j["engine"], engine);
    EXPECT_EQ(j["units"]["sliding_disp"], "m");
  }
  // The summary table is printed, and no temporary file is left behind.
  EXPECT_NE(run.output.find("permanent sliding (mm)"), std::string::npos);
  for (const auto& entry : fs::directory_iterator(out)) EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos);
}

// gnuplot is started without a shell and the paths in its script are quoted for gnuplot, so an output
// folder named with a quote and a space gets its plot like any other.
TEST_F(Cli, PlotIsWrittenIntoAFolderWhoseNameHasAQuoteAndASpace) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_FAIL() << "this test needs gnuplot (gnuplot-nox)";
  const fs::path out = dir_ / "it's a folder";
  // Double quotes for the test's own shell: the folder's name reaches slidelab as one argument.
  const auto run = RunSlidelab("run " + Study("free") + " --set excitation.duration=2 --engines newmark --plots --out \"" +
                               out.string() + "\"");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const fs::path png = out / "botero_romo_free.newmark.png";
  ASSERT_TRUE(fs::exists(png)) << run.output;
  std::ifstream in(png, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");  // a PNG file starts with \x89 P N G
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    EXPECT_EQ(entry.path().filename().string().find(".gnuplot.log"), std::string::npos) << entry.path();
  }
}

TEST_F(Cli, TheSummaryTablePrintsNoNegativeZero) {
  // The fixed base's newmark energies are rounding residues of either sign (~1e-17 J): the table
  // shows 0.000, not -0.000.
  const auto run = RunSlidelab("run " + Study("fixed") + " --engines newmark --out " + (dir_ / "out").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("energy_input (J)"), std::string::npos);
  EXPECT_EQ(run.output.find("-0.000"), std::string::npos) << run.output;
}

TEST_F(Cli, ASavedResultsScenarioLoadsBackAndRerunsTheSame) {
  const std::string out = (dir_ / "out").string();
  ASSERT_EQ(RunSlidelab("run " + Study("free") + " --set excitation.duration=2 --engines coupled --out " + out).exit_code, 0);
  const auto j = nlohmann::json::parse(std::ifstream(fs::path(out) / "botero_romo_free.coupled.json"));
  const std::string again = Write("again.yaml", j["scenario"].dump());
  const auto rerun = RunSlidelab("run " + again + " --engines coupled --out " + (dir_ / "again").string());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  const auto k = nlohmann::json::parse(std::ifstream(dir_ / "again" / "botero_romo_free.coupled.json"));
  EXPECT_EQ(j["permanent_sliding_m"], k["permanent_sliding_m"]);
  EXPECT_EQ(j["events"], k["events"]);
}

TEST_F(Cli, BadInputExitsTwoWithTheFileLineAndKeyAndWritesNothing) {
  const std::string bad = Write("bad.yaml", "name: bad\nbody:\n  kind: rigid\n  base: {mass: -3, size: [1, 1, 1]}\n"
                                            "interface: {condition: free, friction: {static: 0.3}}\n"
                                            "excitation: {kind: sine, frequency: 1, amplitude: 1, duration: 1}\n");
  const std::string out = (dir_ / "out").string();
  const auto run = RunSlidelab("run " + bad + " --out " + out);
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.output.find("bad.yaml:4: body.base.mass: must be > 0 kg (got -3)"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
  // One bad scenario among good ones stops the command before anything runs.
  const auto mixed = RunSlidelab("run " + Study("free") + " " + bad + " --out " + out);
  EXPECT_EQ(mixed.exit_code, kExitBadInput);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, UnknownEngineAndMalformedOverrideExitTwo) {
  const auto engine = RunSlidelab("run " + Study("free") + " --engines coupled,warp --out " + (dir_ / "o").string());
  EXPECT_EQ(engine.exit_code, kExitBadInput);
  EXPECT_NE(engine.output.find("unknown engine 'warp'"), std::string::npos) << engine.output;
  const auto set = RunSlidelab("check " + Study("free") + " --set body.base.mass");
  EXPECT_EQ(set.exit_code, kExitBadInput);
}

TEST_F(Cli, CheckPrintsTheResolvedScenarioAndModesWithoutRunning) {
  const auto check = RunSlidelab("check " + Study("free"));
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("valid"), std::string::npos);
  EXPECT_NE(check.output.find("\"youngs_modulus\""), std::string::npos);
  EXPECT_NE(check.output.find("fixed-base modes"), std::string::npos);
}

TEST_F(Cli, ModesJsonGivesTheNaturalFrequencies) {
  const auto modes = RunSlidelab("modes " + Study("free") + " --json");
  ASSERT_EQ(modes.exit_code, 0) << modes.output;
  const auto j = nlohmann::json::parse(modes.output);
  ASSERT_EQ(j["natural_frequencies_hz"].size(), 3u);
  EXPECT_GT(j["natural_frequencies_hz"][0].get<double>(), 1.0);
  EXPECT_EQ(j["mode_shapes"][0][2], 1.0);
}

TEST(EngineRegistryStub, AnEngineNotCompiledInSaysSoByNameAndListsTheOthers) {
  EngineRegistry registry;
  EngineEntry native;
  native.name = "native";
  native.description = "x";
  native.make = [] { return std::unique_ptr<Engine>(); };  // compiled in: an entry with a make (never called here)
  registry.Add(native);
  EngineEntry warp;
  warp.name = "warp";
  warp.description = "a physics engine";
  warp.kind = EngineKind::kPhysics;
  warp.not_compiled_reason = "this build has no warp adapter";
  registry.Add(warp);
  try {
    registry.Get("warp");
    FAIL() << "expected UnsupportedError";
  } catch (const UnsupportedError& error) {
    EXPECT_STREQ(error.what(), "the warp engine was not compiled in (this build has no warp adapter); use one of: native");
  }
}

}  // namespace
}  // namespace slidelab
