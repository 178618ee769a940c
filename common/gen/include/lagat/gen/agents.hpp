#pragma once
// Random starts and goals: starts distinct, goals distinct, each goal in its start's
// 4-connected component and different from its own start.
#include <memory>
#include <string>

#include "lagat/gen/random.hpp"
#include "lagat/mapf/instance.hpp"

namespace lagat::gen {

enum class Placement {
  // POGEMA's placement: every start and goal is a different cell (no goal is any
  // agent's start). Needs sum over components of floor(size/2) >= n.
  kDisjoint,
  // MovingAI-style: a goal may be another agent's start. Needs n free cells in
  // components of at least two cells; what dense target/evaluation maps need.
  kDistinct,
};

Placement parse_placement(const std::string& s);  // "disjoint" | "distinct"; throws lagat::Error
std::string placement_name(Placement p);

// The most agents `grid` can hold under `p`.
int agent_capacity(const Grid& grid, Placement p);

// Draws n agents on `grid`. Throws lagat::Error ("map M (WxH, F free cells) cannot
// hold n agents ...") when n exceeds agent_capacity.
Instance place_agents(std::shared_ptr<const Grid> grid, int n, Placement p, Rng& rng);

}  // namespace lagat::gen
