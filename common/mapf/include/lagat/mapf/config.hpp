#pragma once
// A configuration: one vertex per agent. A solution: the configurations at
// t = 0..T (T = makespan), first = starts, last = goals.
#include <cstdint>
#include <vector>

#include "lagat/mapf/grid.hpp"

namespace lagat {

using Config = std::vector<VertexId>;
using Solution = std::vector<Config>;

// The cells of a configuration's vertices, agent by agent.
inline std::vector<Cell> cells_of(const Grid& g, const Config& c) {
  std::vector<Cell> out;
  out.reserve(c.size());
  for (VertexId v : c) out.push_back(g.cell(v));
  return out;
}

struct ConfigHash {
  size_t operator()(const Config& c) const noexcept {
    // 64-bit mix per element (splitmix64 finaliser), order-sensitive.
    uint64_t h = 0x9e3779b97f4a7c15ULL ^ c.size();
    for (VertexId v : c) {
      uint64_t z = h + 0x9e3779b97f4a7c15ULL + static_cast<uint64_t>(static_cast<uint32_t>(v));
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      h = z ^ (z >> 31);
    }
    return static_cast<size_t>(h);
  }
};

}  // namespace lagat
