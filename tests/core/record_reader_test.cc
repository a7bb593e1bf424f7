// Record readers on files made in each format, and their messages for bad records.
#include "core/record_reader.h"

#include <gtest/gtest.h>

#include "core/error.h"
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
    const RecordSamples record = ReadRecord(testing::SharedPath(std::string("records/") + e.file), RecordFormat::kColumn, e.dt);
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
            "r.csv: the time column is not uniform: row 2 has time 0.01 s where a uniform step of 0.0133333 s puts 0.0133333 s");
  EXPECT_EQ(ErrorOf([] { ParseCsvRecord("t,a\n0,1\n", "r.csv", 0.0); }),
            "r.csv:1: a csv record needs a header naming the columns 'time' and 'acceleration'");
  EXPECT_EQ(ErrorOf([] { ParseCsvRecord("time,acceleration\n0,1\n0.01\n", "r.csv", 0.0); }), "r.csv:3: expected 2 values, found 1");
}

}  // namespace
}  // namespace slidelab
