#pragma once
// LaCAM's explored table: configuration -> high-level node. One std::unordered_map
// grown to millions of 128-agent configurations stalls the search for about a second
// each time it rehashes (dense-warehouse, vanilla LaCAM, 30 s: 965 ms at 712K entries,
// which no deadline check can interrupt). Here the entries are split over kShards maps
// by a cheap hash of two positions, so one rehash moves 1/kShards of them, and each map
// stores its entries' hash codes, so a rehash does not recompute them.
#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "lagat/mapf/config.hpp"

namespace lagat {

class HNode;

class ExploredTable {
 public:
  static constexpr int kShards = 64;
  using Entry = std::pair<const Config, HNode*>;

  // The node of configuration q, or nullptr.
  HNode* find(const Config& q) const {
    const Map& m = shards_[shard(q)];
    const auto it = m.find(q);
    return it == m.end() ? nullptr : it->second;
  }
  // Adds q (which must be absent) with no node yet. The entry, and the address of
  // its key, stay valid for the table's lifetime.
  Entry& add(Config&& q) {
    Map& m = shards_[shard(q)];
    return *m.emplace(std::move(q), nullptr).first;
  }
  size_t size() const {
    size_t n = 0;
    for (const Map& m : shards_) n += m.size();
    return n;
  }

 private:
  // Not noexcept on purpose: libstdc++ then caches each entry's hash code.
  struct Hash {
    size_t operator()(const Config& c) const { return ConfigHash{}(c); }
  };
  using Map = std::unordered_map<Config, HNode*, Hash>;
  static int shard(const Config& q) {
    if (q.empty()) return 0;
    uint64_t z = (static_cast<uint64_t>(static_cast<uint32_t>(q.front())) << 32) ^
                 static_cast<uint32_t>(q.back()) ^ (q.size() << 20);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<int>((z ^ (z >> 31)) % kShards);
  }
  std::array<Map, kShards> shards_;
};

}  // namespace lagat
