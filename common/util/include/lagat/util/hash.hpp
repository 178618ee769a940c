#pragma once
// FNV-1a 64: the one string hash of the project (instance seeds, map and index
// fingerprints). Stable across platforms and versions; not for security.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace lagat {

constexpr uint64_t kFnv1aBasis = 0xcbf29ce484222325ULL;

// Continues hash `h` over the bytes of `s` (start with kFnv1aBasis).
inline uint64_t fnv1a(std::string_view s, uint64_t h = kFnv1aBasis) {
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

// 16 lower-case hex digits.
inline std::string hex16(uint64_t h) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace lagat
