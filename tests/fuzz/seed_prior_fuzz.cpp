// selector.json text (the learned seed prior): parse and refuse, or return a prior
// whose probability is a number in [0, 1] and which survives its own writer.
#include <cmath>

#include "fuzz_util.hpp"
#include "lagat/selector/seed_prior_file.hpp"

namespace lagat::fuzz {

void check_seed_prior(const std::string& t) {
  value_or_error([&] {
    const lagat::SeedPrior p = lagat::parse_seed_prior(t, "fuzz/selector.json");
    lagat::SeedFeatures f{};
    for (int k = 0; k < lagat::kSeedFeatureCount; ++k) f[k] = static_cast<float>(k) - 3;
    const double q = p.probability(f);
    if (!(q >= 0 && q <= 1)) fail("probability outside [0, 1]");
    const lagat::SeedPrior again =
        lagat::parse_seed_prior(lagat::seed_prior_json(p, {}), "again.json");
    if (again.weights != p.weights || again.map_fingerprint != p.map_fingerprint)
      fail("seed_prior_json round trip");
  });
}

}  // namespace lagat::fuzz

LAGAT_FUZZ_ENTRY(lagat::fuzz::check_seed_prior)
