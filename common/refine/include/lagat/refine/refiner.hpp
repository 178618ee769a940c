#pragma once
// The settings of lacam3's LNS refinement: repeatedly take a group of agents,
// drop their paths, replan them one by one with SIPP against everyone else's
// paths, and keep the result when its cost (sum_of_loss, or SoC) is not worse.
// The steps are LnsSession's (lns.hpp); the search's helper threads run them
// (common/search, Improver).
#include <memory>

#include "lagat/mapf/solution.hpp"
#include "lagat/refine/neighborhood.hpp"

namespace lagat {

struct RefinerConfig {
  // Largest group replanned in one step: 8, as MAPF-LNS (lacam3's is 30); the search's
  // helpers use it (SearchConfig::refiner_group_size takes its default from here). Groups
  // of at most 8 removed more cost per second than 30 in bench/refine_bench and at 30 s
  // in bench/peers.sh (docs/refine.md, docs/peers.md).
  int max_group_size = 8;
  // Group size drawn uniformly in [min_group_size, max_group_size] (capped at N) per step,
  // or with GroupSizeRule::kBandit a power of two in that range picked by a Thompson
  // bandit per destroy heuristic (BALANCE).
  int min_group_size = 1;
  GroupSizeRule group_size_rule = GroupSizeRule::kUniform;
  // How groups are picked; kRandom is lacam3's choice (see neighborhood.hpp).
  Neighborhood neighborhood = Neighborhood::kAdaptive;
  // agent-walk's seed agent: the most delayed of 8 sampled, or (kThompson) a Thompson
  // draw among the seed_top_k most delayed (ADDRESS).
  SeedRule seed_rule = SeedRule::kTournament;
  int seed_top_k = 32;
  // SeedRule::kLearned's prior (seed_prior.hpp); without one kLearned acts as kThompson.
  std::shared_ptr<const SeedPrior> seed_prior;
  // Where a prior with model features gets MAGAT*'s signals (GroupRules::signals).
  std::shared_ptr<SeedSignalBoard> seed_signals;
  // agent-walk's walks (neighborhood.hpp): from any member's path, or MAPF-LNS's from the seed's.
  WalkRule walk_rule = WalkRule::kMembers;
  // The order of the first replan of a group (neighborhood.hpp); further orders are random.
  ReplanOrder replan_order = ReplanOrder::kRandom;
  // SIPP label budget per replanned agent (SippRequest::max_nodes); a replan
  // that runs out of it counts as failed.
  long long sipp_max_nodes = 1'000'000;
  // What a step must not make worse (and SIPP minimises): lacam3's sum_of_loss,
  // or the sum of costs (SIPP then minimises each agent's arrival time).
  Objective objective = Objective::kLoss;
  // Replans of one group per step, each in a new random order, each bounded to beat
  // the best before it; the best is kept (1: prioritized planning in one order, as
  // MAPF-LNS).
  int replan_orders = 1;
  // Share of steps that first take one (vertex, time) of a member's old path out of
  // reach (a wait of a member that waits, else any point before its arrival), so that
  // the group cannot come back unchanged; the step is kept, as any, when not worse.
  double perturb_share = 0;
  // Perturb only once this many of the session's steps in a row lowered nothing (0: from
  // the first step; docs/refine.md, "Perturbing after a stall").
  int perturb_after = 0;
  // Variable neighbourhoods after a stall: once stall_steps of the session's steps in a
  // row lowered nothing, group sizes are drawn uniformly in [max_group_size,
  // stall_group_size] until a step lowers the cost (0: off; docs/refine.md, "Larger groups
  // after a stall").
  int stall_group_size = 0;
  int stall_steps = 1000;
};

}  // namespace lagat
