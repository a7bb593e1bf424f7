// Frames piped to ffmpeg come back from the MP4 (decoded by ffmpeg to raw RGB) close to what was
// drawn, and a render without ffmpeg or without a GL context is refused clearly.
#include "render/video_encoder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "render/animation.h"
#include "render/frame_renderer.h"
#include "render/render_error.h"
#include "render/render_job.h"
#include "tests/render/render_fixture.h"

namespace slidelab::render {
namespace {

namespace fs = std::filesystem;

TEST(VideoEncoder, DecodedFrameMatchesTheRenderedOne) {
  const Result free = testing::ShortStudyRun("botero_romo_free");
  AnimationSettings settings;
  settings.width = 640;
  settings.height = 360;
  settings.from = 1.0;
  settings.to = 2.0;
  const Animation animation({&free}, settings);
  FrameRenderer renderer(testing::TestContext(), settings.width, settings.height, 4);
  const fs::path dir = fs::temp_directory_path() / ("slidelab_video_encoder_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string mp4 = (dir / "clip.mp4").string();
  const std::vector<double> times = FrameTimes(settings.from, settings.to, 10.0, 1.0);
  ASSERT_EQ(times.size(), 11u);
  std::vector<Image> drawn;
  {
    VideoEncoder video(mp4, settings.width, settings.height, 10.0);
    std::vector<TileDrawList> tiles;
    for (double t : times) {
      animation.Compose(t, &tiles);
      renderer.Draw(tiles);
      drawn.emplace_back();
      renderer.ReadBack(&drawn.back());
      // Both ways in: an Image (top row first, RGB) and, as a render does, the GL read-back (RGBA,
      // bottom row first), every other frame.
      if (drawn.size() % 2) {
        video.AddFrame(drawn.back());
      } else {
        video.AddFrame(PixelLayout::kRgbaBottomUp, [&](std::vector<std::uint8_t>* rgba) { renderer.ReadBackRgba(rgba); });
      }
    }
    video.Finish();
  }
  ASSERT_TRUE(fs::exists(mp4));
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename(), "clip.mp4") << "a temporary file was left behind";
  }
  const std::string raw = (dir / "clip.rgb").string();
  const std::string decode = "ffmpeg -v error -y -i " + mp4 + " -f rawvideo -pix_fmt rgb24 " + raw;
  ASSERT_EQ(std::system(decode.c_str()), 0) << decode;
  std::ifstream in(raw, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t frame_bytes = drawn[0].rgb.size();
  ASSERT_EQ(bytes.size(), frame_bytes * times.size()) << "the MP4 does not hold every frame";
  for (std::size_t k : {std::size_t{0}, std::size_t{5}, std::size_t{6}, times.size() - 1}) {
    double sum_abs = 0, sum_sq = 0;
    for (std::size_t i = 0; i < frame_bytes; ++i) {
      const double d = double(static_cast<std::uint8_t>(bytes[k * frame_bytes + i])) - drawn[k].rgb[i];
      sum_abs += std::abs(d);
      sum_sq += d * d;
    }
    const double mean_abs = sum_abs / frame_bytes;
    const double psnr = 10 * std::log10(255.0 * 255.0 / std::max(sum_sq / frame_bytes, 1e-12));
    // Unit: 8-bit code values (0..255) per channel. H.264 at crf 18 is near-transparent, but yuv420p
    // keeps one chroma sample per 2x2 pixels and the RGB->YUV->RGB round trip rounds twice, so sharp
    // colour edges (text, chart, outlines) differ by tens of levels on a few pixels while the mean
    // stays about one level: mean |error| <= 2.5 levels and PSNR >= 32 dB.
    EXPECT_LE(mean_abs, 2.5) << "frame " << k;
    EXPECT_GE(psnr, 32.0) << "frame " << k;
  }
  fs::remove_all(dir);
}

TEST(VideoEncoder, MissingFfmpegIsAnEnvironmentError) {
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", "/nonexistent-slidelab-test", 1);
  EXPECT_THAT([] { FindFfmpeg(); }, ::testing::ThrowsMessage<RenderEnvironmentError>(
                                        ::testing::HasSubstr("needs ffmpeg, which is not on PATH")));
  ::setenv("PATH", saved.c_str(), 1);
}

TEST(GlContext, UnavailableVersionIsAnEnvironmentError) {
  EXPECT_THAT([] { CreateOffscreenContext({9, 9}); },
              ::testing::ThrowsMessage<RenderEnvironmentError>(::testing::HasSubstr("cannot create an off-screen OpenGL 9.9")));
}

}  // namespace
}  // namespace slidelab::render
