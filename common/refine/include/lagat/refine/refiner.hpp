#pragma once
// The settings of lacam3's LNS refinement: repeatedly take a group of agents,
// drop their paths, replan them one by one with SIPP against everyone else's
// paths, and keep the result when its cost (sum_of_loss, or SoC) is not worse.
// The steps are LnsSession's (lns.hpp); the search's helper threads run them
// (common/search, Improver).
#include "lagat/mapf/solution.hpp"
#include "lagat/refine/neighborhood.hpp"

namespace lagat {

struct RefinerConfig {
  // Largest group replanned in one step: lacam3's 30, what the search's helpers use
  // (SearchConfig::refiner_group_size takes its default from here). Alone, groups of at
  // most 8 (as MAPF-LNS) removed more loss per second in bench/refine_bench
  // (docs/refine.md).
  int max_group_size = 30;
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

}  // namespace lagat
