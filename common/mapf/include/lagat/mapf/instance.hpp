#pragma once
// A MAPF instance: a grid plus distinct starts and distinct goals, each goal
// reachable from its start.
#include <memory>
#include <string>
#include <vector>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/grid.hpp"

namespace lagat {

struct Instance {
  std::shared_ptr<const Grid> grid;
  Config starts;
  Config goals;
  std::string map_path;   // where the grid came from (may be empty)
  std::string scen_path;  // where the agents came from (may be empty)

  int num_agents() const { return static_cast<int>(starts.size()); }
};

// Throws lagat::Error naming the agent when starts/goals are not distinct, of
// different sizes, or a goal is unreachable from its start. `origin` prefixes
// the message (e.g. the scen file).
void check_instance(const Instance& ins, const std::string& origin);

// Loads the first `n` agents of a MovingAI .scen on `grid` (n <= 0: all agents).
// Throws ParseError (file, line) for malformed lines, starts/goals off the map
// or on obstacles, duplicates, unreachable goals, and n larger than the file.
Instance load_instance(std::shared_ptr<const Grid> grid, const std::string& scen_path, int n);
// The same on .scen text already read; `origin` names it in errors.
Instance parse_scen(std::shared_ptr<const Grid> grid, const std::string& text,
                    const std::string& origin, int n);
Instance load_instance(const std::string& map_path, const std::string& scen_path, int n);

// MovingAI .scen text: 'version 1', then 'bucket map W H sx sy gx gy optimal'
// rows (tab-separated; optimal = 4-connected shortest-path length, bucket = optimal/4).
std::string to_movingai_scen(const Instance& ins, const std::string& map_name);

}  // namespace lagat
