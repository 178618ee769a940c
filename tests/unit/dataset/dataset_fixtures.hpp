#pragma once
// Small hand-made, valid datasets and instance directories for the dataset tests.
#include <filesystem>
#include <string>
#include <vector>

#include "lagat/dataset/trajectory_data.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/util/atomic_file.hpp"
#include "test_util.hpp"

namespace lagat::test {

inline std::shared_ptr<Grid> grid_from_rows(const std::vector<std::string>& rows,
                                            const std::string& name) {
  std::vector<bool> free_cells;
  for (const auto& r : rows)
    for (char c : r) free_cells.push_back(c == '.');
  return std::make_shared<Grid>(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()),
                                free_cells, name);
}

// Paths as (x, y) per agent per step -> a Solution on g.
inline Solution solution_of(const Grid& g, const std::vector<std::vector<Cell>>& steps) {
  Solution sol;
  for (const auto& row : steps) {
    Config q;
    for (const Cell& c : row) q.push_back(g.vertex(c));
    sol.push_back(q);
  }
  return sol;
}

struct HandMade {
  std::shared_ptr<Grid> grid;
  Instance ins;
  Solution sol;
};

// Map A, 5x4, all free: two agents, T = 2.
inline HandMade episode_a() {
  HandMade h;
  h.grid = grid_from_rows({".....", ".....", ".....", "....."}, "a.map");
  h.sol = solution_of(*h.grid, {{{0, 0}, {4, 3}}, {{1, 0}, {4, 2}}, {{2, 0}, {4, 1}}});
  h.ins.grid = h.grid;
  h.ins.starts = h.sol.front();
  h.ins.goals = h.sol.back();
  return h;
}

// Map B, 4x3 with one obstacle: three agents, T = 3 (agent 2 waits at its goal).
inline HandMade episode_b() {
  HandMade h;
  h.grid = grid_from_rows({"....", ".@..", "...."}, "b.map");
  h.sol = solution_of(*h.grid, {{{0, 0}, {3, 0}, {3, 2}},
                                {{0, 1}, {2, 0}, {3, 2}},
                                {{0, 2}, {1, 0}, {3, 2}},
                                {{1, 2}, {1, 0}, {3, 2}}});
  h.ins.grid = h.grid;
  h.ins.starts = h.sol.front();
  h.ins.goals = h.sol.back();
  return h;
}

inline Episode to_episode(const HandMade& h, int map_id, const std::string& id) {
  Episode e = Episode::from_solution(h.sol, h.ins.goals);
  e.instance_id = id;
  e.kind = "test";
  e.map_id = map_id;
  const Metrics m = compute_metrics(h.ins, h.sol);
  e.soc = m.soc;
  e.soc_lb = m.soc_lb;
  e.timeout_s = 1;
  return e;
}

// maps {a, b}; episodes a, b, a
inline TrajectoryData small_data() {
  TrajectoryData d;
  const HandMade a = episode_a(), b = episode_b();
  d.maps.push_back(StoredMap::from_grid(*a.grid, "a.map"));
  d.maps.push_back(StoredMap::from_grid(*b.grid, "b.map"));
  d.episodes.push_back(to_episode(a, 0, "ep-a"));
  d.episodes.push_back(to_episode(b, 1, "ep-b"));
  d.episodes.push_back(to_episode(a, 0, "ep-a2"));
  return d;
}

// An instance directory as gen_instances + expert leave it: maps/, scens/,
// index.csv, out/solutions/<id>.txt, out/expert.csv.
inline void write_instance(const ScratchDir& dir, const std::string& id, const HandMade& h) {
  dir.file("maps/" + h.grid->name(), to_movingai_map(*h.grid));
  dir.file("scens/" + id + ".scen", to_movingai_scen(h.ins, h.grid->name()));
}

}  // namespace lagat::test
