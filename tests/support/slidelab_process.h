#pragma once
// Running the slidelab binary from a test: its exit code and where its output went.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace slidelab::testing_cli {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs `slidelab ARGS`, capturing its output in `log_path`; `environment` ("NAME=value ...", shell
// quoted) is set for slidelab alone.
inline CommandResult RunSlidelab(const std::string& args, const std::string& log_path, const std::string& environment = "") {
  const std::string command = environment + " '" + SLIDELAB_BINARY + "' " + args + " >'" + log_path + "' 2>&1";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log_path);
  std::stringstream text;
  text << in.rdbuf();
  result.output = text.str();
  return result;
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh, empty folder under the test temporary folder, named with the process id so that runs
// from other worktrees at the same time do not collide. Removed at the end of a test that passed;
// kept for inspection when it failed.
class TestFolder {
 public:
  explicit TestFolder(const std::string& name)
      : path_(std::filesystem::path(::testing::TempDir()) / ("slidelab_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TestFolder() {
    std::error_code ignored;
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(path_, ignored);
  }
  TestFolder(const TestFolder&) = delete;
  TestFolder& operator=(const TestFolder&) = delete;
  operator std::string() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

// The path in single quotes, for a shell command line.
inline std::string Quoted(const std::string& path) {
  std::string out = "'";
  out.append(path);
  out.push_back('\'');
  return out;
}

inline std::string SourcePath(const std::string& relative) { return std::string(SLIDELAB_SOURCE_DIR) + "/" + relative; }

}  // namespace slidelab::testing_cli
