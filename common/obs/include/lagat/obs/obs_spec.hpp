#pragma once
// The shape of MAGAT*'s input (docs/design.md §6): per agent 4 channels of a square
// field of view of side 2R+1 centred on the agent, plus the communication radius.
// Stored in model.json so that solve rebuilds exactly the features a model saw.
namespace lagat {

struct ObsSpec {
  static constexpr int kChannels = 4;
  // Channel order inside one agent's observation.
  static constexpr int kObstacles = 0;  // 1: blocked cell or outside the map
  static constexpr int kAgents = 1;     // 1: another agent stands there
  static constexpr int kGoal = 2;       // 1: the goal, or its projection on the FOV border
  static constexpr int kCostToGo = 3;   // (dist(v,g_i) - dist(Q[i],g_i)) / (2R), free v

  int fov_radius = 5;   // R_obs
  int comm_radius = 7;  // R_comm (Euclidean, inclusive; see comm_graph.hpp)

  int side() const { return 2 * fov_radius + 1; }
  int cells() const { return side() * side(); }
  int floats_per_agent() const { return kChannels * cells(); }
};

}  // namespace lagat
