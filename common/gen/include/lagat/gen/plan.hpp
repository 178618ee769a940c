#pragma once
// What a gen_instances run produces, before anything is generated: one InstanceSpec
// per instance (id, kind, agents, seed, file paths). Instance k's content depends
// only on its spec (the seed is derived from the run's seed and the id), so shard i/N
// (the specs with k % N == i) writes exactly the files the unsharded run writes.
#include <cstdint>
#include <string>
#include <vector>

#include "lagat/gen/agents.hpp"
#include "lagat/gen/maze.hpp"
#include "lagat/gen/random_map.hpp"

namespace lagat::gen {

struct InstanceSpec {
  long long k = 0;  // position in the run; shard i/N owns k % N == i
  std::string id;
  std::string kind;  // maze | random | target | eval
  int agents = 0;
  uint64_t seed = 0;
  std::string map;   // relative to the output directory
  std::string scen;  // relative to the output directory
};

// Pre-training (docs/design.md §3, MAPF-GPT protocol): kind of instance k is maze for a
// maze_ratio share spread evenly over k (exact for every prefix), agents cycle
// through `agents`; one map per instance, maps/<id>.map.
struct PretrainOptions {
  long long count = 21000;
  double maze_ratio = 0.8;
  std::vector<int> agents = {16, 24, 32};
  MazeRange maze;
  RandomMapRange random;
  Placement placement = Placement::kDisjoint;
  uint64_t seed = 0;
  int max_map_draws = 1000;  // redraws of a map outside the ratio band or too small
};

// Target-map (fine-tuning) and evaluation instances on one map, maps/<map_name>.map.
struct FixedMapOptions {
  std::string map_name;
  std::vector<int> agents;
  long long count = 1000;  // target: instances (agents cycle through `agents`)
  int per = 32;            // eval: instances per agent count
  Placement placement = Placement::kDistinct;
  uint64_t seed = 0;
};

bool pretrain_is_maze(long long k, double maze_ratio);
std::vector<InstanceSpec> pretrain_plan(const PretrainOptions& o);
// ids target-000000 ...
std::vector<InstanceSpec> target_plan(const FixedMapOptions& o);
// ids eval-<map>-<agents, 3 digits>-<j, 3 digits>, k = agent-count position * per + j
std::vector<InstanceSpec> eval_plan(const FixedMapOptions& o);

// The pre-training instance of `spec`: its map (maze or random, redrawn while the
// maze ratio is outside the band or the map cannot hold the agents) and agents,
// all from instance_rng(spec.seed, spec.id). Throws lagat::Error after max_map_draws failures.
Instance make_pretrain_instance(const InstanceSpec& spec, const PretrainOptions& o);
// Agents for `spec` on a fixed map, from instance_rng(spec.seed, spec.id).
Instance make_fixed_map_instance(const InstanceSpec& spec, std::shared_ptr<const Grid> grid,
                                 Placement p);

}  // namespace lagat::gen
