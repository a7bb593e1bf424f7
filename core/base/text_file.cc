#include "core/base/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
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

namespace {

// Room for `size` bytes in *buffer, keeping its first `keep` bytes.
void Reserve(TextFileBuffer* buffer, std::size_t size, std::size_t keep) {
  if (buffer->capacity >= size) return;
  std::unique_ptr<char[]> grown(new char[size]);  // default-initialized: not zeroed
  if (keep) std::copy(buffer->data.get(), buffer->data.get() + keep, grown.get());
  buffer->data = std::move(grown);
  buffer->capacity = size;
}

}  // namespace

std::string_view ReadTextFileInto(const std::string& path, const std::string& what, TextFileBuffer* buffer) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": " + what + " file cannot be opened (missing or unreadable)");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat status {};
  if (::fstat(fd, &status) != 0) throw InputError(path + ": " + what + " file cannot be opened (missing or unreadable)");
  if (S_ISDIR(status.st_mode)) throw InputError(path + ": is a folder, not a " + what + " file");
  // A regular file is read to the size it has now (as ReadTextFile does), in one read() unless the
  // kernel returns less; anything else (a pipe) until it ends.
  const bool regular = S_ISREG(status.st_mode);
  const std::size_t expected = regular ? static_cast<std::size_t>(status.st_size) : 0;
  Reserve(buffer, std::max<std::size_t>(expected, 1), 0);
  std::size_t size = 0;
  while (!regular || size < expected) {
    if (size == buffer->capacity) Reserve(buffer, 2 * buffer->capacity, size);
    const ssize_t got = ::read(fd, buffer->data.get() + size, (regular ? expected : buffer->capacity) - size);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0 || (got == 0 && regular)) throw InputError(path + ": " + what + " file could not be read to its end");
    if (got == 0) break;
    size += static_cast<std::size_t>(got);
  }
  return std::string_view(buffer->data.get(), size);
}

}  // namespace slidelab
