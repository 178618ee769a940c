#pragma once
// Prioritized planning (Silver 2005) with SIPP: agents in some order, each
// planned against the paths of those before it. Incomplete, but quick; the
// refiner's tests and benchmark use it to get initial solutions.
#include <random>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/refine/sipp.hpp"

namespace lagat {

// A valid solution, or an empty one when `attempts` orders (the first two:
// longest distance first, then random ones) all failed or `stop` was reached.
// Every other attempt reserves the starts of agents not planned yet.
Solution plan_prioritized(const Instance& ins, const DistTable& dist, std::mt19937_64& rng,
                          int attempts = 10, const StopCondition& stop = {});

}  // namespace lagat
