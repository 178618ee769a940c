#include "lagat/refine/seed_signals.hpp"

namespace lagat {

void SeedSignalBoard::offer(const Paths& paths) {
  if (!wants_plan_.load(std::memory_order_relaxed)) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!wants_plan_.load(std::memory_order_relaxed) || closed_) return;
    plan_ = paths;
    pending_ = true;
    ++offered_;
    wants_plan_.store(false, std::memory_order_relaxed);
  }
  changed_.notify_all();
}

std::shared_ptr<const ModelSignals> SeedSignalBoard::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

bool SeedSignalBoard::take_plan(Paths* out) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return pending_ || closed_; });
  if (closed_) return false;
  out->swap(plan_);
  pending_ = false;
  ++taken_;
  return true;
}

long long SeedSignalBoard::plans_offered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return offered_;
}

void SeedSignalBoard::publish(ModelSignals signals) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    signals.plan = taken_;
    latest_ = std::make_shared<const ModelSignals>(std::move(signals));
    wants_plan_.store(!closed_, std::memory_order_relaxed);
  }
  changed_.notify_all();
}

void SeedSignalBoard::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    wants_plan_.store(false, std::memory_order_relaxed);
  }
  changed_.notify_all();
}

bool SeedSignalBoard::wait_for_signals() const {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return latest_ != nullptr || closed_; });
  return latest_ != nullptr;
}

}  // namespace lagat
