#include "render/overlay.h"

#include <cmath>

#include "render/bitmap_font.h"

namespace slidelab::render {

void Overlay::Quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, const Rgba& c) {
  const OverlayVertex a{x0, y0, u0, v0, {c[0], c[1], c[2], c[3]}}, b{x1, y0, u1, v0, {c[0], c[1], c[2], c[3]}},
      d{x1, y1, u1, v1, {c[0], c[1], c[2], c[3]}}, e{x0, y1, u0, v1, {c[0], c[1], c[2], c[3]}};
  vertices_.insert(vertices_.end(), {a, b, d, a, d, e});
}

void Overlay::Fill(const PixelRect& rect, const Rgba& color) {
  Quad(rect.x, rect.y, rect.x + rect.width, rect.y + rect.height, -1, -1, -1, -1, color);
}

void Overlay::Line(double x0, double y0, double x1, double y1, double width, const Rgba& color) {
  const double dx = x1 - x0, dy = y1 - y0, length = std::hypot(dx, dy);
  if (length == 0) return;
  // Widened by a pixel each side; the shader fades the fringe by the distance from the centre line
  // (v, pixels), which anti-aliases the line without multisampling. u encodes the half width.
  const double half = width / 2, reach = half + 1.0;
  const double nx = -dy / length * reach, ny = dx / length * reach;
  const float u = static_cast<float>(-2.0 - half), out = static_cast<float>(reach);
  const OverlayVertex a{float(x0 + nx), float(y0 + ny), u, out, {color[0], color[1], color[2], color[3]}};
  const OverlayVertex b{float(x1 + nx), float(y1 + ny), u, out, {color[0], color[1], color[2], color[3]}};
  const OverlayVertex c{float(x1 - nx), float(y1 - ny), u, -out, {color[0], color[1], color[2], color[3]}};
  const OverlayVertex d{float(x0 - nx), float(y0 - ny), u, -out, {color[0], color[1], color[2], color[3]}};
  vertices_.insert(vertices_.end(), {a, b, c, a, c, d});
}

void Overlay::Text(int x, int y, const std::string& text, int scale, const Rgba& color) {
  const FontAtlas& font = BuiltinFont();
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == ' ') continue;
    const int cell = FontAtlas::CellIndex(text[i]);
    const float u0 = float((cell % FontAtlas::kColumns) * FontAtlas::kCellWidth) / font.width;
    const float v0 = float((cell / FontAtlas::kColumns) * FontAtlas::kCellHeight) / font.height;
    const float u1 = u0 + float(FontAtlas::kGlyphWidth) / font.width;
    const float v1 = v0 + float(FontAtlas::kGlyphHeight) / font.height;
    const float gx = float(x + static_cast<int>(i) * FontAtlas::kCellWidth * scale);
    Quad(gx, float(y), gx + FontAtlas::kGlyphWidth * scale, float(y + FontAtlas::kGlyphHeight * scale), u0, v0, u1, v1,
         color);
  }
}

int Overlay::TextWidth(const std::string& text, int scale) {
  return text.empty() ? 0 : (static_cast<int>(text.size()) * FontAtlas::kCellWidth - 1) * scale;
}

int Overlay::TextHeight(int scale) { return FontAtlas::kGlyphHeight * scale; }

}  // namespace slidelab::render
