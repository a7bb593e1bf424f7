#pragma once
// slidelab's own 5x7 bitmap font (printable ASCII), embedded so text needs no font package and
// renders the same everywhere (the tests compare pixels). Glyphs (5 wide, 7 tall above the baseline
// and one row of descender) sit in 6x9 cells of an atlas.

#include <cstdint>
#include <vector>

namespace slidelab::render {

struct FontAtlas {
  static constexpr int kGlyphWidth = 5;
  static constexpr int kGlyphHeight = 8;   // descender row included
  static constexpr int kCellWidth = 6;   // glyph plus one column of spacing
  static constexpr int kCellHeight = 9;  // glyph plus one row of spacing
  static constexpr int kColumns = 16;    // cells per atlas row
  static constexpr int kFirst = 32;      // ' '
  static constexpr int kLast = 126;      // '~'
  int width = 0;                        // pixels
  int height = 0;
  std::vector<std::uint8_t> coverage;  // width * height, 255 where a glyph pixel is set, top row first

  // Cell (column, row) of a character; characters outside the range show as '?'.
  static int CellIndex(char c);
};

// Builds the atlas from the embedded glyph table (throws std::logic_error for a malformed glyph).
const FontAtlas& BuiltinFont();

}  // namespace slidelab::render
