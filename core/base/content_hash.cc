#include "core/base/content_hash.h"

#include <cstdio>

namespace slidelab {

std::uint64_t Fnv1a(std::uint64_t hash, std::string_view bytes) {
  constexpr std::uint64_t kFnvPrime = 1099511628211ull;
  for (const char byte : bytes) {
    hash ^= static_cast<unsigned char>(byte);
    hash *= kFnvPrime;
  }
  return hash;
}

std::string HashHex(std::uint64_t hash) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

}  // namespace slidelab
