#pragma once
// Small instances for the search tests: hand-made corridors and seeded random maps.
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "lagat/mapf/grid.hpp"
#include "lagat/mapf/instance.hpp"

namespace lagat::test {

inline std::shared_ptr<const Grid> grid_of(const std::vector<std::string>& rows) {
  std::string text = "type octile\nheight " + std::to_string(rows.size()) + "\nwidth " +
                     std::to_string(rows[0].size()) + "\nmap\n";
  for (const auto& r : rows) text += r + "\n";
  return std::make_shared<const Grid>(parse_movingai_map(text, "test.map"));
}

inline Instance instance_of(std::shared_ptr<const Grid> g, const std::vector<Cell>& starts,
                            const std::vector<Cell>& goals) {
  Instance ins;
  ins.grid = g;
  for (const Cell& c : starts) ins.starts.push_back(g->vertex(c));
  for (const Cell& c : goals) ins.goals.push_back(g->vertex(c));
  return ins;
}

// A seeded w x h map with `ratio` obstacles and n agents with distinct starts
// and goals in the largest component.
inline Instance random_instance(int w, int h, double ratio, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::string> rows(h, std::string(w, '.'));
  std::uniform_real_distribution<double> u(0, 1);
  for (auto& r : rows)
    for (auto& c : r)
      if (u(rng) < ratio) c = '@';
  auto g = grid_of(rows);
  std::vector<int> count(g->num_components(), 0);
  for (VertexId v = 0; v < g->num_vertices(); ++v) ++count[g->components()[v]];
  const int big = static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
  std::vector<VertexId> cells;
  for (VertexId v = 0; v < g->num_vertices(); ++v)
    if (g->components()[v] == big) cells.push_back(v);
  Instance ins;
  ins.grid = g;
  std::vector<VertexId> a = cells, b = cells;
  std::shuffle(a.begin(), a.end(), rng);
  std::shuffle(b.begin(), b.end(), rng);
  ins.starts.assign(a.begin(), a.begin() + n);
  ins.goals.assign(b.begin(), b.begin() + n);
  return ins;
}

}  // namespace lagat::test
