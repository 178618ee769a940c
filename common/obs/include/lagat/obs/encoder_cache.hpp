#pragma once
// A memo of a policy's per-agent encoder for one search: an agent's observation
// (all ObsSpec::floats_per_agent() floats, as their 128-bit XXH3 fingerprint) -> the
// encoder's output for it. MAGAT*'s CNN sees one agent's field of view and nothing
// else, so an agent whose observation is unchanged since an earlier node (it waited and
// nobody near it moved: most agents in a dense LaCAM search) gets the same features back
// without a CNN pass (docs/model.md, "Encoder cache"). Two different observations share
// a fingerprint with probability about 2^-128 per comparison; keeping the fingerprint
// instead of the observation's 484 floats takes the cache from ~11 to ~3 MB at the
// default capacity.
// Nothing can go stale while the weights are fixed: a solve's Policy never
// changes; the trainer's model does, so training never uses one.
// Bounded: a ring of `capacity` slots, the oldest entry is evicted first.
// Not thread-safe; one cache per search (ConfigScorer owns one).
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace lagat {

class EncoderCache {
 public:
  // ~3 MB for MAGAT*'s 192-float encodings. Hits come from the last few nodes (agents that
  // waited): on dense-warehouse 128 a ring of 1024, 4096 or 16384 hits 36-44% alike, and
  // 16384 (then 44 MB, full keys) put `solve` over 2x lacam3's peak memory (docs/peers.md,
  // "Memory").
  static constexpr size_t kDefaultCapacity = 4096;
  explicit EncoderCache(size_t capacity = kDefaultCapacity);

  // Sizes of a key (observation) and a value (encoding), fixed by the first
  // call; lagat::Error when a later call disagrees (a different model or spec).
  void set_shape(size_t key_floats, size_t value_floats);
  // The cached encoding of `observation`, or nullptr. The pointer is valid until
  // the next insert().
  const float* find(const float* observation);
  void insert(const float* observation, const float* encoding);

  size_t capacity() const { return capacity_; }
  size_t size() const { return index_.size(); }
  long long hits() const { return hits_; }
  long long misses() const { return misses_; }

 private:
  struct Fingerprint {
    uint64_t low = 0, high = 0;
    bool operator==(const Fingerprint& o) const { return low == o.low && high == o.high; }
  };
  Fingerprint fingerprint(const float* observation) const;
  float* value(size_t slot) { return &values_[slot * value_floats_]; }

  size_t capacity_;
  size_t key_floats_ = 0, value_floats_ = 0;
  std::vector<float> values_;
  std::vector<Fingerprint> slot_key_;
  size_t next_ = 0;
  std::unordered_multimap<uint64_t, size_t> index_;  // fingerprint's low half -> slot
  long long hits_ = 0, misses_ = 0;
};

}  // namespace lagat
