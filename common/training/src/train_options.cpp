#include "lagat/training/train_options.hpp"

#include <cmath>

#include "lagat/util/error.hpp"

namespace lagat {

TrainProfile train_profile(const std::string& name) {
  if (name == "quick") return {"quick", 3, 2, 100, {1, 5}};
  if (name == "paper") return {"paper", 200, 4, 500, {1, 5, 15, 60}};
  throw Error("unknown training profile \"" + name + "\" (use quick or paper)");
}

DaggerOptions TrainOptions::dagger_options() const {
  const TrainProfile p = train_profile(profile);
  DaggerOptions d = dagger;
  if (d.every <= 0) d.every = p.dagger_every;
  if (d.instances <= 0) d.instances = p.dagger_instances;
  if (d.expert_timeouts_s.empty()) d.expert_timeouts_s = p.dagger_timeouts_s;
  if (d.step_factor <= 0) throw Error("--dagger-step-factor must be positive");
  d.progress = progress;
  return d;
}

double cosine_lr(int64_t step, int64_t total_steps, double lr_max, double lr_min) {
  if (total_steps <= 0) return lr_max;
  const double t = std::min<double>(1.0, static_cast<double>(step) / total_steps);
  return lr_min + (lr_max - lr_min) * 0.5 * (1.0 + std::cos(M_PI * t));
}

}  // namespace lagat
