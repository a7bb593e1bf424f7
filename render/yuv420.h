#pragma once
// RGB(A) frames to the planar YUV 4:2:0 that H.264 (yuv420p) stores, so that ffmpeg need not convert
// them: its rgb24 -> yuv420p conversion (swscale) cost 4 ms a 1280x720 frame, as much as half the
// encoding, and ran inside the encoder's process; this one runs on the render's writer thread. The
// coefficients are swscale's default ones, ITU-R BT.601 in the limited (video) range: Y 16..235,
// U and V 16..240 around 128, so players show the colours as before. Each chroma sample is the
// mean of its 2x2 pixels.

#include <cstdint>
#include <vector>

namespace slidelab::render {

enum class PixelLayout {
  kRgbTopDown,     // 3 bytes a pixel, the top row first (Image)
  kRgbaBottomUp,   // 4 bytes a pixel, the bottom row first (as OpenGL reads a frame back)
};

// The bytes of one yuv420p frame of width x height (both even): Y, then U, then V planes.
inline std::size_t Yuv420Bytes(int width, int height) {
  return static_cast<std::size_t>(width) * height * 3 / 2;
}

// Converts `pixels` (width x height, both even) into `yuv` (resized to Yuv420Bytes).
void ToYuv420(const std::uint8_t* pixels, PixelLayout layout, int width, int height, std::vector<std::uint8_t>* yuv);

}  // namespace slidelab::render
