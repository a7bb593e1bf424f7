// slidelab batch as a user meets it: the bundled records (data/records) through every native engine, resume,
// bad rows, shards, polarity and stochastic records (docs/batch.md).
#include <gtest/gtest.h>
#include <cmath>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "cli/batch/batch_cases.h"
#include "cli/batch/batch_manifest.h"
#include "core/base/error.h"
#include "core/base/text_split.h"
#include "core/io/scenario_loader.h"
#include "core/kernels/kmax.h"
#include "tests/support/run_command.h"
#include "tests/support/slammer_reference.h"
#include "tests/support/test_scenarios.h"
#include "engines/builtin_engines.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;
using testing::RunSlidelab;

struct Row {
  std::map<std::string, std::string> cells;
  const std::string& operator[](const std::string& name) const { return cells.at(name); }
  double number(const std::string& name) const { return std::stod(cells.at(name)); }
};

std::vector<Row> ReadResults(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = SplitCsvLine(line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = SplitCsvLine(line);
    Row row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row.cells[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

class Batch : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("slidelab_batch_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string Record(const std::string& name) const { return testing::RecordPath(name); }
  fs::path dir_;
};

TEST_F(Batch, SharedRecordsThroughEveryNativeEngine) {
  // A flexible body (the reference study's) on the three bundled records, at two yields, through
  // newmark, decoupled and coupled; index.csv gives each record's dt and PGA.
  struct Shared { const char* file; const char* dt; double pga_g; };
  const Shared shared[] = {{"CapeMendocino1992_PET-000", "0.02", 0.59},
                           {"LomaPrieta1989_LGP-000", "0.005", 0.966},
                           {"Northridge1994_RRS-228", "0.01", 0.825}};
  std::string manifest = "id,record,dt,ky_g,engine,set\n";
  for (const Shared& s : shared) {
    for (const char* engine : {"newmark", "decoupled", "coupled"}) {
      manifest += std::string(s.file) + "-" + engine + "," + Record(s.file) + "," + s.dt + ",0.15," + engine +
                  ",simulation.output_dt=" + s.dt + "\n";
    }
  }
  const std::string path = Write("manifest.csv", manifest);
  const auto run = RunSlidelab("batch " + path + " --out " + (dir_ / "out").string() + " --threads 2 --scenario " +
                               testing::SourcePath("scenarios/botero_romo_free.yaml"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<Row> rows = ReadResults(dir_ / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 9u) << run.output;
  std::map<std::string, const Row*> by_id;
  for (const Row& row : rows) by_id[row["id"]] = &row;
  for (const Shared& s : shared) {
    for (const char* engine : {"newmark", "decoupled", "coupled"}) {
      const Row& row = *by_id.at(std::string(s.file) + "-" + engine);
      EXPECT_EQ(row["status"], "ok") << row["message"];
      EXPECT_EQ(row["engine"], engine);
      EXPECT_NEAR(row.number("pga_g"), s.pga_g, 0.0015) << s.file;  // index.csv rounds to 0.001 g
      EXPECT_GT(row.number("max_sliding_m"), 0.0) << s.file << " " << engine << ": ky 0.15 g is below every PGA";
      EXPECT_GT(row.number("arias_m_s"), 0.0);
      EXPECT_GT(row.number("d5_95_s"), 0.0);
      EXPECT_NEAR(row.number("ky_g"), 0.15, 1e-12);
      if (std::string(engine) == "newmark") {
        EXPECT_EQ(row["ky_kmax"], "");  // kmax is for the flexible formulations
      } else {
        EXPECT_GT(row.number("ky_kmax"), 0.0);
      }
    }
  }
}

// The batch reads a record once for all its cases and lets it go after the last one: a value is
// made once however many ask, kept until forgotten, and made again if asked for after that.
TEST(BatchRecordCache, MakesOnceKeepsUntilForgottenThenMakesAgain) {
  cli::OnceCache<int> cache;
  int made = 0;
  auto make = [&] { return ++made; };
  EXPECT_EQ(*cache.Get("a", make).value, 1);
  EXPECT_EQ(*cache.Get("a", make).value, 1);
  EXPECT_EQ(*cache.Get("b", make).value, 2);
  EXPECT_EQ(made, 2);
  cache.Forget("a");
  EXPECT_EQ(*cache.Get("b", make).value, 2);  // the others stay
  EXPECT_EQ(*cache.Get("a", make).value, 3);
  EXPECT_EQ(made, 3);
}

// One record used by 40 cases (three runs of 16 handed to threads), interleaved in the manifest with
// another record's, on two threads: every case of a record sees the same record (its intensity
// columns equal a batch of that case alone), whichever thread read it and whenever it was let go.
TEST_F(Batch, ARecordOfManyCasesIsTheSameForEachOfThem) {
  const std::string pet = Record("CapeMendocino1992_PET-000");
  const std::string lgp = Record("LomaPrieta1989_LGP-000");
  std::string manifest = "id,record,dt,ky_g\n";
  for (int i = 0; i < 40; ++i) {
    manifest += "p" + std::to_string(i) + "," + pet + ",0.02," + std::to_string(0.05 + 0.005 * i) + "\n";
    if (i % 10 == 0) manifest += "l" + std::to_string(i) + "," + lgp + ",0.005,0.1\n";
  }
  for (int i = 40; i < 48; ++i) manifest += "p" + std::to_string(i) + "," + pet + ",0.02,0.1\n";
  const auto run = RunSlidelab("batch " + Write("manifest.csv", manifest) + " --out " + (dir_ / "out").string() +
                               " --threads 2 --no-progress");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto alone = RunSlidelab("batch " + Write("alone.csv", "id,record,dt,ky_g\np," + pet + ",0.02,0.1\n") +
                                 " --out " + (dir_ / "alone").string() + " --no-progress");
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  const Row reference = ReadResults(dir_ / "alone" / "results.csv").at(0);
  const std::vector<Row> rows = ReadResults(dir_ / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 52u);
  int pet_rows = 0;
  for (const Row& row : rows) {
    EXPECT_EQ(row["status"], "ok") << row["message"];
    if (row["id"][0] != 'p') continue;
    ++pet_rows;
    // The same text for the same record: the values are the same doubles.
    for (const char* column : {"pga_g", "pgv_m_s", "arias_m_s", "d5_95_s"}) EXPECT_EQ(row[column], reference[column]) << column;
    if (row["ky_g"] == reference["ky_g"]) {
      EXPECT_EQ(row["permanent_sliding_m"], reference["permanent_sliding_m"]) << row["id"];
    }
  }
  EXPECT_EQ(pet_rows, 48);
}

TEST_F(Batch, TheRowsYieldReplacesABaseGivenByItsYieldAcceleration) {
  // A slope base written with interface.yield_acceleration_g (0.3 g) and rows at ky 0.1 g must slide
  // as the same base written with friction for 0.1 g: mu = (0.1 + sin 10 deg) / cos 10 deg.
  const std::string body = "body: {kind: modal, height: 20, shear_wave_velocity: 300, damping: {ratio: 0.05}}\n"
                           "excitation: {kind: pulse, amplitude: 0.0, length: 1.0}\nsimulation: {output_dt: 0.02}\n";
  const double mu = (0.1 + std::sin(10.0 * M_PI / 180.0)) / std::cos(10.0 * M_PI / 180.0);
  const std::string by_yield = Write("by_yield.yaml", "name: y\n" + body +
      "interface: {condition: free, incline_deg: 10, sliding: downslope-only, yield_acceleration_g: 0.3}\n");
  const std::string by_friction = Write("by_friction.yaml", "name: f\n" + body +
      "interface: {condition: free, incline_deg: 10, sliding: downslope-only, friction: {static: " +
      std::to_string(mu) + "}}\n");
  const std::string manifest = Write("manifest.csv", "id,record,dt,ky_g,polarity,engine\n"
      "pet," + Record("CapeMendocino1992_PET-000") + ",0.02,0.1,inverse,coupled\n");
  std::map<std::string, double> permanent;
  for (const auto& [name, base] : {std::pair{"yield", by_yield}, std::pair{"friction", by_friction}}) {
    const fs::path out = dir_ / name;
    const auto run = RunSlidelab("batch " + manifest + " --scenario " + base + " --out " + out.string() + " --no-progress");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const std::vector<Row> rows = ReadResults(out / "results.csv");
    ASSERT_EQ(rows.size(), 1u);
    ASSERT_EQ(rows[0]["status"], "ok") << rows[0]["message"];
    EXPECT_NEAR(rows[0].number("ky_g"), 0.1, 1e-12);
    permanent[name] = rows[0].number("permanent_sliding_m");
  }
  ASSERT_GT(permanent["yield"], 0.01);  // m: ky 0.1 g slides; 0.3 g would not slide this much
  // The friction base's mu is printed to 6 digits (std::to_string): 1e-6 relative in the yield.
  EXPECT_NEAR(permanent["yield"], permanent["friction"], 1e-4 * permanent["yield"]);
}

TEST_F(Batch, TheKernelAgreesWithTheNewmarkEngineThroughTheBatch) {
  // --series runs the newmark engine (it has time series); without it the batch uses the kernel.
  const std::string manifest = "id,record,dt,ky_g,polarity\ncape," + Record("CapeMendocino1992_PET-000") + ",0.02,0.1,both\n";
  const std::string path = Write("manifest.csv", manifest);
  const std::string base = Write("base.yaml",
                                 "name: b\nbody: {kind: rigid, base: {mass: 1, size: [1, 1, 1]}}\n"
                                 "interface: {condition: free, friction: {static: 0.2}}\n"
                                 "excitation: {kind: pulse, amplitude: 0, length: 1}\nsimulation: {output_dt: 0.02}\n");
  ASSERT_EQ(RunSlidelab("batch " + path + " --scenario " + base + " --out " + (dir_ / "kernel").string()).exit_code, 0);
  const auto engine_run = RunSlidelab("batch " + path + " --scenario " + base + " --series --out " + (dir_ / "engine").string());
  ASSERT_EQ(engine_run.exit_code, 0) << engine_run.output;
  const auto kernel = ReadResults(dir_ / "kernel" / "results.csv");
  const auto engine = ReadResults(dir_ / "engine" / "results.csv");
  ASSERT_EQ(kernel.size(), 2u);
  ASSERT_EQ(engine.size(), 2u);
  std::map<std::string, double> kernel_permanent;
  for (const Row& row : kernel) {
    kernel_permanent[row["polarity"]] = row.number("permanent_sliding_m");
    ASSERT_GT(std::abs(row.number("permanent_sliding_m")), 1e-3) << "a case that slides";
    EXPECT_EQ(row["message"], "newmark kernel");
  }
  for (const Row& row : engine) {
    // Two exact solutions, printed to 9 significant digits, and the engine's 2 s tail lets it stop.
    EXPECT_NEAR(row.number("permanent_sliding_m"), kernel_permanent.at(row["polarity"]), 1e-8) << row["polarity"];
  }
  EXPECT_TRUE(fs::exists(dir_ / "engine" / "series" / "cape.newmark.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "engine" / "series" / "cape-inverse.newmark.csv"));
}

TEST_F(Batch, TheModalKernelsAgreeWithTheirEnginesThroughTheBatch) {
  // A slope's modal body: without --series decoupled and coupled run the one-mode kernels, with
  // it their engines; both polarities, downslope-only.
  const std::string manifest = "id,record,dt,ky_g,engine,polarity\n"
                               "cape-d," + Record("CapeMendocino1992_PET-000") + ",0.02,0.1,decoupled,both\n"
                               "cape-c," + Record("CapeMendocino1992_PET-000") + ",0.02,0.1,coupled,both\n";
  const std::string path = Write("manifest.csv", manifest);
  const std::string base = Write("slope.yaml",
                                 "name: slope\nbody: {kind: modal, height: 20, shear_wave_velocity: 300, damping: {ratio: 0.05}}\n"
                                 "interface: {condition: free, sliding: downslope-only, friction: {static: 0.2}}\n"
                                 "excitation: {kind: pulse, amplitude: 0, length: 1}\nsimulation: {output_dt: 0.02}\n");
  ASSERT_EQ(RunSlidelab("batch " + path + " --scenario " + base + " --out " + (dir_ / "kernel").string()).exit_code, 0);
  const auto engine_run = RunSlidelab("batch " + path + " --scenario " + base + " --series --out " + (dir_ / "engine").string());
  ASSERT_EQ(engine_run.exit_code, 0) << engine_run.output;
  std::map<std::string, const Row*> kernel_rows;
  const auto kernel = ReadResults(dir_ / "kernel" / "results.csv");
  const auto engine = ReadResults(dir_ / "engine" / "results.csv");
  ASSERT_EQ(kernel.size(), 4u);
  ASSERT_EQ(engine.size(), 4u);
  for (const Row& row : kernel) {
    kernel_rows[row["id"] + row["polarity"]] = &row;
    EXPECT_EQ(row["message"], row["engine"] + " kernel");
    ASSERT_GT(row.number("permanent_sliding_m"), 1e-3) << "a case that slides downslope";
  }
  for (const Row& row : engine) {
    const Row& fast = *kernel_rows.at(row["id"] + row["polarity"]);
    // Two exact solutions (tests/core/kernels/modal_sliding_kernel_test.cc: within 1e-11 m), printed to 9 significant digits.
    EXPECT_NEAR(row.number("permanent_sliding_m"), fast.number("permanent_sliding_m"), 1e-8) << row["id"];
    EXPECT_NEAR(row.number("max_sliding_m"), fast.number("max_sliding_m"), 1e-8) << row["id"];  // downslope-only: s never falls back
    // kmax from the kernel's fixed-base mode and from the engines' equivalent motion: rounding, then 9 digits.
    EXPECT_NEAR(row.number("ky_kmax"), fast.number("ky_kmax"), 1e-8 * row.number("ky_kmax")) << row["id"];
    EXPECT_GT(row.number("ky_kmax"), 0.0);
  }
}

// SLAMMER's slope (tests/support/slammer_reference.h) as a batch base with `scheme`.
std::string SlammerBase(const std::string& scheme) {
  return "name: slope\nbody: {kind: modal, height: 20, shear_wave_velocity: 200, damping: {ratio: 0.25}}\n"
         "interface: {condition: free, sliding: downslope-only, yield_acceleration_g: 0.1}\n"
         "excitation: {kind: pulse, amplitude: 0, length: 1}\nsimulation: {output_dt: 0.01, scheme: " + scheme + "}\n";
}

TEST_F(Batch, SlammerPolaritiesAreSlammersColumnsForEveryAnalysis) {
  // One polarity cell, slammer-both, for the three analyses: each row must be SLAMMER's own column
  // of that name (its rigid block and its flexible routines read the record's sign oppositely),
  // and newmark rows with scheme slammer must run the engine (SLAMMER's steps), not the exact kernel;
  // decoupled and coupled rows run SLAMMER's steps summarized (the slammer kernels).
  const char* engines[] = {"newmark", "decoupled", "coupled"};
  std::string manifest = "id,record,dt,engine,polarity,tail\n";
  for (const auto& reference : testing::kSlammerReference) {
    for (const char* engine : engines) {
      manifest += std::string(reference.record) + "-" + engine + "," + Record(reference.record) + "," +
                  std::to_string(reference.dt) + "," + engine + ",slammer-both,0\n";
    }
  }
  const std::string path = Write("manifest.csv", manifest);
  const auto run = RunSlidelab("batch " + path + " --scenario " + Write("slope.yaml", SlammerBase("slammer")) +
                               " --out " + (dir_ / "out").string() + " --no-progress");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::map<std::string, const Row*> by_key;
  const std::vector<Row> rows = ReadResults(dir_ / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 18u);
  for (const Row& row : rows) {
    by_key[row["id"] + " " + row["polarity"]] = &row;
    EXPECT_EQ(row["scheme"], "slammer");
    const bool newmark = row["engine"] == "newmark";
    EXPECT_EQ(row["path"], newmark ? "engine" : "kernel") << row["id"] << ": the exact rigid-block kernel is not SLAMMER's";
    if (!newmark) EXPECT_EQ(row["message"], "slammer " + row["engine"] + " kernel");
  }
  for (const auto& reference : testing::kSlammerReference) {
    for (int analysis = 0; analysis < 3; ++analysis) {
      for (int polarity = 0; polarity < 2; ++polarity) {
        const std::string key = std::string(reference.record) + "-" + engines[analysis] +
                                (polarity == 0 ? " slammer-normal" : " slammer-inverse");
        const double expected = reference.displacement[analysis][polarity];
        // results.csv prints 9 significant digits (5e-9 relative); the engines reproduce SLAMMER to
        // 1e-9 m (slammer_reference_test.cc).
        EXPECT_NEAR(by_key.at(key)->number("permanent_sliding_m"), expected, 1e-8 * expected + 1e-9) << key;
      }
    }
  }
}

TEST_F(Batch, TheSlammerKernelsAreTheirEnginesThroughTheBatch) {
  // Without --series decoupled and coupled rows with scheme slammer run SLAMMER's steps summarized,
  // with it their engines (a full Result): the same numbers, both polarities, with a tail and without.
  std::string manifest = "id,record,dt,engine,polarity,tail\n";
  for (const char* engine : {"decoupled", "coupled"}) {
    for (const char* tail : {"0", "2"}) {
      manifest += std::string("rrs-") + engine + "-" + tail + "," + Record("Northridge1994_RRS-228") + ",0.01," + engine +
                  ",slammer-both," + tail + "\n";
    }
  }
  const std::string path = Write("manifest.csv", manifest);
  const std::string base = Write("slope.yaml", SlammerBase("slammer"));
  ASSERT_EQ(RunSlidelab("batch " + path + " --scenario " + base + " --out " + (dir_ / "k").string()).exit_code, 0);
  ASSERT_EQ(RunSlidelab("batch " + path + " --scenario " + base + " --series --out " + (dir_ / "e").string()).exit_code, 0);
  std::map<std::string, const Row*> kernel_rows;
  const auto kernel = ReadResults(dir_ / "k" / "results.csv");
  const auto engine = ReadResults(dir_ / "e" / "results.csv");
  ASSERT_EQ(kernel.size(), 8u);
  ASSERT_EQ(engine.size(), 8u);
  for (const Row& row : kernel) {
    kernel_rows[row["id"] + row["polarity"]] = &row;
    EXPECT_EQ(row["path"], "kernel");
  }
  for (const Row& row : engine) {
    EXPECT_EQ(row["path"], "engine");
    const Row& fast = *kernel_rows.at(row["id"] + row["polarity"]);
    // The same scheme on the same inputs (equal to 1e-11 m, slammer_reference_test.cc), printed to 9 digits.
    EXPECT_EQ(row["permanent_sliding_m"], fast["permanent_sliding_m"]) << row["id"];
    EXPECT_EQ(row["max_sliding_m"], fast["max_sliding_m"]) << row["id"];
    EXPECT_EQ(row["ky_kmax"], fast["ky_kmax"]) << row["id"];
    EXPECT_EQ(row["message"].find("still sliding") == std::string::npos,
              fast["message"].find("still sliding") == std::string::npos) << row["id"];
  }
}

// A scheme slammer row's kmax is the fixed-base body's, which the scheme does not change: the batch
// takes a modal body's from its mode's closed form (as for the exact kernels' rows); it must be the
// engines' equivalent motion's peak (core/kernels/kmax.h), computed here on the same scenario.
TEST_F(Batch, ASlammerRowsKmaxIsTheFixedBaseBodysPeak) {
  const std::string record = Record("Northridge1994_RRS-228");
  const std::string manifest = Write("manifest.csv", "id,record,dt,engine,tail\n"
      "d," + record + ",0.01,decoupled,2\nc," + record + ",0.01,coupled,0\n");
  const std::string base = Write("slope.yaml", SlammerBase("slammer"));
  ASSERT_EQ(RunSlidelab("batch " + manifest + " --scenario " + base + " --out " + (dir_ / "k").string()).exit_code, 0);
  std::map<std::string, double> ky_kmax;
  for (const Row& row : ReadResults(dir_ / "k" / "results.csv")) ky_kmax[row["id"]] = row.number("ky_kmax");
  for (const auto& [id, tail] : {std::pair{"d", "2"}, std::pair{"c", "0"}}) {
    const Scenario scenario = LoadScenarioFromText(
        "name: slope\nbody: {kind: modal, height: 20, shear_wave_velocity: 200, damping: {ratio: 0.25}}\n"
        "interface: {condition: free, sliding: downslope-only, yield_acceleration_g: 0.1}\n"
        "excitation: {kind: record, format: column, units: g, dt: 0.01, tail: " + std::string(tail) + ", file: " + record +
            "}\nsimulation: {output_dt: 0.01, scheme: slammer}\n",
        "slope.yaml", ".", BuiltinScenarioSections());
    const double expected = 0.1 * kStandardGravity / PeakEquivalentAcceleration(scenario);
    // The closed form equals the engines' motion within 1e-10 relative (modal_kmax_test.cc); the
    // cell is printed to 9 digits (5e-9 relative).
    EXPECT_NEAR(ky_kmax.at(id), expected, 1e-8 * expected) << id;
  }
}

TEST_F(Batch, ResultsSayWhichSchemeAndWhichPathRanEachRow) {
  const std::string manifest = Write("manifest.csv", "id,record,dt,engine,ky_g\n"
      "n," + Record("Northridge1994_RRS-228") + ",0.01,newmark,0.1\n"
      "d," + Record("Northridge1994_RRS-228") + ",0.01,decoupled,0.1\n"
      "c," + Record("Northridge1994_RRS-228") + ",0.01,coupled,0.1\n");
  const std::string base = Write("slope.yaml", SlammerBase("exact"));
  ASSERT_EQ(RunSlidelab("batch " + manifest + " --scenario " + base + " --out " + (dir_ / "k").string()).exit_code, 0);
  ASSERT_EQ(RunSlidelab("batch " + manifest + " --scenario " + base + " --series --out " + (dir_ / "e").string()).exit_code, 0);
  for (const auto& [out, path] : {std::pair{"k", "kernel"}, std::pair{"e", "engine"}}) {
    const std::vector<Row> rows = ReadResults(dir_ / out / "results.csv");
    ASSERT_EQ(rows.size(), 3u);
    for (const Row& row : rows) {
      EXPECT_EQ(row["scheme"], "exact");
      EXPECT_EQ(row["path"], path) << row["id"];
    }
  }
}

TEST_F(Batch, AResultsFileWithoutSchemeAndPathIsUpgradedOnResume) {
  // results.csv of the release before the scheme and path columns: its rows are kept (not run
  // again), given empty cells, and the new rows are written under the new header.
  const std::string manifest = Write("manifest.csv", "id,record,dt,ky_g\n"
      "old," + Record("Northridge1994_RRS-228") + ",0.01,0.2\nnew," + Record("Northridge1994_RRS-228") + ",0.01,0.2\n");
  fs::create_directories(dir_ / "out");
  std::ofstream(dir_ / "out" / "results.csv")
      << "id,record,engine,polarity,ky_g,permanent_sliding_m,max_sliding_m,pga_g,pgv_m_s,arias_m_s,d5_95_s,"
         "ky_kmax,wall_time_s,status,message\n"
         "old,x,newmark,normal,0.2,0.125,0.125,0.8,1.6,7.4,7,,0.001,ok,newmark kernel\n";
  const auto run = RunSlidelab("batch " + manifest + " --out " + (dir_ / "out").string() + " --no-progress");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<Row> rows = ReadResults(dir_ / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["id"], "old");
  EXPECT_EQ(rows[0]["permanent_sliding_m"], "0.125");  // kept as it was, not recomputed
  EXPECT_EQ(rows[0]["max_abs_sliding_m"], "0.125");    // its max_sliding_m, under the new name
  EXPECT_EQ(rows[0]["scheme"], "");
  EXPECT_EQ(rows[1]["id"], "new");
  EXPECT_EQ(rows[1]["path"], "kernel");
}

TEST_F(Batch, AnEngineCaseEchoesTheRowsUnitsNotTheBases) {
  // The base reads its record in gal; the row's record is in g (the default). The series JSON must
  // say g, or re-reading the case from its echo would divide the motion by 980.665.
  const std::string base = Write("gal.yaml", "name: gal\nbody: {kind: rigid, base: {mass: 1, size: [1, 1, 1]}}\n"
      "interface: {condition: free, friction: {static: 0.1}}\n"
      "excitation: {kind: record, format: column, units: gal, dt: 0.02, file: " + Record("CapeMendocino1992_PET-000") + "}\n"
      "simulation: {output_dt: 0.02}\n");
  const std::string manifest = Write("manifest.csv", "id,record,dt\npet," + Record("CapeMendocino1992_PET-000") + ",0.02\n");
  ASSERT_EQ(RunSlidelab("batch " + manifest + " --scenario " + base + " --series --out " + (dir_ / "out").string()).exit_code, 0);
  std::ifstream in(dir_ / "out" / "series" / "pet.newmark.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"units\": \"g\""), std::string::npos) << json.substr(0, 2000);
  EXPECT_EQ(json.find("\"units\": \"gal\""), std::string::npos);
}

TEST_F(Batch, SlammerPolaritiesNeedOneOfSlammersAnalyses) {
  const std::string manifest = Write("manifest.csv", "id,record,dt,engine,polarity\n"
      "x," + Record("Northridge1994_RRS-228") + ",0.01,bullet,slammer-normal\n"
      "y," + Record("Northridge1994_RRS-228") + ",0.01,newmark,slammer-sideways\n");
  const auto run = RunSlidelab("batch " + manifest + " --out " + (dir_ / "out").string() + " --no-progress");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("manifest.csv:2: column 'polarity'"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("newmark, decoupled or coupled"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("manifest.csv:3: column 'polarity'"), std::string::npos) << run.output;
}

TEST_F(Batch, PolarityBothGivesMirrorSlidingOnAHorizontalPlane) {
  const std::string path = Write("manifest.csv", "id,record,dt,ky_g,polarity\nrrs," + Record("Northridge1994_RRS-228") + ",0.01,0.2,both\n");
  ASSERT_EQ(RunSlidelab("batch " + path + " --out " + (dir_ / "out").string()).exit_code, 0);
  const auto rows = ReadResults(dir_ / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 2u);
  const double a = rows[0].number("permanent_sliding_m");
  const double b = rows[1].number("permanent_sliding_m");
  ASSERT_GT(std::abs(a), 1e-3) << "a case that slides";
  // Two-way sliding on a horizontal plane is odd in the record: mirror to print precision (9 digits).
  EXPECT_NEAR(a, -b, 1e-8 * std::abs(a));
  EXPECT_EQ(rows[0]["max_sliding_m"], rows[1]["max_sliding_m"]);
  // max_sliding_m is the old name of max_abs_sliding_m (docs/outputs.md: Renamed), written beside it.
  for (const auto& row : rows) EXPECT_EQ(row["max_abs_sliding_m"], row["max_sliding_m"]);
}

// The manifest's format column takes time-series: the same samples as two columns (time, value)
// give the same case as the one-column file with its dt.
TEST_F(Batch, ATimeSeriesRecordIsTheColumnRecordWithItsTimes) {
  std::ifstream column(Record("Northridge1994_RRS-228"));
  std::ostringstream two_columns;
  two_columns.precision(17);
  std::string value;
  for (int i = 0; std::getline(column, value); ++i) two_columns << i * 0.01 << " " << value << "\n";
  const std::string series = Write("rrs.txt", two_columns.str());
  const std::string path = Write("manifest.csv", "id,record,format,dt,ky_g\ncolumn," + Record("Northridge1994_RRS-228") +
                                                     ",column,0.01,0.2\nseries," + series + ",time-series,,0.2\n");
  const auto run = RunSlidelab("batch " + path + " --out " + (dir_ / "out").string() + " --no-progress");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::map<std::string, double> sliding;  // by id: the rows come in the order the cases finish
  for (const auto& row : ReadResults(dir_ / "out" / "results.csv")) sliding[row["id"]] = row.number("permanent_sliding_m");
  ASSERT_EQ(sliding.size(), 2u);
  ASSERT_GT(std::abs(sliding["column"]), 1e-3) << "a case that slides";
  // dt from the time column is (last - first) / (n - 1) = 0.01 s to rounding (1e-17 s); the samples
  // are the same numbers: the results agree to their 9 printed digits.
  EXPECT_NEAR(sliding["series"], sliding["column"], 1e-8 * std::abs(sliding["column"]));
}

TEST_F(Batch, ResumesByIdNothingRecomputed) {
  const std::string path = Write("manifest.csv", "id,record,dt,ky_g\na," + Record("CapeMendocino1992_PET-000") + ",0.02,0.1\nb," +
                                                      Record("Northridge1994_RRS-228") + ",0.01,0.1\n");
  const std::string out = (dir_ / "out").string();
  ASSERT_EQ(RunSlidelab("batch " + path + " --out " + out).exit_code, 0);
  std::ifstream first_file(dir_ / "out" / "results.csv");
  const std::string first((std::istreambuf_iterator<char>(first_file)), {});
  const auto rerun = RunSlidelab("batch " + path + " --out " + out);
  EXPECT_EQ(rerun.exit_code, 0);
  EXPECT_NE(rerun.output.find("batch: 0 cases run"), std::string::npos) << rerun.output;
  EXPECT_NE(rerun.output.find("2 already in"), std::string::npos) << rerun.output;
  std::ifstream second_file(dir_ / "out" / "results.csv");
  const std::string second((std::istreambuf_iterator<char>(second_file)), {});
  EXPECT_EQ(first, second);

  // A row cut off by a crash is dropped and its case runs again.
  const std::string cut = first.substr(0, first.size() - 5);
  std::ofstream(dir_ / "out" / "results.csv", std::ios::trunc) << cut;
  const auto repaired = RunSlidelab("batch " + path + " --out " + out);
  EXPECT_EQ(repaired.exit_code, 0);
  EXPECT_NE(repaired.output.find("batch: 1 cases run"), std::string::npos) << repaired.output;
  EXPECT_EQ(ReadResults(dir_ / "out" / "results.csv").size(), 2u);
}

// A results.csv begun by the release before max_abs_sliding_m, scheme and path (its header without
// them) is upgraded on resume: its row keeps its values, max_abs_sliding_m copied from its old name,
// and the case run now gets the row of a fresh run.
TEST_F(Batch, ResumesAResultsFileBegunBeforeTheRename) {
  const std::string path = Write("manifest.csv", "id,record,dt,ky_g\na," + Record("CapeMendocino1992_PET-000") + ",0.02,0.1\nb," +
                                                      Record("Northridge1994_RRS-228") + ",0.01,0.1\n");
  const std::string fresh = (dir_ / "fresh").string();
  ASSERT_EQ(RunSlidelab("batch " + path + " --out " + fresh + " --no-progress").exit_code, 0);
  std::map<std::string, Row> by_id;
  for (const auto& row : ReadResults(dir_ / "fresh" / "results.csv")) by_id[row["id"]] = row;
  ASSERT_EQ(by_id.size(), 2u);
  // The old file: its header and case a's row, without the new columns (the sixth, after
  // permanent_sliding_m, and the last two).
  const auto as_old = [](const std::string& line) {
    std::vector<std::string> cells = SplitCsvLine(line);
    cells.erase(cells.begin() + 6);
    cells.resize(cells.size() - 2);
    std::string joined;
    for (const auto& cell : cells) joined += (joined.empty() ? "" : ",") + cell;
    return joined;
  };
  std::ifstream fresh_file(dir_ / "fresh" / "results.csv");
  std::string header, line, row_a;
  std::getline(fresh_file, header);
  while (std::getline(fresh_file, line)) if (line.rfind("a,", 0) == 0) row_a = line;
  ASSERT_FALSE(row_a.empty());
  ASSERT_EQ(SplitCsvLine(header)[6], "max_abs_sliding_m");
  fs::create_directories(dir_ / "old");
  std::ofstream(dir_ / "old" / "results.csv") << as_old(header) << "\n" << as_old(row_a) << "\n";
  const auto resumed = RunSlidelab("batch " + path + " --out " + (dir_ / "old").string() + " --no-progress");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("batch: 1 cases run"), std::string::npos) << resumed.output;
  std::ifstream old_file(dir_ / "old" / "results.csv");
  std::getline(old_file, line);
  EXPECT_EQ(line, header);
  int rows = 0;
  while (std::getline(old_file, line)) {
    ++rows;
    EXPECT_EQ(SplitCsvLine(line).size(), SplitCsvLine(header).size()) << line;
  }
  EXPECT_EQ(rows, 2);
  for (const auto& row : ReadResults(dir_ / "old" / "results.csv")) {
    const Row& expected = by_id[row["id"]];
    EXPECT_EQ(row["max_abs_sliding_m"], expected["max_abs_sliding_m"]) << row["id"];
    EXPECT_EQ(row["max_sliding_m"], expected["max_abs_sliding_m"]) << row["id"];
    EXPECT_EQ(row["permanent_sliding_m"], expected["permanent_sliding_m"]) << row["id"];
    EXPECT_EQ(row["pga_g"], expected["pga_g"]) << row["id"];
    EXPECT_EQ(row["scheme"], row["id"] == "a" ? "" : "exact") << row["id"];
  }
}

TEST_F(Batch, ABadRowIsReportedWithItsLineAndTheOthersStillRun) {
  const std::string path = Write("manifest.csv", "id,record,dt,ky_g\n"
                                                 "good1," + Record("CapeMendocino1992_PET-000") + ",0.02,0.1\n"
                                                 "bad," + Record("CapeMendocino1992_PET-000") + ",-0.02,0.1\n"
                                                 "# a comment line\n"
                                                 "missing,/nonexistent/record.txt,0.01,0.1\n"
                                                 "good2," + Record("Northridge1994_RRS-228") + ",0.01,0.1\n");
  const auto run = RunSlidelab("batch " + path + " --out " + (dir_ / "out").string());
  EXPECT_EQ(run.exit_code, kExitBadInput) << run.output;
  EXPECT_NE(run.output.find(path + ":3: column 'dt': must be > 0 s (got '-0.02')"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(path + ":5: id missing: /nonexistent/record.txt: record file cannot be opened"), std::string::npos)
      << run.output;
  const auto rows = ReadResults(dir_ / "out" / "results.csv");
  std::set<std::string> ids;
  for (const Row& row : rows) ids.insert(row["id"]);
  EXPECT_EQ(ids, (std::set<std::string>{"good1", "good2"}));
}

TEST_F(Batch, ShardsPartitionTheRows) {
  // Stochastic records: no files needed; their keys are separated by ',' so the cell is quoted.
  std::string manifest = "id,record,ky_g\n";
  for (int i = 0; i < 7; ++i) {
    manifest += "s" + std::to_string(i) + ",\"stochastic:seed=" + std::to_string(i) + ",pga=0.3,duration=5\",0.1\n";
  }
  const std::string path = Write("manifest.csv", manifest);
  std::set<std::string> all;
  for (int shard = 0; shard < 3; ++shard) {
    const fs::path out = dir_ / ("shard" + std::to_string(shard));
    const auto run = RunSlidelab("batch " + path + " --shard " + std::to_string(shard) + "/3 --out " + out.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    for (const Row& row : ReadResults(out / "results.csv")) {
      const int index = std::stoi(row["id"].substr(1));
      EXPECT_EQ(index % 3, shard) << row["id"];
      EXPECT_TRUE(all.insert(row["id"]).second) << row["id"] << " in two shards";
      EXPECT_NEAR(row.number("pga_g"), 0.3, 1e-8);  // the generator scales to its peak exactly; printed to 9 digits
    }
  }
  EXPECT_EQ(all.size(), 7u);
  EXPECT_EQ(RunSlidelab("batch " + path + " --shard 3/3 --out " + (dir_ / "x").string()).exit_code, kExitBadInput);
}

TEST_F(Batch, AStochasticRecordsSeriesIsWritten) {
  // A generated record has no file: its series' scenario names it by its spec (it used to stop the
  // case with "cannot make absolute path").
  const std::string path = Write("manifest.csv", "id,record,ky_g\ns,\"stochastic:seed=3,duration=5\",0.1\n");
  const auto run = RunSlidelab("batch " + path + " --series --out " + (dir_ / "out").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<Row> rows = ReadResults(dir_ / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0]["status"], "ok") << rows[0]["message"];
  std::ifstream json(dir_ / "out" / "series" / "s.newmark.json");
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("stochastic:seed=3,duration=5"), std::string::npos) << text.substr(0, 400);
}

TEST_F(Batch, AnUnusableManifestHeaderIsBadInput) {
  const std::string path = Write("manifest.csv", "id,recrod\n");
  const auto run = RunSlidelab("batch " + path + " --out " + (dir_ / "out").string());
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.output.find(path + ":1: unknown manifest column 'recrod'"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace slidelab
