#pragma once
// Iterative refinement (lacam3's LNS refiner): repeatedly take a group of
// agents, drop their paths, replan them one by one with SIPP against everyone
// else's paths, and keep the result when its cost (sum_of_loss, or SoC) is not worse.
// This header is the contract between the search core (common/search) and the
// refiner implementation (common/refine/src).
#include <atomic>
#include <cstdint>
#include <memory>
#include <random>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/refine/neighborhood.hpp"
#include "lagat/util/deadline.hpp"

namespace lagat {

struct RefinerConfig {
  // Largest group replanned in one step. lacam3 uses 30; 8 (as MAPF-LNS) removed
  // several times more loss per second in bench/refine_bench (docs/refine.md).
  int max_group_size = 8;
  int num_refiners = 4;  // concurrent refiner threads in IterativeRefiner (lacam3: 4)
  // Group size drawn uniformly in [min_group_size, max_group_size] (capped at N) per step.
  int min_group_size = 1;
  // How groups are picked; kRandom is lacam3's choice (see neighborhood.hpp).
  Neighborhood neighborhood = Neighborhood::kAdaptive;
  // SIPP label budget per replanned agent (SippRequest::max_nodes); a replan
  // that runs out of it counts as failed.
  long long sipp_max_nodes = 1'000'000;
  // What a step must not make worse (and SIPP minimises): lacam3's sum_of_loss,
  // or the sum of costs (SIPP then minimises each agent's arrival time).
  Objective objective = Objective::kLoss;
};

// One LNS step on `sol` (a valid solution of `ins`). Returns a valid solution
// whose cost (cfg.objective) is <= that of `sol`; `sol` itself when the group's replan
// failed, was worse, or the deadline passed. Deterministic given `rng`'s state.
Solution refine_once(const Instance& ins, const DistTable& dist, const Solution& sol,
                     std::mt19937_64& rng, const Deadline& deadline, const RefinerConfig& cfg);

// Sequential refinement until the deadline or `max_iterations` steps (< 0: no
// cap). Deterministic given the seed when the deadline does not cut it short.
Solution refine_until(const Instance& ins, const DistTable& dist, Solution sol,
                      const Deadline& deadline, const RefinerConfig& cfg, uint64_t seed,
                      long long max_iterations = -1);

// cfg.num_refiners threads refining concurrently until stop() or the deadline.
// Keeps the best (lowest cost in cfg.objective) valid solution seen, from its own work or
// offered from outside (e.g. a better solution the search just found).
class IterativeRefiner {
 public:
  IterativeRefiner(const Instance& ins, const DistTable& dist, const RefinerConfig& cfg,
                   uint64_t seed);
  ~IterativeRefiner();  // stops and joins
  IterativeRefiner(const IterativeRefiner&) = delete;
  IterativeRefiner& operator=(const IterativeRefiner&) = delete;

  void offer(const Solution& sol);       // kept if better than the current best
  void start(const Deadline& deadline);  // spawns the threads; needs an offered solution
  void stop();                           // signals and joins; idempotent
  Solution best() const;                 // snapshot (empty before any offer)
  int best_cost() const;                 // cost (cfg.objective) of best(); INT_MAX before any offer
  long long iterations() const;          // LNS steps done so far, all threads
  bool running() const;                  // some thread still refining (false after the deadline)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lagat
