#pragma once
// lacam3's anytime helpers, run beside the search once it has a solution: each
// helper thread repeatedly takes the best known solution and either refines it
// (LNS: common/refine's LnsSession, replanning a group of agents with SIPP,
// keeping non-worse plans) or, with probability recursive_rate, runs a
// recursive LaCAM* from one of its intermediate configurations. Results are
// handed to the search, which merges them into its graph (LaCAM* rewiring).
// With cfg.objective = kSoc the helpers spend the last cfg.soc_polish_share of
// the time refining the best solution's sum of costs instead (LNS, SoC objective).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/search/search_config.hpp"
#include "lagat/util/deadline.hpp"

namespace lagat {

class SharedIncumbent;

// What one helper's jobs have achieved: loss removed and time spent per kind.
struct HelperYield {
  double recursive_gain = 0, recursive_ms = 0;
  double refine_gain = 0, refine_ms = 0;
};

// Share of helper time given to recursive calls: cfg.recursive_rate until both
// kinds have run (or when cfg.recursive_adaptive is off), then each kind's share
// of the loss removed per ms, clamped to [recursive_rate, recursive_rate_max].
double recursive_share(const SearchConfig& cfg, const HelperYield& yield);

// The start race's rounds (SearchConfig::refiner_race_starts): the candidates each round
// refines, the better half (rounded up) going on, until one is left; {} for 0 or 1 start.
std::vector<int> race_round_sizes(int starts);

// A place among the helpers searching a fresh plan at once (restarts, the start race;
// SearchConfig::refiner_fresh_plans_at_once, 0: any number): each holds a LaCAM* graph
// while it searches. Not held when all `at_once` are taken; `running` counts the held.
class FreshPlanSlot {
 public:
  FreshPlanSlot() = default;
  FreshPlanSlot(std::atomic<int>* running, int at_once);
  FreshPlanSlot(const FreshPlanSlot&) = delete;
  FreshPlanSlot& operator=(const FreshPlanSlot&) = delete;
  FreshPlanSlot& operator=(FreshPlanSlot&& other) noexcept;
  ~FreshPlanSlot();
  bool held() const { return running_ != nullptr; }

 private:
  std::atomic<int>* running_ = nullptr;
};

class Improver {
 public:
  // Solves from `start` to the goals within `deadline`; empty when it fails.
  using RecursiveCall = std::function<Solution(const Config& start, const Deadline& deadline,
                                               uint64_t seed, const std::atomic<bool>* cancel)>;

  // refine_only: the search only collects the helpers' plans (Planner::refine_only).
  Improver(const Instance& ins, const DistTable& dist, const SearchConfig& cfg, uint64_t seed,
           RecursiveCall recursive, bool refine_only = false);
  ~Improver();
  Improver(const Improver&) = delete;
  Improver& operator=(const Improver&) = delete;

  // Spawns `threads` helpers working from `best` until stop() or `deadline`.
  void start(const Solution& best, const Deadline& deadline, int threads);
  // The search found a better solution (its sum_of_loss is `loss`).
  void publish(const Solution& best, int loss);
  // Moves the helpers' results (oldest first) into *out; false when none.
  bool take(std::vector<Solution>* out);
  bool has_results() const { return pending_.load(std::memory_order_relaxed); }
  void stop();  // signals and joins; idempotent
  long long refine_steps() const { return refine_steps_; }
  long long recursive_calls() const { return recursive_calls_; }
  long long refine_restarts() const { return refine_restarts_; }  // fresh trajectories begun
  long long shared_conflicts() const;  // commits refused on the shared incumbent

 private:
  class Helper;  // one helper thread's loop and state (improver.cpp)
  void run(int worker, Deadline deadline);
  void post(Solution sol);
  void offer_soc(const Solution& plan);  // with mu_ held
  SharedIncumbent* join_shared(const Solution& plan);
  const Instance& ins_;
  const DistTable& dist_;
  SearchConfig cfg_;
  uint64_t seed_;
  RecursiveCall recursive_;
  bool refine_only_;
  int helpers_ = 0;
  std::unique_ptr<SharedIncumbent> shared_;  // refine_only, several helpers, SoC phase
  std::vector<std::thread> threads_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> pending_{false};
  std::atomic<long long> refine_steps_{0}, recursive_calls_{0}, refine_restarts_{0};
  mutable std::mutex mu_;
  std::atomic<int> fresh_plans_running_{0};  // helpers searching a fresh plan now
  Solution best_;
  int best_loss_ = 0;
  uint64_t best_version_ = 0;  // bumped by every publish that replaced best_
  Solution soc_best_;          // with cfg.objective = kSoc: the lowest-SoC plan seen
  int soc_best_cost_ = 0;
  uint64_t soc_best_version_ = 0;
  std::vector<Solution> results_;
};

}  // namespace lagat
