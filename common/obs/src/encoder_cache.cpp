#include "lagat/obs/encoder_cache.hpp"

#include <algorithm>
#include <string>

#include "lagat/util/error.hpp"

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace lagat {

EncoderCache::EncoderCache(size_t capacity) : capacity_(capacity) {}

void EncoderCache::set_shape(size_t key_floats, size_t value_floats) {
  if (key_floats == 0 || value_floats == 0) throw Error("encoder cache: empty key or value shape");
  if (key_floats_ == key_floats && value_floats_ == value_floats) return;
  if (key_floats_ != 0)
    throw Error("encoder cache: shape " + std::to_string(key_floats) + " -> " +
                std::to_string(value_floats) + " floats, but it holds " +
                std::to_string(key_floats_) + " -> " + std::to_string(value_floats_));
  key_floats_ = key_floats;
  value_floats_ = value_floats;
  // Reserved, not filled: the slots are used in order, so a search that guides a few
  // nodes touches only those (zero-filling a whole ring made a first model call slow).
  values_.reserve(capacity_ * value_floats_);
  slot_key_.assign(capacity_, Fingerprint{});
  index_.reserve(capacity_);
}

EncoderCache::Fingerprint EncoderCache::fingerprint(const float* observation) const {
  const XXH128_hash_t h = XXH3_128bits(observation, key_floats_ * sizeof(float));
  return {h.low64, h.high64};
}

const float* EncoderCache::find(const float* observation) {
  if (key_floats_ == 0) throw Error("encoder cache: used before set_shape");
  if (capacity_ > 0) {
    const Fingerprint f = fingerprint(observation);
    const auto range = index_.equal_range(f.low);
    for (auto it = range.first; it != range.second; ++it)
      if (slot_key_[it->second] == f) {
        ++hits_;
        return value(it->second);
      }
  }
  ++misses_;
  return nullptr;
}

void EncoderCache::insert(const float* observation, const float* encoding) {
  if (key_floats_ == 0) throw Error("encoder cache: used before set_shape");
  if (capacity_ == 0) return;
  const size_t slot = next_;
  next_ = (next_ + 1) % capacity_;
  if (index_.size() == capacity_) {  // full: the slot holds the oldest entry; evict it
    const auto range = index_.equal_range(slot_key_[slot].low);
    for (auto it = range.first; it != range.second; ++it)
      if (it->second == slot) {
        index_.erase(it);
        break;
      }
  }
  const Fingerprint f = fingerprint(observation);
  if (values_.size() == slot * value_floats_)  // first use of this slot
    values_.resize(values_.size() + value_floats_);
  std::copy(encoding, encoding + value_floats_, value(slot));
  slot_key_[slot] = f;
  index_.emplace(f.low, slot);
}

}  // namespace lagat
