#pragma once
// Small hand-made instances with one valid solution and one solution per
// violation kind, shared by the solution and `solve check` tests.
#include <string>
#include <vector>

#include "lagat/mapf/result_io.hpp"

namespace lagat::test {

// 3x3 map with an obstacle in the centre:
//   . . .
//   . @ .
//   . . .
inline const char* kRingMap = "type octile\nheight 3\nwidth 3\nmap\n...\n.@.\n...\n";

struct Case {
  std::string name;
  std::vector<Cell> starts, goals;
  std::vector<std::vector<Cell>> solution;
  bool valid;
  ViolationKind kind;  // when !valid
  int step, agent;     // where the first violation is
};

inline std::vector<Case> ring_cases() {
  using C = std::vector<Cell>;
  return {
      {"valid",
       {{0, 0}, {2, 2}},
       {{2, 0}, {0, 2}},
       {C{{0, 0}, {2, 2}}, C{{1, 0}, {1, 2}}, C{{2, 0}, {0, 2}}},
       true,
       ViolationKind::kEmpty,
       0,
       0},
      {"wait_then_go",
       {{0, 0}, {1, 0}},
       {{1, 0}, {2, 0}},
       {C{{0, 0}, {1, 0}}, C{{0, 0}, {2, 0}}, C{{1, 0}, {2, 0}}},
       true,
       ViolationKind::kEmpty,
       0,
       0},
      {"vertex_conflict",
       {{0, 0}, {2, 0}},
       {{2, 0}, {0, 0}},
       {C{{0, 0}, {2, 0}}, C{{1, 0}, {1, 0}}, C{{2, 0}, {0, 0}}},
       false,
       ViolationKind::kVertexConflict,
       1,
       0},
      {"swap_conflict",
       {{0, 0}, {1, 0}},
       {{1, 0}, {0, 0}},
       {C{{0, 0}, {1, 0}}, C{{1, 0}, {0, 0}}},
       false,
       ViolationKind::kSwapConflict,
       1,
       0},
      {"jump",
       {{0, 0}, {2, 2}},
       {{2, 0}, {2, 2}},
       {C{{0, 0}, {2, 2}}, C{{2, 0}, {2, 2}}},
       false,
       ViolationKind::kJump,
       1,
       0},
      {"blocked_cell",
       {{0, 1}, {2, 2}},
       {{2, 1}, {2, 2}},
       {C{{0, 1}, {2, 2}}, C{{1, 1}, {2, 2}}, C{{2, 1}, {2, 2}}},
       false,
       ViolationKind::kBlockedCell,
       1,
       0},
      {"wrong_start",
       {{0, 0}, {2, 2}},
       {{1, 0}, {2, 2}},
       {C{{0, 1}, {2, 2}}, C{{0, 0}, {2, 2}}, C{{1, 0}, {2, 2}}},
       false,
       ViolationKind::kWrongStart,
       0,
       0},
      {"wrong_goal",
       {{0, 0}, {2, 2}},
       {{2, 0}, {2, 2}},
       {C{{0, 0}, {2, 2}}, C{{1, 0}, {2, 2}}},
       false,
       ViolationKind::kWrongGoal,
       1,
       0},
      {"missing_agent",
       {{0, 0}, {2, 2}},
       {{1, 0}, {2, 2}},
       {C{{0, 0}, {2, 2}}, C{{1, 0}}},
       false,
       ViolationKind::kMissingAgent,
       1,
       -1},
  };
}

inline std::string scen_of(const Case& c) {
  std::string s = "version 1\n";
  for (size_t i = 0; i < c.starts.size(); ++i)
    s += "0\tring.map\t3\t3\t" + std::to_string(c.starts[i].x) + "\t" +
         std::to_string(c.starts[i].y) + "\t" + std::to_string(c.goals[i].x) + "\t" +
         std::to_string(c.goals[i].y) + "\t0\n";
  return s;
}

inline ResultFile result_of(const Case& c) {
  ResultFile r;
  r.fields = {
      {"agents", std::to_string(c.starts.size())}, {"map_file", "ring.map"}, {"solved", "1"}};
  r.starts = c.starts;
  r.goals = c.goals;
  r.solution = c.solution;
  return r;
}

}  // namespace lagat::test
