// A result written by result_writer reads back as the same Result, and its summary as the same
// Summary under the new or the old key names; malformed files are InputErrors that name the file,
// line and column.
#include "core/io/result_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/io/result_writer.h"
#include "core/io/scenario_loader.h"
#include "engines/api/engine_registry.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("slidelab_result_reader_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Result ShortRun() {
  // The free reference study cut to 3 s: it slides within that time, so there are events.
  const Scenario scenario = LoadScenario(SLIDELAB_SOURCE_DIR "/scenarios/botero_romo_free.yaml", ScenarioSections(),
                                         {{"excitation.duration", "3"}, {"excitation.tail", "0"},
                                          {"simulation.output_dt", "0.01"}});
  return EngineRegistry::Global().Get("coupled").Run(scenario);
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The JSON made as one written before csv_hash was (its line removed), so a CSV edited by a test
// reaches the CSV checks instead of being refused as not this JSON's.
void DropCsvHash(const std::string& json_path) {
  std::string text = ReadAll(json_path);
  const std::size_t at = text.find("  \"csv_hash\"");
  ASSERT_NE(at, std::string::npos);
  text.erase(at, text.find('\n', at) + 1 - at);
  WriteText(json_path, text);
}

TEST(ResultReader, ReadsBackWhatTheWriterWrote) {
  const Result written = ShortRun();
  const fs::path dir = TempDir("roundtrip");
  const WrittenFiles files = WriteResult(written, Summarize(written), dir.string());
  const Result read = ReadResult(files.json, ScenarioSections());
  EXPECT_EQ(read.engine, "coupled");
  EXPECT_EQ(read.scenario->name, written.scenario->name);
  EXPECT_EQ(read.scenario->body.plates.size(), written.scenario->body.plates.size());
  EXPECT_DOUBLE_EQ(read.scenario->body.base.size[0], written.scenario->body.base.size[0]);
  ASSERT_EQ(read.channels.size(), written.channels.size());
  ASSERT_EQ(read.rows(), written.rows());
  for (std::size_t c = 0; c < read.channels.size(); ++c) {
    EXPECT_EQ(read.channels[c].name, written.channels[c].name);
    EXPECT_EQ(read.channels[c].unit, written.channels[c].unit);
    for (std::size_t r = 0; r < read.rows(); r += 17) {
      // The CSV holds 10 significant digits.
      EXPECT_NEAR(read.columns[c][r], written.columns[c][r], 1e-9 * (1 + std::abs(written.columns[c][r])));
    }
  }
  ASSERT_EQ(read.events.size(), written.events.size());
  ASSERT_FALSE(read.events.empty());
  EXPECT_DOUBLE_EQ(read.events[0].time, written.events[0].time);
  EXPECT_EQ(read.events[0].kind, written.events[0].kind);
}

TEST(ResultReader, MalformedJsonNamesLineAndColumn) {
  const fs::path dir = TempDir("bad_json");
  WriteText(dir / "x.coupled.json", "{\n  \"engine\": \"coupled\",\n  \"csv\": oops\n}\n");
  try {
    ReadResult((dir / "x.coupled.json").string(), ScenarioSections());
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr("x.coupled.json:3:"));
    EXPECT_THAT(error.what(), ::testing::HasSubstr("not valid JSON"));
  }
}

// Found by fuzz_result: a number past a double's range made nlohmann throw out_of_range, which no
// reader caught (std::terminate in the fuzzer; "compare" and "render" would exit 4, not 2).
TEST(ResultReader, ANumberPastADoublesRangeIsBadInputAtItsLine) {
  const fs::path dir = TempDir("huge_number");
  WriteText(dir / "x.coupled.json", "{\n  \"engine\": \"coupled\",\n  \"energy\": 5.4e16718\n}\n");
  for (const bool summary : {true, false}) {
    try {
      if (summary) {
        ReadSummary((dir / "x.coupled.json").string());
      } else {
        ReadResult((dir / "x.coupled.json").string(), ScenarioSections());
      }
      FAIL() << "no InputError";
    } catch (const InputError& error) {
      EXPECT_THAT(error.what(), ::testing::HasSubstr("x.coupled.json:3:13: not valid JSON ("));
      EXPECT_THAT(error.what(), ::testing::HasSubstr("number overflow parsing '5.4e16718'"));
    }
  }
}

TEST(ResultReader, MissingKeyIsNamed) {
  const fs::path dir = TempDir("missing_key");
  WriteText(dir / "x.coupled.json", "{\"engine\": \"coupled\", \"scenario\": {}}\n");
  EXPECT_THAT([&] { ReadResult((dir / "x.coupled.json").string(), ScenarioSections()); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("key 'csv' is required")));
}

TEST(ResultReader, BadScenarioValueNamesTheJsonFilesLine) {
  const Result written = ShortRun();
  const fs::path dir = TempDir("bad_scenario");
  const WrittenFiles files = WriteResult(written, Summarize(written), dir.string());
  std::ifstream in(files.json);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  in.close();
  // Make the first plate's mass negative, and remember the line it is on.
  std::size_t mass_line = 0;
  for (std::size_t i = 0; i < lines.size() && !mass_line; ++i) {
    const std::string mass = "\"mass\": 4.44";
    const std::size_t at = lines[i].find(mass);
    if (at != std::string::npos) {
      lines[i].replace(at, mass.size(), "\"mass\": -4.44");
      mass_line = i + 1;
    }
  }
  ASSERT_GT(mass_line, 0u);
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  WriteText(files.json, text);
  EXPECT_THAT([&] { ReadResult(files.json, ScenarioSections()); },
              ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                  ::testing::HasSubstr(files.json + ":" + std::to_string(mass_line) + ":"),
                  ::testing::HasSubstr("body.plates.0.mass"))));
}

// fuzz_result found an event direction of 1.6e35 converted to int (undefined behaviour): a direction
// is the slip's sign, so anything but -1, 0 or 1 is bad input naming the event.
TEST(ResultReader, AnEventDirectionThatIsNotASignIsBadInput) {
  const Result written = ShortRun();
  const fs::path dir = TempDir("bad_direction");
  const WrittenFiles files = WriteResult(written, Summarize(written), dir.string());
  std::string text = ReadAll(files.json);
  const std::string direction = "\"direction\": ";
  const std::size_t at = text.find(direction);
  ASSERT_NE(at, std::string::npos);
  const std::size_t value = at + direction.size();
  text.replace(value, text.find_first_of(",\n}", value) - value, "155555555555555555555555555555555555");
  WriteText(files.json, text);
  EXPECT_THAT([&] { ReadResult(files.json, ScenarioSections()); },
              ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                  ::testing::HasSubstr("events.0.direction must be -1, 0 or 1"), ::testing::HasSubstr("1.5555"))));
}

TEST(ResultReader, BadCsvFieldNamesLineColumnAndChannel) {
  const Result written = ShortRun();
  const fs::path dir = TempDir("bad_csv");
  const WrittenFiles files = WriteResult(written, Summarize(written), dir.string());
  // Corrupt the second field of the third data row (file line 4).
  std::ifstream in(files.csv);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  in.close();
  const std::size_t comma = lines[3].find(',');
  lines[3] = lines[3].substr(0, comma + 1) + "abc" + lines[3].substr(lines[3].find(',', comma + 1));
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  WriteText(files.csv, text);
  DropCsvHash(files.json);
  EXPECT_THAT([&] { ReadResult(files.json, ScenarioSections()); },
              ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                  ::testing::HasSubstr(":4:" + std::to_string(comma + 2) + ": channel table_acc must be a finite number"),
                  ::testing::HasSubstr("'abc'"))));
}

TEST(ResultReader, ShortRowIsAnError) {
  const Result written = ShortRun();
  const fs::path dir = TempDir("short_row");
  const WrittenFiles files = WriteResult(written, Summarize(written), dir.string());
  std::ofstream(files.csv, std::ios::app) << "1,2,3\n";
  DropCsvHash(files.json);
  EXPECT_THAT([&] { ReadResult(files.json, ScenarioSections()); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("the row has 3 fields")));
}

// The pair a kill between the writer's two renames leaves: the new CSV beside the old JSON. Read as
// one result it would give the old JSON's summary with the new CSV's series; it is refused instead.
TEST(ResultReader, ACsvFromAnotherRunThanItsJsonIsRefused) {
  const Result written = ShortRun();
  const fs::path old_dir = TempDir("pair_old"), new_dir = TempDir("pair_new");
  const WrittenFiles old_files = WriteResult(written, Summarize(written), old_dir.string());
  const Scenario other = LoadScenario(SLIDELAB_SOURCE_DIR "/scenarios/botero_romo_free.yaml", ScenarioSections(),
                                      {{"excitation.duration", "3"}, {"excitation.tail", "0"},
                                       {"simulation.output_dt", "0.01"}, {"interface.friction.kinetic", "0.25"}});
  const Result rerun = EngineRegistry::Global().Get("coupled").Run(other);
  const WrittenFiles new_files = WriteResult(rerun, Summarize(rerun), new_dir.string());
  ASSERT_NE(ReadAll(old_files.csv), ReadAll(new_files.csv));
  EXPECT_NO_THROW(ReadResult(old_files.json, ScenarioSections()));  // the pair as written reads
  fs::copy_file(new_files.csv, old_files.csv, fs::copy_options::overwrite_existing);
  EXPECT_THAT([&] { ReadResult(old_files.json, ScenarioSections()); },
              ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                  ::testing::HasSubstr(old_files.csv + ": is not the CSV " + old_files.json + " was written with"),
                  ::testing::HasSubstr("the CSV's " + CsvHash(ReadAll(new_files.csv))))));
  // A JSON written before csv_hash existed is read as before, unchecked.
  DropCsvHash(old_files.json);
  EXPECT_NO_THROW(ReadResult(old_files.json, ScenarioSections()));
}

TEST(ResultReader, TheJsonCarriesTheHashOfItsCsvsBytes) {
  const Result written = ShortRun();
  const fs::path dir = TempDir("csv_hash");
  const WrittenFiles files = WriteResult(written, Summarize(written), dir.string());
  const nlohmann::json j = nlohmann::json::parse(ReadAll(files.json));
  // FNV-1a of the bytes, recomputed here from its definition (offset basis and prime of FNV-1a 64).
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char byte : ReadAll(files.csv)) hash = (hash ^ byte) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  EXPECT_EQ(j.at("csv_hash").get<std::string>(), hex);
}

// The summary keys renamed for one name per quantity (docs/outputs.md: Renamed) are written under
// both names for one release, and read under either: a JSON written before the rename reads as the
// summary of the same run, and so does one written after the old names are dropped.
// Ordered: the file written back keeps its keys' order, as the writer wrote them.
nlohmann::ordered_json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::ordered_json::parse(in);
}

void ExpectSameSummary(const Summary& read, const Summary& written) {
  // The JSON holds doubles as nlohmann writes them: shortest round-trip text, so equal bit for bit.
  EXPECT_EQ(read.permanent_sliding, written.permanent_sliding);
  EXPECT_EQ(read.ended_sticking, written.ended_sticking);
  EXPECT_EQ(read.max_abs_sliding, written.max_abs_sliding);
  EXPECT_EQ(read.sliding_peak_to_peak, written.sliding_peak_to_peak);
  EXPECT_EQ(read.slip_episodes, written.slip_episodes);
  EXPECT_EQ(read.first_slip_time, written.first_slip_time);
  EXPECT_EQ(read.table_acc_at_first_slip, written.table_acc_at_first_slip);
  EXPECT_EQ(read.rigid_yield_acc, written.rigid_yield_acc);
  EXPECT_EQ(read.peak_abs_acc, written.peak_abs_acc);
  EXPECT_EQ(read.peak_rod_stress, written.peak_rod_stress);
  EXPECT_EQ(read.energy_final, written.energy_final);
  EXPECT_EQ(read.max_abs_residual, written.max_abs_residual);
  EXPECT_EQ(read.relative_residual, written.relative_residual);
  EXPECT_EQ(read.natural_frequencies_hz, written.natural_frequencies_hz);
}

TEST(ResultSummary, RenamedKeysAreWrittenUnderBothNames) {
  const Result run = ShortRun();
  const Summary summary = Summarize(run);
  ASSERT_TRUE(summary.first_slip_time) << "the 3 s cut of the free study slides, so every key has a number";
  const fs::path dir = TempDir("renamed_both");
  const nlohmann::ordered_json j = ReadJson(WriteResult(run, summary, dir.string()).json);
  ASSERT_EQ(RenamedSummaryKeys().size(), 10u);
  for (const RenamedKey& key : RenamedSummaryKeys()) {
    ASSERT_TRUE(j.contains(key.name)) << key.name;
    ASSERT_TRUE(j.contains(key.old_name)) << key.old_name;
    EXPECT_EQ(j[key.name], j[key.old_name]) << key.name;
  }
  EXPECT_EQ(j["permanent_sliding_m"].get<double>(), summary.permanent_sliding);
  EXPECT_EQ(j["table_acc_at_first_slip_mps2"].get<double>(), *summary.table_acc_at_first_slip);
  ExpectSameSummary(ReadSummary((dir / (run.scenario->name + ".coupled.json")).string()), summary);
  fs::remove_all(dir);
}

TEST(ResultSummary, ReadsAJsonWithOnlyTheOldNamesOrOnlyTheNew) {
  const Result run = ShortRun();
  const Summary summary = Summarize(run);
  const fs::path dir = TempDir("renamed_one");
  const std::string path = WriteResult(run, summary, dir.string()).json;
  const nlohmann::ordered_json both = ReadJson(path);
  for (const bool keep_old : {true, false}) {
    nlohmann::ordered_json one = both;
    for (const RenamedKey& key : RenamedSummaryKeys()) one.erase(keep_old ? key.name : key.old_name);
    WriteText(path, one.dump(2));
    ExpectSameSummary(ReadSummary(path), summary);
    // The run itself (what render draws) reads as before.
    EXPECT_EQ(ReadResult(path, ScenarioSections()).rows(), run.rows());
  }
  // Under neither name: the message names both.
  nlohmann::ordered_json neither = both;
  neither.erase("permanent_sliding_m");
  neither.erase("permanent_sliding");
  WriteText(path, neither.dump(2));
  try {
    ReadSummary(path);
    FAIL() << "a result without its permanent sliding must not read";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr("'permanent_sliding_m' (or its old name 'permanent_sliding')"));
    EXPECT_THAT(error.what(), ::testing::HasSubstr(path));
  }
  fs::remove_all(dir);
}

// docs/outputs.md's Renamed table lists every renamed key with the release that drops it.
TEST(ResultSummary, EveryRenameIsDocumented) {
  std::ifstream in(SLIDELAB_SOURCE_DIR "/docs/outputs.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_THAT(doc, ::testing::HasSubstr("## Renamed"));
  const std::string renamed = doc.substr(doc.find("## Renamed"));
  for (const RenamedKey& key : RenamedSummaryKeys()) {
    EXPECT_THAT(renamed, ::testing::HasSubstr(std::string("| `") + key.old_name + "` | `" + key.name + "` | " +
                                              kRenamedKeysDroppedIn + " |"));
  }
}

}  // namespace
}  // namespace slidelab
