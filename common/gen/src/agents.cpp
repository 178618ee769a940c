#include "lagat/gen/agents.hpp"

#include <algorithm>

#include "lagat/util/error.hpp"

namespace lagat::gen {

namespace {

std::vector<int> component_sizes(const Grid& g) {
  std::vector<int> sizes(g.num_components(), 0);
  for (const int c : g.components()) ++sizes[c];
  return sizes;
}

// POGEMA's placing(): walk the free cells in random order; a cell of a component
// with a pending agent becomes that agent's goal, otherwise it becomes a new start
// if its component still has room for a start and a goal.
void place_disjoint(const Grid& g, int n, Rng& rng, Instance& ins) {
  std::vector<VertexId> order(g.num_vertices());
  for (VertexId v = 0; v < g.num_vertices(); ++v) order[v] = v;
  shuffle(order, rng);
  std::vector<int> room = component_sizes(g);
  std::vector<std::vector<int>> pending(room.size());
  ins.starts.clear();
  ins.goals.assign(n, kNoVertex);
  int done = 0;
  for (const VertexId v : order) {
    const int c = g.components()[v];
    if (!pending[c].empty()) {
      ins.goals[pending[c].back()] = v;
      pending[c].pop_back();
      if (++done == n) break;
    } else if (static_cast<int>(ins.starts.size()) < n && room[c] >= 2) {
      room[c] -= 2;
      pending[c].push_back(static_cast<int>(ins.starts.size()));
      ins.starts.push_back(v);
    }
  }
}

// Starts: the first n cells (of components with >= 2 cells) of a random order. Goals:
// per component, a random order of its cells handed out so that no agent gets its own
// start; the last agent of a full component swaps with an earlier one if needed.
void place_distinct(const Grid& g, int n, Rng& rng, Instance& ins) {
  const std::vector<int> sizes = component_sizes(g);
  std::vector<VertexId> order;
  for (VertexId v = 0; v < g.num_vertices(); ++v)
    if (sizes[g.components()[v]] >= 2) order.push_back(v);
  shuffle(order, rng);
  ins.starts.assign(order.begin(), order.begin() + n);
  ins.goals.assign(n, kNoVertex);
  std::vector<std::vector<VertexId>> pool(sizes.size());
  for (VertexId v = 0; v < g.num_vertices(); ++v) pool[g.components()[v]].push_back(v);
  for (auto& cells : pool) shuffle(cells, rng);
  std::vector<std::vector<int>> agents_of(sizes.size());
  for (int i = 0; i < n; ++i) {
    const int c = g.components()[ins.starts[i]];
    auto& cells = pool[c];
    if (cells.back() == ins.starts[i] && cells.size() >= 2)
      std::swap(cells.back(), cells[cells.size() - 2]);
    if (cells.back() != ins.starts[i]) {
      ins.goals[i] = cells.back();
      cells.pop_back();
    } else {  // only its own start is left: trade goals with an earlier agent
      const int j = agents_of[c].front();
      ins.goals[i] = ins.goals[j];
      ins.goals[j] = cells.back();
      cells.pop_back();
    }
    agents_of[c].push_back(i);
  }
}

}  // namespace

Placement parse_placement(const std::string& s) {
  if (s == "disjoint") return Placement::kDisjoint;
  if (s == "distinct") return Placement::kDistinct;
  throw Error("--placement: '" + s + "' is not 'disjoint' or 'distinct'");
}

std::string placement_name(Placement p) {
  return p == Placement::kDisjoint ? "disjoint" : "distinct";
}

int agent_capacity(const Grid& grid, Placement p) {
  int cap = 0;
  for (const int s : component_sizes(grid))
    if (s >= 2) cap += p == Placement::kDisjoint ? s / 2 : s;
  return cap;
}

Instance place_agents(std::shared_ptr<const Grid> grid, int n, Placement p, Rng& rng) {
  const Grid& g = *grid;
  const int cap = agent_capacity(g, p);
  if (n < 1 || n > cap)
    throw Error("map " + (g.name().empty() ? std::string("(generated)") : g.name()) + " (" +
                std::to_string(g.width()) + "x" + std::to_string(g.height()) + ", " +
                std::to_string(g.num_vertices()) + " free cells) cannot hold " + std::to_string(n) +
                " agents with " + placement_name(p) + " placement: at most " + std::to_string(cap));
  Instance ins;
  ins.grid = grid;
  if (p == Placement::kDisjoint)
    place_disjoint(g, n, rng, ins);
  else
    place_distinct(g, n, rng, ins);
  return ins;
}

}  // namespace lagat::gen
