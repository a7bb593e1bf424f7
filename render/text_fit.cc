#include "render/text_fit.h"

namespace slidelab::render {

std::string Ellipsize(const std::string& text, std::size_t max) {
  if (text.size() <= max) return text;
  if (max <= 3) return text.substr(0, max);
  const std::size_t kept = max - 3, head = (kept + 1) / 2, tail = kept - head;
  return text.substr(0, head) + "..." + text.substr(text.size() - tail);
}

std::vector<std::string> WrapText(const std::string& text, std::size_t max, std::size_t max_lines) {
  std::vector<std::string> lines;
  if (max == 0 || max_lines == 0) return lines;
  std::size_t at = 0;
  while (at < text.size() && text[at] == ' ') ++at;
  while (at < text.size()) {
    if (lines.size() + 1 == max_lines && text.size() - at > max) {
      // The last line: what is left, cut at its end.
      lines.push_back(text.substr(at, max - std::min<std::size_t>(3, max)) + std::string(std::min<std::size_t>(3, max), '.'));
      return lines;
    }
    std::size_t end = std::min(text.size(), at + max);
    if (end < text.size() && text[end] != ' ') {
      const std::size_t space = text.rfind(' ', end);
      if (space != std::string::npos && space > at) end = space;  // else a word longer than a line: cut it
    }
    std::size_t last = end;
    while (last > at && text[last - 1] == ' ') --last;
    lines.push_back(text.substr(at, last - at));
    at = end;
    while (at < text.size() && text[at] == ' ') ++at;
  }
  return lines;
}

}  // namespace slidelab::render
