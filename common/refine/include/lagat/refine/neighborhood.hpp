#pragma once
// How an LNS step picks the group of agents to replan (MAPF-LNS, Li et al.
// 2021, and lacam3): uniformly random agents (lacam3's choice), agents met by
// random walks that could shorten a delayed agent's path, or agents passing
// through a map area around a random junction. kAdaptive draws one of the three
// by weights that follow the loss each has recently removed (adaptive LNS);
// kBandit by Thompson sampling (BALANCE's top level). The group size is uniform in
// [min, max] or, with GroupSizeRule::kBandit, a power of two picked by a Thompson
// bandit per heuristic (BALANCE's bottom level). agent-walk starts from the most
// delayed of 8 sampled agents, or (SeedRule::kThompson) from a Thompson draw among the
// top-K most delayed agents, each with its own success posterior (ADDRESS), or
// (SeedRule::kLearned) the same with a learned prior (seed_prior.hpp) lent to each
// candidate's posterior, a two-armed bandit choosing per group between the prior and
// none, so a useless prior costs little. SeedRule::kTabu is MAPF-LNS's sweep: the most
// delayed agent not yet a seed since the sweep began, so every delayed agent seeds a group
// before any seeds a second.
#include <algorithm>
#include <array>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "lagat/mapf/dist_table.hpp"
#include "lagat/refine/bandit.hpp"
#include "lagat/refine/collision_table.hpp"
#include "lagat/refine/paths.hpp"
#include "lagat/refine/seed_features.hpp"
#include "lagat/refine/seed_prior.hpp"
#include "lagat/refine/seed_signals.hpp"

namespace lagat {

enum class Neighborhood { kAdaptive, kRandom, kAgentWalk, kMapArea, kBandit };
enum class GroupSizeRule { kUniform, kBandit };
enum class SeedRule { kTournament, kThompson, kLearned, kTabu };
// agent-walk's walks: kMembers from points of any member's path, each walk ending at its
// first move that could not shorten that member's path; kSeed (MAPF-LNS's) from the start
// and then random points of the seed's path, each walk choosing among the moves that
// could still shorten the seed's path until none is left.
enum class WalkRule { kMembers, kSeed };
// The order a group is replanned in: random (MAPF-LNS's), or an agent-walk group's seed
// first and the others in random order, so the delayed agent the walk was for takes the
// space its walk freed before the agents met there replan around it.
enum class ReplanOrder { kRandom, kSeedFirst };
const char* to_string(Neighborhood n);
const char* to_string(GroupSizeRule r);
const char* to_string(SeedRule r);
const char* to_string(WalkRule r);
const char* to_string(ReplanOrder r);
// The inverses of to_string; throw lagat::Error naming the valid names on others.
Neighborhood parse_neighborhood(const std::string& name);
GroupSizeRule parse_group_size_rule(const std::string& name);
SeedRule parse_seed_rule(const std::string& name);
WalkRule parse_walk_rule(const std::string& name);
ReplanOrder parse_replan_order(const std::string& name);

struct GroupRules {
  int min_size = 1, max_size = 30;  // capped at the agent count
  GroupSizeRule size_rule = GroupSizeRule::kUniform;
  SeedRule seed_rule = SeedRule::kTournament;
  int seed_top_k = 32;  // kThompson, kLearned: the seed is one of this many most delayed agents
  std::shared_ptr<const SeedPrior> prior;  // kLearned's (without one: as kThompson)
  WalkRule walk_rule = WalkRule::kMembers;
  // kLearned with a prior that uses the model's features: where the plan is offered to
  // MAGAT* and its signals are read (seed_signals.hpp); nullptr: those features unknown.
  std::shared_ptr<SeedSignalBoard> signals;
};

// The k most delayed agents with delay > 0, most delayed first (ties: lower index).
void most_delayed(const std::vector<int>& delay, int k, std::vector<int>* out);

class GroupSelector {
 public:
  GroupSelector(const DistTable& dist, int num_agents, const GroupRules& rules = {});

  // Fills `group` with distinct agents (as many as the drawn size, at most the agent
  // count) and returns the strategy used (never kAdaptive or kBandit). `delay[i]` =
  // path cost of i minus its lower bound.
  Neighborhood pick(Neighborhood mode, const Paths& paths, const std::vector<int>& delay,
                    const CollisionTable& ct, std::mt19937_64& rng, std::vector<int>* group);
  // Feeds back what the last pick achieved: `improvement` (cost removed, >= 0) for
  // `work` (the step's SIPP expansions: deterministic, unlike its time).
  void report(int improvement, double work);
  // From the next pick on, sizes are drawn uniformly in [max_size, wide_max] (capped at
  // the agent count; the size bandits are neither consulted nor fed), until widen(0).
  void widen(int wide_max) { wide_max_ = std::min(wide_max, num_agents_); }
  // The group an agent-walk from `seed` would pick (topped up with random agents to
  // `size`), for counterfactual labels (LnsSession::try_seeds): no bandit is consulted or fed.
  void pick_agent_walk_from(int seed, int size, const Paths& paths, const CollisionTable& ct,
                            std::mt19937_64& rng, std::vector<int>* group);
  double weight(Neighborhood n) const { return weights_[index(n)]; }
  int last_size() const { return last_size_; }
  int last_seed() const { return last_seed_; }  // agent-walk's seed agent (-1: none)
  const std::vector<int>& size_arms() const { return sizes_; }
  const ThompsonBandit& size_bandit(Neighborhood used) const { return size_bandits_[index(used)]; }
  const ThompsonBandit& heuristic_bandit() const { return heuristic_bandit_; }
  double seed_success(int agent) const { return seed_posterior_.mean(agent); }
  // kLearned: arm 0 = the candidates' own posteriors, arm 1 = with the learned prior.
  const ThompsonBandit& seed_source_bandit() const { return seed_source_bandit_; }
  int last_seed_source() const { return last_seed_source_; }  // -1: not kLearned

 private:
  static int index(Neighborhood n) { return static_cast<int>(n) - 1; }
  Neighborhood draw_heuristic(Neighborhood mode, std::mt19937_64& rng);
  int draw_size(Neighborhood used, std::mt19937_64& rng);
  int pick_seed(const Paths& paths, const std::vector<int>& delay, const CollisionTable& ct,
                std::mt19937_64& rng);
  int pick_tabu_seed(const std::vector<int>& delay);
  double prior_probability(int agent, int rank, const Paths& paths, const std::vector<int>& delay,
                           const CollisionTable& ct);
  void walk_from(int seed, int size, const Paths& paths, const CollisionTable& ct,
                 std::mt19937_64& rng, std::vector<int>* group);
  void walk_from_seed(int seed, int size, const Paths& paths, const CollisionTable& ct,
                      std::mt19937_64& rng, std::vector<int>* group);
  bool add(int agent, std::vector<int>* group);
  void pick_random(int size, std::mt19937_64& rng, std::vector<int>* group);
  void pick_agent_walk(int size, const Paths& paths, const std::vector<int>& delay,
                       const CollisionTable& ct, std::mt19937_64& rng, std::vector<int>* group);
  void pick_map_area(int size, const Paths& paths, const CollisionTable& ct, std::mt19937_64& rng,
                     std::vector<int>* group);

  const DistTable& dist_;
  const Grid& grid_;
  int num_agents_;
  GroupRules rules_;
  std::array<double, 3> weights_{1.0, 1.0, 1.0};  // kRandom, kAgentWalk, kMapArea
  ThompsonBandit heuristic_bandit_{3};            // the same three
  std::vector<int> sizes_;                        // GroupSizeRule::kBandit's arms
  std::array<ThompsonBandit, 3> size_bandits_;    // per heuristic
  ThompsonBandit seed_posterior_;                 // per agent: did seeding a group pay?
  ThompsonBandit seed_source_bandit_{2};          // kLearned: without / with the prior
  // kLearned's per-agent features, recomputed when the agent was in a group since or
  // they are kPriorRefresh picks old (others' paths change the path's heat slowly).
  std::vector<SeedFeatures> prior_features_;
  std::vector<long long> prior_pick_;            // the pick they were computed at (-1: never)
  std::shared_ptr<const ModelSignals> signals_;  // rules_.signals' latest, read per pick
  long long picks_ = 0;
  RewardScale heuristic_scale_, size_scale_;
  std::vector<int> top_;    // kThompson: candidate seeds
  std::vector<char> tabu_;  // kTabu: already a seed in this sweep
  int tabu_count_ = 0;
  // The last pick, for report().
  Neighborhood last_mode_ = Neighborhood::kRandom, last_used_ = Neighborhood::kRandom;
  int last_size_ = 0, last_size_arm_ = -1, last_seed_ = -1, last_seed_source_ = -1;
  std::vector<int> member_stamp_;  // per agent: stamp_ when in the group
  std::vector<int> vertex_stamp_;  // per vertex: stamp_ when seen by BFS
  std::vector<VertexId> queue_;
  std::vector<int> order_;       // agent permutation for random picks
  std::vector<VertexId> moves_;  // kSeed walks: the moves left to try
  int stamp_ = 0;
  int wide_max_ = 0;  // widen()'s largest size (<= rules_.max_size: not widened)
};

}  // namespace lagat
