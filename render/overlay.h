#pragma once
// Flat 2D drawing over a tile in pixels (origin at the tile's top-left, y down): filled rectangles,
// thick lines and text in the built-in bitmap font. It only builds vertices; FrameRenderer draws them.

#include <array>
#include <string>
#include <vector>

namespace slidelab::render {

using Rgba = std::array<float, 4>;

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;  // top-left corner and size, pixels
  bool Contains(int px, int py) const { return px >= x && px < x + width && py >= y && py < y + height; }
};

struct OverlayVertex {
  float x, y;        // pixels in the tile
  float u, v;        // font atlas coordinates; u = -1 for a fill; for a line u = -2 - half width
                     // and v the distance from its centre line (pixels), for its anti-aliased edge
  float color[4];
};

class Overlay {
 public:
  void Fill(const PixelRect& rect, const Rgba& color);
  void Line(double x0, double y0, double x1, double y1, double width, const Rgba& color);
  // Draws `text` with its top-left corner at (x, y), each font pixel `scale` pixels wide.
  void Text(int x, int y, const std::string& text, int scale, const Rgba& color);
  static int TextWidth(const std::string& text, int scale);
  static int TextHeight(int scale);
  const std::vector<OverlayVertex>& vertices() const { return vertices_; }
  void Clear() { vertices_.clear(); }

 private:
  void Quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, const Rgba& color);
  std::vector<OverlayVertex> vertices_;
};

}  // namespace slidelab::render
