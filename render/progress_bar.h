#pragma once
// A one-line progress bar on stderr for long renders, drawn only when stderr is a terminal.

#include <chrono>
#include <string>

namespace slidelab::render {

class ProgressBar {
 public:
  // `enabled` false draws nothing (use StderrIsTerminal() for the default).
  ProgressBar(std::string label, int total, bool enabled);
  void Update(int done);  // redraws at most ten times a second
  void Finish();          // the final state and a newline
  static bool StderrIsTerminal();

 private:
  void Draw(int done);
  std::string label_;
  int total_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace slidelab::render
