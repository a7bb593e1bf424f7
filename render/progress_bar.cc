#include "render/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace slidelab::render {

ProgressBar::ProgressBar(std::string label, int total, bool enabled)
    : label_(std::move(label)), total_(total > 0 ? total : 1), enabled_(enabled),
      start_(std::chrono::steady_clock::now()), last_draw_(start_ - std::chrono::seconds(1)) {}

bool ProgressBar::StderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

void ProgressBar::Update(int done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  Draw(done);
}

void ProgressBar::Finish() {
  if (!enabled_) return;
  Draw(total_);
  std::fputc('\n', stderr);
}

void ProgressBar::Draw(int done) {
  constexpr int kWidth = 30;
  const double fraction = static_cast<double>(done) / total_;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double remaining = rate > 0 ? (total_ - done) / rate : 0.0;
  char bar[kWidth + 1];
  const int filled = static_cast<int>(fraction * kWidth);
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '-';
  bar[kWidth] = '\0';
  std::fprintf(stderr, "\r%s [%s] %3d%%  %d/%d frames  %.1f frames/s  ETA %d s ", label_.c_str(), bar,
               static_cast<int>(fraction * 100), done, total_, rate, static_cast<int>(remaining + 0.5));
  std::fflush(stderr);
}

}  // namespace slidelab::render
