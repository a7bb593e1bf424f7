// What a batch writes cannot be torn or mixed: a second batch on one results file is refused, two
// cases that would write the same --series files are refused when the manifest is read, and a row
// glued by an earlier torn write is named instead of resumed past (docs/batch.md, DIR/results.csv).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/support/slidelab_process.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;
using testing_cli::Quoted;
using testing_cli::ReadText;
using testing_cli::RunSlidelab;
using testing_cli::TestFolder;

const std::string kRecord = SLIDELAB_SOURCE_DIR "/data/records/CapeMendocino1992_PET-000";

std::string Manifest(const fs::path& dir, const std::string& rows) {
  const fs::path path = dir / "m.csv";
  std::ofstream(path) << "id,record,dt,ky_g,polarity\n" << rows;
  return path.string();
}

TEST(BatchWriters, ASecondBatchOnTheSameResultsFileIsRefusedWhileTheFirstHoldsIt) {
  TestFolder folder("batch_writers_lock");
  const fs::path dir{std::string(folder)}, out = dir / "out";
  const std::string manifest = Manifest(dir, "a," + kRecord + ",0.02,0.1,normal\n");
  const std::string args = "batch " + Quoted(manifest) + " --out " + Quoted(out.string()) + " --no-progress";
  ASSERT_EQ(RunSlidelab(args, (dir / "first.log").string()).exit_code, 0);
  const std::string before = ReadText((out / "results.csv").string());
  // This process stands for the first batch, still running: it holds the lock the batch takes.
  const int fd = ::open((out / "results.csv").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  std::ofstream(manifest, std::ios::app) << "b," << kRecord << ",0.02,0.2,normal\n";
  const auto second = RunSlidelab(args, (dir / "second.log").string());
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find((out / "results.csv").string() + ": another slidelab batch is writing this file"),
            std::string::npos)
      << second.output;
  EXPECT_EQ(ReadText((out / "results.csv").string()), before);
  ::close(fd);  // the first batch ends: now the second may resume
  const auto third = RunSlidelab(args, (dir / "third.log").string());
  EXPECT_EQ(third.exit_code, 0) << third.output;
  EXPECT_NE(third.output.find("1 cases run"), std::string::npos) << third.output;
}

TEST(BatchWriters, CasesThatWouldWriteTheSameSeriesFilesAreRefusedBeforeAnythingRuns) {
  TestFolder folder("batch_writers_series");
  const fs::path dir{std::string(folder)}, out = dir / "out";
  // a, polarity both, writes a-inverse.newmark.*; so does the id a-inverse.
  const std::string manifest = Manifest(dir, "a," + kRecord + ",0.02,0.1,both\na-inverse," + kRecord + ",0.02,0.2,normal\n");
  const auto run = RunSlidelab("batch " + Quoted(manifest) + " --series --out " + Quoted(out.string()) + " --no-progress",
                               (dir / "log").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(manifest + ":3: column 'id': id a-inverse (polarity normal) would write the same --series "
                                       "files a-inverse.newmark.csv and .json as id a (polarity inverse) on line 2"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(out));
  // Without --series nothing collides: results.csv keys rows by id and polarity.
  const auto plain = RunSlidelab("batch " + Quoted(manifest) + " --out " + Quoted(out.string()) + " --no-progress",
                                 (dir / "log").string());
  EXPECT_EQ(plain.exit_code, 0) << plain.output;
}

TEST(BatchWriters, AGluedRowInResultsIsNamedByItsLineNotResumedPast) {
  TestFolder folder("batch_writers_glued");
  const fs::path dir{std::string(folder)}, out = dir / "out";
  const std::string manifest = Manifest(dir, "a," + kRecord + ",0.02,0.1,normal\nb," + kRecord + ",0.02,0.2,normal\n");
  const std::string args = "batch " + Quoted(manifest) + " --out " + Quoted(out.string()) + " --no-progress";
  ASSERT_EQ(RunSlidelab(args, (dir / "first.log").string()).exit_code, 0);
  // What an older slidelab left after a short write: part of a's row, then b's whole row after it.
  std::string text = ReadText((out / "results.csv").string());
  const std::size_t second_row = text.find('\n', text.find('\n') + 1) + 1;
  text.erase(second_row - 20, 20);  // a's row cut short, b's row glued to it
  std::ofstream(out / "results.csv", std::ios::binary) << text;
  const auto resume = RunSlidelab(args, (dir / "resume.log").string());
  EXPECT_EQ(resume.exit_code, 2) << resume.output;
  EXPECT_NE(resume.output.find((out / "results.csv").string() + ":2: the row has "), std::string::npos) << resume.output;
  EXPECT_NE(resume.output.find("cells, a results row has 18"), std::string::npos) << resume.output;
  EXPECT_EQ(ReadText((out / "results.csv").string()), text);  // left for the user to mend
}

}  // namespace
}  // namespace slidelab
