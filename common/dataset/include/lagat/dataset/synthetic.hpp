#pragma once
// Synthetic trajectories for benchmarks (loader_bench, model_bench --train):
// `episodes` random size x size maps with 20% obstacles, like the pre-training
// ones, each with `agents` agents doing `steps` random-walk moves (not
// collision-free: the loader never validates, and the cost of featurising or
// training on a configuration does not depend on it).
#include <cstdint>

#include "lagat/dataset/trajectory_data.hpp"

namespace lagat {

TrajectoryData synthetic_trajectories(int episodes, int agents, int size, int steps, uint64_t seed);

}  // namespace lagat
