#include "lagat/training/train_options.hpp"

#include <cmath>

#include "lagat/util/error.hpp"

namespace lagat {

TrainProfile train_profile(const std::string& name) {
  if (name == "quick") return {"quick", 3};
  if (name == "paper") return {"paper", 200};
  throw Error("unknown training profile \"" + name + "\" (use quick or paper)");
}

double cosine_lr(int64_t step, int64_t total_steps, double lr_max, double lr_min) {
  if (total_steps <= 0) return lr_max;
  const double t = std::min<double>(1.0, static_cast<double>(step) / total_steps);
  return lr_min + (lr_max - lr_min) * 0.5 * (1.0 + std::cos(M_PI * t));
}

}  // namespace lagat
