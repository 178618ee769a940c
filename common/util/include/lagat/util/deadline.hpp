#pragma once
// A wall-clock budget shared by everything a solver runs. Cheap to query from
// any thread; a limit <= 0 ms means "expired at once", kNoLimit means never.
#include <chrono>
#include <limits>

namespace lagat {

class Deadline {
 public:
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();

  explicit Deadline(double limit_ms = kNoLimit)
      : start_(std::chrono::steady_clock::now()), limit_ms_(limit_ms) {}

  double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }
  double remaining_ms() const { return limit_ms_ - elapsed_ms(); }
  bool expired() const { return elapsed_ms() >= limit_ms_; }
  double limit_ms() const { return limit_ms_; }
  // A deadline that ends at the earlier of this one and `ms` from now.
  Deadline sub(double ms) const {
    Deadline d = *this;
    const double until = elapsed_ms() + ms;
    if (until < d.limit_ms_) d.limit_ms_ = until;
    return d;
  }

 private:
  std::chrono::steady_clock::time_point start_;
  double limit_ms_;
};

}  // namespace lagat
