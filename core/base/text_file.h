#pragma once
// The one way a whole text file is read (scenarios, records, recordings, manifests, result JSON).

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace slidelab {

// The bytes of `path`. Throws InputError "<path>: <what> file cannot be opened (missing or
// unreadable)" or "... could not be read to its end"; `what` says which file it is ("scenario").
std::string ReadTextFile(const std::string& path, const std::string& what);

// Storage a thread keeps for the files it reads one after the other: grown when a file is larger,
// never zeroed (the read overwrites it), so reading many files costs no fresh pages.
struct TextFileBuffer {
  std::unique_ptr<char[]> data;
  std::size_t capacity = 0;
};

// The bytes of `path` read with one read() into *buffer, as a view into it (valid until the next
// read into the same buffer); the same errors as ReadTextFile.
std::string_view ReadTextFileInto(const std::string& path, const std::string& what, TextFileBuffer* buffer);

}  // namespace slidelab
