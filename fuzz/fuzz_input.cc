#include "fuzz_input.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace slidelab::fuzz {

namespace {

void RemoveProcessFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(ProcessFolder(), ignored);
}

}  // namespace

const std::string& ProcessFolder() {
  static const std::string folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    const std::filesystem::path path =
        std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / ("slidelab-fuzz-" + std::to_string(getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
    return path.string();
  }();
  static const bool registered = (std::atexit(RemoveProcessFolder), true);
  (void)registered;
  return folder;
}

std::string WriteInput(const std::string& name, std::string_view bytes) {
  const std::string path = ProcessFolder() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

void RemoveInput(const std::string& name) {
  std::error_code ignored;
  std::filesystem::remove(ProcessFolder() + "/" + name, ignored);
}

std::pair<std::string_view, std::optional<std::string_view>> SplitParts(std::string_view input) {
  const std::size_t at = input.find(kPartSeparator);
  if (at == std::string_view::npos) return {input, std::nullopt};
  return {input.substr(0, at), input.substr(at + kPartSeparator.size())};
}

}  // namespace slidelab::fuzz
