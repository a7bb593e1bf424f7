// Lab recordings: units, rename and time offset from the sidecar, and the messages for bad recordings.
#include "core/lab/lab_recording.h"

#include <gtest/gtest.h>

#include <functional>

#include "core/base/error.h"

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

const char* kCsv =
    "# a comment line\n"
    "t,acc_table,base_acc,LVDT\n"
    "1000,0.0,0.0,1.0\n"
    "1005,0.1,0.2,1.5\n"
    "1010,-0.1,-0.2,2.0\n";

const char* kSidecar =
    "description: three rows\n"
    "synthetic: true\n"
    "time_offset: 1.0\n"
    "rename: {t: time, acc_table: table_acc, LVDT: sliding_disp}\n"
    "units: {time: ms, table_acc: g, base_acc: gal, sliding_disp: mm}\n";

TEST(LabRecording, ConvertsUnitsRenamesAndOffsetsTime) {
  const LabRecording rec = ParseLabRecording(kCsv, "r.csv", kSidecar, "r.yaml");
  ASSERT_EQ(rec.time.size(), 3u);
  // ms -> s, minus the 1 s offset; exact to rounding (1e-12 s, far below a step of 5 ms).
  EXPECT_NEAR(rec.time[0], 0.0, 1e-12);
  EXPECT_NEAR(rec.time[2], 0.010, 1e-12);
  EXPECT_NEAR(rec.dt, 0.005, 1e-12);
  EXPECT_TRUE(rec.synthetic);
  EXPECT_EQ(rec.description, "three rows");
  ASSERT_EQ(rec.channels.size(), 3u);
  EXPECT_EQ(rec.channel("table_acc").file_column, "acc_table");
  EXPECT_EQ(rec.channel("table_acc").file_unit, "g");
  EXPECT_DOUBLE_EQ(rec.channel("table_acc").values[1], 0.1 * 9.80665);
  EXPECT_DOUBLE_EQ(rec.channel("base_acc").values[1], 0.2 * 0.01);  // gal = cm/s2
  EXPECT_DOUBLE_EQ(rec.channel("sliding_disp").values[2], 2.0e-3);  // mm -> m
  EXPECT_EQ(rec.channel("sliding_disp").si_unit, "m");
}

TEST(LabRecording, WithoutSidecarChannelsAreSi) {
  const LabRecording rec = ParseLabRecording("time,table_acc,plate3_acc\n0,1,2\n0.01,1,2\n0.02,1,2\n", "r.csv", "", "");
  EXPECT_EQ(rec.channel("plate3_acc").file_unit, "m/s2");
  EXPECT_DOUBLE_EQ(rec.channel("plate3_acc").values[0], 2.0);
  EXPECT_EQ(ErrorOf([&] { rec.channel("base_acc"); }),
            "r.csv: the recording has no channel 'base_acc' (it has: time, table_acc, plate3_acc)");
}

TEST(LabRecording, BadRecordingsNameFileLineAndRule) {
  EXPECT_EQ(ErrorOf([] { ParseLabRecording("time,base_acc\n0,1\n0.1,1\n0.2,1\n", "r.csv", "", ""); }),
            "r.csv:1: the recording needs a 'table_acc' column, the motion that drives the model (got: time, base_acc)");
  EXPECT_EQ(ErrorOf([] { ParseLabRecording("table_acc,base_acc\n0,1\n0.1,1\n0.2,1\n", "r.csv", "", ""); }),
            "r.csv:1: the recording needs a 'time' column (got: table_acc, base_acc)");
  EXPECT_EQ(ErrorOf([] { ParseLabRecording("time,table_acc\n0,1\n0.1,1\n0.1,1\n", "r.csv", "", ""); }),
            "r.csv:4: time must increase: 0.1 s follows 0.1 s");
  EXPECT_EQ(ErrorOf([] { ParseLabRecording("time,table_acc\n0,1\n0.1,nan\n0.2,1\n", "r.csv", "", ""); }),
            "r.csv:3: column 'table_acc' holds 'nan' (NaN or infinite): cut or repair the row; gaps are not interpolated");
  EXPECT_EQ(ErrorOf([] { ParseLabRecording("time,table_acc\n0,1\n0.1,\n0.2,1\n", "r.csv", "", ""); }),
            "r.csv:3: column 'table_acc' is empty (a recording needs every value)");
  EXPECT_EQ(ErrorOf([] { ParseLabRecording("time,table_acc\n0,1\n0.1,1,3\n", "r.csv", "", ""); }),
            "r.csv:3: expected 2 values (one per column), found 3");
  EXPECT_EQ(ErrorOf([] { ParseLabRecording("time,table_acc\n0,1\n0.1,1\n0.3,1\n", "r.csv", "", ""); }),
            "r.csv: time is not uniformly sampled: row 2 is at 0.1 s where a uniform step of 0.15 s puts 0.15 s "
            "(resample the recording)");
  EXPECT_EQ(ErrorOf([] { ParseLabRecording("time,table_acc,temperature\n0,1,2\n", "r.csv", "", ""); }),
            "r.csv:1: column 'temperature' is not a channel a run writes (time, table_acc, base_acc, plateN_acc, "
            "sliding_disp, ...); rename it or list it under ignore: in the sidecar");
}

TEST(LabRecording, BadSidecarsNameFileLineKeyAndValue) {
  const char* csv = "time,table_acc,LVDT\n0,1,2\n0.1,1,2\n0.2,1,2\n";
  EXPECT_EQ(ErrorOf([&] { ParseLabRecording(csv, "r.csv", "rename: {LVDT: sliding_disp}\nunits: {sliding_disp: inch}\n", "r.yaml"); }),
            "r.yaml:2: units.sliding_disp: is not a known unit of this channel (one of m | mm) (got 'inch')");
  EXPECT_EQ(ErrorOf([&] { ParseLabRecording(csv, "r.csv", "rename: {LVDT: sliding_disp}\nunits: {table_acc: mm}\n", "r.yaml"); }),
            "r.yaml:2: units.table_acc: is not a known unit of this channel (one of m/s2 | g | gal) (got 'mm')");
  EXPECT_EQ(ErrorOf([&] { ParseLabRecording(csv, "r.csv", "rename: {LVDT: sliding_disp}\nunits: {base_acc: g}\n", "r.yaml"); }),
            "r.yaml:2: units.base_acc: names a channel the CSV lacks (its channels: time, table_acc, sliding_disp) "
            "(got 'base_acc')");
  EXPECT_EQ(ErrorOf([&] { ParseLabRecording(csv, "r.csv", "rename: {lvdt: sliding_disp}\n", "r.yaml"); }),
            "r.yaml:1: rename.lvdt: names a column the CSV lacks (its columns: time, table_acc, LVDT) (got 'lvdt')");
  EXPECT_EQ(ErrorOf([&] { ParseLabRecording(csv, "r.csv", "ignore: [LVDT]\nunit: {}\n", "r.yaml"); }),
            "r.yaml:2: unit: is not a sidecar key (units, rename, time_offset, ignore, description, synthetic, csv_hash) "
            "(got 'unit')");
  // An item of ignore: that is itself a list stopped the command as a failed run ("yaml-cpp: bad
  // conversion", exit 4); found by fuzz/lab_recording_fuzz.cc.
  EXPECT_EQ(ErrorOf([&] { ParseLabRecording(csv, "r.csv", "ignore: [[LVDT]]\n", "r.yaml"); }),
            "r.yaml:1: ignore: must be a list of the file's column names (got a list or mapping in it)");
  EXPECT_EQ(ErrorOf([&] { ParseLabRecording(csv, "r.csv", "ignore: [LVDT, {a: 1}]\n", "r.yaml"); }),
            "r.yaml:1: ignore: must be a list of the file's column names (got a list or mapping in it)");
  // A column left out with ignore: is not read at all.
  const LabRecording rec = ParseLabRecording(csv, "r.csv", "ignore: [LVDT]\n", "r.yaml");
  EXPECT_EQ(rec.channels.size(), 1u);
}

// synth-lab's sidecar names its CSV's hash: a CSV of another run (a stop between the two renames) or
// one edited since is refused, not read with a sidecar that does not describe it. The reference hash
// is FNV-1a 64 of the CSV's bytes computed apart from slidelab (Python, the published FNV constants).
TEST(LabRecording, ASidecarsCsvHashMustBeTheCsvs) {
  const char* csv = "time,table_acc\n0,1\n0.1,1\n0.2,1\n";
  EXPECT_EQ(ParseLabRecording(csv, "r.csv", "synthetic: true\ncsv_hash: 3a57ba04030ad84c\n", "r.yaml").time.size(), 3u);
  EXPECT_EQ(ErrorOf([&] { ParseLabRecording("time,table_acc\n0,1\n0.1,2\n0.2,1\n", "r.csv", "synthetic: true\ncsv_hash: 3a57ba04030ad84c\n", "r.yaml"); }),
            "r.yaml:2: csv_hash: is not the hash of r.csv (its bytes hash to 8c424511e26f7773): the two files are not one "
            "synth-lab recording (a run stopped between writing them, or the CSV was edited); make it again, or remove "
            "csv_hash from the sidecar to read an edited CSV (got '3a57ba04030ad84c')");
}

}  // namespace
}  // namespace slidelab
