// An AtomicFile shows its content under the real name only once committed, and leaves nothing when
// abandoned; the same for a file another process wrote.
#include "core/base/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/error.h"
#include "core/base/text_file.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("slidelab_atomic_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFileTest, CommittedContentAppearsUnderItsNameAndNothingElseIsLeft) {
  const std::string path = (dir_ / "sub" / "out.txt").string();
  WriteFileAtomically(path, "one\ntwo\n");
  EXPECT_EQ(ReadTextFile(path, "test"), "one\ntwo\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "sub"), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, AnAbandonedFileLeavesTheOldContentAndNoTemporary) {
  const std::string path = (dir_ / "out.txt").string();
  WriteFileAtomically(path, "old");
  {
    AtomicFile file(path);
    std::fputs("new, half written", file.Open());
  }
  EXPECT_EQ(ReadTextFile(path, "test"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, AFileAnotherWriterPutAtTheTemporaryIsCommittedToo) {
  const std::string path = (dir_ / "plot.png").string();
  AtomicFile file(path);
  std::ofstream(file.temporary()) << "drawn by someone else";
  file.Commit();
  EXPECT_EQ(ReadTextFile(path, "test"), "drawn by someone else");
  EXPECT_FALSE(fs::exists(file.temporary()));
}

// A pid that certainly belonged to a process that is gone: a child that has exited and been reaped.
pid_t DeadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST_F(AtomicFileTest, TheFirstWriteIntoAFolderRemovesTemporariesOfProcessesThatAreGone) {
  fs::create_directories(dir_);
  const std::string dead = (dir_ / ("a.csv.tmp-" + std::to_string(DeadPid()))).string();
  const std::string live = (dir_ / ("b.csv.tmp-" + std::to_string(::getppid()))).string();  // our parent runs
  const std::string other = (dir_ / "notes.tmp-draft").string();                            // not a pid
  for (const auto& path : {dead, live, other}) std::ofstream(path) << "left";
  WriteFileAtomically((dir_ / "c.csv").string(), "new");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_EQ(ReadTextFile((dir_ / "c.csv").string(), "test"), "new");
}

TEST_F(AtomicFileTest, ARenameThatFailsNamesTheFileAndTheOsReasonAndLeavesNoTemporary) {
  // A folder stands where the file goes: rename(2) refuses with EISDIR.
  const fs::path target = dir_ / "out.csv";
  fs::create_directories(target / "inside");
  AtomicFile file(target.string());
  file.Write("content");
  try {
    file.Commit();
    FAIL() << "no error";
  } catch (const OutputError& error) {
    EXPECT_EQ(std::string(error.what()), target.string() + ": cannot be renamed into place: " + std::strerror(EISDIR) +
                                             " (" + file.temporary() + ")");
  }
  EXPECT_FALSE(fs::exists(file.temporary()));
  EXPECT_TRUE(fs::is_directory(target / "inside"));
}

TEST_F(AtomicFileTest, ReadingAMissingFileNamesItAndWhatItIs) {
  try {
    ReadTextFile((dir_ / "none.yaml").string(), "scenario");
    FAIL() << "no error";
  } catch (const std::exception& error) {
    EXPECT_EQ(std::string(error.what()), (dir_ / "none.yaml").string() + ": scenario file cannot be opened (missing or unreadable)");
  }
}

}  // namespace
}  // namespace slidelab
