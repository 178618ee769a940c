#pragma once
// splitmix64 finaliser: turns (seed, index) style combinations into
// well-spread 64-bit stream seeds. Shared by every stage that derives
// per-item RNG seeds, so they all mix the same way.
#include <cstdint>

namespace lagat {

inline uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace lagat
