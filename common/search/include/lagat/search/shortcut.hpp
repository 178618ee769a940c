#pragma once
// Shortcutting a solution: when configuration t + k (k > 1) is one joint step
// away from configuration t (every agent stays or moves to a neighbour, no two
// agents swap), the configurations in between can be dropped. This never raises
// sum_of_loss, and it shortens the long, wandering first solutions LaCAM finds
// on dense instances; LaCAM* merges the shortcuts into its graph as new edges.
#include <vector>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/grid.hpp"

namespace lagat {

// True when `b` can follow `a` in one step (both collision-free configurations).
bool is_one_step(const Grid& g, const Config& a, const Config& b,
                 std::vector<int>* occupant_scratch);

// Greedy: from each kept configuration, jump to the farthest one within `window`
// steps that is one step away. Returns `plan` unchanged when nothing is skipped.
Solution shortcut(const Grid& g, const Solution& plan, int window);

}  // namespace lagat
