// The frames' conversion to yuv420p against BT.601's limited-range closed form (what ffmpeg's swscale
// did before and what its decoder inverts), in both pixel layouts.
#include "render/yuv420.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slidelab::render {
namespace {

// BT.601 limited range in real arithmetic (R, G, B in 0..255).
double Y(double r, double g, double b) { return 16 + (65.481 * r + 128.553 * g + 24.966 * b) / 255; }
double U(double r, double g, double b) { return 128 + (-37.797 * r - 74.203 * g + 112.0 * b) / 255; }
double V(double r, double g, double b) { return 128 + (112.0 * r - 93.786 * g - 18.214 * b) / 255; }

TEST(Yuv420, PrimariesAndGreysAreBt601LimitedRange) {
  // Each colour as a 2x2 frame: one chroma sample.
  const int colours[][3] = {{0, 0, 0}, {255, 255, 255}, {255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {204, 204, 189}, {46, 102, 194}};
  for (const auto& c : colours) {
    std::vector<std::uint8_t> rgb;
    for (int i = 0; i < 4; ++i) rgb.insert(rgb.end(), {std::uint8_t(c[0]), std::uint8_t(c[1]), std::uint8_t(c[2])});
    std::vector<std::uint8_t> yuv;
    ToYuv420(rgb.data(), PixelLayout::kRgbTopDown, 2, 2, &yuv);
    ASSERT_EQ(yuv.size(), 6u);
    // Unit: 8-bit code values; 0.5 is the rounding to the nearest integer, 0.01 the 16-bit fixed
    // point coefficients' error at full scale.
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(yuv[i], Y(c[0], c[1], c[2]), 0.51) << c[0] << "," << c[1] << "," << c[2];
    EXPECT_NEAR(yuv[4], U(c[0], c[1], c[2]), 0.51) << c[0] << "," << c[1] << "," << c[2];
    EXPECT_NEAR(yuv[5], V(c[0], c[1], c[2]), 0.51) << c[0] << "," << c[1] << "," << c[2];
  }
}

// A 4x2 frame, left half red and right half blue, top row light: the bottom-up RGBA layout (as GL
// reads back) gives the same planes as the top-down RGB one, and each chroma sample is its block's.
TEST(Yuv420, BottomUpRgbaIsFlippedAndChromaIsTheBlockMean) {
  const std::uint8_t top[4][3] = {{255, 0, 0}, {255, 0, 0}, {0, 0, 255}, {0, 0, 255}};
  const std::uint8_t bottom[4][3] = {{128, 0, 0}, {128, 0, 0}, {0, 0, 128}, {0, 0, 128}};
  std::vector<std::uint8_t> rgb, rgba;
  for (const auto* row : {top, bottom}) {
    for (int x = 0; x < 4; ++x) rgb.insert(rgb.end(), {row[x][0], row[x][1], row[x][2]});
  }
  for (const auto* row : {bottom, top}) {  // GL: the bottom row first
    for (int x = 0; x < 4; ++x) rgba.insert(rgba.end(), {row[x][0], row[x][1], row[x][2], 255});
  }
  std::vector<std::uint8_t> a, b;
  ToYuv420(rgb.data(), PixelLayout::kRgbTopDown, 4, 2, &a);
  ToYuv420(rgba.data(), PixelLayout::kRgbaBottomUp, 4, 2, &b);
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.size(), 12u);
  EXPECT_NEAR(a[0], Y(255, 0, 0), 0.51);   // top left
  EXPECT_NEAR(a[4], Y(128, 0, 0), 0.51);   // bottom left
  EXPECT_NEAR(a[8], U(191.5, 0, 0), 0.51);   // left block: the mean of 255 and 128 red
  EXPECT_NEAR(a[9], U(0, 0, 191.5), 0.51);   // right block
  EXPECT_NEAR(a[10], V(191.5, 0, 0), 0.51);
  EXPECT_NEAR(a[11], V(0, 0, 191.5), 0.51);
}

}  // namespace
}  // namespace slidelab::render
