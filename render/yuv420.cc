#include "render/yuv420.h"

namespace slidelab::render {

namespace {

// BT.601 limited range in 16-bit fixed point (x 65536): Y = 16 + 0.256788 R + 0.504129 G + 0.097906 B,
// U = 128 - 0.148223 R - 0.290993 G + 0.439216 B, V = 128 + 0.439216 R - 0.367788 G - 0.071427 B.
constexpr int kYr = 16829, kYg = 33039, kYb = 6416;
constexpr int kUr = -9714, kUg = -19070, kUb = 28784;
constexpr int kVr = 28784, kVg = -24103, kVb = -4681;

template <int kChannels>
void Convert(const std::uint8_t* pixels, bool bottom_up, int width, int height, std::uint8_t* y_plane,
             std::uint8_t* u_plane, std::uint8_t* v_plane) {
  const std::size_t stride = static_cast<std::size_t>(width) * kChannels;
  // Image row r of the output is source row r, or height - 1 - r when the source is bottom-up.
  const auto row = [&](int r) { return pixels + stride * static_cast<std::size_t>(bottom_up ? height - 1 - r : r); };
  for (int r = 0; r < height; r += 2) {
    const std::uint8_t* a = row(r);
    const std::uint8_t* b = row(r + 1);
    std::uint8_t* ya = y_plane + static_cast<std::size_t>(r) * width;
    std::uint8_t* yb = ya + width;
    std::uint8_t* u = u_plane + static_cast<std::size_t>(r / 2) * (width / 2);
    std::uint8_t* v = v_plane + static_cast<std::size_t>(r / 2) * (width / 2);
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = a + x * kChannels;
      const std::uint8_t* q = b + x * kChannels;
      ya[x] = static_cast<std::uint8_t>((kYr * p[0] + kYg * p[1] + kYb * p[2] + (16 << 16) + 32768) >> 16);
      yb[x] = static_cast<std::uint8_t>((kYr * q[0] + kYg * q[1] + kYb * q[2] + (16 << 16) + 32768) >> 16);
    }
    for (int x = 0; x < width / 2; ++x) {
      const std::uint8_t* p = a + 2 * x * kChannels;
      const std::uint8_t* q = b + 2 * x * kChannels;
      // Sums of the 2x2 block: the mean is folded into the shift (16 + 2 bits).
      const int red = p[0] + p[kChannels] + q[0] + q[kChannels];
      const int green = p[1] + p[kChannels + 1] + q[1] + q[kChannels + 1];
      const int blue = p[2] + p[kChannels + 2] + q[2] + q[kChannels + 2];
      u[x] = static_cast<std::uint8_t>((kUr * red + kUg * green + kUb * blue + (128 << 18) + (1 << 17)) >> 18);
      v[x] = static_cast<std::uint8_t>((kVr * red + kVg * green + kVb * blue + (128 << 18) + (1 << 17)) >> 18);
    }
  }
}

}  // namespace

void ToYuv420(const std::uint8_t* pixels, PixelLayout layout, int width, int height, std::vector<std::uint8_t>* yuv) {
  yuv->resize(Yuv420Bytes(width, height));
  std::uint8_t* y = yuv->data();
  std::uint8_t* u = y + static_cast<std::size_t>(width) * height;
  std::uint8_t* v = u + static_cast<std::size_t>(width / 2) * (height / 2);
  if (layout == PixelLayout::kRgbTopDown) {
    Convert<3>(pixels, false, width, height, y, u, v);
  } else {
    Convert<4>(pixels, true, width, height, y, u, v);
  }
}

}  // namespace slidelab::render
