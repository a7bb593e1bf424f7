// Input that used to hang, exhaust memory, fail as a run (exit 4) or mislead: each is refused when
// it is read (InputError, exit 2) with the file, line, key, rule and the numbers, and a limit of
// core/model/run_limits.h is raised by the scenario's `limits:` section.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/base/error.h"
#include "core/base/text_file.h"
#include "core/io/records/record_reader.h"
#include "core/io/scenario_loader.h"
#include "core/lab/lab_recording.h"
#include "core/model/scenario_sections.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;

const char* kBlock = R"(name: block
body: {kind: rigid, base: {mass: 1.0, size: [0.1, 0.1, 0.05]}}
interface:
  condition: free
  friction: {law: coulomb, static: 0.3, kinetic: 0.3}
excitation: {kind: sine, frequency: 1.0, amplitude: 4.0, duration: 2.5}
)";

std::string ErrorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

std::string LoadError(const std::string& text, const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const auto& set : sets) overrides.push_back(ParseOverride(set));
  return ErrorOf([&] { LoadScenarioFromText(text, "s.yaml", ".", ScenarioSections(), overrides); });
}

std::string With(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// A folder of its own for files the tests write.
class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("slidelab_bounds_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  std::string LoadFileError(const std::string& scenario_text) {
    const std::string path = Write("s.yaml", scenario_text);
    return ErrorOf([&] { LoadScenario(path, ScenarioSections()); });
  }
  fs::path dir_;
};

// The sine's frequency bounds the events (four per cycle): 4294967296 Hz hung the native engines,
// 1e6 Hz wrote a 472 MB JSON, 1e308 Hz ended as a "non-finite state".
TEST(WorkBounds, AFrequencyWhoseEventsNoRunCouldHoldIsRefusedWithTheNumbers) {
  EXPECT_EQ(LoadError(With(kBlock, "frequency: 1.0", "frequency: 4294967296")),
            "s.yaml:6: excitation.frequency: gives 1.07e+10 excitation cycles over 2.5 s, up to 4.29e+10 stick/slip events "
            "(about 8.16e+03 GB of JSON); at most 1e+06 events (limits.max_events raises it) (got 4294967296)");
  EXPECT_NE(LoadError(With(kBlock, "frequency: 1.0", "frequency: 1e6")).find("excitation.frequency: gives 2.5e+06 excitation cycles"),
            std::string::npos);
  // 1e308 Hz x 2.5 s overflows: the count is infinite, not zero.
  EXPECT_NE(LoadError(With(kBlock, "frequency: 1.0", "frequency: 1e308")).find("excitation.frequency: gives inf excitation cycles"),
            std::string::npos);
  // Raised explicitly, the same scenario loads (4 events a cycle x 2.5e6 cycles = 1e7).
  EXPECT_EQ(LoadError(With(kBlock, "frequency: 1.0", "frequency: 1e6") + "limits: {max_events: 1e7}\n"), "no error");
  EXPECT_EQ(LoadError(With(kBlock, "frequency: 1.0", "frequency: 1e6"), {"limits.max_events=1e7"}), "no error");
}

// Rows: duration 1e9 or 1e308, tail 1e308 and output_dt 1e-10 ended in std::bad_alloc (exit 4).
TEST(WorkBounds, RowsBeyondTheLimitAreRefusedAtOutputDtWithTheCount) {
  EXPECT_EQ(LoadError(With(kBlock, "duration: 2.5", "duration: 1e9") + "limits: {max_events: 1e10}\n"),
            "s.yaml: simulation.output_dt (the default, 0.001 s) gives 1e+12 rows over the 1e+09 s of motion and tail (about "
            "3e+05 GB of CSV); at most 1e+07 (limits.max_rows raises it)");
  EXPECT_NE(LoadError(With(kBlock, "duration: 2.5", "duration: 1e308") + "limits: {max_events: 1e308}\n").find("gives inf rows"),
            std::string::npos);
  EXPECT_NE(LoadError(With(kBlock, "duration: 2.5", "duration: 2.5, tail: 1e308")).find("gives inf rows"), std::string::npos);
  EXPECT_EQ(LoadError(kBlock + std::string("simulation: {output_dt: 1e-10}\n")),
            "s.yaml:7: simulation.output_dt: gives 2.5e+10 rows over the 2.5 s of motion and tail (about 7.5e+03 GB of CSV); "
            "at most 1e+07 (limits.max_rows raises it) (got 1e-10)");
  EXPECT_EQ(LoadError(kBlock + std::string("simulation: {output_dt: 1e-6}\nlimits: {max_rows: 3e6}\n")), "no error");
  EXPECT_EQ(LoadError(kBlock + std::string("limits: {max_rows: 0}\n")), "s.yaml:7: limits.max_rows: must be >= 1 (got 0)");
  EXPECT_EQ(LoadError(kBlock + std::string("limits: {max_row: 5}\n")),
            "s.yaml:7: limits.max_row: is not a known key here; did you mean `max_rows`? (got 'max_row')");
}

// yaml-cpp keeps both of two equal keys and a lookup finds the first: `mass` twice ran with the first.
TEST(YamlDocument, AKeyGivenTwiceIsRefusedWithBothLines) {
  EXPECT_EQ(LoadError(With(kBlock, "  condition: free\n", "  condition: free\n  condition: fixed\n")),
            "s.yaml:5: interface.condition: is given twice in one mapping (first at line 4); give it once (got 'condition')");
  EXPECT_EQ(LoadError(With(kBlock, "base: {mass: 1.0,", "base: {mass: 1.0, mass: 2.0,")),
            "s.yaml:2: body.base.mass: is given twice in one mapping (first at line 2); give it once (got 'mass')");
}

// `? [a, b]: 1` gave "yaml-cpp: bad conversion" as a failed run (exit 4).
TEST(YamlDocument, AKeyThatIsAListIsRefusedWithItsLine) {
  EXPECT_EQ(LoadError(kBlock + std::string("? [a, b]\n: 1\n")), "s.yaml:7: <top level>: a key must be a single word (got a list)");
  EXPECT_EQ(LoadError(With(kBlock, "  condition: free\n", "  condition: free\n  ? {a: 1}\n  : 2\n")),
            "s.yaml:5: interface: a key must be a single word (got a mapping)");
}

// Non-UTF-8 text passed the loader and then broke the JSON writer (exit 4, a CSV without its JSON).
TEST(YamlDocument, TextThatIsNotUtf8IsRefusedAtItsLine) {
  EXPECT_EQ(LoadError(kBlock + std::string("description: caf\xe9 test\n")),
            "s.yaml:7: description: text must be UTF-8 (it is written to the JSON outputs) (got 'caf\\xe9 test')");
  EXPECT_EQ(LoadError(kBlock + std::string("description: caf\xc3\xa9 \xe2\x82\xac\n")), "no error");  // café €
  EXPECT_EQ(LoadError(kBlock, {"description=\xff"}), "s.yaml: --set: description: text must be UTF-8 (it is written to the JSON "
                                                     "outputs) (got '\\xff')");
}

// Deep nesting was reported as "bad file" at line 0.
TEST(YamlDocument, NestingDeeperThanTheParserAllowsIsNamed) {
  const std::string deep = "description: " + std::string(3000, '[') + std::string(3000, ']') + "\n";
  const std::string error = LoadError(kBlock + deep);
  EXPECT_EQ(error.rfind("s.yaml:7: not valid YAML: nested more than ", 0), 0u) << error;
  EXPECT_NE(error.find(" levels deep (a scenario nests 4)"), std::string::npos) << error;
}

// Found by fuzz_scenario: an alias inside its own anchor is a value that holds itself; the check
// followed it without end, copying a longer path each level (past libFuzzer's 10 s and 2 GB).
TEST(YamlDocument, AnAliasInsideItsOwnAnchorIsRefusedAtItsLine) {
  // Line 9 holds the anchor `&n`, where yaml-cpp marks the value the alias repeats.
  const std::string error = LoadError(kBlock + std::string("compare:\n  tolerances:\n    newmark: &n\n      rms_base_acc: 1.0\n      again: *n\n"));
  EXPECT_EQ(error.rfind("s.yaml:9: compare.tolerances.newmark.again.again.again.", 0), 0u) << error;
  EXPECT_NE(error.find("...: values nest at most 64 levels deep (a scenario nests 4) (got deeper: a value inside itself? "
                       "(an alias inside its own anchor))"), std::string::npos) << error;
}

// An alias repeated inside aliases is read in full by the check, each repetition of its text
// counted: a long text repeated by aliases is refused by its characters, not read each time.
TEST(YamlDocument, AliasesRepeatingALongTextAreBoundedByTheirCharacters) {
  std::string text = kBlock + std::string("x0: &a0 ") + std::string(2000, 'v') + "\n";
  for (int level = 1; level <= 4; ++level) {
    const std::string previous = "*a" + std::to_string(level - 1);
    text += "x" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 20; ++i) text += (i ? ", " : "") + previous;
    text += "]\n";
  }
  // 20^4 = 160,000 repetitions of a 2,000-character value: 3.2e8 characters, 1.6e5 values.
  EXPECT_EQ(LoadError(text), "s.yaml: holds more than 16000000 characters of keys and values (aliases inside aliases?); a "
                             "scenario has a few thousand");
}

// A name with a newline or a NUL named every output one file; 300 characters failed at the write.
TEST(Names, ANameIsAShortWordOfLettersDigitsAndUnderscoresDashesDots) {
  const std::string rule =
      "name: must be 1 to 64 letters, digits, '_', '-' or '.', not starting with '.' or '-' (it names the output files)";
  EXPECT_EQ(LoadError(With(kBlock, "name: block", "name: \"a\\nb\"")), "s.yaml:1: " + rule + " (got 'a\\x0ab')");
  EXPECT_EQ(LoadError(With(kBlock, "name: block", "name: \"a\\0b\"")), "s.yaml:1: " + rule + " (got 'a\\x00b')");
  EXPECT_EQ(LoadError(With(kBlock, "name: block", "name: " + std::string(300, 'a'))),
            "s.yaml:1: " + rule + " (got '" + std::string(80, 'a') + "...' (300 characters))");
  EXPECT_EQ(LoadError(With(kBlock, "name: block", "name: .hidden")), "s.yaml:1: " + rule + " (got '.hidden')");
  EXPECT_EQ(LoadError(With(kBlock, "name: block", "name: Block_2.v-3")), "no error");
  EXPECT_EQ(LoadError(With(kBlock, "name: block", "name: " + std::string(64, 'a'))), "no error");
}

// A rule broken by a --set list item was attributed to the file's line.
TEST(Overrides, AListItemSetOnTheCommandLineIsReportedAsSet) {
  EXPECT_EQ(LoadError(kBlock, {"body.base.size.0=-1"}), "s.yaml: --set: body.base.size.0: every side must be > 0 m (got -1)");
  EXPECT_EQ(LoadError(With(kBlock, "size: [0.1, 0.1, 0.05]", "size: [0.1,\n    -0.1, 0.05]")),
            "s.yaml:3: body.base.size.1: every side must be > 0 m (got -0.1)");
}

TEST_F(Files, AFolderWhereAFileIsExpectedIsNamed) {
  EXPECT_EQ(ErrorOf([&] { ReadTextFile(dir_.string(), "scenario"); }), dir_.string() + ": is a folder, not a scenario file");
  fs::create_directories(dir_ / "rec.txt");
  EXPECT_NE(LoadFileError(With(kBlock, "excitation: {kind: sine, frequency: 1.0, amplitude: 4.0, duration: 2.5}",
                               "excitation: {kind: record, file: rec.txt, dt: 0.01}"))
                .find("rec.txt: is a folder, not a record file"),
            std::string::npos);
}

const std::string kRecordExcitation = "excitation: {kind: sine, frequency: 1.0, amplitude: 4.0, duration: 2.5}";

// A scale of 0 ran a table that does not move.
TEST_F(Files, AScaleOfZeroIsRefused) {
  Write("rec.txt", "0.1\n0.2\n");
  EXPECT_EQ(LoadFileError(With(kBlock, kRecordExcitation, "excitation: {kind: record, file: rec.txt, dt: 0.01, scale: 0}")),
            (dir_ / "s.yaml").string() + ":6: excitation.scale: must not be 0 (the table would not move) (got 0)");
}

// 1e308 g is finite, 1e308 x 9.80665 m/s2 is not: it ended as a "non-finite state" of the run.
TEST_F(Files, AValueThatOverflowsInSiIsRefusedAtItsLine) {
  const std::string record = Write("rec.txt", "0.1\n\n1e308\n");
  const std::string error = LoadFileError(With(kBlock, kRecordExcitation, "excitation: {kind: record, file: rec.txt, dt: 0.01}"));
  EXPECT_EQ(error.rfind(record + ":3: the value 1e+308 times 9.80665 (units to m/s2) times excitation.scale 1 is beyond the "
                                 "largest number (overflow) [",
                        0),
            0u)
      << error;
}

// An AT2 NPTS of 1e18 reserved 8 EB (std::bad_alloc, exit 4); 1e30 was shown as -9223372036854775808.
TEST(RecordCounts, AnAt2NptsBeyondTheFileIsRefusedBeforeAnythingIsReserved) {
  const std::string head = "PEER\nx\nACCELERATION TIME SERIES IN UNITS OF G\n";
  EXPECT_EQ(ErrorOf([&] { ParseAt2Record(head + "NPTS= 1e18, DT= .01 SEC\n0.1 0.2\n", "r.AT2", 0.0); }),
            "r.AT2:4: the AT2 header's NPTS (1e+18) must be a whole number of values that the 8 bytes after the header can hold");
  EXPECT_EQ(ErrorOf([&] { ParseAt2Record(head + "NPTS= 1e30, DT= .01 SEC\n0.1 0.2\n", "r.AT2", 0.0); }),
            "r.AT2:4: the AT2 header's NPTS (1e+30) must be a whole number of values that the 8 bytes after the header can hold");
  EXPECT_EQ(ErrorOf([&] { ParseAt2Record(head + "NPTS= 2, DT= .01 SEC\n0.1 0.2\n", "r.AT2", 0.0); }), "no error");
}

std::string CosmosHead(const std::string& comment_count, const std::string& data_line) {
  std::string text = "Corrected accelerogram\n";
  text += "  100 Integer-header values follow on  10 lines, Format= (10I8)\n";
  for (int i = 0; i < 10; ++i) text += "       0       0       0       0       0       0       0       0       0       0\n";
  text += "   50 Real-header values follow on  10 lines, Format= (5F15.6)\n";
  for (int i = 0; i < 10; ++i) {
    for (int k = 0; k < 5; ++k) text += (i * 5 + k + 1 == 34) ? "       0.010000" : "       0.000000";
    text += "\n";
  }
  text += comment_count + " Comment line(s) follow, each starting with a \"|\":\n| a comment\n";
  return text + data_line + "\n   1.00000   2.00000\n";
}

// A comment count of 9223372036854775807 looped past the end of the file (a hang in a debug build).
TEST(RecordCounts, CosmosCountsAreBoundedByTheFile) {
  const std::string data = "     2 acceleration pts, approx    0 secs, units=cm/sec2(04), Format=(8F10.5)";
  EXPECT_EQ(ErrorOf([&] { ParseCosmosRecord(CosmosHead("9223372036854775807", data), "r.V2", 0.0); }),
            "r.V2:24: says 9223372036854775807 comment lines follow but the file ends after 3");
  EXPECT_EQ(ErrorOf([&] { ParseCosmosRecord(CosmosHead("    1", "1000000000000000" + data.substr(6)), "r.V2", 0.0); }),
            "r.V2:26: the data line says 1000000000000000 acceleration pts, more than the 21 bytes after it can hold");
  EXPECT_EQ(ErrorOf([&] { ParseCosmosRecord(CosmosHead("    1", data), "r.V2", 0.0); }), "no error");
}

std::string KnetFile(const std::string& frequency, const std::string& scale, const std::string& counts) {
  std::string text;
  const char* labels[] = {"Origin Time", "Lat.", "Long.", "Depth. (km)", "Mag.", "Station Code", "Station Lat.",
                          "Station Long.", "Station Height(m)", "Record Time", "Sampling Freq(Hz)", "Duration Time(s)",
                          "Dir.", "Scale Factor", "Max. Acc. (gal)", "Last Correction", "Memo."};
  for (const char* label : labels) {
    std::string value = "0";
    if (std::string(label) == "Sampling Freq(Hz)") value = frequency;
    if (std::string(label) == "Scale Factor") value = scale;
    text += std::string(label) + std::string(18 - std::string(label).size(), ' ') + value + "\n";
  }
  return text + counts;
}

// A K-NET scale of 1e308 gal per count overflowed into a "non-finite state".
TEST(RecordCounts, AKnetCountThatOverflowsIsRefusedAtItsLine) {
  // 1 x 1e308 is the largest finite order of magnitude; 2 x 1e308 is past it.
  EXPECT_EQ(ErrorOf([] { ParseKnetRecord(KnetFile("100Hz", "1e308(gal)/1", "1\n2 4\n"), "r.NS", 0.0); }),
            "r.NS:19: the count 2 times the Scale Factor (1e+308 gal per count, line 14) is beyond the largest number (overflow)");
}

// A tiny K-NET sampling frequency gave a step of 1e300 s: the rows are refused, naming the record.
TEST_F(Files, ATinyKnetFrequencyIsRefusedByTheRows) {
  Write("r.NS", KnetFile("1e-300Hz", "3920(gal)/6182761", "1 2 3\n"));
  const std::string error =
      LoadFileError(With(kBlock, kRecordExcitation, "excitation: {kind: record, file: r.NS, format: knet}"));
  EXPECT_NE(error.find("simulation.output_dt (the default, 0.001 s) gives 2e+303 rows over the 2e+300 s of motion and tail (about 6e+296 GB of CSV), the record's 3 samples of dt 1e+300 s"), std::string::npos) << error;
}

// A csv record's cell "1.0.0" was read as two samples.
TEST(RecordCounts, ACsvCellHoldsOneNumberReadWhole) {
  EXPECT_EQ(ErrorOf([] { ParseCsvRecord("time,acceleration\n0,0.1\n0.01,1.0.0\n", "r.csv", 0.0); }),
            "r.csv:3: column 2 must hold one number, read whole (got '1.0.0')");
  EXPECT_EQ(ErrorOf([] { ParseCsvRecord("time,acceleration\n0,0.1\n0.01,1-2\n", "r.csv", 0.0); }),
            "r.csv:3: column 2 must hold one number, read whole (got '1-2')");
  const RecordSamples record = ParseCsvRecord("time,acceleration,\n0, 0.1,\n0.01,\"-0.2\"\n", "r.csv", 0.0);
  EXPECT_EQ(record.values, (std::vector<double>{0.1, -0.2}));
}

// Lab recordings (core/lab) read the same way: a 1e308 g value ended as a "non-finite state", a
// huge time_offset was reported as "time must increase", a spreadsheet's byte order mark as an
// unknown column.
TEST(LabRecordingBounds, AValueThatOverflowsInSiIsRefusedAtItsLine) {
  EXPECT_EQ(ErrorOf([] { ParseLabRecording("time,table_acc\n0,0\n0.01,1e308\n0.02,0\n", "r.csv", "units: {table_acc: g}\n", "r.yaml"); }),
            "r.csv:3: column 'table_acc': '1e308' g is beyond the largest number in m/s2 (overflow)");
}

TEST(LabRecordingBounds, AnOffsetThatRoundsTheTimesTogetherIsNamedAsTheOffset) {
  EXPECT_EQ(ErrorOf([] { ParseLabRecording("time,table_acc\n0,0\n0.01,0\n0.02,0\n", "r.csv", "time_offset: 1e300\n", "r.yaml"); }),
            "r.yaml:1: time_offset: time_offset 1e+300 s is so large that the times 0 s and 0.01 s become equal once it is "
            "subtracted (double precision); give an offset near the times (got " + std::to_string(1e300) + ")");
}

TEST(LabRecordingBounds, AByteOrderMarkBeforeTheHeaderIsNotPartOfTheFirstColumn) {
  const LabRecording recording = ParseLabRecording("\xEF\xBB\xBFtime,table_acc\n0,0\n0.01,1\n0.02,0\n", "r.csv", "", "");
  EXPECT_EQ(recording.time.size(), 3u);
  EXPECT_EQ(recording.channel("table_acc").values[1], 1.0);
}

TEST(LabRecordingBounds, TheSidecarIsCheckedAsAScenarioIs) {
  EXPECT_EQ(ErrorOf([] { ParseLabRecording("time,table_acc\n0,0\n0.01,1\n0.02,0\n", "r.csv", "time_offset: 1\ntime_offset: 2\n",
                                           "r.yaml"); }),
            "r.yaml:2: time_offset: is given twice in one mapping (first at line 1); give it once (got 'time_offset')");
}

}  // namespace
}  // namespace slidelab
