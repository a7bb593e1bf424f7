// The progress lines of run, compare, validate and render as a user sees them: one line per engine
// when stderr is a terminal (a pseudo-terminal here), nothing when it is redirected or with
// --no-progress (docs/outputs.md: Progress).
#include <gtest/gtest.h>
#include <pty.h>
#include <termios.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <string>

#include "tests/support/run_command.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;

struct TerminalRun {
  int exit_code = -1;
  std::string terminal;  // what reached the terminal: stderr only (stdout goes to /dev/null)
};

// Runs `slidelab ARGS` with its stderr on a new pseudo-terminal, reading what it draws there.
TerminalRun RunOnTerminal(const std::string& args) {
  TerminalRun run;
  int master = -1, slave = -1;
  if (::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) return run;
  // Bytes as written: without output processing a "\n" stays one (no "\r\n"), so a redraw's "\r"
  // tells apart from a line's end.
  termios mode{};
  ::tcgetattr(slave, &mode);
  mode.c_oflag &= ~static_cast<tcflag_t>(OPOST);
  ::tcsetattr(slave, TCSANOW, &mode);
  const std::string command = std::string("exec '") + SLIDELAB_BINARY + "' " + args + " >/dev/null";
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(master);
    ::dup2(slave, STDERR_FILENO);
    ::close(slave);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(slave);
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(master, buffer, sizeof buffer);
    if (n > 0) run.terminal.append(buffer, static_cast<std::size_t>(n));
    else if (n < 0 && errno == EINTR) continue;
    else break;  // EIO once the child's side is closed
  }
  ::close(master);
  int status = 0;
  ::waitpid(child, &status, 0);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

class Progress : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("slidelab_progress_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Study(const std::string& which) const { return testing::SourcePath("scenarios/botero_romo_" + which + ".yaml"); }
  std::string Out() const { return "'" + (dir_ / "out").string() + "'"; }
  // The final line of an engine's bar: the whole of the scenario's time, in ms.
  static std::string FinalCount(const std::string& which, const std::vector<Override>& overrides = {}) {
    const long ms = std::lround(1e3 * testing::ReferenceStudy(which, overrides).excitation.end_time());
    return "] " + std::to_string(ms) + "/" + std::to_string(ms) + "  ";
  }
  fs::path dir_;
};

// A line of `label`'s bar that ends the way it must at the end of the run.
bool HasFinalLine(const std::string& terminal, const std::string& label, const std::string& count) {
  for (std::size_t at = terminal.find(label + " ["); at != std::string::npos; at = terminal.find(label + " [", at + 1)) {
    const std::size_t end = terminal.find_first_of("\r\n", at);
    const std::string line = terminal.substr(at, end - at);
    if (line.find(count) != std::string::npos && end != std::string::npos && terminal[end] != '\r') return true;
  }
  return false;
}

TEST_F(Progress, RunDrawsOneLinePerEngineOnATerminal) {
  const auto run = RunOnTerminal("run " + Study("free") + " --engines newmark,coupled --out " + Out());
  ASSERT_EQ(run.exit_code, 0) << run.terminal;
  const std::string count = FinalCount("free");
  EXPECT_TRUE(HasFinalLine(run.terminal, "botero_romo_free newmark", count)) << run.terminal;
  EXPECT_TRUE(HasFinalLine(run.terminal, "botero_romo_free coupled", count)) << run.terminal;
  EXPECT_NE(run.terminal.find(" ms/s  ETA "), std::string::npos) << run.terminal;
}

TEST_F(Progress, NoProgressDrawsNothingOnATerminal) {
  const auto run = RunOnTerminal("run " + Study("free") + " --engines newmark,coupled --no-progress --out " + Out());
  ASSERT_EQ(run.exit_code, 0) << run.terminal;
  EXPECT_NE(run.terminal.find("wrote "), std::string::npos) << "stderr did reach the terminal: " << run.terminal;
  EXPECT_EQ(run.terminal.find(" ms/s"), std::string::npos) << run.terminal;
  EXPECT_EQ(run.terminal.find('\r' + std::string("botero")), std::string::npos) << run.terminal;
  EXPECT_EQ(run.terminal.find("botero_romo_free newmark ["), std::string::npos) << run.terminal;
}

TEST_F(Progress, RedirectedStderrGetsNoProgress) {
  // stderr into a file (RunSlidelab: 2>&1 into a pipe): no bar, no carriage return.
  const auto run = testing::RunSlidelab("run " + Study("free") + " --engines newmark,coupled --out " + Out());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("wrote "), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find('\r'), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find(" ms/s"), std::string::npos) << run.output;
}

TEST_F(Progress, CompareAndValidateDrawALinePerEngineAndTakeNoProgress) {
  const std::string compare = "compare " + Study("free") + " --engines coupled,newmark --no-plots --out " + Out();
  const auto shown = RunOnTerminal(compare);
  ASSERT_EQ(shown.exit_code, 0) << shown.terminal;
  EXPECT_TRUE(HasFinalLine(shown.terminal, "botero_romo_free coupled", FinalCount("free"))) << shown.terminal;
  EXPECT_TRUE(HasFinalLine(shown.terminal, "botero_romo_free newmark", FinalCount("free"))) << shown.terminal;
  const auto quiet = RunOnTerminal(compare + " --no-progress");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.terminal;
  EXPECT_EQ(quiet.terminal.find(" ms/s"), std::string::npos) << quiet.terminal;

  const std::string validate = "validate " + Study("free") + " --lab " + testing::SourcePath("data/examples/free_lab.csv") +
                               " --engines newmark --no-plots --out " + Out();
  const auto lab = RunOnTerminal(validate);
  ASSERT_EQ(lab.exit_code, 0) << lab.terminal;
  EXPECT_NE(lab.terminal.find("botero_romo_free newmark ["), std::string::npos) << lab.terminal;
  const auto lab_quiet = RunOnTerminal(validate + " --no-progress");
  ASSERT_EQ(lab_quiet.exit_code, 0) << lab_quiet.terminal;
  EXPECT_EQ(lab_quiet.terminal.find(" ms/s"), std::string::npos) << lab_quiet.terminal;
}

#ifdef SLIDELAB_HAS_RENDER
TEST_F(Progress, RenderDrawsTheEnginesLineAndTakesNoProgress) {
  // render runs the scenario first (its engine's line) and then draws (the frames' bar); a still
  // has no frames' bar, so the engine's line is the one to see and to turn off.
  const std::string render = "render " + Study("free") + " --set excitation.duration=2 --engines newmark --size 64x48 "
                             "--msaa 1 --still 1 --out " + Out();
  const auto shown = RunOnTerminal(render);
  ASSERT_EQ(shown.exit_code, 0) << shown.terminal;
  EXPECT_TRUE(HasFinalLine(shown.terminal, "botero_romo_free newmark", FinalCount("free", {{"excitation.duration", "2"}})))
      << shown.terminal;
  const auto quiet = RunOnTerminal(render + " --no-progress");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.terminal;
  EXPECT_EQ(quiet.terminal.find(" ms/s"), std::string::npos) << quiet.terminal;
}
#endif

TEST_F(Progress, BatchTakesTheSameFlag) {
  const auto help = testing::RunSlidelab("batch --help");
  EXPECT_NE(help.output.find("--no-progress"), std::string::npos) << help.output;
}

}  // namespace
}  // namespace slidelab
