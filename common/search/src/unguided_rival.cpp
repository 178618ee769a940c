#include "lagat/search/unguided_rival.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <exception>

#include "lagat/search/planner.hpp"

namespace lagat {

SearchConfig UnguidedRival::config(bool scatter) {
  SearchConfig c = SearchConfig::vanilla();
  c.swap = true;
  c.scatter = scatter;
  return c;
}

UnguidedRival::UnguidedRival(const Instance& ins, const DistTable& dist, uint64_t seed,
                             bool scatter, std::shared_ptr<const Scatter> paths)
    : ins_(ins), dist_(dist), seed_(seed), scatter_(scatter), paths_(std::move(paths)) {}

UnguidedRival::~UnguidedRival() { stop(); }

void UnguidedRival::start(const Deadline& deadline) {
  thread_ = std::thread([this, deadline] {
    PlannerHooks hooks;
    hooks.cancel = &cancel_;
    hooks.progress = &progress_;
    hooks.scatter = paths_;
    try {
      Planner planner(ins_, dist_, config(scatter_), seed_, hooks);
      result_ = planner.solve(deadline);
    } catch (const std::exception& e) {  // e.g. out of memory: the guided search goes on alone
      spdlog::warn("unguided rival stopped: {}", e.what());
      result_ = SearchResult{};
    }
    finished_.store(true, std::memory_order_release);
  });
}

bool UnguidedRival::wait_for(long long k) const {
  // The rival's iterations take microseconds, a guided node a model call: this
  // waits at all only while the rival's thread starts or is descheduled.
  for (int spins = 0; iterations() < k && !finished(); ++spins) {
    if (spins < 100)
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  return iterations() >= k;
}

void UnguidedRival::stop() {
  cancel_.store(true, std::memory_order_relaxed);
  if (thread_.joinable()) thread_.join();
}

}  // namespace lagat
