#include "lagat/gen/rooms.hpp"

#include <algorithm>
#include <numeric>

#include "lagat/util/error.hpp"

namespace lagat::gen {

namespace {

// One wall segment: its cells, in order along the segment.
struct Segment {
  std::vector<int> cells;  // cell indices y*width+x
};

std::vector<Segment> wall_segments(const RoomsParams& p, int width) {
  std::vector<Segment> segs;
  for (int i = 0; i + 1 < p.rooms_x; ++i) {  // vertical walls
    const int x = (i + 1) * (p.room_width + 1) - 1;
    for (int j = 0; j < p.rooms_y; ++j) {
      Segment s;
      for (int k = 0; k < p.room_height; ++k)
        s.cells.push_back((j * (p.room_height + 1) + k) * width + x);
      segs.push_back(std::move(s));
    }
  }
  for (int i = 0; i + 1 < p.rooms_y; ++i) {  // horizontal walls
    const int y = (i + 1) * (p.room_height + 1) - 1;
    for (int j = 0; j < p.rooms_x; ++j) {
      Segment s;
      for (int k = 0; k < p.room_width; ++k)
        s.cells.push_back(y * width + j * (p.room_width + 1) + k);
      segs.push_back(std::move(s));
    }
  }
  return segs;
}

void check(const RoomsParams& p) {
  if (p.rooms_x < 1 || p.rooms_y < 1)
    throw Error("rooms: need at least one room in each direction");
  if (p.room_width < 1 || p.room_height < 1) throw Error("rooms: room sides must be at least 1");
  if (p.doors_per_wall < 1 || p.doors_per_wall > std::min(p.room_width, p.room_height))
    throw Error("rooms: doors per wall must lie in 1..min(room width, room height)");
  if (!(p.core_obstacle_ratio >= 0.0 && p.core_obstacle_ratio <= 1.0))
    throw Error("rooms: core obstacle ratio must lie in [0, 1]");
  const int expected = num_wall_segments(p) * p.doors_per_wall;
  if (!p.doors.empty() && static_cast<int>(p.doors.size()) != expected)
    throw Error("rooms: " + std::to_string(p.doors.size()) +
                " door offsets given, the layout has " + std::to_string(num_wall_segments(p)) +
                " wall segments x " + std::to_string(p.doors_per_wall) +
                " doors = " + std::to_string(expected));
}

// Offsets of the doors of segment `s` (length `len`): explicit or drawn distinct.
std::vector<int> door_offsets(const RoomsParams& p, size_t s, int len, Rng& rng) {
  std::vector<int> out;
  if (!p.doors.empty()) {
    for (int d = 0; d < p.doors_per_wall; ++d) {
      const int off = p.doors[s * p.doors_per_wall + d];
      if (off < 0 || off >= len)
        throw Error("rooms: door offset " + std::to_string(off) + " of wall segment " +
                    std::to_string(s) + " is outside 0.." + std::to_string(len - 1));
      out.push_back(off);
    }
    return out;
  }
  std::vector<int> all(len);
  std::iota(all.begin(), all.end(), 0);
  for (int d = 0; d < p.doors_per_wall; ++d) {
    const int j = static_cast<int>(uniform_int(rng, d, len - 1));
    std::swap(all[d], all[j]);
    out.push_back(all[d]);
  }
  return out;
}

}  // namespace

int num_wall_segments(const RoomsParams& p) {
  return (p.rooms_x - 1) * p.rooms_y + (p.rooms_y - 1) * p.rooms_x;
}

Grid generate_rooms(const RoomsParams& p, Rng& rng, const std::string& name) {
  check(p);
  const int width = p.rooms_x * p.room_width + p.rooms_x - 1;
  const int height = p.rooms_y * p.room_height + p.rooms_y - 1;
  if (static_cast<long long>(width) * height > 100000000LL) throw Error("rooms: map too large");
  std::vector<bool> free_cells(static_cast<size_t>(width) * height, true);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if ((x + 1) % (p.room_width + 1) == 0 || (y + 1) % (p.room_height + 1) == 0)
        free_cells[static_cast<size_t>(y) * width + x] = false;  // walls and crossings
  const auto segs = wall_segments(p, width);
  for (size_t s = 0; s < segs.size(); ++s)
    for (const int off : door_offsets(p, s, static_cast<int>(segs[s].cells.size()), rng))
      free_cells[segs[s].cells[off]] = true;
  std::vector<int> core;
  for (int ry = 0; ry < p.rooms_y; ++ry)
    for (int rx = 0; rx < p.rooms_x; ++rx)
      for (int y = 1; y + 1 < p.room_height; ++y)
        for (int x = 1; x + 1 < p.room_width; ++x)
          core.push_back((ry * (p.room_height + 1) + y) * width + rx * (p.room_width + 1) + x);
  const int blocked = static_cast<int>(static_cast<double>(core.size()) * p.core_obstacle_ratio);
  for (int i = 0; i < blocked; ++i) {
    const int j = static_cast<int>(uniform_int(rng, i, static_cast<int64_t>(core.size()) - 1));
    std::swap(core[i], core[j]);
    free_cells[core[i]] = false;
  }
  return Grid(width, height, free_cells, name);
}

}  // namespace lagat::gen
