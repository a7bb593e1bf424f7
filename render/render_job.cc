#include "render/render_job.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "core/base/error.h"
#include "core/base/progress_bar.h"
#include "render/frame_renderer.h"
#include "render/png_writer.h"
#include "render/video_encoder.h"

namespace slidelab::render {

std::vector<double> FrameTimes(double from, double to, double fps, double slow_motion) {
  if (!(fps > 0) || !std::isfinite(fps)) throw InputError(fmt::format("--fps must be a positive number (got {})", fps));
  if (!(slow_motion > 0) || !std::isfinite(slow_motion)) {
    throw InputError(fmt::format("--slow-motion must be a positive number (got {})", slow_motion));
  }
  const double step = 1.0 / (fps * slow_motion);
  // The small allowance keeps the last frame when (to - from) is a whole number of steps.
  const long count = static_cast<long>(std::floor((to - from) / step + 1e-9)) + 1;
  std::vector<double> times;
  times.reserve(count);
  for (long k = 0; k < count; ++k) times.push_back(from + k * step);
  return times;
}

RenderReport RenderAnimation(const Animation& animation, const GlContext& context, const OutputSettings& settings,
                             const std::string& output) {
  const auto start = std::chrono::steady_clock::now();
  const AnimationSettings& frame = animation.settings();
  const std::vector<double> times = FrameTimes(frame.from, frame.to, settings.fps, settings.slow_motion);
  FrameRenderer renderer(context, frame.width, frame.height, settings.samples);
  std::unique_ptr<VideoEncoder> video;
  if (settings.png_frames) {
    std::filesystem::create_directories(output);
  } else {
    video = std::make_unique<VideoEncoder>(output, frame.width, frame.height, settings.fps);
  }
  ProgressBar progress(std::filesystem::path(output).filename().string(), "frames", times.size(), settings.progress);
  std::vector<TileDrawList> tiles;
  Image image;
  for (std::size_t k = 0; k < times.size(); ++k) {
    animation.Compose(times[k], &tiles);
    renderer.Draw(tiles);
    if (video) {
      video->AddFrame(PixelLayout::kRgbaBottomUp, [&](std::vector<std::uint8_t>* rgba) { renderer.ReadBackRgba(rgba); });
    } else {
      renderer.ReadBack(&image);
      WritePng(image, (std::filesystem::path(output) / fmt::format("frame_{:06d}.png", k)).string());
    }
    progress.Advance();
  }
  if (video) video->Finish();
  progress.Finish();
  RenderReport report;
  report.output = output;
  report.frames = static_cast<int>(times.size());
  report.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

void RenderStill(const Animation& animation, const GlContext& context, int samples, double t, const std::string& path) {
  const AnimationSettings& frame = animation.settings();
  if (!(t >= frame.from && t <= frame.to)) {
    throw InputError(fmt::format("--still {}: the time must lie in the window shown, {} .. {} s", t, frame.from, frame.to));
  }
  FrameRenderer renderer(context, frame.width, frame.height, samples);
  std::vector<TileDrawList> tiles;
  animation.Compose(t, &tiles);
  renderer.Draw(tiles);
  Image image;
  renderer.ReadBack(&image);
  WritePng(image, path);
}

}  // namespace slidelab::render
