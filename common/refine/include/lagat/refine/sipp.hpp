#pragma once
// Safe-interval path planning (Phillips & Likhachev 2011) for one agent against
// the paths in a CollisionTable, minimising the path's loss (lacam3's sum_of_loss
// term: every step counts except staying at the goal) or, with
// SippRequest::minimise_time, its arrival time (the SoC term). The agent avoids vertex
// and swap conflicts with every enrolled path and must be able to rest at its
// goal forever once it arrives (nobody enrolled uses the goal afterwards).
// A SippPlanner owns its search buffers, so repeated calls allocate nothing
// once warmed up; use one per thread.
#include <atomic>
#include <climits>
#include <vector>

#include "lagat/mapf/grid.hpp"
#include "lagat/refine/collision_table.hpp"
#include "lagat/refine/paths.hpp"
#include "lagat/util/deadline.hpp"

namespace lagat {

// When a long computation must give up: a deadline and/or an external flag.
struct StopCondition {
  const Deadline* deadline = nullptr;
  const std::atomic<bool>* stop = nullptr;
  bool reached() const {
    return (stop != nullptr && stop->load(std::memory_order_relaxed)) ||
           (deadline != nullptr && deadline->expired());
  }
};

struct SippRequest {
  VertexId start = kNoVertex;
  VertexId goal = kNoVertex;
  const std::vector<int>* cost_to_go = nullptr;  // distances to `goal` (DistTable row)
  int max_cost = INT_MAX;                        // prune plans whose cost would exceed this
  long long max_nodes = 1'000'000;               // give up (no path) past this many labels
  // Minimise the arrival time at the goal (the agent's SoC term) instead of the
  // loss: waiting at the goal before the final arrival then costs like any wait.
  bool minimise_time = false;
};

class SippPlanner {
 public:
  explicit SippPlanner(const Grid& grid);

  // A minimum-cost path from start to goal (trimmed at arrival), or an empty
  // path when none within max_cost exists or `stop` was reached first.
  Path plan(const SippRequest& req, const CollisionTable& ct, const StopCondition& stop = {});

  long long expansions() const { return expansions_; }  // total over all calls

 private:
  struct Interval {
    int begin, end;  // inclusive; end = kOpenEnd for the last, unbounded one
  };
  struct Node {
    VertexId v;
    int interval;  // index into keys_
    int t;         // arrival time at v
    int g;         // cost so far (loss, or t with minimise_time)
    int parent;    // node index, -1 at the start
  };
  struct HeapEntry {
    int f, g, node;
  };
  // Heap order: lowest f first, then highest g (deeper), then oldest node.
  struct Worse {
    bool operator()(const HeapEntry& a, const HeapEntry& b) const {
      if (a.f != b.f) return a.f > b.f;
      if (a.g != b.g) return a.g < b.g;
      return a.node > b.node;
    }
  };
  // Safe intervals of one vertex, kept across searches while the vertex's
  // entries in the collision table stay the same.
  struct CachedIntervals {
    uint64_t table_id = 0;
    uint32_t version = 0;
    std::vector<Interval> intervals;
  };
  static constexpr int kOpenEnd = INT_MAX / 2;

  void compute_intervals(VertexId v, const CollisionTable& ct, std::vector<Interval>* out) const;

  void reset_search();
  // Index range of v's safe intervals in keys_, set up on first use per search.
  std::pair<int, int> intervals_of(VertexId v, const CollisionTable& ct);
  bool dominated(int interval, int t, int g, int except_node) const;
  void record(int interval, int node);
  void push(VertexId v, int interval, int t, int g, int parent, int h);
  void expand(int node_index, const SippRequest& req, const CollisionTable& ct);
  Path backtrack(int node_index) const;

  const Grid& grid_;
  int search_id_ = 0;
  std::vector<int> stamp_;  // per vertex: search_id_ when its intervals are valid
  std::vector<int> first_interval_, num_intervals_;
  // This search's (vertex, interval) keys, intervals copied from cache_, with the
  // generated labels kept for dominance: earliest arrival and most free waiting
  // at the goal (t - g), as node indices (-1 = none).
  struct Key {
    Interval interval;
    int earliest_node = -1, slack_node = -1;
  };
  std::vector<Key> keys_;
  std::vector<CachedIntervals> cache_;  // per vertex
  std::vector<Node> nodes_;
  std::vector<HeapEntry> open_;
  long long expansions_ = 0;
};

}  // namespace lagat
