#pragma once
// SVG pictures of MAPF instances and solutions (docs/solve.md "Pictures").
// One cell is one SVG unit; agents are coloured discs with their id, goals squares
// of the same colour. A solution is animated with SMIL (one <animateTransform> per
// agent, one key frame per timestep, linear in between), so the file plays in any
// browser offline; a click pauses and resumes it (inline script). Torch-free.
#include <string>
#include <vector>

#include "lagat/mapf/grid.hpp"

namespace lagat {

struct SvgOptions {
  double seconds_per_step = 0.3;  // animation speed
  int cell_px = 0;                // pixels per cell (0: about 720 px on the long side)
  std::string title;              // a line above the map
  // Per agent (empty: none): true draws the agent with a dashed outline (e.g. the
  // agents the deadlock detector released from guidance, solve render --trace).
  std::vector<bool> marked;
  std::string marked_label = "marked";  // what the legend calls them
};

// The map with agent i's start (disc) and goal (square) in colour i.
std::string render_instance_svg(const Grid& grid, const std::vector<Cell>& starts,
                                const std::vector<Cell>& goals, const SvgOptions& options);

// A solution: steps[t][i] is agent i's cell at timestep t (t = 0..makespan, as in a
// lacam3 result file). Throws lagat::Error when steps is empty or ragged.
std::string render_solution_svg(const Grid& grid, const std::vector<Cell>& goals,
                                const std::vector<std::vector<Cell>>& steps,
                                const SvgOptions& options);

// Agent i's colour, "#rrggbb": hues spread by the golden angle so neighbours differ.
std::string agent_colour(int i);

}  // namespace lagat
