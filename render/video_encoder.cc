#include "render/video_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "render/render_error.h"

extern char** environ;

namespace slidelab::render {

std::string FindFfmpeg() {
  const char* path = std::getenv("PATH");
  std::string folders = path ? path : "";
  std::size_t start = 0;
  while (start <= folders.size()) {
    const std::size_t colon = folders.find(':', start);
    const std::string folder = folders.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    const std::string candidate = (folder.empty() ? std::string(".") : folder) + "/ffmpeg";
    struct stat info;
    if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  throw RenderEnvironmentError("MP4 output needs ffmpeg, which is not on PATH (" + folders +
                               "); install it (apt-get install ffmpeg) or write PNG frames with --frames");
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  if (width % 2 || height % 2) {
    throw InputError("MP4 (yuv420p) needs an even frame width and height (got " + std::to_string(width) + "x" +
                     std::to_string(height) + ")");
  }
  const std::string ffmpeg = FindFfmpeg();
  const std::filesystem::path target(path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  temporary_ = path + ".tmp-" + std::to_string(::getpid());
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno));
  // A write to a dead ffmpeg must fail with EPIPE, not kill this process.
  ::signal(SIGPIPE, SIG_IGN);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                   "-pix_fmt", "rgb24", "-s", size, "-framerate", rate, "-i", "pipe:0",
                                   "-c:v", "libx264", "-preset", "veryfast", "-crf", "18", "-pix_fmt", "yuv420p",
                                   "-movflags", "+faststart", "-f", "mp4", temporary_};
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  const int spawned = posix_spawn(&child_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    child_ = -1;
    throw std::runtime_error("cannot start " + ffmpeg + ": " + std::strerror(spawned));
  }
  pipe_ = fds[1];
  ::fcntl(pipe_, F_SETFD, FD_CLOEXEC);
  ::fcntl(pipe_, F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups per frame; the kernel may refuse, which is fine
  writer_ = std::thread([this] { WriteFrames(); });
}

void VideoEncoder::WriteFrames() {
  while (true) {
    std::vector<std::uint8_t> frame;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    const std::uint8_t* data = frame.data();
    std::size_t left = frame.size();
    while (left > 0 && write_error_.empty()) {
      const ssize_t written = ::write(pipe_, data, left);
      if (written < 0) {
        if (errno == EINTR) continue;
        std::lock_guard lock(mutex_);
        write_error_ = std::strerror(errno);
        break;
      }
      data += written;
      left -= static_cast<std::size_t>(written);
    }
    std::lock_guard lock(mutex_);
    spare_.push_back(std::move(frame));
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
  if (child_ > 0) {
    // Stopping ffmpeg first makes a blocked write fail (EPIPE), so the writer can end.
    ::kill(child_, SIGTERM);
    {
      std::lock_guard lock(mutex_);
      queue_.clear();
    }
    StopWriter();
    if (pipe_ >= 0) ::close(pipe_);
    int status = 0;
    ::waitpid(child_, &status, 0);
    std::remove(temporary_.c_str());
  } else {
    StopWriter();
    if (pipe_ >= 0) ::close(pipe_);
  }
}

void VideoEncoder::AddFrame(const Image& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw std::logic_error("a frame of another size was given to the video encoder");
  }
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < 2 || !write_error_.empty(); });
  if (!write_error_.empty()) {
    throw std::runtime_error("ffmpeg stopped taking frames (" + write_error_ + "); see its message above");
  }
  std::vector<std::uint8_t> buffer;
  if (!spare_.empty()) {
    buffer = std::move(spare_.back());
    spare_.pop_back();
  }
  buffer.assign(frame.rgb.begin(), frame.rgb.end());
  queue_.push_back(std::move(buffer));
  lock.unlock();
  changed_.notify_all();
}

void VideoEncoder::Finish() {
  StopWriter();  // drains the queue first
  ::close(pipe_);
  pipe_ = -1;
  int status = 0;
  while (::waitpid(child_, &status, 0) < 0 && errno == EINTR) {
  }
  child_ = -1;
  if (!write_error_.empty() || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(temporary_.c_str());
    throw std::runtime_error("ffmpeg failed writing " + path_ + " (exit status " + std::to_string(WEXITSTATUS(status)) +
                             "); see its message above");
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    std::remove(temporary_.c_str());
    throw std::runtime_error(path_ + ": cannot be renamed into place");
  }
}

}  // namespace slidelab::render
