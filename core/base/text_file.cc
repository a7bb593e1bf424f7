#include "core/base/text_file.h"

#include <filesystem>
#include <fstream>

#include "core/base/error.h"

namespace slidelab {

std::string ReadTextFile(const std::string& path, const std::string& what) {
  // A folder opens as a stream whose size reads as 2^63 - 1 bytes: name it instead.
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw InputError(path + ": is a folder, not a " + what + " file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path + ": " + what + " file cannot be opened (missing or unreadable)");
  const std::streamoff size = in.tellg();
  std::string text;
  if (size > 0) {
    text.resize(static_cast<std::size_t>(size));
    in.seekg(0);
    in.read(text.data(), size);
    if (in.gcount() != size) throw InputError(path + ": " + what + " file could not be read to its end");
  }
  return text;
}

}  // namespace slidelab
