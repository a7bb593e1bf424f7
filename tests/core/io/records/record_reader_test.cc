// Record readers on files made in each format, and their messages for bad records.
#include "core/io/records/record_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "core/base/error.h"
#include "core/io/scenario_loader.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

std::string ErrorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(ColumnRecord, ReadsTheSharedRecordsAsIndexCsvDescribes) {
  struct Expected { const char* file; double dt; std::size_t npts; double pga_g; };
  for (const Expected& e : {Expected{"CapeMendocino1992_PET-000", 0.02, 1800, 0.59},
                            Expected{"LomaPrieta1989_LGP-000", 0.005, 4981, 0.966},
                            Expected{"Northridge1994_RRS-228", 0.01, 1991, 0.825}}) {
    const RecordSamples record = ReadRecord(testing::RecordPath(e.file), RecordFormat::kColumn, e.dt);
    EXPECT_EQ(record.values.size(), e.npts) << e.file;
    double peak = 0.0;
    for (double v : record.values) peak = std::max(peak, std::abs(v));
    // index.csv rounds the PGA to three decimals.
    EXPECT_NEAR(peak, e.pga_g, 0.0015) << e.file;
  }
}

TEST(ColumnRecord, NeedsADtAndNumbers) {
  EXPECT_EQ(ErrorOf([] { ParseColumnRecord("0.1\n0.2\n", "r.txt", 0.0); }),
            "r.txt: a column record needs excitation.dt > 0 (the file has no time step)");
  EXPECT_EQ(ErrorOf([] { ParseColumnRecord("0.1\n0.2\nabc\n", "r.txt", 0.01); }), "r.txt:3: not a number: 'abc'");
  EXPECT_EQ(ErrorOf([] { ParseColumnRecord("\n  \n", "r.txt", 0.01); }), "r.txt: the record holds no acceleration values");
  EXPECT_EQ(ErrorOf([] { ParseColumnRecord("0.1\nnan\n", "r.txt", 0.01); }), "r.txt:2: not a finite number: 'nan'");
  EXPECT_EQ(ParseColumnRecord("0\n0\n1E-3\n", "r.txt", 0.01).values.size(), 3u);  // exact zeros are data
}

// Each of these once read as two samples (the scanner split them), shifting the rest of the record.
TEST(ColumnRecord, RefusesALineThatIsNotOneWholeNumber) {
  for (const char* line : {"0.0123 0.0456", "1.0.0", "1-2", "0.5+0.5", "1,5", "0.1;"}) {
    const std::string text = std::string("0.1\n0.2\n") + line + "\n0.3\n";
    EXPECT_EQ(ErrorOf([&] { ParseColumnRecord(text, "r.txt", 0.01); }),
              std::string("r.txt:3: a column record holds one number per line, read whole (got '") + line +
                  "'); time and acceleration in two columns are format: time-series");
  }
  // Blanks around the number, CRLF line ends, blank lines and a leading '+' are not a second value.
  const RecordSamples record = ParseColumnRecord("  0.1 \r\n\n\t-2E-3\t\n+0.5\n", "r.txt", 0.01);
  EXPECT_EQ(record.values, (std::vector<double>{0.1, -2e-3, 0.5}));
}

TEST(TimeSeriesRecord, TakesDtFromTheTimeColumn) {
  const RecordSamples record =
      ParseTimeSeriesRecord("# time acceleration\n0.000 0.1\n0.005, -0.2\r\n\n0.010\t0.3\n0.015 0\n", "r.txt", 0.0);
  // (0.015 - 0) / 3 in double: one rounding of each.
  EXPECT_NEAR(record.dt, 0.005, 1e-15);
  EXPECT_EQ(record.values, (std::vector<double>{0.1, -0.2, 0.3, 0.0}));
  EXPECT_NO_THROW(ParseTimeSeriesRecord("0 1\n0.01 2\n0.02 3\n", "r.txt", 0.01));
  // The same file through ReadRecord by its format.
  const std::string path = ::testing::TempDir() + "/time_series_record_test.txt";
  std::ofstream(path) << "0 1\n0.01 2\n0.02 3\n";
  EXPECT_EQ(ReadRecord(path, RecordFormat::kTimeSeries, 0.0).values.size(), 3u);
  std::remove(path.c_str());
}

TEST(TimeSeriesRecord, RefusesOtherShapesAnUnevenStepAndADisagreeingDt) {
  EXPECT_EQ(ErrorOf([] { ParseTimeSeriesRecord("0 1\n0.01\n", "r.txt", 0.0); }),
            "r.txt:2: a time-series record holds two numbers per line, time (s) and acceleration, read whole (got '0.01')");
  EXPECT_EQ(ErrorOf([] { ParseTimeSeriesRecord("0 1 2\n", "r.txt", 0.0); }),
            "r.txt:1: a time-series record holds two numbers per line, time (s) and acceleration, read whole (got '0 1 2')");
  EXPECT_EQ(ErrorOf([] { ParseTimeSeriesRecord("0 1\n0.01 1.0.0\n", "r.txt", 0.0); }),
            "r.txt:2: a time-series record holds two numbers per line, time (s) and acceleration, read whole (got '0.01 1.0.0')");
  EXPECT_EQ(ErrorOf([] { ParseTimeSeriesRecord("0 1\n", "r.txt", 0.0); }),
            "r.txt:1: the time column needs at least two rows to give its time step");
  // 0.0133 where a uniform 0.01 s step puts 0.01: 33 % of a step, far over the 1 % allowed.
  EXPECT_EQ(ErrorOf([] { ParseTimeSeriesRecord("0 1\n0.01 1\n0.03 1\n0.04 1\n", "r.txt", 0.0); }),
            "r.txt:2: the time column is not uniform within 1 % of a step: time 0.01 s where a uniform step of 0.0133333 s puts "
            "0.0133333 s");
  EXPECT_EQ(ErrorOf([] { ParseTimeSeriesRecord("0 1\n0.01 1\n0.02 1\n", "r.txt", 0.02); }),
            "r.txt: excitation.dt (0.02) disagrees with the time column's step (0.01); leave dt out or make them equal");
  EXPECT_EQ(ErrorOf([] { ParseTimeSeriesRecord("0.02 1\n0.01 1\n0 1\n", "r.txt", 0.0); }), "r.txt:3: the time column must increase");
}

// The column reader takes the text in one pass; what it keeps of each value's line (runs of lines
// between blank ones) must name the same line a line-by-line count does.
TEST(ColumnRecord, NamesEachValuesLineAcrossBlankAndCrlfLines) {
  const RecordSamples record = ParseColumnRecord("  0.1 \r\n\n\t-2E-3\t\n+0.5\n\n \r\n\n7\n8", "r.txt", 0.01);
  EXPECT_EQ(record.values, (std::vector<double>{0.1, -2e-3, 0.5, 7.0, 8.0}));
  const std::size_t lines[] = {1, 3, 4, 8, 9};
  for (std::size_t i = 0; i < record.values.size(); ++i) EXPECT_EQ(record.LineOf(i), lines[i]) << i;
  EXPECT_EQ(record.LineOf(5), 0u);  // no such value
}

// Every value of a generated record (printed as SLAMMER's and the bench's files are, and with
// other spellings) is the double strtod reads from its line: both round correctly, so any
// difference is a reader's fault.
TEST(ColumnRecord, ReadsEveryValueAsStrtodDoes) {
  std::string text;
  std::vector<std::string> printed;
  char buffer[40];
  for (int i = 0; i < 5000; ++i) {
    const double value = std::sin(0.37 * i) * std::pow(10.0, (i % 13) - 6);
    const char* format = i % 4 == 0 ? "%.6E" : i % 4 == 1 ? "%.9f" : i % 4 == 2 ? "%.17g" : "%g";
    std::snprintf(buffer, sizeof buffer, format, value);
    printed.push_back(buffer);
    text += (i % 7 == 0 ? "  " : "") + printed.back() + (i % 5 == 0 ? "\r\n" : "\n");
  }
  const RecordSamples record = ParseColumnRecord(text, "r.txt", 0.01);
  ASSERT_EQ(record.values.size(), printed.size());
  for (std::size_t i = 0; i < printed.size(); ++i) {
    EXPECT_EQ(record.values[i], std::strtod(printed[i].c_str(), nullptr)) << printed[i];
    EXPECT_EQ(record.LineOf(i), i + 1);
  }
}

// One thread reads its records into one buffer: a short file after a long one must give only its
// own values (not the long one's tail), and an empty one none.
TEST(ColumnRecord, FilesReadOneAfterTheOtherKeepTheirOwnBytes) {
  const std::string dir = ::testing::TempDir();
  const std::string long_path = dir + "/column_long.txt", short_path = dir + "/column_short.txt",
                    empty_path = dir + "/column_empty.txt";
  {
    std::ofstream long_file(long_path, std::ios::binary);
    for (int i = 0; i < 100000; ++i) long_file << "0.25\n";
    std::ofstream(short_path, std::ios::binary) << "1.5\n-2";
    std::ofstream(empty_path, std::ios::binary) << "";
  }
  EXPECT_EQ(ReadRecord(long_path, RecordFormat::kColumn, 0.01).values.size(), 100000u);
  EXPECT_EQ(ReadRecord(short_path, RecordFormat::kColumn, 0.01).values, (std::vector<double>{1.5, -2.0}));
  EXPECT_EQ(ErrorOf([&] { ReadRecord(empty_path, RecordFormat::kColumn, 0.01); }),
            empty_path + ": the record holds no acceleration values");
  EXPECT_EQ(ReadRecord(long_path, RecordFormat::kColumn, 0.01).values.back(), 0.25);
}

TEST(ColumnRecord, AMissingFileIsNamed) {
  EXPECT_EQ(ErrorOf([] { ReadRecord("/nonexistent/rec.txt", RecordFormat::kColumn, 0.01); }),
            "/nonexistent/rec.txt: record file cannot be opened (missing or unreadable)");
}

const char* kAt2 =
    "PEER NGA STRONG MOTION DATABASE RECORD\r\n"
    "Test event, test station, 000\r\n"
    "ACCELERATION TIME SERIES IN UNITS OF G\r\n"
    "NPTS=    5, DT=   .0050 SEC\r\n"
    "  .1000000E-01 -.2000000E-01\r\n"
    "  .3000000E-01-0.4000000E-01  0.5E-01\r\n";

TEST(At2Record, ReadsHeaderCrlfAndNumbersThatRunTogether) {
  const RecordSamples record = ParseAt2Record(kAt2, "r.at2", 0.0);
  EXPECT_DOUBLE_EQ(record.dt, 0.005);
  ASSERT_EQ(record.values.size(), 5u);
  EXPECT_DOUBLE_EQ(record.values[2], 0.03);
  EXPECT_DOUBLE_EQ(record.values[3], -0.04);
  EXPECT_DOUBLE_EQ(record.values[4], 0.05);
}

TEST(At2Record, ReadsTheOlderHeaderOfTwoNumbers) {
  const RecordSamples record = ParseAt2Record("a\nb\nc\n   3   0.0100   NPTS, DT\n1 2 3\n", "r.at2", 0.0);
  EXPECT_DOUBLE_EQ(record.dt, 0.01);
  EXPECT_EQ(record.values.size(), 3u);
}

TEST(At2Record, RejectsAnNptsMismatchAndAConflictingDt) {
  std::string wrong = kAt2;
  wrong.replace(wrong.find("NPTS=    5"), 10, "NPTS=    6");
  EXPECT_EQ(ErrorOf([&] { ParseAt2Record(wrong, "r.at2", 0.0); }), "r.at2:4: the AT2 header says NPTS = 6 but the file holds 5 values");
  EXPECT_EQ(ErrorOf([] { ParseAt2Record(kAt2, "r.at2", 0.01); }),
            "r.at2:4: excitation.dt (0.01) disagrees with the AT2 header's DT (0.005); the header wins, so leave dt out or make them equal");
  EXPECT_NO_THROW(ParseAt2Record(kAt2, "r.at2", 0.005));
}

TEST(CsvRecord, TakesTimeAndAccelerationByName) {
  const RecordSamples record = ParseCsvRecord("acceleration,time,other\n0.1,0.0,9\n0.2,0.01,9\n-0.1,0.02,9\n", "r.csv", 0.0);
  EXPECT_NEAR(record.dt, 0.01, 1e-15);
  EXPECT_EQ(record.values, (std::vector<double>{0.1, 0.2, -0.1}));
}

TEST(CsvRecord, RejectsANonUniformTimeColumnAndAMissingColumn) {
  EXPECT_EQ(ErrorOf([] { ParseCsvRecord("time,acceleration\n0,1\n0.01,1\n0.03,1\n0.04,1\n", "r.csv", 0.0); }),
            "r.csv:3: the csv time column is not uniform within 1 % of a step: time 0.01 s where a uniform step of 0.0133333 s "
            "puts 0.0133333 s");
  EXPECT_EQ(ErrorOf([] { ParseCsvRecord("t,a\n0,1\n", "r.csv", 0.0); }),
            "r.csv:1: a csv record needs a header naming the columns 'time' and 'acceleration'");
  EXPECT_EQ(ErrorOf([] { ParseCsvRecord("time,acceleration\n0,1\n0.01\n", "r.csv", 0.0); }), "r.csv:3: expected 2 values, found 1");
}

// A K-NET file as NIED writes it: 17 header lines, then counts eight to a line.
std::string KnetFile(const std::string& frequency, const std::string& scale, const std::string& counts) {
  return "Origin Time       2006/01/18 23:25:00\n"
         "Lat.              37.798\n"
         "Lon.              142.200\n"
         "Depth. (km)       36\n"
         "Mag.              5.7\n"
         "Station Code      MYG002\n"
         "Station Lat.      38.7262\n"
         "Station Lon.      141.5109\n"
         "Station Height(m) 79\n"
         "Record Time       2006/01/18 23:25:46\n"
         "Sampling Freq(Hz) " + frequency + "\n"
         "Duration Time(s)  108\n"
         "Dir.              N-S\n"
         "Scale Factor      " + scale + "\n"
         "Max. Acc. (gal)   48.060\n"
         "Last Correction   2006/01/18 23:25:31\n"
         "Memo.\n" + counts;
}

TEST(KnetRecord, ScalesCountsToGalAndRemovesTheMean) {
  const std::string text = KnetFile("100Hz", "7845(gal)/8223790", "    8009     9006     7998     8001\n    8009     8007\n");
  const RecordSamples record = ParseKnetRecord(text, "r.NS", 0.0);
  EXPECT_DOUBLE_EQ(record.dt, 0.01);
  ASSERT_TRUE(record.units.has_value());
  EXPECT_EQ(*record.units, RecordUnits::kGal);
  ASSERT_EQ(record.values.size(), 6u);
  const double scale = 7845.0 / 8223790.0;  // gal per count
  const double mean_count = (8009.0 + 9006 + 7998 + 8001 + 8009 + 8007) / 6.0;
  // Rounding only: two products and a mean of numbers near 8 gal, so 1e-12 gal is ample.
  EXPECT_NEAR(record.values[0], (8009.0 - mean_count) * scale, 1e-12);
  EXPECT_NEAR(record.values[1], (9006.0 - mean_count) * scale, 1e-12);
  double sum = 0.0;
  for (double v : record.values) sum += v;
  EXPECT_NEAR(sum, 0.0, 1e-12);
}

TEST(KnetRecord, CrlfLineEndsAndAKiKnetScale) {
  std::string text = KnetFile("200Hz", "3920(gal)/6182761", "1 -1\n3 -3\n");
  for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 2)) text.insert(at, "\r");
  const RecordSamples record = ParseKnetRecord(text, "r.EW2", 0.005);
  EXPECT_DOUBLE_EQ(record.dt, 0.005);
  EXPECT_NEAR(record.values[2], 3.0 * 3920.0 / 6182761.0, 1e-15);
}

TEST(KnetRecord, NamesTheBadHeaderLineAndTheBadCount) {
  EXPECT_EQ(ErrorOf([] { ParseKnetRecord(KnetFile("fast", "7845(gal)/8223790", "1\n"), "r.NS", 0.0); }),
            "r.NS:11: Sampling Freq(Hz) must be a number > 0 such as '100Hz' (got 'fast')");
  EXPECT_EQ(ErrorOf([] { ParseKnetRecord(KnetFile("100Hz", "7845/8223790", "1\n"), "r.NS", 0.0); }),
            "r.NS:14: Scale Factor must read like '7845(gal)/8223790' (got '7845/8223790')");
  EXPECT_EQ(ErrorOf([] { ParseKnetRecord(KnetFile("100Hz", "7845(gal)/8223790", "1 2\n3 x4\n"), "r.NS", 0.0); }),
            "r.NS:19: not a number: 'x4'");
  EXPECT_EQ(ErrorOf([] { ParseKnetRecord(KnetFile("100Hz", "7845(gal)/8223790", "1\n"), "r.NS", 0.02); }),
            "r.NS:11: excitation.dt (0.02) disagrees with the header's sampling frequency (100 Hz, dt 0.01 s); leave dt out or make them equal");
  EXPECT_EQ(ErrorOf([] { ParseKnetRecord("Origin Time 2006\n", "r.NS", 0.0); }),
            "r.NS:2: a K-NET file needs 17 header lines (Origin Time ... Memo.) before the counts");
}

// A COSMOS V2 file: text header, integer and real headers, comments, then the acceleration block
// in fixed-width fields, followed by the velocity block the reader must leave alone.
std::string CosmosFile(const std::string& data_line, const std::string& data, double dt) {
  std::string reals;
  for (int i = 1; i <= 100; ++i) {
    char field[16];
    std::snprintf(field, sizeof field, "%15.6f", i == 34 ? dt : -999.0);
    reals += field;
    if (i % 5 == 0) reals += "\n";
  }
  std::string ints;
  for (int i = 1; i <= 100; ++i) {
    ints += "    -999";
    if (i % 10 == 0) ints += "\n";
  }
  return "Corrected acceleration  (Format v01.20 with 13 text lines) Src: test\n" + std::string(12, '\n') +
         " 100 Integer-header values follow on  10 lines, Format= (10I8)\n" + ints +
         " 100 Real-header values follow on  20 lines, Format= (5F15.6)\n" + reals +
         "   2 Comment line(s) follow, each starting with a \"|\":\n| 1 acceleration pts is no data line\n| two\n" +
         data_line + "\n" + data +
         "End-of-data for Chan  1 acceleration\n"
         "     5 velocity     pts, approx    0 secs, units=cm/sec (03), Format=(8F10.5)\n"
         "   9.00000   9.00000   9.00000   9.00000   9.00000\n";
}

TEST(CosmosRecord, ReadsTheAccelerationBlockInFixedWidthFields) {
  // The fourth and fifth fields fill their ten characters and touch.
  const std::string text = CosmosFile("     5 acceleration pts, approx    0 secs, units=cm/sec2(04), Format=(3F10.5)",
                                      "   1.00000  -2.50000   0.12500\n-123.45678-234.56789\n", 0.005);
  const RecordSamples record = ParseCosmosRecord(text, "r.V2", 0.0);
  EXPECT_DOUBLE_EQ(record.dt, 0.005);
  ASSERT_TRUE(record.units.has_value());
  EXPECT_EQ(*record.units, RecordUnits::kGal);
  EXPECT_EQ(record.values, (std::vector<double>{1.0, -2.5, 0.125, -123.45678, -234.56789}));
}

TEST(CosmosRecord, NamesAShortBlockABadFieldAndAConflictingDt) {
  const std::string line = "     5 acceleration pts, approx    0 secs, units=cm/sec2(04), Format=(8F10.5)";
  // 13 text lines + 1 + 10 + 1 + 20 + 3 = 48 lines before the data line, which is line 49.
  EXPECT_EQ(ErrorOf([&] { ParseCosmosRecord(CosmosFile(line, "   1.00000   2.0000x\n", 0.01), "r.V2", 0.0); }),
            "r.V2:50: a 10-character field must hold one finite number (got '2.0000x')");
  EXPECT_EQ(ErrorOf([&] { ParseCosmosRecord(CosmosFile(line, "   1.00000\n", 0.01), "r.V2", 0.02); }),
            "r.V2:25: excitation.dt (0.02) disagrees with the COSMOS header's sampling interval (0.01); leave dt out or make them equal");
  EXPECT_EQ(ErrorOf([&] { ParseCosmosRecord(CosmosFile(line, "", -999.0), "r.V2", 0.0); }),
            "r.V2:25: real-header entry 34 (sampling interval, s) must be > 0 (got -999.000000)");
  EXPECT_EQ(ErrorOf([&] { ParseCosmosRecord(CosmosFile(
                "     5 acceleration pts, approx    0 secs, units=furlongs, Format=(8F10.5)", "", 0.01), "r.V2", 0.0); }),
            "r.V2:49: the data line's units must be cm/sec2, m/sec2 or g (got '     5 acceleration pts, approx    0 secs, units=furlongs, Format=(8F10.5)')");
  EXPECT_EQ(ErrorOf([] { ParseCosmosRecord("just text\n", "r.V2", 0.0); }),
            "r.V2: no 'acceleration pts' data line: not a COSMOS V2 acceleration file");
}

TEST(RecordFormats, KnetAndCosmosThroughTheScenarioLoaderInSi) {
  const std::string dir = ::testing::TempDir();
  const std::string knet = dir + "/loader_test.NS";
  {
    std::ofstream out(knet);
    out << KnetFile("100Hz", "100(gal)/100", "10 -10\n");
  }
  const std::string scenario =
      "name: k\nbody: {kind: rigid, base: {mass: 1, size: [0.1, 0.1, 0.1]}}\n"
      "interface: {condition: free, friction: {static: 0.2}}\n"
      "excitation: {kind: record, file: " + knet + ", format: knet}\n";
  const Scenario loaded = LoadScenarioFromText(scenario, "k.yaml", dir, ScenarioSections());
  ASSERT_EQ(loaded.excitation.record()->acceleration.size(), 2u);
  EXPECT_EQ(loaded.excitation.record()->units, RecordUnits::kGal);
  EXPECT_NEAR(loaded.excitation.record()->acceleration[0], 0.10, 1e-15);  // 10 gal = 0.1 m/s^2
  const std::string conflicting =
      "name: k\nbody: {kind: rigid, base: {mass: 1, size: [0.1, 0.1, 0.1]}}\n"
      "interface: {condition: free, friction: {static: 0.2}}\n"
      "excitation: {kind: record, file: " + knet + ", format: knet, units: g}\n";
  const std::string message = ErrorOf([&] { LoadScenarioFromText(conflicting, "k.yaml", dir, ScenarioSections()); });
  EXPECT_NE(message.find("units"), std::string::npos) << message;
  EXPECT_NE(message.find("disagrees with the units the record file states"), std::string::npos) << message;
}

}  // namespace
}  // namespace slidelab
