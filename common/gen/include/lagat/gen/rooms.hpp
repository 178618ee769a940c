#pragma once
// Room layouts: a rooms_x x rooms_y grid of room_width x room_height rooms split by
// 1-cell walls (no outer wall); wall crossings are blocked and every wall segment
// between two neighbouring rooms has `doors_per_wall` door cells. Optionally each
// room's core (the room minus a free 1-cell ring, so every room stays connected
// through its ring) gets random obstacles.
#include <string>
#include <vector>

#include "lagat/gen/random.hpp"
#include "lagat/mapf/grid.hpp"

namespace lagat::gen {

struct RoomsParams {
  int rooms_x = 4, rooms_y = 4;
  int room_width = 5, room_height = 5;
  int doors_per_wall = 1;
  // Explicit door offsets (0-based, along the segment), doors_per_wall per segment:
  // first the vertical walls left to right, each top to bottom, then the horizontal
  // walls top to bottom, each left to right. Empty: drawn at random (distinct offsets).
  std::vector<int> doors;
  // Exactly int(core_cells * core_obstacle_ratio) of all rooms' core cells, chosen
  // uniformly at random, are blocked.
  double core_obstacle_ratio = 0.0;
};

// Width rooms_x*room_width + rooms_x-1, height likewise. Draws the doors (if not given)
// and then the core obstacles from `rng`. Throws lagat::Error on bad parameters.
Grid generate_rooms(const RoomsParams& p, Rng& rng, const std::string& name = "");

// Number of wall segments, i.e. doors.size() / doors_per_wall for an explicit list.
int num_wall_segments(const RoomsParams& p);

}  // namespace lagat::gen
