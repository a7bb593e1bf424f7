#pragma once
// An 8-bit RGB image, rows top to bottom, 3 bytes a pixel: what a frame is read back as and what
// the PNG and video writers take.

#include <cstdint>
#include <vector>

namespace slidelab::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  const std::uint8_t* pixel(int x, int y) const { return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
};

}  // namespace slidelab::render
