#include "lagat/refine/sipp.hpp"

#include <algorithm>
#include <cassert>

#include "lagat/mapf/dist_table.hpp"

namespace lagat {

namespace {
constexpr int kStopCheckPeriod = 128;  // pops between two looks at the clock
}  // namespace

SippPlanner::SippPlanner(const Grid& grid)
    : grid_(grid),
      stamp_(grid.num_vertices(), 0),
      first_interval_(grid.num_vertices(), 0),
      num_intervals_(grid.num_vertices(), 0),
      cache_(grid.num_vertices()) {}

void SippPlanner::reset_search() {
  ++search_id_;
  keys_.clear();
  nodes_.clear();
  open_.clear();
}

void SippPlanner::compute_intervals(VertexId v, const CollisionTable& ct,
                                    std::vector<Interval>* out) const {
  out->clear();
  const int rest = ct.rest_from(v);
  const int limit = std::min(ct.horizon(), rest);
  const int32_t* row = ct.row(v);
  int begin = 0;
  for (int t = 0; t < limit; ++t) {
    if (row[t] < 0) continue;
    if (begin < t) out->push_back({begin, t - 1});
    begin = t + 1;
  }
  if (rest == CollisionTable::kNever) {
    out->push_back({begin, kOpenEnd});
  } else if (begin < rest) {
    out->push_back({begin, rest - 1});
  }
}

std::pair<int, int> SippPlanner::intervals_of(VertexId v, const CollisionTable& ct) {
  if (stamp_[v] != search_id_) {
    stamp_[v] = search_id_;
    CachedIntervals& c = cache_[v];
    if (c.table_id != ct.id() || c.version != ct.version(v)) {
      compute_intervals(v, ct, &c.intervals);
      c.table_id = ct.id();
      c.version = ct.version(v);
    }
    first_interval_[v] = static_cast<int>(keys_.size());
    num_intervals_[v] = static_cast<int>(c.intervals.size());
    for (const Interval& iv : c.intervals) keys_.push_back({iv, -1, -1});
  }
  return {first_interval_[v], first_interval_[v] + num_intervals_[v]};
}

// Label A = (t_a, g_a) dominates (t, g) in the same interval when it arrives no
// later and, after waiting until t, has no higher loss: g_a + (t - t_a) <= g
// (waiting elsewhere than the goal costs one per step).
bool SippPlanner::dominated(int interval, int t, int g, int except_node) const {
  for (int s : {keys_[interval].earliest_node, keys_[interval].slack_node}) {
    if (s < 0 || s == except_node) continue;
    const Node& a = nodes_[s];
    if (a.t <= t && a.g - a.t <= g - t) return true;
  }
  return false;
}

void SippPlanner::record(int interval, int node) {
  const Node& n = nodes_[node];
  int& e = keys_[interval].earliest_node;
  if (e < 0 || n.t < nodes_[e].t || (n.t == nodes_[e].t && n.g < nodes_[e].g)) e = node;
  int& s = keys_[interval].slack_node;
  if (s < 0 || n.t - n.g > nodes_[s].t - nodes_[s].g ||
      (n.t - n.g == nodes_[s].t - nodes_[s].g && n.t < nodes_[s].t))
    s = node;
}

void SippPlanner::push(VertexId v, int interval, int t, int g, int parent, int h) {
  if (dominated(interval, t, g, -1)) return;
  const int node = static_cast<int>(nodes_.size());
  nodes_.push_back({v, interval, t, g, parent});
  record(interval, node);
  open_.push_back({g + h, g, node});
  std::push_heap(open_.begin(), open_.end(), Worse{});
}

void SippPlanner::expand(int node_index, const SippRequest& req, const CollisionTable& ct) {
  const Node cur = nodes_[node_index];
  const int cur_end = keys_[cur.interval].interval.end;
  // Waiting at the goal is free for the loss (not for the arrival time).
  const bool free_wait = cur.v == req.goal && !req.minimise_time;
  const int horizon = ct.horizon();
  const std::vector<int>& h = *req.cost_to_go;
  for (VertexId u : grid_.neighbors(cur.v)) {
    const int hu = h[u];
    if (hu >= DistTable::kUnreachable) continue;
    const auto [lo, hi] = intervals_of(u, ct);
    for (int k = lo; k < hi; ++k) {
      const Interval next = keys_[k].interval;
      if (next.begin > cur_end + 1) break;
      if (next.end < cur.t + 1) continue;
      const int first = std::max(cur.t, next.begin - 1);
      const int last = std::min(cur_end, next.end - 1);
      int depart = first;  // earliest departure without a swap
      while (depart <= last && depart < horizon && ct.swap_conflict(cur.v, u, depart)) ++depart;
      if (depart > last) continue;
      const int g = cur.g + (free_wait ? 1 : depart + 1 - cur.t);
      if (g + hu > req.max_cost) continue;
      push(u, k, depart + 1, g, node_index, hu);
      if (!free_wait) continue;
      // Waiting at the goal is free: also leave as late as possible.
      int late = last;
      while (late > depart && late < horizon && ct.swap_conflict(cur.v, u, late)) --late;
      if (late > depart) push(u, k, late + 1, g, node_index, hu);
    }
  }
}

Path SippPlanner::backtrack(int node_index) const {
  Path path(nodes_[node_index].t + 1);
  int child = node_index;
  path[nodes_[child].t] = nodes_[child].v;
  for (int p = nodes_[child].parent; p >= 0; child = p, p = nodes_[p].parent)
    for (int t = nodes_[p].t; t < nodes_[child].t; ++t) path[t] = nodes_[p].v;
  return path;
}

Path SippPlanner::plan(const SippRequest& req, const CollisionTable& ct,
                       const StopCondition& stop) {
  assert(req.cost_to_go != nullptr);
  reset_search();
  const int h_start = (*req.cost_to_go)[req.start];
  if (h_start >= DistTable::kUnreachable || h_start > req.max_cost) return {};
  const auto [lo, hi] = intervals_of(req.start, ct);
  if (lo == hi || keys_[lo].interval.begin != 0) return {};  // start taken at t = 0
  push(req.start, lo, 0, 0, -1, h_start);
  for (long long pops = 0; !open_.empty(); ++pops) {
    if (pops % kStopCheckPeriod == 0 && stop.reached()) return {};
    if (static_cast<long long>(nodes_.size()) > req.max_nodes) return {};
    std::pop_heap(open_.begin(), open_.end(), Worse{});
    const int node = open_.back().node;
    open_.pop_back();
    const Node& n = nodes_[node];
    if (dominated(n.interval, n.t, n.g, node)) continue;
    if (n.v == req.goal && keys_[n.interval].interval.end == kOpenEnd) return backtrack(node);
    ++expansions_;
    expand(node, req, ct);
  }
  return {};
}

}  // namespace lagat
