#pragma once
// LaCAM's two search levels. A high-level node (HNode) is a configuration with
// its LaCAM* bookkeeping (g, h, parent, neighbours for rewiring), PIBT
// priorities, and a breadth-first tree of low-level constraints (LNode: "agent
// who[d] must move to where[d]", for the first depth agents in priority order).
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/search/preference.hpp"

namespace lagat {

struct LNode {
  std::vector<int> who;
  std::vector<VertexId> where;
  int depth() const { return static_cast<int>(who.size()); }
};

class HNode {
 public:
  // `config` must outlive the node (the explored table owns it). Priorities as
  // PIBT: +1 per step away from the goal, back to the fractional tie-breaker at it.
  HNode(const Config& config, HNode* parent, int g, int h, const DistTable& dist,
        std::mt19937_64& rng);

  const Config& config() const { return *config_; }
  HNode* parent() const { return parent_; }
  const std::vector<HNode*>& neighbors() const { return neighbors_; }
  const std::vector<int>& order() const { return order_; }  // agents, highest priority first
  const std::vector<float>& priorities() const { return priorities_; }
  int g() const { return g_; }
  int h() const { return h_; }
  int f() const { return g_ + h_; }
  long long id() const { return id_; }  // creation index within its planner (root = 0)

  // Next low-level constraint set (breadth-first), or false when exhausted.
  // Each call that returns a set also expands it by the next agent's candidates.
  bool next_constraint(LNode* out, const Grid& g, std::mt19937_64& rng, long long* created);
  // Forget all generated constraints and start again from the empty one.
  void reset_constraints();
  bool constraints_exhausted() const { return head_ >= tree_.size(); }

  // PIBT guidance of this node (computed at most once), and the agents that
  // ignore it. Both are read by the planner; hooks may grow `unguided`.
  std::shared_ptr<const Guidance> guidance;
  bool guidance_done = false;
  std::vector<char> unguided;  // empty, or one flag per agent

 private:
  friend class Planner;
  void add_neighbor(HNode* n);
  const Config* config_;
  HNode* parent_;
  std::vector<HNode*> neighbors_;
  int g_, h_;
  long long id_ = 0;
  std::vector<float> priorities_;
  std::vector<int> order_;
  // The constraint tree, breadth-first: entries [head_, end) are the queue.
  // Each entry adds one (agent, vertex) to its parent entry's constraints.
  struct TreeEntry {
    int32_t parent;  // index in tree_, -1 for the empty root
    int32_t agent;
    VertexId where;
    int32_t depth;
  };
  std::vector<TreeEntry> tree_;
  size_t head_ = 0;
};

}  // namespace lagat
