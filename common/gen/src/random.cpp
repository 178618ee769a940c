#include "lagat/gen/random.hpp"

#include <limits>

#include "lagat/util/hash.hpp"
#include "lagat/util/seed.hpp"

namespace lagat::gen {

uint64_t instance_seed(uint64_t run_seed, std::string_view id) {
  return splitmix64(splitmix64(run_seed) ^ fnv1a(id)) >> 33;
}

Rng instance_rng(uint64_t seed, std::string_view id) {
  return Rng(splitmix64(splitmix64(seed + 0x632be59bd9b4e019ULL) ^ fnv1a(id)));
}

int64_t uniform_int(Rng& rng, int64_t lo, int64_t hi) {
  const uint64_t range = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo);
  if (range == std::numeric_limits<uint64_t>::max()) return static_cast<int64_t>(rng());
  const uint64_t n = range + 1;
  // Reject the top partial block so every residue is equally likely.
  const uint64_t limit =
      std::numeric_limits<uint64_t>::max() - std::numeric_limits<uint64_t>::max() % n;
  uint64_t x = rng();
  while (x >= limit) x = rng();
  return static_cast<int64_t>(static_cast<uint64_t>(lo) + x % n);
}

double uniform_real(Rng& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);  // 2^-53
  return lo + (hi - lo) * u;
}

size_t weighted_choice(Rng& rng, const std::vector<double>& weights) {
  double total = 0.0;
  for (const double w : weights) total += w;
  const double u = uniform_real(rng, 0.0, total);
  double acc = 0.0;
  for (size_t i = 0; i < weights.size(); ++i) {
    acc += weights[i];
    if (u < acc) return i;
  }
  // Rounding can leave u == total: take the last index with positive weight.
  for (size_t i = weights.size(); i > 0; --i)
    if (weights[i - 1] > 0.0) return i - 1;
  return 0;
}

}  // namespace lagat::gen
