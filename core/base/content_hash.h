#pragma once
// FNV-1a (64 bit): the one byte hash of the project, for fingerprints that tell contents apart
// (scenario_hash, a run JSON's csv_hash). Not cryptographic: it detects change, not forgery.

#include <cstdint>
#include <string>
#include <string_view>

namespace slidelab {

inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;

// `hash` (kFnvOffset to start) mixed with `bytes`.
std::uint64_t Fnv1a(std::uint64_t hash, std::string_view bytes);

// 16 lower-case hex digits of a hash.
std::string HashHex(std::uint64_t hash);

}  // namespace slidelab
