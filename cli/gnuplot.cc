#include "cli/gnuplot.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace slidelab::cli {

bool HaveGnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string GnuplotEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '_' || c == '^' || c == '@' || c == '&' || c == '~') out += "\\";
    if (c == '\'') out += "''";
    else out += c;
  }
  return out;
}

void DrawWithGnuplot(const std::string& script, const std::string& data_path, const std::string& temporary,
                     const std::string& png_path) {
  std::FILE* gnuplot = popen("gnuplot 2>&1", "w");
  if (!gnuplot) {
    std::filesystem::remove(data_path);
    throw std::runtime_error("gnuplot cannot be started");
  }
  std::fputs(script.c_str(), gnuplot);
  const int status = pclose(gnuplot);
  std::filesystem::remove(data_path);
  if (status != 0 || !std::filesystem::exists(temporary)) {
    std::filesystem::remove(temporary);
    throw std::runtime_error("gnuplot failed to draw " + png_path);
  }
  std::filesystem::rename(temporary, png_path);
}

}  // namespace slidelab::cli
