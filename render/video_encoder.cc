#include "render/video_encoder.h"

#include <fcntl.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "render/render_error.h"

namespace slidelab::render {

std::string FindFfmpeg() {
  const std::string ffmpeg = FindOnPath("ffmpeg");
  if (!ffmpeg.empty()) return ffmpeg;
  const char* path = std::getenv("PATH");
  throw RenderEnvironmentError("MP4 output needs ffmpeg, which is not on PATH (" + std::string(path ? path : "") +
                               "); install it (apt-get install ffmpeg) or write PNG frames with --frames");
}

namespace {

// ffmpeg for frames of this size, both checked before any folder or file is made.
std::string FfmpegFor(int width, int height) {
  if (width % 2 || height % 2) {
    throw InputError("MP4 (yuv420p) needs an even frame width and height (got " + std::to_string(width) + "x" +
                     std::to_string(height) + ")");
  }
  return FindFfmpeg();
}

std::vector<std::string> FfmpegArguments(const std::string& ffmpeg, int width, int height, double fps,
                                         const std::string& output) {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  // yuv420p in: the frames are converted by the writer thread (render/yuv420.h), half the bytes
  // of rgb24 through the pipe and no conversion in ffmpeg.
  return {ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
          "-pix_fmt", "yuv420p", "-s", size, "-framerate", rate, "-i", "pipe:0",
          // superfast: 27% less encoding CPU than veryfast at the same crf (PSNR within 0.03 dB on
          // the study's frames), for files about 2.4 times larger (~6 MB for the study's 34 s).
          "-c:v", "libx264", "-preset", "superfast", "-crf", "18", "-pix_fmt", "yuv420p",
          "-movflags", "+faststart", "-f", "mp4", output};
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps)
    : width_(width), height_(height), program_(FfmpegFor(width, height)), file_(path),
      ffmpeg_(FfmpegArguments(program_, width, height, fps, file_.temporary())) {
  ::fcntl(ffmpeg_.input(), F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups per frame; the kernel may refuse, which is fine
  writer_ = std::thread([this] { WriteFrames(); });
}

void VideoEncoder::WriteFrames() {
  std::vector<std::uint8_t> yuv;
  while (true) {
    Frame frame;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    bool written = write_error_.empty();
    if (written) {
      ToYuv420(frame.pixels.data(), frame.layout, width_, height_, &yuv);
      written = ffmpeg_.Write(yuv.data(), yuv.size());
    }
    const int error = errno;
    std::lock_guard lock(mutex_);
    if (!written && write_error_.empty()) write_error_ = std::strerror(error);
    spare_.push_back(std::move(frame.pixels));
  }
}

void VideoEncoder::StopWriter() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (writer_.joinable()) writer_.join();
}

VideoEncoder::~VideoEncoder() {
  // An unfinished video: stopping ffmpeg first makes a blocked write fail (EPIPE), so the writer can
  // end; the AtomicFile then removes the temporary.
  ffmpeg_.Stop();
  {
    std::lock_guard lock(mutex_);
    queue_.clear();
  }
  StopWriter();
  ffmpeg_.Wait();
}

void VideoEncoder::AddFrame(const Image& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw std::logic_error("a frame of another size was given to the video encoder");
  }
  AddFrame(PixelLayout::kRgbTopDown, [&](std::vector<std::uint8_t>* buffer) { buffer->assign(frame.rgb.begin(), frame.rgb.end()); });
}

void VideoEncoder::AddFrame(PixelLayout layout, const std::function<void(std::vector<std::uint8_t>*)>& fill) {
  std::vector<std::uint8_t> buffer;
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.size() < 2 || !write_error_.empty(); });
    if (!write_error_.empty()) {
      throw std::runtime_error("ffmpeg stopped taking frames (" + write_error_ + "); see its message above");
    }
    if (!spare_.empty()) {
      buffer = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  fill(&buffer);  // outside the lock: the writer converts and writes the frame before meanwhile
  const std::size_t expected = static_cast<std::size_t>(width_) * height_ * (layout == PixelLayout::kRgbTopDown ? 3 : 4);
  if (buffer.size() != expected) throw std::logic_error("a frame of another size was given to the video encoder");
  {
    std::lock_guard lock(mutex_);
    queue_.push_back({std::move(buffer), layout});
  }
  changed_.notify_all();
}

void VideoEncoder::Finish() {
  StopWriter();  // drains the queue first
  const int status = ffmpeg_.Wait();
  if (!write_error_.empty() || status != 0) {
    throw std::runtime_error("ffmpeg failed writing " + file_.path() + " (exit status " + std::to_string(status) +
                             "); see its message above");
  }
  file_.Commit();
}

}  // namespace slidelab::render
