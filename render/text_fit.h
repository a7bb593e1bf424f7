#pragma once
// Text made to fit a panel. The bitmap font is fixed-width, so a panel's width is a number of
// characters: a name longer than that is shortened, a message is broken into lines.

#include <cstddef>
#include <string>
#include <vector>

namespace slidelab::render {

// `text` in at most `max` characters: unchanged when it fits, else its middle replaced by "..."
// (both ends kept: names of related runs differ most often at their start or their end).
std::string Ellipsize(const std::string& text, std::size_t max);

// `text` in lines of at most `max` characters (max >= 1), broken at spaces where it can and inside a
// word longer than a line; at most `max_lines`, the last one ellipsized when text is left over.
std::vector<std::string> WrapText(const std::string& text, std::size_t max, std::size_t max_lines);

}  // namespace slidelab::render
