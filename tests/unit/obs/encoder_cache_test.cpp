// EncoderCache: lookups by the whole observation's fingerprint, FIFO eviction at capacity, shape
// checks.
#include "lagat/obs/encoder_cache.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "lagat/util/error.hpp"

namespace lagat {
namespace {

std::vector<float> key(float a, float b, float c) { return {a, b, c}; }

TEST(EncoderCache, ReturnsWhatWasInsertedForTheSameObservationOnly) {
  EncoderCache cache(8);
  cache.set_shape(3, 2);
  const auto k1 = key(0, 1, 0.5f), k2 = key(0, 1, 0.25f);
  const std::vector<float> v1 = {7, 8};
  EXPECT_EQ(cache.find(k1.data()), nullptr);
  cache.insert(k1.data(), v1.data());
  const float* hit = cache.find(k1.data());
  ASSERT_NE(hit, nullptr);
  EXPECT_EQ(hit[0], 7);
  EXPECT_EQ(hit[1], 8);
  EXPECT_EQ(cache.find(k2.data()), nullptr);  // one float differs: a miss
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_EQ(cache.misses(), 2);
  EXPECT_EQ(cache.size(), 1u);
}

TEST(EncoderCache, EvictsTheOldestEntryWhenFull) {
  EncoderCache cache(2);
  cache.set_shape(3, 1);
  const auto a = key(1, 0, 0), b = key(2, 0, 0), c = key(3, 0, 0);
  const float va = 10, vb = 20, vc = 30;
  cache.insert(a.data(), &va);
  cache.insert(b.data(), &vb);
  cache.insert(c.data(), &vc);  // evicts a
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.find(a.data()), nullptr);
  ASSERT_NE(cache.find(b.data()), nullptr);
  EXPECT_EQ(*cache.find(b.data()), 20);
  EXPECT_EQ(*cache.find(c.data()), 30);
}

TEST(EncoderCache, ZeroCapacityNeverHitsAndShapeChangesAreErrors) {
  EncoderCache off(0);
  off.set_shape(3, 1);
  const auto a = key(1, 2, 3);
  const float v = 1;
  off.insert(a.data(), &v);
  EXPECT_EQ(off.find(a.data()), nullptr);
  EncoderCache cache(4);
  EXPECT_THROW(cache.find(a.data()), Error);  // before set_shape
  cache.set_shape(3, 1);
  cache.set_shape(3, 1);  // same shape again is fine
  EXPECT_THROW(cache.set_shape(4, 1), Error);
  EXPECT_THROW(EncoderCache(4).set_shape(0, 1), Error);
}

}  // namespace
}  // namespace lagat
