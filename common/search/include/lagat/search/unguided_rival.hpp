#pragma once
// LaGAT's fallback against misguidance (docs/solve.md "Weak models"): unguided
// LaCAM (vanilla LaCAM plus lacam3's swap operation: cost-to-go PIBT, no model)
// races a guided search to the first solution on a thread of its own (the core
// that guided LaCAM leaves idle until its first solution). The guided planner
// makes its model call k + 1 only once the rival has started k iterations, so
// with a rival that solves in R iterations the guided search's first solution
// (its own or the rival's, added to its graph) comes after at most R + 1 model
// calls: a bound in counts, whatever the model, and in time about the rival's
// own. Guided iterations without a model call (known configurations, failed
// constraints) never wait.
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/search/scatter.hpp"
#include "lagat/search/search_config.hpp"
#include "lagat/search/search_result.hpp"
#include "lagat/util/deadline.hpp"

namespace lagat {

class UnguidedRival {
 public:
  // The rival's search: SearchConfig::vanilla() with swap (vanilla alone fails on
  // dense-warehouse at 64 agents in 10 s, where this solves in milliseconds);
  // `scatter`: with the expert's space-utilisation hints.
  static SearchConfig config(bool scatter = false);

  // `ins` and `dist` (ins.goals' cost-to-go) must outlive the rival. With `scatter` on,
  // `paths` (the guided planner's, built for ins.starts) are the hints, else it builds its own.
  UnguidedRival(const Instance& ins, const DistTable& dist, uint64_t seed, bool scatter = false,
                std::shared_ptr<const Scatter> paths = nullptr);
  ~UnguidedRival();  // stop()
  UnguidedRival(const UnguidedRival&) = delete;
  UnguidedRival& operator=(const UnguidedRival&) = delete;

  void start(const Deadline& deadline);
  // Blocks until the rival has started k iterations or has finished; true when it
  // has started k (false: it finished in fewer).
  bool wait_for(long long k) const;
  bool finished() const { return finished_.load(std::memory_order_acquire); }
  // Iterations started so far.
  long long iterations() const { return progress_.load(std::memory_order_acquire); }
  // Cancels the search (if still running) and joins; idempotent.
  void stop();
  // After stop(): the rival's result; its solution is empty when it found none.
  const SearchResult& result() const { return result_; }

 private:
  const Instance& ins_;
  const DistTable& dist_;
  uint64_t seed_;
  bool scatter_;
  std::shared_ptr<const Scatter> paths_;
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> finished_{false};
  std::atomic<long long> progress_{0};
  SearchResult result_;
};

}  // namespace lagat
