// Every output call of a small `slidelab run` and `slidelab batch` made to fail in turn (the LD_PRELOAD
// shim write_faults.cc: one call failing, the disk filling at that call, or kill -9 there), and what is
// left checked each time: the command says why (the OS reason) and exits non-zero; each run's pair is
// the old one whole, the new one whole, or absent, never torn or mismatched (a kill between the two
// renames leaves a pair ReadResult refuses); results.csv never holds a torn or glued row that a
// resume keeps. The reference for "whole" is each file's bytes from an unfaulted run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/base/text_split.h"
#include "core/io/result_reader.h"
#include "core/io/result_writer.h"
#include "engines/builtin_engines.h"
#include "tests/support/slidelab_process.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;
using testing_cli::CommandResult;
using testing_cli::Quoted;
using testing_cli::ReadText;
using testing_cli::TestFolder;

// A rigid block under 1 s of sine: a few hundred rows, so each run is a few milliseconds.
constexpr const char* kScenario =
    "name: tiny\n"
    "body: {kind: rigid, base: {mass: 10, size: [0.2, 0.2, 0.1]}}\n"
    "interface: {condition: free, friction: {law: coulomb, static: 0.3, kinetic: 0.3}}\n"
    "excitation: {kind: sine, frequency: 2, amplitude: 4, duration: 1, ramp: 0.2, tail: 0.2}\n"
    "simulation: {output_dt: 0.005}\n";

const std::vector<std::string> kEngines = {"coupled", "newmark"};

CommandResult RunWithShim(const std::string& environment, const std::string& args, const std::string& log) {
  return testing_cli::RunSlidelab(args, log, "LD_PRELOAD=" + Quoted(WRITE_FAULTS_LIBRARY) + " " + environment);
}

bool SaysTheOsReason(const std::string& output) {
  return output.find("No space left on device") != std::string::npos ||
         output.find("Input/output error") != std::string::npos;
}

std::vector<std::string> Temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(entry.path().string());
  }
  return out;
}

// The number of output calls the shim counts in a run of `args` with nothing failing.
long CountCalls(const std::string& args, const fs::path& dir) {
  const std::string count_file = (dir / "count.txt").string();
  const CommandResult run = RunWithShim("SLIDELAB_FAULT_COUNT_FILE=" + Quoted(count_file), args, (dir / "count.log").string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return std::atol(ReadText(count_file).c_str());
}

struct Pair {
  std::string csv, json;
};

class WriterFaults : public ::testing::Test {
 protected:
  WriterFaults() : folder_("writer_faults") {}
  void SetUp() override {
    dir_ = std::string(folder_);
    std::ofstream(dir_ / "tiny.yaml") << kScenario;
  }
  std::string RunArgs(const std::string& out, bool new_friction) const {
    return "run " + Quoted((dir_ / "tiny.yaml").string()) + " --engines coupled,newmark --out " + Quoted(out) +
           (new_friction ? " --set interface.friction.kinetic=0.25" : "");
  }
  std::map<std::string, Pair> Pairs(const fs::path& out) const {
    std::map<std::string, Pair> pairs;
    for (const auto& engine : kEngines) {
      pairs[engine] = {ReadText((out / ("tiny." + engine + ".csv")).string()),
                       ReadText((out / ("tiny." + engine + ".json")).string())};
    }
    return pairs;
  }
  // Puts the old pairs back in `out` (and nothing else).
  void Reset(const fs::path& out) const {
    fs::remove_all(out);
    fs::create_directories(out);
    for (const auto& [engine, pair] : old_) {
      std::ofstream(out / ("tiny." + engine + ".csv"), std::ios::binary) << pair.csv;
      std::ofstream(out / ("tiny." + engine + ".json"), std::ios::binary) << pair.json;
    }
  }
  // For each engine: both files absent, or both present and one of the two whole pairs' CSV with a
  // JSON that names its hash and reads back as one result. Returns the engines whose pair is new.
  std::set<std::string> ExpectWholePairs(const fs::path& out, const std::string& context) const {
    std::set<std::string> renewed;
    for (const auto& engine : kEngines) {
      const fs::path csv = out / ("tiny." + engine + ".csv"), json = out / ("tiny." + engine + ".json");
      if (!fs::exists(csv) && !fs::exists(json)) continue;
      EXPECT_TRUE(fs::exists(csv) && fs::exists(json)) << context << ": one file of " << engine << "'s pair";
      if (!fs::exists(csv) || !fs::exists(json)) continue;
      const std::string csv_text = ReadText(csv.string());
      const bool is_old = csv_text == old_.at(engine).csv, is_new = csv_text == new_.at(engine).csv;
      EXPECT_TRUE(is_old || is_new) << context << ": " << engine << "'s CSV is torn (" << csv_text.size() << " bytes)";
      const nlohmann::json j = nlohmann::json::parse(ReadText(json.string()), nullptr, false);
      EXPECT_FALSE(j.is_discarded()) << context << ": " << engine << "'s JSON is torn";
      if (j.is_discarded()) continue;
      EXPECT_EQ(j.value("csv_hash", ""), CsvHash(csv_text)) << context << ": " << engine << "'s pair is mismatched";
      EXPECT_NO_THROW(ReadResult(json.string(), BuiltinScenarioSections())) << context;
      if (is_new) renewed.insert(engine);
    }
    return renewed;
  }
  TestFolder folder_;
  fs::path dir_;
  std::map<std::string, Pair> old_, new_;
};

TEST_F(WriterFaults, AFailingOrShortWriteFsyncOrRenameLeavesOnlyWholePairsAndSaysWhy) {
  const fs::path old_out = dir_ / "old", new_out = dir_ / "new", out = dir_ / "out";
  ASSERT_EQ(testing_cli::RunSlidelab(RunArgs(old_out.string(), false), (dir_ / "old.log").string()).exit_code, 0);
  ASSERT_EQ(testing_cli::RunSlidelab(RunArgs(new_out.string(), true), (dir_ / "new.log").string()).exit_code, 0);
  old_ = Pairs(old_out);
  new_ = Pairs(new_out);
  ASSERT_NE(old_["coupled"].csv, new_["coupled"].csv) << "the two frictions must give different results";

  Reset(out);
  const long calls = CountCalls(RunArgs(out.string(), true), dir_);
  // Per engine at least: a write of each file, an fsync of each, two renames. Fewer means the shim
  // does not see the writers' calls and the loop below would prove nothing.
  ASSERT_GE(calls, 12);
  for (const std::string mode : {"fail", "full"}) {
    for (long n = 1; n <= calls; ++n) {
      const std::string context = mode + std::string(" at call ") + std::to_string(n);
      Reset(out);
      const CommandResult run = RunWithShim("SLIDELAB_FAULT_MODE=" + mode + " SLIDELAB_FAULT_AT=" + std::to_string(n),
                                            RunArgs(out.string(), true), (dir_ / "fault.log").string());
      EXPECT_EQ(run.exit_code, 4) << context << "\n" << run.output;
      EXPECT_TRUE(SaysTheOsReason(run.output)) << context << "\n" << run.output;
      const std::set<std::string> renewed = ExpectWholePairs(out, context);
      // One call failing costs one engine's pair at most: the other engine still ran and wrote.
      if (mode == std::string("fail")) {
        EXPECT_EQ(renewed.size(), 1u) << context << "\n" << run.output;
      }
      EXPECT_TRUE(Temporaries(out).empty()) << context << ": " << Temporaries(out).front();
    }
    // A fault planned past the last call never hits: exit 0 and both pairs new and whole, so the
    // loop above covered every call the run makes.
    Reset(out);
    const std::string context = mode + std::string(" past the last call");
    const CommandResult clean = RunWithShim("SLIDELAB_FAULT_MODE=" + mode + " SLIDELAB_FAULT_AT=" + std::to_string(calls + 1),
                                            RunArgs(out.string(), true), (dir_ / "fault.log").string());
    EXPECT_EQ(clean.exit_code, 0) << context << "\n" << clean.output;
    EXPECT_EQ(ExpectWholePairs(out, context).size(), kEngines.size()) << context;
    EXPECT_TRUE(Temporaries(out).empty()) << context;
  }
}

TEST_F(WriterFaults, AKillAtAnyCallLeavesAPairThatIsWholeOrRefusedAndTheNextRunCleansUp) {
  const fs::path old_out = dir_ / "old", new_out = dir_ / "new", out = dir_ / "out";
  ASSERT_EQ(testing_cli::RunSlidelab(RunArgs(old_out.string(), false), (dir_ / "old.log").string()).exit_code, 0);
  ASSERT_EQ(testing_cli::RunSlidelab(RunArgs(new_out.string(), true), (dir_ / "new.log").string()).exit_code, 0);
  old_ = Pairs(old_out);
  new_ = Pairs(new_out);
  Reset(out);
  const long calls = CountCalls(RunArgs(out.string(), true), dir_);
  ASSERT_GE(calls, 12);
  int refused = 0;
  for (long n = 1; n <= calls; ++n) {
    const std::string context = "killed at call " + std::to_string(n);
    Reset(out);
    const CommandResult run = RunWithShim("SLIDELAB_FAULT_MODE=crash SLIDELAB_FAULT_AT=" + std::to_string(n),
                                          RunArgs(out.string(), true), (dir_ / "fault.log").string());
    EXPECT_NE(run.exit_code, 0) << context;
    for (const auto& engine : kEngines) {
      const fs::path csv = out / ("tiny." + engine + ".csv"), json = out / ("tiny." + engine + ".json");
      ASSERT_TRUE(fs::exists(csv) && fs::exists(json)) << context << ": a kill removes nothing";
      const std::string csv_text = ReadText(csv.string());
      EXPECT_TRUE(csv_text == old_[engine].csv || csv_text == new_[engine].csv) << context << ": torn CSV";
      const std::string json_text = ReadText(json.string());
      const bool json_old = json_text == old_[engine].json;
      const nlohmann::json j = nlohmann::json::parse(json_text, nullptr, false);
      ASSERT_FALSE(j.is_discarded()) << context << ": torn JSON";
      if (j.value("csv_hash", "") == CsvHash(csv_text)) {
        EXPECT_NO_THROW(ReadResult(json.string(), BuiltinScenarioSections())) << context;
      } else {
        // The new CSV renamed, the old JSON still there: read as one result, it would mix two runs.
        EXPECT_TRUE(json_old) << context;
        try {
          ReadResult(json.string(), BuiltinScenarioSections());
          ADD_FAILURE() << context << ": a mismatched pair was read as one result";
        } catch (const InputError& error) {
          EXPECT_NE(std::string(error.what()).find("csv_hash"), std::string::npos) << error.what();
          ++refused;
        }
      }
    }
    // The next run, unfaulted, removes the killed run's temporaries and writes whole pairs.
    const CommandResult again = testing_cli::RunSlidelab(RunArgs(out.string(), true), (dir_ / "again.log").string());
    EXPECT_EQ(again.exit_code, 0) << context << "\n" << again.output;
    EXPECT_TRUE(Temporaries(out).empty()) << context << ": " << Temporaries(out).front();
    EXPECT_EQ(ExpectWholePairs(out, context + ", run again").size(), kEngines.size());
  }
  // Each engine's kill between its two renames gives one mismatched pair.
  EXPECT_EQ(refused, static_cast<int>(kEngines.size()));
}

// results.csv after a faulted batch: every line but perhaps a torn last one is a whole row (18 cells);
// after a resume with nothing failing, every case is there exactly once.
TEST_F(WriterFaults, ABatchWhoseWritesFailNeverKeepsATornOrGluedRow) {
  const std::string record = SLIDELAB_SOURCE_DIR "/data/records/CapeMendocino1992_PET-000";
  std::ofstream(dir_ / "manifest.csv") << "id,record,format,dt,ky_g,polarity\n"
                                       << "a," << record << ",column,0.02,0.10,both\n"
                                       << "b," << record << ",column,0.02,0.20,normal\n"
                                       << "c," << record << ",column,0.02,0.30,normal\n";
  const fs::path out = dir_ / "batch";
  const std::string args = "batch " + Quoted((dir_ / "manifest.csv").string()) + " --out " + Quoted(out.string()) +
                           " --threads 1 --no-progress";
  const std::set<std::string> keys = {"a\tnormal", "a\tinverse", "b\tnormal", "c\tnormal"};
  fs::create_directories(out);
  const long calls = CountCalls(args, dir_);
  ASSERT_GE(calls, 5);  // the header and four rows, one write each
  // results.csv's columns (docs/batch.md), spelled out: the test does not link the CLI.
  const std::size_t columns = SplitCsvLine("id,record,engine,polarity,ky_g,permanent_sliding_m,max_abs_sliding_m,"
                                           "max_sliding_m,pga_g,pgv_m_s,arias_m_s,d5_95_s,ky_kmax,wall_time_s,status,"
                                           "message,scheme,path").size();
  for (const std::string mode : {"fail", "full", "crash"}) {
    for (long n = 1; n <= calls; ++n) {
      const std::string context = mode + std::string(" at call ") + std::to_string(n);
      fs::remove_all(out);
      const CommandResult run = RunWithShim("SLIDELAB_FAULT_MODE=" + mode + " SLIDELAB_FAULT_AT=" + std::to_string(n),
                                            args, (dir_ / "fault.log").string());
      EXPECT_NE(run.exit_code, 0) << context << "\n" << run.output;
      if (mode != std::string("crash")) {
        EXPECT_TRUE(SaysTheOsReason(run.output)) << context << "\n" << run.output;
      }
      const std::string text = ReadText((out / "results.csv").string());
      std::istringstream lines(text);
      std::string line;
      std::size_t read = 0;
      while (std::getline(lines, line)) {
        read += line.size() + 1;
        if (read > text.size()) break;  // the last line without its newline: torn, dropped on resume
        EXPECT_EQ(SplitCsvLine(line).size(), columns) << context << ": a glued or torn row: " << line;
      }
      const CommandResult resume = testing_cli::RunSlidelab(args, (dir_ / "resume.log").string());
      EXPECT_EQ(resume.exit_code, 0) << context << "\n" << resume.output;
      std::istringstream rows(ReadText((out / "results.csv").string()));
      std::getline(rows, line);
      std::multiset<std::string> seen;
      while (std::getline(rows, line)) {
        const std::vector<std::string> cells = SplitCsvLine(line);
        ASSERT_EQ(cells.size(), columns) << context << ": " << line;
        seen.insert(cells[0] + "\t" + cells[3]);
      }
      EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()), keys) << context;
      EXPECT_EQ(seen.size(), keys.size()) << context << ": a case written twice";
    }
    // Planned past the last call, the fault never hits: the batch exits 0 with every case once.
    fs::remove_all(out);
    const CommandResult clean = RunWithShim("SLIDELAB_FAULT_MODE=" + mode + " SLIDELAB_FAULT_AT=" + std::to_string(calls + 1),
                                            args, (dir_ / "fault.log").string());
    EXPECT_EQ(clean.exit_code, 0) << mode << " past the last call\n" << clean.output;
    std::istringstream rows(ReadText((out / "results.csv").string()));
    std::string line;
    std::getline(rows, line);
    std::multiset<std::string> seen;
    while (std::getline(rows, line)) {
      const std::vector<std::string> cells = SplitCsvLine(line);
      ASSERT_EQ(cells.size(), columns) << mode << " past the last call: " << line;
      seen.insert(cells[0] + "\t" + cells[3]);
    }
    EXPECT_EQ(seen, std::multiset<std::string>(keys.begin(), keys.end())) << mode << " past the last call";
    EXPECT_TRUE(Temporaries(out).empty()) << mode << " past the last call";
  }
}

}  // namespace
}  // namespace slidelab
