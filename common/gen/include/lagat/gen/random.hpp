#pragma once
// Portable random draws for the generators. std::mt19937_64's output is fixed by
// the standard, but std::uniform_int_distribution & co. differ between standard
// libraries; these helpers do not, so a seed gives byte-identical files everywhere.
#include <cstdint>
#include <random>
#include <string_view>
#include <utility>
#include <vector>

namespace lagat::gen {

using Rng = std::mt19937_64;

// The per-instance seed (index.csv's seed column): a splitmix64 mix of the run's seed
// and the instance id (FNV-1a), in [0, 2^31) so that it also serves as a lacam3-style
// int solver seed. It does not depend on the count, the shard or other instances.
uint64_t instance_seed(uint64_t run_seed, std::string_view id);
// The generator of instance `id` with index seed `seed`: both enter the state, so two
// ids whose 31-bit seeds collide still get different instances.
Rng instance_rng(uint64_t seed, std::string_view id);

// Uniform integer in [lo, hi] (inclusive); unbiased (rejection sampling).
int64_t uniform_int(Rng& rng, int64_t lo, int64_t hi);
// Uniform real in [lo, hi) with 53 random bits.
double uniform_real(Rng& rng, double lo, double hi);

// Fisher-Yates shuffle with uniform_int.
template <class T>
void shuffle(std::vector<T>& v, Rng& rng) {
  for (size_t i = v.size(); i > 1; --i) {
    const size_t j = static_cast<size_t>(uniform_int(rng, 0, static_cast<int64_t>(i) - 1));
    std::swap(v[i - 1], v[j]);
  }
}

// Index drawn with probability weights[i] / sum(weights); weights >= 0, sum > 0.
size_t weighted_choice(Rng& rng, const std::vector<double>& weights);

}  // namespace lagat::gen
