#pragma once
// MP4 video (H.264, yuv420p) by piping raw RGB frames to an ffmpeg process (Debian ffmpeg). The
// file is written under a temporary name beside the target and renamed into place by Finish(), so an
// interrupted render leaves no half video. A writer thread converts each frame to yuv420p
// (render/yuv420.h) and feeds ffmpeg while the next frame is drawn, so drawing, converting and
// encoding overlap.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/base/atomic_file.h"
#include "core/base/child_process.h"
#include "render/image.h"
#include "render/yuv420.h"

namespace slidelab::render {

// The ffmpeg executable found on PATH; throws RenderEnvironmentError (exit 2) when there is none.
std::string FindFfmpeg();

class VideoEncoder {
 public:
  // Starts ffmpeg for frames of width x height (both even: yuv420p halves the chroma) at `fps`
  // frames a second. Throws RenderEnvironmentError without ffmpeg, std::runtime_error when it cannot
  // be started.
  VideoEncoder(const std::string& path, int width, int height, double fps);
  ~VideoEncoder();  // an unfinished video is abandoned: ffmpeg is stopped and the temporary removed
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Queues a copy of the frame (waits while two are queued). Throws std::runtime_error when ffmpeg
  // has stopped taking frames.
  void AddFrame(const Image& frame);
  // The same, the frame's pixels in `layout` written by `fill` straight into a buffer the encoder
  // reuses (a renderer reading back into it: no copy on the drawing thread).
  void AddFrame(PixelLayout layout, const std::function<void(std::vector<std::uint8_t>*)>& fill);
  // Ends the stream, waits for ffmpeg and renames the video into place; throws when ffmpeg failed.
  void Finish();

 private:
  int width_, height_;
  std::string program_;  // ffmpeg's path
  AtomicFile file_;       // ffmpeg writes its temporary; Finish renames it into place
  ChildProcess ffmpeg_;  // after file_: stopped and waited for before the temporary is removed
  void WriteFrames();
  void StopWriter();
  std::thread writer_;
  std::mutex mutex_;
  std::condition_variable changed_;
  struct Frame {
    std::vector<std::uint8_t> pixels;
    PixelLayout layout = PixelLayout::kRgbTopDown;
  };
  std::deque<Frame> queue_;  // frames waiting for ffmpeg
  std::vector<std::vector<std::uint8_t>> spare_;  // buffers to reuse
  bool closing_ = false;
  std::string write_error_;
};

}  // namespace slidelab::render
