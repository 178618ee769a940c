#pragma once
// Per-agent paths, the refiner's working form of a solution. A path holds the
// agent's vertices at t = 0..T_i, trimmed at its arrival T_i (the last time it
// is not yet resting at its goal for good); a solution pads shorter paths with
// their last vertex.
#include <vector>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/solution.hpp"

namespace lagat {

using Path = std::vector<VertexId>;
using Paths = std::vector<Path>;

// Splits a solution into trimmed per-agent paths (each at least one vertex long).
Paths to_paths(const Solution& sol);
// Joins paths into configurations t = 0..max T_i, padding each path with its end.
Solution to_solution(const Paths& paths);
// Steps not spent staying at the path's end vertex (lacam3's path loss);
// sum over agents = sum_of_loss of the joined solution.
int path_loss(const Path& path);
// The agent's arrival time T_i (its term of the sum of costs): the last t at
// which it is not at the path's end vertex, plus one; 0 if it never leaves it.
int path_arrival(const Path& path);
// The path's term of `objective`: path_loss or path_arrival.
inline int path_cost(const Path& path, Objective objective) {
  return objective == Objective::kSoc ? path_arrival(path) : path_loss(path);
}

}  // namespace lagat
