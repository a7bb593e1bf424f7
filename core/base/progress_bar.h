#pragma once
// The one progress bar of the program (batch cases, render frames, an engine's simulated time in
// run, compare, validate and render: cli/common/engine_progress.h): a line on stderr redrawn about
// five times a second from its own thread, so a slow item does not freeze it, and only when stderr
// is a terminal: a log file or a pipe gets no carriage returns, whoever asks for the bar.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace slidelab {

// The bar's line for `done` of `total` items after `elapsed_s` seconds, without the leading
// carriage return: "[label ][####......] done/total  R unit/s  ETA h:mm:ss".
std::string ProgressLine(const std::string& label, const std::string& unit, std::size_t done, std::size_t total,
                         double elapsed_s);

class ProgressBar {
 public:
  // `unit` names the items ("cases", "frames"); `label` (may be empty) goes before the bar. Draws
  // nothing unless `wanted` and stderr is a terminal.
  ProgressBar(std::string label, std::string unit, std::size_t total, bool wanted);
  ~ProgressBar();  // Finish()
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void Advance() { done_.fetch_add(1, std::memory_order_relaxed); }  // one item done; from any thread
  void Set(std::size_t done) { done_.store(done, std::memory_order_relaxed); }  // `done` items done; from any thread
  void Finish();  // draws the final state and ends the line (once)

  static bool StderrIsTerminal();

 private:
  void Draw(bool final);
  std::string label_, unit_;
  std::size_t total_;
  bool enabled_;
  std::atomic<std::size_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable stop_signal_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace slidelab
