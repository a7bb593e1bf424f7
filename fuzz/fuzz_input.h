#pragma once
// What the fuzz targets share: a folder of the process's own for the readers that take a path, and
// the split of one input into two files (a lab recording and its sidecar, a result's JSON and CSV).

#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace slidelab::fuzz {

// The line that separates an input's two files. A seed holds it once; without it there is no
// second file (no sidecar, no result CSV).
inline constexpr std::string_view kPartSeparator = "\n#~~ next file ~~#\n";

// An empty folder of this process's own ($TMPDIR/slidelab-fuzz-<pid>), made on first use and
// removed at a normal exit (a crash leaves it, beside the reproducer libFuzzer keeps).
const std::string& ProcessFolder();

// Writes `bytes` to ProcessFolder()/name, replacing what was there, and returns its path. Aborts
// when the file cannot be written: a harness fault, never the reader's.
std::string WriteInput(const std::string& name, std::string_view bytes);

// Removes ProcessFolder()/name if it exists.
void RemoveInput(const std::string& name);

// The input before the first kPartSeparator and, when there is one, the input after it.
std::pair<std::string_view, std::optional<std::string_view>> SplitParts(std::string_view input);

// The input as text.
inline std::string_view AsText(const unsigned char* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace slidelab::fuzz
