#pragma once
// LNS refinement, the one mechanism (the search's helpers, the tests and
// bench/refine_bench all use it): the current per-agent paths, their collision
// table and the SIPP planner, so that consecutive steps on one solution cost
// only the replanning of the group.
#include <random>
#include <vector>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/refine/collision_table.hpp"
#include "lagat/refine/neighborhood.hpp"
#include "lagat/refine/paths.hpp"
#include "lagat/refine/refiner.hpp"
#include "lagat/refine/sipp.hpp"
#include "lagat/util/deadline.hpp"

namespace lagat {

struct LnsStepResult {
  bool accepted = false;  // the group's new paths replaced the old ones
  int cost_before = 0;    // the whole solution's cost (cfg.objective) before the step
  int cost_after = 0;
  int group_size = 0;
  Neighborhood neighborhood = Neighborhood::kRandom;
  // Set on accepted steps whose replan avoided a blocked point of a member's old path
  // (RefinerConfig::perturb_share), so the plan changed.
  bool perturbed = false;
};

// What replanning the group seeded by one agent would have removed (try_seeds).
struct SeedTrial {
  int seed = -1;
  int gain = 0;            // cost removed (0 when the replan failed or was not better)
  bool replanned = false;  // the replan succeeded within the group's old cost
  int group_size = 0;
};

class LnsSession {
 public:
  // `sol` must be a valid solution of `ins`; `ins` and `dist` must outlive the session.
  LnsSession(const Instance& ins, const DistTable& dist, const Solution& sol,
             const RefinerConfig& cfg);

  // Replaces the current plan (e.g. by a better one found elsewhere).
  void reset(const Solution& sol);
  // Gives these agents their paths in `source` (which fit each other's and the other
  // agents': e.g. a shared incumbent's). All old paths leave the table first.
  void assign(const std::vector<int>& agents, const Paths& source);
  // The agents of the last step (its group), and undoing it when it was accepted.
  const std::vector<int>& last_group() const { return group_; }
  void undo_last_step();
  // One LNS step: pick a group, replan it with SIPP in random order against the
  // others, keep the new paths when the cost (cfg.objective) is not worse (with a
  // temperature: worse by at most a slack drawn per step, below).
  LnsStepResult step(std::mt19937_64& rng, const StopCondition& stop);
  // Simulated annealing's acceptance: each step draws a slack s ~ Exponential(mean T)
  // and keeps a replan whose group got worse by at most s, so a step worse by d is
  // kept with probability exp(-d / T), as Metropolis's rule; SIPP's bound widens by s.
  // 0 (the default): never worse. The session's cost can then rise: its caller keeps
  // the best plan seen.
  void set_temperature(double t) { temperature_ = t; }

  // The counterfactual oracle behind the learned seed prior's labels: for each seed, the
  // group an agent-walk from it picks (`size` agents, every seed from the same random
  // state), replanned as a step would (same order rule and budget) and then taken back.
  // The plan is unchanged afterwards; `rng` advances as by one of those replans.
  std::vector<SeedTrial> try_seeds(const std::vector<int>& seeds, int size, std::mt19937_64& rng,
                                   const StopCondition& stop);

  int cost() const { return total_cost_; }  // in cfg.objective: sum_of_loss or SoC
  const Paths& paths() const { return paths_; }
  Solution solution() const { return to_solution(paths_); }
  long long steps() const { return steps_; }
  const GroupSelector& selector() const { return selector_; }
  const std::vector<int>& delays() const { return delay_; }  // cost minus lower bound
  const CollisionTable& collision_table() const { return ct_; }

 private:
  struct Blocked {
    VertexId v = kNoVertex;
    int t = 0;
  };
  void block_a_point(std::mt19937_64& rng);
  int take_out_group(int* lower_bound);
  int replan_group(int budget, int lower_bound, const StopCondition& stop);

  const Instance& ins_;
  const DistTable& dist_;
  RefinerConfig cfg_;
  Paths paths_;
  int agent_cost(const Path& p) const { return path_cost(p, cfg_.objective); }
  std::vector<int> cost_;   // per agent
  std::vector<int> delay_;  // cost minus dist(start, goal)
  int total_cost_ = 0;
  double temperature_ = 0;
  CollisionTable ct_;
  SippPlanner sipp_;
  GroupSelector selector_;
  std::vector<int> group_;
  Paths new_paths_;
  std::vector<int> scratch_times_;  // block_a_point's candidate times
  Blocked blocked_;                 // this step's blocked point (kNoVertex: none)
  std::vector<int> saved_group_;    // replan_orders > 1: the best order so far ...
  Paths saved_paths_;               // ... and its paths
  long long steps_ = 0;
  // Steps since one of this session's steps lowered the cost (not reset() nor
  // assign(): a helper that adopts others' plans still counts its own stall).
  long long steps_since_gain_ = 0;
  bool last_accepted_ = false;  // new_paths_ then holds the group's old paths
};

}  // namespace lagat
