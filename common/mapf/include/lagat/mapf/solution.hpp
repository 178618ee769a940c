#pragma once
// Solution checks and the metrics lacam3 reports (same definitions as its
// metrics.cpp, so numbers compare one to one).
#include <optional>
#include <string>
#include <vector>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"

namespace lagat {

enum class ViolationKind {
  kEmpty,           // no configurations at all
  kMissingAgent,    // a configuration with the wrong number of agents
  kBlockedCell,     // a position off the map or on an obstacle
  kWrongStart,      // t = 0 differs from the starts
  kWrongGoal,       // t = T differs from the goals
  kJump,            // a move to a non-adjacent cell
  kVertexConflict,  // two agents on one vertex
  kSwapConflict,    // two agents swapping along an edge
};
const char* to_string(ViolationKind k);

struct Violation {
  ViolationKind kind;
  int step = 0;        // timestep t where it happens
  int agent = -1;      // first agent involved (-1 when not about one agent)
  int other = -1;      // second agent for conflicts
  std::string detail;  // extra words (e.g. how many agents a config holds)
  std::string describe() const;
};

// The first violation in time order (then by agent), or nullopt if valid.
std::optional<Violation> find_violation(const Instance& ins, const Solution& sol);
// Same for positions read from a file (cells may be blocked or off the map).
std::optional<Violation> find_violation(const Instance& ins,
                                        const std::vector<std::vector<Cell>>& cells);
// Cells -> vertex ids; call only after find_violation(cells) found nothing.
Solution to_solution(const Grid& g, const std::vector<std::vector<Cell>>& cells);

// What anytime refinement minimises: lacam3's sum_of_loss (steps not spent
// staying at the goal; Markovian, so LaCAM*'s own edge cost) or the sum of costs
// (SoC, each agent's last arrival at its goal: the quality docs/design.md §1 reports).
enum class Objective { kLoss, kSoc };
const char* to_string(Objective o);                  // "loss", "soc"
Objective parse_objective(const std::string& name);  // throws lagat::Error on other names

struct Metrics {
  int soc = 0, soc_lb = 0;
  int makespan = 0, makespan_lb = 0;
  int sum_of_loss = 0, sum_of_loss_lb = 0;
};

// Arrival time of agent i: last t at which it is not yet resting at its final vertex.
int path_cost(const Solution& sol, int i);
int sum_of_costs(const Solution& sol);
int makespan(const Solution& sol);
int sum_of_loss(const Solution& sol);
// sum_of_loss or sum_of_costs.
int solution_cost(const Solution& sol, Objective objective);
int sum_of_costs_lower_bound(const Instance& ins, const DistTable& dist);
int makespan_lower_bound(const Instance& ins, const DistTable& dist);
Metrics compute_metrics(const Instance& ins, const Solution& sol, const DistTable& dist);
Metrics compute_metrics(const Instance& ins, const Solution& sol);

}  // namespace lagat
