#pragma once
// How an LNS step picks the group of agents to replan (MAPF-LNS, Li et al.
// 2021, and lacam3): uniformly random agents (lacam3's choice), agents met by
// random walks that could shorten a delayed agent's path, or agents passing
// through a map area around a random junction. kAdaptive draws one of the three
// by weights that follow the loss each has recently removed (adaptive LNS).
#include <array>
#include <random>
#include <vector>

#include "lagat/mapf/dist_table.hpp"
#include "lagat/refine/collision_table.hpp"
#include "lagat/refine/paths.hpp"

namespace lagat {

enum class Neighborhood { kAdaptive, kRandom, kAgentWalk, kMapArea };
const char* to_string(Neighborhood n);

class GroupSelector {
 public:
  GroupSelector(const DistTable& dist, int num_agents);

  // Fills `group` with up to `size` distinct agents and returns the strategy
  // used (never kAdaptive). `delay[i]` = path loss of i minus its lower bound.
  Neighborhood pick(Neighborhood mode, int size, const Paths& paths, const std::vector<int>& delay,
                    const CollisionTable& ct, std::mt19937_64& rng, std::vector<int>* group);
  // Feeds back what a step with `used` achieved (loss removed, >= 0).
  void report(Neighborhood used, int improvement, int group_size);
  double weight(Neighborhood n) const { return weights_[index(n)]; }

 private:
  static int index(Neighborhood n) { return static_cast<int>(n) - 1; }
  bool add(int agent, std::vector<int>* group);
  void pick_random(int size, std::mt19937_64& rng, std::vector<int>* group);
  void pick_agent_walk(int size, const Paths& paths, const std::vector<int>& delay,
                       const CollisionTable& ct, std::mt19937_64& rng, std::vector<int>* group);
  void pick_map_area(int size, const Paths& paths, const CollisionTable& ct, std::mt19937_64& rng,
                     std::vector<int>* group);

  const DistTable& dist_;
  const Grid& grid_;
  int num_agents_;
  std::array<double, 3> weights_{1.0, 1.0, 1.0};  // kRandom, kAgentWalk, kMapArea
  std::vector<int> member_stamp_;                 // per agent: stamp_ when in the group
  std::vector<int> vertex_stamp_;                 // per vertex: stamp_ when seen by BFS
  std::vector<VertexId> queue_;
  std::vector<int> order_;  // agent permutation for random picks
  int stamp_ = 0;
};

}  // namespace lagat
